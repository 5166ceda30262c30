// The depth functions of one linear component, shared by the direct sum
// (linear_wave_field.cc, which applies them on SIMD vectors) and the
// precomputed lattice (precomputed_wave_field.cc), written without cosh/sinh
// of k h so they neither overflow in deep water nor lose the shallow-water
// limit:
//   C(z) = cosh(k (z + h)) / sinh(k h) = (e1 + e2) / (1 - q)
//   S(z) = sinh(k (z + h)) / sinh(k h) = (e1 - e2) / (1 - q)
//   P(z) = cosh(k (z + h)) / cosh(k h) = (e1 + e2) / (1 + q)
// with e1 = exp(k z), e2 = exp(-k (z + 2 h)) = q / e1, q = exp(-2 k h).
// Their z-derivatives are k S, k C and k (e1 - e2) / (1 + q).

#ifndef HYDROFIT_WAVES_DEPTH_FUNCTIONS_H_
#define HYDROFIT_WAVES_DEPTH_FUNCTIONS_H_

#include <algorithm>
#include <cmath>

#include "hydrofit/waves.h"

namespace hydrofit {
namespace internal {

/// The z-independent factors of a component of wave number k [rad/m] in
/// depth h [m] (infinite allowed): q = exp(-2 k h), 1 / (1 - q) (by expm1,
/// accurate at the shallow-water end) and 1 / (1 + q).
struct DepthFactors {
  double q = 0.0, r_minus = 1.0, r_plus = 1.0;
};
inline DepthFactors DepthFactorsOf(double k, double h) {
  const double two_kh = 2.0 * k * h;
  DepthFactors d;
  d.q = std::exp(-two_kh);
  d.r_minus = 1.0 / -std::expm1(-two_kh);
  d.r_plus = 1.0 / (1.0 + d.q);
  return d;
}

/// C, S, P and dP/dz at height z [m] (exp(k z) capped at exp(700)).
struct DepthValues {
  double c = 0.0, s = 0.0, p = 0.0, p_z = 0.0;
};
inline DepthValues DepthFunctions(double k, double z, const DepthFactors& d) {
  const double e1 = std::exp(std::min(k * z, 700.0));
  const double e2 = e1 > 0.0 ? d.q / e1 : 0.0;
  DepthValues v;
  v.c = (e1 + e2) * d.r_minus;
  v.s = (e1 - e2) * d.r_minus;
  v.p = (e1 + e2) * d.r_plus;
  v.p_z = k * (e1 - e2) * d.r_plus;
  return v;
}

// StretchedHeight (waves.h), inline for the precomputed field's queries
inline bool StretchedHeightOf(Stretching stretching, double z, double h,
                              double eta, double eta_x, double eta_y,
                              EvaluationHeight* out) {
  const bool below_bed = z < -h;
  const double zc = below_bed ? -h : z;
  EvaluationHeight& e = *out;
  e = EvaluationHeight();
  e.ze = zc;
  e.ze_z = below_bed ? 0.0 : 1.0;
  switch (stretching) {
    case Stretching::kNone:
      break;
    case Stretching::kVertical:
      if (zc > 0.0) {
        e.ze = 0.0;
        e.ze_z = 0.0;
      }
      break;
    case Stretching::kExtrapolation:
      if (zc > 0.0) {
        // f(0) + z f'(0), whose z-derivative is f'(0)
        e.ze = 0.0;
        e.dz = zc;
      }
      break;
    case Stretching::kWheeler:
      if (std::isinf(h)) {
        // the limit h -> inf of the mapping: a shift by eta
        e.ze = zc - eta;
        e.ze_x = -eta_x;
        e.ze_y = -eta_y;
      } else {
        const double column = h + eta;
        // a trough below the bed (nonsense sea): treat as dry
        if (column <= 0.0) return false;
        // h (z + h) / (h + eta) - h, written so that ze = 0 at z = eta
        e.ze = h * (zc - eta) / column;
        const double dze_deta = -h * (zc + h) / (column * column);
        e.ze_x = dze_deta * eta_x;
        e.ze_y = dze_deta * eta_y;
        e.ze_z *= h / column;
      }
      break;
  }
  return true;
}

}  // namespace internal
}  // namespace hydrofit

#endif  // HYDROFIT_WAVES_DEPTH_FUNCTIONS_H_
