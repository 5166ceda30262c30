// Spectral moments of a one-sided density and the sea-state parameters
// derived from them.

#include <cmath>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/signal.h"

namespace hydrofit {
namespace signal {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

SpectralMoments ComputeSpectralMoments(const std::vector<double>& omega,
                                       const std::vector<double>& density) {
  if (omega.size() != density.size() || omega.size() < 2) {
    throw InputError("spectral moments: got " + std::to_string(omega.size()) +
                     " frequencies and " + std::to_string(density.size()) +
                     " densities; expected the same number, at least 2");
  }
  const size_t n = omega.size();
  const double dw = omega[1] - omega[0];
  SpectralMoments m;
  for (size_t k = 0; k < n; ++k) {
    const double w = omega[k], s = density[k] * dw;
    m.m0 += s;
    m.m1 += w * s;
    m.m2 += w * w * s;
    m.m4 += w * w * w * w * s;
  }
  const double nan = std::nan("");
  m.hs = 4.0 * std::sqrt(std::max(m.m0, 0.0));
  // the peak among k >= 1 (the mean, k = 0, is not a wave)
  size_t peak = 1;
  for (size_t k = 2; k < n; ++k) {
    if (density[k] > density[peak]) peak = k;
  }
  if (!(density[peak] > 0.0)) {
    m.omega_peak = m.omega_peak_bin = m.tp = nan;
  } else {
    m.omega_peak_bin = omega[peak];
    double d = 0.0;
    if (peak + 1 < n) {
      const double sm = density[peak - 1], s0 = density[peak],
                   sp = density[peak + 1];
      const double curvature = sm - 2.0 * s0 + sp;
      if (curvature < 0.0) d = 0.5 * (sm - sp) / curvature;
      d = std::max(-0.5, std::min(0.5, d));
    }
    m.omega_peak = omega[peak] + d * dw;
    m.tp = 2.0 * kPi / m.omega_peak;
  }
  m.tz = m.m0 > 0.0 && m.m2 > 0.0 ? 2.0 * kPi * std::sqrt(m.m0 / m.m2) : nan;
  m.tm01 = m.m0 > 0.0 && m.m1 > 0.0 ? 2.0 * kPi * m.m0 / m.m1 : nan;
  m.bandwidth =
      m.m0 > 0.0 && m.m4 > 0.0
          ? std::sqrt(std::max(0.0, 1.0 - m.m2 * m.m2 / (m.m0 * m.m4)))
          : nan;
  return m;
}

SpectralMoments ComputeSpectralMoments(const PowerSpectrum& psd) {
  return ComputeSpectralMoments(psd.omega, psd.density);
}

}  // namespace signal
}  // namespace hydrofit
