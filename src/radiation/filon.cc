// Filon moments and the transforms of a sampled kernel (see filon.h).

#include "radiation/filon.h"

#include <glog/logging.h>

#include <cmath>

namespace hydrofit {
namespace radiation_internal {
namespace {

// Below this x = t H the moments are summed as Taylor series: the largest
// term is x^4 / 4! < 0.7, so less than one digit is lost to the alternation,
// while the recurrence (divisions by x) would lose digits as x -> 0.
constexpr double kSeriesLimit = 2.0;

struct UnitMoments {
  double c0, s1, c2, s3;  // I_0^c, I_1^s, I_2^c, I_3^s
};

UnitMoments Unit(double x) {
  UnitMoments m{0.0, 0.0, 0.0, 0.0};
  if (x < kSeriesLimit) {
    // I_n^c = sum_k (-1)^k x^2k / ((2k)! (n + 2k + 1)),
    // I_n^s = sum_k (-1)^k x^(2k+1) / ((2k+1)! (n + 2k + 2)).
    const double x2 = x * x;
    double even = 1.0;  // (-1)^k x^2k / (2k)!
    double odd = x;     // (-1)^k x^(2k+1) / (2k+1)!
    for (int k = 0; k < 40; ++k) {
      m.c0 += even / (2 * k + 1);
      m.c2 += even / (2 * k + 3);
      m.s1 += odd / (2 * k + 3);
      m.s3 += odd / (2 * k + 5);
      even *= -x2 / ((2 * k + 1) * (2 * k + 2));
      odd *= -x2 / ((2 * k + 2) * (2 * k + 3));
      if (std::abs(even) < 1e-18 && std::abs(odd) < 1e-18) break;
    }
    return m;
  }
  // I_n^c = sin x / x - (n / x) I_(n-1)^s, I_n^s = -cos x / x + (n / x)
  // I_(n-1)^c, from I_0^c = sin x / x.
  const double s = std::sin(x), c = std::cos(x);
  const double ic0 = s / x;
  const double is1 = -c / x + ic0 / x;
  const double ic2 = s / x - 2.0 * is1 / x;
  const double is3 = -c / x + 3.0 * ic2 / x;
  m.c0 = ic0;
  m.s1 = is1;
  m.c2 = ic2;
  m.s3 = is3;
  return m;
}

}  // namespace

SymmetricMoments Moments(double t, double half_width) {
  const double h = half_width;
  const UnitMoments u = Unit(t * h);
  SymmetricMoments m;
  m.c0 = 2.0 * h * u.c0;
  m.s1 = 2.0 * h * h * u.s1;
  m.c2 = 2.0 * h * h * h * u.c2;
  m.s3 = 2.0 * h * h * h * h * u.s3;
  return m;
}

void KernelTransforms(const std::vector<Matrix6d>& kernel, double dt, double s,
                      Matrix6d* cos_part, Matrix6d* sin_over_s) {
  CHECK_GE(kernel.size(), 2u);
  CHECK_GT(dt, 0.0);
  CHECK_GE(s, 0.0);
  const int n = static_cast<int>(kernel.size()) - 1;  // intervals
  Matrix6d even = Matrix6d::Zero();  // sum of cos(s c) (p0 C0 + p2 C2) ...
  Matrix6d odd = Matrix6d::Zero();
  Matrix6d cos_sum = Matrix6d::Zero(), sin_sum = Matrix6d::Zero();
  if (s == 0.0) {
    // the limits: int p dtau and int p tau dtau
    for (int k = 0; k + 2 <= n; k += 2) {
      const double c = (k + 1) * dt, h = dt;
      const Matrix6d p0 = kernel[k + 1];
      const Matrix6d p1 = (kernel[k + 2] - kernel[k]) / (2.0 * dt);
      const Matrix6d p2 =
          (kernel[k + 2] - 2.0 * kernel[k + 1] + kernel[k]) / (2.0 * dt * dt);
      const Matrix6d integral = 2.0 * h * p0 + (2.0 * h * h * h / 3.0) * p2;
      cos_sum += integral;
      sin_sum += c * integral + (2.0 * h * h * h / 3.0) * p1;
    }
    if (n % 2 == 1) {
      const double c = (n - 0.5) * dt, h = 0.5 * dt;
      const Matrix6d p0 = 0.5 * (kernel[n - 1] + kernel[n]);
      const Matrix6d p1 = (kernel[n] - kernel[n - 1]) / dt;
      cos_sum += 2.0 * h * p0;
      sin_sum += c * 2.0 * h * p0 + (2.0 * h * h * h / 3.0) * p1;
    }
    *cos_part = cos_sum;
    *sin_over_s = sin_sum;
    return;
  }
  // pairs of intervals share one set of moments (uniform grid)
  const SymmetricMoments m2 = Moments(s, dt);
  for (int k = 0; k + 2 <= n; k += 2) {
    const double c = (k + 1) * dt;
    const double cs = std::cos(s * c), sn = std::sin(s * c);
    // p0 = L1, p1 = (L2 - L0) / 2dt, p2 = (L2 - 2 L1 + L0) / 2dt^2
    even = m2.c0 * kernel[k + 1] +
           (m2.c2 / (2.0 * dt * dt)) *
               (kernel[k + 2] - 2.0 * kernel[k + 1] + kernel[k]);
    odd = (m2.s1 / (2.0 * dt)) * (kernel[k + 2] - kernel[k]);
    cos_sum += cs * even - sn * odd;
    sin_sum += sn * even + cs * odd;
  }
  if (n % 2 == 1) {
    const SymmetricMoments m1 = Moments(s, 0.5 * dt);
    const double c = (n - 0.5) * dt;
    const double cs = std::cos(s * c), sn = std::sin(s * c);
    even = m1.c0 * 0.5 * (kernel[n - 1] + kernel[n]);
    odd = (m1.s1 / dt) * (kernel[n] - kernel[n - 1]);
    cos_sum += cs * even - sn * odd;
    sin_sum += sn * even + cs * odd;
  }
  *cos_part = cos_sum;
  *sin_over_s = sin_sum / s;
}

}  // namespace radiation_internal
}  // namespace hydrofit
