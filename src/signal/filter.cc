// Zero-phase low-pass filtering by FFT (signal.h, LowPassZeroPhase).

#include <cmath>
#include <complex>
#include <vector>


#include "hydrofit/signal.h"

namespace hydrofit {
namespace signal {

std::vector<double> LowPassZeroPhase(const std::vector<double>& x, double dt,
                                     double cutoff_hz) {
  const int n = static_cast<int>(x.size());
  if (n < 3 || !(dt > 0.0) || !(cutoff_hz > 0.0)) return x;
  if (cutoff_hz >= 0.5 / dt) return x;
  // the line through the end samples is taken out (and put back after), so
  // the signal starts and ends at 0; its odd reflection at both ends is then
  // continuous with its first derivative, also across the FFT's wrap
  const double a = x[0], b = (x[n - 1] - x[0]) / (n - 1);
  std::vector<double> z(n);
  for (int k = 0; k < n; ++k) z[k] = x[k] - (a + b * k);
  std::vector<double> ext;
  ext.reserve(3 * n - 2);
  for (int k = n - 1; k >= 1; --k) ext.push_back(-z[k]);
  for (double v : z) ext.push_back(v);
  for (int k = n - 2; k >= 0; --k) ext.push_back(-z[k]);
  const int m = static_cast<int>(ext.size());
  std::vector<std::complex<double>> spec = Dft(ext);
  const double df = 1.0 / (m * dt);
  const double f1 = 1.5 * cutoff_hz;
  for (int j = 0; j < m; ++j) {
    const double f = (j <= m / 2 ? j : m - j) * df;
    double gain = 1.0;
    if (f >= f1) {
      gain = 0.0;
    } else if (f > cutoff_hz) {
      gain = 0.5 * (1.0 + std::cos(3.14159265358979323846 * (f - cutoff_hz) /
                                   (f1 - cutoff_hz)));
    }
    spec[j] *= gain;
  }
  const std::vector<double> back = InverseDftReal(spec);
  std::vector<double> y(back.begin() + (n - 1), back.begin() + (2 * n - 1));
  for (int k = 0; k < n; ++k) y[k] += a + b * k;
  return y;
}

}  // namespace signal
}  // namespace hydrofit
