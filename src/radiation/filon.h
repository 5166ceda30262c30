// Filon quadrature pieces shared by the kernel and the reconstruction
// (internal to src/radiation).
//
// On a segment [c - H, c + H] a polynomial p(u) = p0 + p1 u + p2 u^2 + p3 u^3
// in u = w - c integrates against cos(t w) = cos(t c) cos(t u) - sin(t c)
// sin(t u) and sin(t w) = sin(t c) cos(t u) + cos(t c) sin(t u) exactly:
//   int p cos(t w) dw = cos(t c) (p0 C0 + p2 C2) - sin(t c) (p1 S1 + p3 S3)
//   int p sin(t w) dw = sin(t c) (p0 C0 + p2 C2) + cos(t c) (p1 S1 + p3 S3)
// with the symmetric moments C_n = int_-H^H u^n cos(t u) du (n even) and
// S_n = int_-H^H u^n sin(t u) du (n odd); C_n = 2 H^(n+1) I_n^c(t H) etc.,
// I_n^c(x) = int_0^1 v^n cos(x v) dv, I_n^s(x) = int_0^1 v^n sin(x v) dv.

#ifndef HYDROFIT_RADIATION_FILON_H_
#define HYDROFIT_RADIATION_FILON_H_

#include <vector>

#include "hydrofit/hydro_database.h"

namespace hydrofit {
namespace radiation_internal {

/// Symmetric moments over [-H, H] at angular parameter t >= 0.
struct SymmetricMoments {
  double c0 = 0.0;  ///< int cos(t u) du
  double s1 = 0.0;  ///< int u sin(t u) du
  double c2 = 0.0;  ///< int u^2 cos(t u) du
  double s3 = 0.0;  ///< int u^3 sin(t u) du
};

/// The moments for t >= 0, H > 0: Taylor series for t H < 2 (exact to
/// rounding, no cancellation as t -> 0), the upward recurrence above.
SymmetricMoments Moments(double t, double half_width);

/// Cosine and (1/s) sine transforms of a kernel sampled on tau_n = n dt,
/// truncated at tau_N (N = samples - 1), by the classical Filon rule
/// (piecewise quadratic on pairs of intervals; a last odd interval linear):
///   *cos_part = int_0^tau_N L cos(s tau) dtau,
///   *sin_over_s = (1/s) int_0^tau_N L sin(s tau) dtau (s = 0: int L tau).
void KernelTransforms(const std::vector<Matrix6d>& kernel, double dt, double s,
                      Matrix6d* cos_part, Matrix6d* sin_over_s);

}  // namespace radiation_internal
}  // namespace hydrofit

#endif  // HYDROFIT_RADIATION_FILON_H_
