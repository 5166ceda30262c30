// The scalar types the physics core is compiled for.
//
// Physics code is templated on its scalar T and instantiated explicitly for
// exactly these two types (extern template in the public headers, the
// definitions in src/core/*_instantiations.cc). Jet has 8 derivative slots:
// the fitting layer differentiates with stride 8 in as many passes as needed.

#ifndef HYDROFIT_SCALAR_H_
#define HYDROFIT_SCALAR_H_

#include <type_traits>

#include <ceres/jet.h>

namespace hydrofit {

/// Number of derivative slots of the Jet scalar.
inline constexpr int kJetSize = 8;
/// The automatic-differentiation scalar of the core.
using Jet = ceres::Jet<double, kJetSize>;

/// The value (scalar part) of a double or a Jet.
inline double Value(double x) { return x; }
inline double Value(const Jet& x) { return x.a; }

template <typename T>
inline constexpr bool kIsJet = !std::is_same_v<T, double>;

}  // namespace hydrofit

#endif  // HYDROFIT_SCALAR_H_
