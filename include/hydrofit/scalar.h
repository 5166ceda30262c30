// The scalar types the physics core is compiled for.
//
// Physics code is templated on its scalar T and instantiated explicitly for
// double and for ceres::Jet<double, N> at a few widths N (extern template in
// the public headers, the definitions in src/core/instantiate_*.cc, one file
// per scalar so they compile in parallel). A fit or a sensitivity study of n
// parameters uses the narrowest compiled width >= n (JetWidthFor), so it pays
// for about n derivative slots, not 8; above 8 it differentiates with stride 8
// in as many passes as needed.

#ifndef HYDROFIT_SCALAR_H_
#define HYDROFIT_SCALAR_H_

#include <type_traits>
#include <utility>

#include <ceres/jet.h>

namespace hydrofit {

/// A Jet of N derivative slots.
template <int N>
using JetN = ceres::Jet<double, N>;

/// The widest compiled width (the stride of multi-pass differentiation).
inline constexpr int kJetSize = 8;
/// The widest automatic-differentiation scalar of the core.
using Jet = JetN<kJetSize>;

/// Calls X(N) for every compiled Jet width N. Adding a width here compiles
/// the core for it (src/core/instantiate_jet<N>.cc must exist).
#define HYDROFIT_FOR_EACH_JET_WIDTH(X) X(1) X(2) X(3) X(4) X(6) X(8)

/// The narrowest compiled width with at least n slots (kJetSize for n > 8).
constexpr int JetWidthFor(int n) {
  return n <= 1 ? 1 : n <= 2 ? 2 : n <= 3 ? 3 : n <= 4 ? 4 : n <= 6 ? 6 : 8;
}

/// Calls f(std::integral_constant<int, W>()) for W = JetWidthFor(n), so that
/// f can instantiate its work on JetN<W>.
template <typename F>
decltype(auto) WithJetWidth(int n, F&& f) {
  switch (JetWidthFor(n)) {
    case 1:
      return std::forward<F>(f)(std::integral_constant<int, 1>());
    case 2:
      return std::forward<F>(f)(std::integral_constant<int, 2>());
    case 3:
      return std::forward<F>(f)(std::integral_constant<int, 3>());
    case 4:
      return std::forward<F>(f)(std::integral_constant<int, 4>());
    case 6:
      return std::forward<F>(f)(std::integral_constant<int, 6>());
    default:
      return std::forward<F>(f)(std::integral_constant<int, 8>());
  }
}

/// The value (scalar part) of a double or a Jet.
inline double Value(double x) { return x; }
template <int N>
inline double Value(const ceres::Jet<double, N>& x) {
  return x.a;
}

template <typename T>
inline constexpr bool kIsJet = !std::is_same_v<T, double>;

}  // namespace hydrofit

#endif  // HYDROFIT_SCALAR_H_
