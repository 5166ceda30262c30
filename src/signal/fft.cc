// The discrete Fourier transform of any length in O(n log n): Eigen's
// kissfft where the length's prime factors are small, Bluestein's chirp-z
// algorithm (a convolution by power-of-two FFTs) where a large prime factor
// would make kissfft's generic butterfly O(n p).

#include <cmath>
#include <complex>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "hydrofit/signal.h"

namespace hydrofit {
namespace signal {

namespace {

using Complex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

// The largest prime factor of n (1 for n <= 1).
long LargestPrimeFactor(long n) {
  long largest = 1;
  for (long p = 2; p * p <= n; ++p) {
    while (n % p == 0) {
      largest = p;
      n /= p;
    }
  }
  return n > 1 ? n : largest;
}

// kissfft's specialised butterflies are 2, 3, 4 and 5; anything larger is
// its generic O(p) butterfly
constexpr long kLargestFastFactor = 5;

// Bluestein: X_k = w_k sum_j (x_j w_j) conj(w_{k-j}), w_j = e^{-i pi j^2 / n},
// the sum a circular convolution of length m >= 2n - 1 (a power of two).
std::vector<Complex> Bluestein(const std::vector<Complex>& x) {
  const long n = static_cast<long>(x.size());
  long m = 1;
  while (m < 2 * n - 1) m *= 2;
  std::vector<Complex> w(n);
  for (long j = 0; j < n; ++j) {
    // j^2 mod 2n keeps the angle small and exact for large j
    const long q = static_cast<long>((static_cast<__int128>(j) * j) % (2 * n));
    w[j] = std::polar(1.0, -kPi * static_cast<double>(q) / n);
  }
  std::vector<Complex> a(m, Complex(0.0)), b(m, Complex(0.0));
  for (long j = 0; j < n; ++j) a[j] = x[j] * w[j];
  b[0] = std::conj(w[0]);
  for (long j = 1; j < n; ++j) b[j] = b[m - j] = std::conj(w[j]);
  Eigen::FFT<double> fft;
  std::vector<Complex> fa, fb, conv;
  fft.fwd(fa, a);
  fft.fwd(fb, b);
  for (long k = 0; k < m; ++k) fa[k] *= fb[k];
  fft.inv(conv, fa);
  std::vector<Complex> out(n);
  for (long k = 0; k < n; ++k) out[k] = conv[k] * w[k];
  return out;
}

}  // namespace

std::vector<Complex> Dft(const std::vector<double>& x) {
  std::vector<Complex> out;
  if (x.empty()) return out;
  if (x.size() == 1) return {Complex(x[0], 0.0)};  // (kissfft fails on 1)
  if (LargestPrimeFactor(static_cast<long>(x.size())) <= kLargestFastFactor) {
    Eigen::FFT<double> fft;
    fft.fwd(out, x);
    return out;
  }
  return Bluestein(std::vector<Complex>(x.begin(), x.end()));
}

std::vector<double> InverseDftReal(const std::vector<Complex>& spectrum) {
  const size_t n = spectrum.size();
  std::vector<double> out(n);
  if (n == 0) return out;
  if (n == 1) return {spectrum[0].real()};
  if (LargestPrimeFactor(static_cast<long>(n)) <= kLargestFastFactor) {
    Eigen::FFT<double> fft;
    std::vector<Complex> back;
    fft.inv(back, spectrum);
    for (size_t j = 0; j < n; ++j) out[j] = back[j].real();
    return out;
  }
  // x = conj(DFT(conj(X))) / n
  std::vector<Complex> c(n);
  for (size_t k = 0; k < n; ++k) c[k] = std::conj(spectrum[k]);
  const std::vector<Complex> t = Bluestein(c);
  for (size_t j = 0; j < n; ++j) out[j] = t[j].real() / static_cast<double>(n);
  return out;
}

}  // namespace signal
}  // namespace hydrofit
