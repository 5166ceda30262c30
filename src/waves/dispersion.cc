// Finite-depth dispersion relation omega^2 = g k tanh(k h).

#include <glog/logging.h>

#include <cmath>

#include "hydrofit/waves.h"

namespace hydrofit {

double WaveNumber(double omega, double depth, double gravity) {
  CHECK_GT(omega, 0.0) << "WaveNumber: omega must be positive";
  CHECK_GT(depth, 0.0) << "WaveNumber: depth must be positive";
  CHECK_GT(gravity, 0.0) << "WaveNumber: gravity must be positive";
  CHECK(std::isfinite(omega)) << "WaveNumber: omega = " << omega;

  const double k_deep = omega * omega / gravity;
  if (std::isinf(depth)) return k_deep;

  // dimensionless form: find y = k h with y tanh(y) = x, x = omega^2 h / g.
  // y tanh(y) is increasing in y, ~ y^2 for small y and ~ y for large y, so
  // newton on it is well conditioned at both ends.
  const double x = k_deep * depth;

  // start from the explicit approximation of Fenton and McKee (1990),
  // y = x / tanh(x^(3/4))^(2/3), within 1.7 % everywhere and exact in the
  // deep- and shallow-water limits; newton then converges in a few steps.
  double y = x / std::pow(std::tanh(std::pow(x, 0.75)), 2.0 / 3.0);

  for (int iteration = 0; iteration < 30; ++iteration) {
    const double t = std::tanh(y);
    const double f = y * t - x;
    // d(y tanh y)/dy = tanh y + y sech^2 y; 1 - t^2 is exact enough here and
    // goes to 0 (not inf / inf) for large y.
    const double df = t + y * (1.0 - t * t);
    const double step = f / df;
    y -= step;
    if (std::abs(step) <= 4.0e-16 * y) break;
  }
  return y / depth;
}

}  // namespace hydrofit
