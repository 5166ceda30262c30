// Tests of the signal-analysis module (hydrofit/signal.h) against signals of
// known properties: white noise (flat density sigma^2 dt / pi), a sea
// synthesised from hydrofit's JONSWAP and Bretschneider spectra (variance,
// peak, Hs), a 1-DOF mass-spring-damper driven by a random input (its RAO
// and phase), a sine (statistics, zero-crossing period), and the errors.
//
// The random signals are sums of cosines at the Fourier frequencies of the
// whole record, k 2 pi / (N dt), with amplitudes from the spectrum and
// phases from a seeded generator, built by one inverse FFT: over the record
// such a signal is exactly periodic, its sample variance is exactly
// sum a_k^2 / 2, and a linear system's steady response to it is exactly the
// same sum with a_k multiplied by H(omega_k).

#include "hydrofit/signal.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/waves.h"

namespace hydrofit {
namespace signal {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;

// Uniform in [0, 1) from a 64-bit Mersenne twister (portable).
double Uniform(std::mt19937_64* gen) {
  return static_cast<double>((*gen)() >> 11) * 0x1.0p-53;
}

// x_n = sum_k Re(z_k exp(i omega_k t_n)), t_n = n dt, omega_k = 2 pi k /
// (N dt), for complex amplitudes z_k, k = 0 .. N/2 (N even, z_0 and z_{N/2}
// real parts only).
std::vector<double> FromAmplitudes(const std::vector<std::complex<double>>& z,
                                   int n) {
  std::vector<std::complex<double>> full(n, 0.0);
  for (int k = 1; k < n / 2; ++k) {
    full[k] = 0.5 * n * z[k];
    full[n - k] = std::conj(full[k]);
  }
  full[0] = static_cast<double>(n) * z[0].real();
  Eigen::FFT<double> fft;
  std::vector<double> x;
  fft.inv(x, full);
  return x;
}

// Random phases; amplitudes a_k = sqrt(2 S(omega_k) d_omega) of a one-sided
// density S [u^2 s/rad].
template <typename Density>
std::vector<std::complex<double>> RandomPhaseAmplitudes(Density s, int n,
                                                        double dt,
                                                        std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  const double dw = 2.0 * kPi / (n * dt);
  std::vector<std::complex<double>> z(n / 2 + 1, 0.0);
  for (int k = 1; k < n / 2; ++k) {
    const double a = std::sqrt(2.0 * s(k * dw) * dw);
    z[k] = std::polar(a, 2.0 * kPi * Uniform(&gen));
  }
  return z;
}

double SampleVariance(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= x.size();
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  return var / x.size();
}

std::vector<double> Gaussian(int n, double sigma, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::vector<double> x(n);
  for (int i = 0; i < n; i += 2) {  // Box-Muller, portable
    const double r = sigma * std::sqrt(-2.0 * std::log(1.0 - Uniform(&gen)));
    const double phi = 2.0 * kPi * Uniform(&gen);
    x[i] = r * std::cos(phi);
    if (i + 1 < n) x[i + 1] = r * std::sin(phi);
  }
  return x;
}

// ------------------------------------------------------------ windows

// Dft against the naive sum, for lengths with small factors (kissfft) and
// with large prime ones (Bluestein: issue 17, a segment of 100003 samples
// took 727 s, against 1.4 s for 131072): the same transform within 1e-10 of
// the largest |X_k| (round-off of a length-2m convolution, about 1e-13
// when written), and InverseDftReal undoes it to 1e-12.
TEST(Dft, AnyLengthMatchesTheNaiveSum) {
  std::mt19937_64 gen(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const int n : {1, 2, 3, 7, 12, 97, 210, 1009, 2003}) {
    std::vector<double> x(n);
    for (double& v : x) v = normal(gen);
    const std::vector<std::complex<double>> fast = signal::Dft(x);
    ASSERT_EQ(static_cast<int>(fast.size()), n);
    double largest = 0.0, error = 0.0;
    for (int k = 0; k < n; ++k) {
      std::complex<double> sum(0.0, 0.0);
      for (int j = 0; j < n; ++j) {
        const long q = (static_cast<long>(j) * k) % n;
        sum += x[j] * std::polar(1.0, -2.0 * M_PI * q / n);
      }
      largest = std::max(largest, std::abs(sum));
      error = std::max(error, std::abs(sum - fast[k]));
    }
    EXPECT_LE(error, 1e-10 * largest) << n;
    const std::vector<double> back = signal::InverseDftReal(fast);
    for (int j = 0; j < n; ++j) EXPECT_NEAR(back[j], x[j], 1e-12) << n;
  }
}

TEST(SignalWindowTest, NamesAndCoefficients) {
  Window w;
  EXPECT_TRUE(ParseWindow("hann", &w));
  EXPECT_EQ(w, Window::kHann);
  EXPECT_TRUE(ParseWindow("hamming", &w));
  EXPECT_EQ(w, Window::kHamming);
  EXPECT_TRUE(ParseWindow("rectangular", &w));
  EXPECT_EQ(w, Window::kRectangular);
  EXPECT_FALSE(ParseWindow("hanning", &w));
  EXPECT_FALSE(ParseWindow("Hann", &w));
  EXPECT_EQ(WindowNames(), "hann, hamming, rectangular");
  Detrend d;
  EXPECT_TRUE(ParseDetrend("linear", &d));
  EXPECT_EQ(d, Detrend::kLinear);
  EXPECT_FALSE(ParseDetrend("quadratic", &d));

  // periodic Hann: 0 at n = 0, 1 at n = L/2, sum = L/2, sum w^2 = 3L/8
  const std::vector<double> h = WindowCoefficients(Window::kHann, 64);
  double sum = 0.0, sum2 = 0.0;
  for (double v : h) {
    sum += v;
    sum2 += v * v;
  }
  EXPECT_NEAR(h[0], 0.0, 1e-15);
  EXPECT_NEAR(h[32], 1.0, 1e-15);
  EXPECT_NEAR(sum, 32.0, 1e-12);
  EXPECT_NEAR(sum2, 24.0, 1e-12);
  // Hamming: 0.08 at the ends, 1 in the middle
  const std::vector<double> m = WindowCoefficients(Window::kHamming, 64);
  EXPECT_NEAR(m[0], 0.08, 1e-15);
  EXPECT_NEAR(m[32], 1.0, 1e-15);
}

// ------------------------------------------------------------ Welch PSD

// White noise of variance sigma^2 sampled every dt has the one-sided
// density sigma^2 dt / pi [u^2 s/rad] on [0, pi/dt]: the per-rad/s scaling
// in closed form. Each bin of the Welch estimate is an average of K ~ 500
// segments (n_d ~ 0.95 K independent for Hann at 50 %), so its relative
// error is ~ 1/sqrt(n_d) ~ 4.6 %; the mean over ~255 interior bins has
// ~0.3 %, so 2 % is > 5 sigma.
TEST(WelchTest, WhiteNoiseDensityIsSigmaSquaredDtOverPi) {
  const double dt = 0.2, sigma = 1.7;
  const std::vector<double> x = Gaussian(1 << 17, sigma, 7);
  for (Window w : {Window::kHann, Window::kHamming, Window::kRectangular}) {
    SCOPED_TRACE(WindowName(w));
    WelchOptions o;
    o.window = w;
    o.segment_samples = 512;
    const PowerSpectrum p = WelchPsd(x, dt, o);
    ASSERT_EQ(p.omega.size(), 257u);
    EXPECT_NEAR(p.omega.back(), kPi / dt, 1e-12);
    EXPECT_NEAR(p.info.delta_omega, 2.0 * kPi / (512 * dt), 1e-15);
    EXPECT_EQ(p.info.step_samples, 256);
    EXPECT_EQ(p.info.segments, 1 + ((1 << 17) - 512) / 256);
    double mean = 0.0;
    for (size_t k = 1; k + 1 < p.density.size(); ++k) mean += p.density[k];
    mean /= p.density.size() - 2;
    EXPECT_NEAR(mean / (sigma * sigma * dt / kPi), 1.0, 0.02);
    // and it integrates to the variance (Parseval, up to the weighting)
    const SpectralMoments m = ComputeSpectralMoments(p);
    EXPECT_NEAR(m.m0 / SampleVariance(x), 1.0, 0.02);
  }
  // equivalent noise bandwidths in bins: 1.5 (Hann), 1.3628 (Hamming), 1
  WelchOptions o;
  o.segment_samples = 512;
  const std::vector<double> x_short(x.begin(), x.begin() + 4096);
  EXPECT_NEAR(
      WelchPsd(x_short, dt, o).info.noise_bandwidth / (2.0 * kPi / (512 * dt)),
      1.5, 1e-12);
  o.window = Window::kHamming;
  EXPECT_NEAR(
      WelchPsd(x_short, dt, o).info.noise_bandwidth / (2.0 * kPi / (512 * dt)),
      1.3628, 1e-4);
}

// A sea synthesised from a spectrum of hydrofit/waves.h: the Welch PSD
// integrates to the record's sample variance (2 %, the tolerance;
// the estimate weights the samples by the overlapping windows, an error of
// ~1/sqrt(n_d) with n_d ~ 150 segments), its peak is at the input Tp within
// one frequency bin (the estimate is the spectrum smoothed by the window's
// kernel, which moves the JONSWAP peak by a fraction of a bin, and each bin
// has a random error ~ 1/sqrt(n_d) ~ 8 % that can move the largest value to
// a neighbouring bin on a peak that flat), and Hs = 4 sqrt(m0) is within
// 1.5 % of the input Hs (half the relative error of m0, plus the JONSWAP
// normalisation factor 1 - 0.287 ln(gamma), which is itself good to ~1 %).
TEST(WelchTest, SynthesisedSeaVarianceTpAndHs) {
  const int n = 1 << 16;
  const double dt = 0.25;  // 4.5 h; Nyquist 12.6 rad/s
  for (SpectrumType type :
       {SpectrumType::kJonswap, SpectrumType::kBretschneider}) {
    SCOPED_TRACE(SpectrumName(type));
    SpectrumParameters sp;
    sp.type = type;
    sp.hs = 4.0;
    sp.tp = 10.0;
    sp.gamma = 3.3;
    const std::vector<double> eta = FromAmplitudes(
        RandomPhaseAmplitudes(
            [&](double w) { return SpectralDensity(sp, w, kG); }, n, dt, 11),
        n);
    WelchOptions o;
    o.segment_duration = 200.0;  // 20 Tp: the peak falls on bin 20
    const PowerSpectrum p = WelchPsd(eta, dt, o);
    EXPECT_EQ(p.info.segment_samples, 800);
    EXPECT_EQ(p.info.segments, 1 + (n - 800) / 400);
    const SpectralMoments m = ComputeSpectralMoments(p);
    const double var = SampleVariance(eta);
    EXPECT_NEAR(m.m0 / var, 1.0, 0.02) << "m0 " << m.m0 << ", var " << var;
    const double wp = 2.0 * kPi / sp.tp;
    EXPECT_NEAR(m.omega_peak, wp, p.info.delta_omega)
        << "Tp " << m.tp << " s, delta_omega " << p.info.delta_omega;
    EXPECT_NEAR(m.hs / sp.hs, 1.0, 0.015) << "Hs " << m.hs;
    std::printf(
        "%s: m0 / variance - 1 = %.4f, omega_p error %.4f bins, Hs "
        "%.4f m (input %.1f), Tp %.3f s (input %.1f)\n",
        SpectrumName(type).c_str(), m.m0 / var - 1.0,
        (m.omega_peak - wp) / p.info.delta_omega, m.hs, sp.hs, m.tp, sp.tp);
    // the periods of a Bretschneider spectrum in closed form, from
    // m_n = m0 wp^n 1.25^(n/4) Gamma(1 - n/4): Tz = Tp / 1.4077, Tm01 =
    // Tp / 1.2957; the estimate cuts the omega^-5 tail at Nyquist (20 wp),
    // which lowers m2 by 0.3 % and m1 by less
    if (type == SpectrumType::kBretschneider) {
      EXPECT_NEAR(m.tz / (sp.tp / 1.4077), 1.0, 0.02) << m.tz;
      EXPECT_NEAR(m.tm01 / (sp.tp / 1.2957), 1.0, 0.02) << m.tm01;
    }
  }
}

// Detrending. A ramp b t under two sines: the linear detrend removes it
// (m0 = the sines' variance, 1 %: leakage of the sines and the window's
// weighting); the mean detrend leaves in each segment the line
// b dt (i - (L - 1) / 2), whose tapered energy sum w_i^2 (b dt (i - ic))^2 /
// sum w_i^2 is added to m0 (within 3 %: the cross terms between the line and
// the sines); without detrending the segment means c_s stay in the lowest
// bins, where the Hann taper puts exactly c_s^2 of m0 (bins 0 and 1:
// (1/8 + 1/16) c^2 L^2 / (U L / 2) with U = 3 L / 8), so m0 grows by the
// mean of c_s^2 (1 %).
TEST(WelchTest, DetrendNoneMeanLinear) {
  const int n = 20000, L = 2000;
  const double dt = 0.1, b = 0.01;
  std::vector<double> x(n), ramp(n);
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    x[i] = 1.3 * std::cos(0.9 * t) + 0.4 * std::sin(2.1 * t + 1.0);
    ramp[i] = x[i] + 5.0 + b * t;
  }
  const double var = 1.3 * 1.3 / 2 + 0.4 * 0.4 / 2;
  WelchOptions o;
  o.segment_samples = L;
  o.detrend = Detrend::kLinear;
  EXPECT_NEAR(ComputeSpectralMoments(WelchPsd(ramp, dt, o)).m0 / var, 1.0,
              0.01);
  o.detrend = Detrend::kMean;
  const double m0_x = ComputeSpectralMoments(WelchPsd(x, dt, o)).m0;
  EXPECT_NEAR(m0_x / var, 1.0, 0.01);
  const std::vector<double> w = WindowCoefficients(Window::kHann, L);
  double line = 0.0, u = 0.0;
  for (int i = 0; i < L; ++i) {
    const double r = b * dt * (i - 0.5 * (L - 1));
    line += w[i] * w[i] * r * r;
    u += w[i] * w[i];
  }
  line /= u;
  const PowerSpectrum mean_detrended = WelchPsd(ramp, dt, o);
  const double m0_mean = ComputeSpectralMoments(mean_detrended).m0;
  EXPECT_NEAR((m0_mean - m0_x) / line, 1.0, 0.03)
      << m0_mean << " " << m0_x << " " << line;
  o.detrend = Detrend::kNone;
  double c2 = 0.0;
  const WelchInfo& info = mean_detrended.info;
  for (int s = 0; s < info.segments; ++s) {
    const double c = 5.0 + b * dt * (s * info.step_samples + 0.5 * (L - 1));
    c2 += c * c / info.segments;
  }
  EXPECT_NEAR(ComputeSpectralMoments(WelchPsd(ramp, dt, o)).m0 / (m0_mean + c2),
              1.0, 0.01);
}

// ------------------------------------------------------------ RAO

// x = h * eta for m x'' + c x' + k x = k eta: H = 1 / (1 - r^2 + 2 i zeta r),
// r = omega / omega_n; x is the exact steady response (each Fourier
// component multiplied by H), plus white measurement noise on x. The H1
// estimate is unbiased by output noise; its random error (Bendat & Piersol)
// is eps = sqrt(1 - gamma^2) / (gamma sqrt(2 n_d)) in |H| and eps rad in the
// phase: with n_d ~ 0.95 K ~ 1940 segments, eps <= 0.53 % where gamma^2 >
// 0.9, so 2 % is ~ 4 eps. The window's spectral kernel (rms width
// sigma = 0.58 delta_omega = 0.0071 rad/s for Hann) averages the complex H
// around each bin; near the resonance H ~ 1 / (i zeta - delta), whose
// relative curvature is 2 / (zeta omega_n)^2, a bias of -(sigma / (zeta
// omega_n))^2 = -0.5 % at the peak (-2 % with segments half as long).
TEST(TransferFunctionTest, RecoversTheRaoOfAMassSpringDamper) {
  const int n = 1 << 20;
  const double dt = 0.5;  // Nyquist 6.3 rad/s
  const double wn = 1.0, zeta = 0.1;
  auto h = [&](double w) {
    const double r = w / wn;
    return 1.0 / std::complex<double>(1.0 - r * r, 2.0 * zeta * r);
  };
  SpectrumParameters sp;
  sp.type = SpectrumType::kBretschneider;
  sp.hs = 2.0;
  sp.tp = 8.0;
  const std::vector<std::complex<double>> z_eta = RandomPhaseAmplitudes(
      [&](double w) { return SpectralDensity(sp, w, kG); }, n, dt, 3);
  std::vector<std::complex<double>> z_x(z_eta.size());
  const double dw_record = 2.0 * kPi / (n * dt);
  for (size_t k = 0; k < z_eta.size(); ++k) {
    z_x[k] = h(k * dw_record) * z_eta[k];
  }
  const std::vector<double> eta = FromAmplitudes(z_eta, n);
  std::vector<double> x = FromAmplitudes(z_x, n);
  const double noise = 0.02 * std::sqrt(SampleVariance(x));
  const std::vector<double> e = Gaussian(n, noise, 5);
  for (int i = 0; i < n; ++i) x[i] += e[i];

  WelchOptions o;
  o.segment_samples = 1024;  // 512 s, delta_omega = 0.0123 rad/s
  const auto start = std::chrono::steady_clock::now();
  const TransferFunction t = EstimateTransferFunction(eta, x, dt, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  EXPECT_EQ(t.info.segments, 1 + (n - 1024) / 512);
  int coherent = 0;
  double worst_amplitude = 0.0, worst_phase_deg = 0.0;
  double w_lo = 1e9, w_hi = 0.0, w_worst = 0.0;
  for (size_t k = 1; k < t.omega.size(); ++k) {
    EXPECT_GE(t.coherence[k], 0.0);
    EXPECT_LE(t.coherence[k], 1.0);
    if (t.coherence[k] <= 0.9) continue;
    ++coherent;
    const std::complex<double> exact = h(t.omega[k]);
    const double amp_err = t.amplitude[k] / std::abs(exact) - 1.0;
    const double phase_err_deg =
        std::arg(t.h[k] / exact) * 180.0 / kPi;  // wrapped difference
    if (std::abs(amp_err) > worst_amplitude) w_worst = t.omega[k];
    worst_amplitude = std::max(worst_amplitude, std::abs(amp_err));
    worst_phase_deg = std::max(worst_phase_deg, std::abs(phase_err_deg));
    EXPECT_NEAR(amp_err, 0.0, 0.02) << "omega " << t.omega[k];
    EXPECT_NEAR(phase_err_deg, 0.0, 2.0) << "omega " << t.omega[k];
    EXPECT_NEAR(t.phase[k], std::arg(exact), 2.0 * kPi / 180.0);
    w_lo = std::min(w_lo, t.omega[k]);
    w_hi = std::max(w_hi, t.omega[k]);
  }
  // the sea's band around the resonance: 0.5 .. 2.0 rad/s is 122 bins
  EXPECT_GT(coherent, 100);
  EXPECT_LT(w_lo, 0.6);
  EXPECT_GT(w_hi, 1.8);
  std::printf(
      "RAO: %d bins with coherence > 0.9 (%.3f .. %.3f rad/s), worst "
      "|H| error %.3f %% (at %.3f rad/s), worst phase error %.3f deg; "
      "estimate in %.3f s\n",
      coherent, w_lo, w_hi, 100.0 * worst_amplitude, w_worst, worst_phase_deg,
      seconds);
  // where the sea has no energy the noise dominates: coherence far below
  // 0.9 above 5 rad/s (|H|^2 S_eta ~ 1e-7 of the noise's density there)
  for (size_t k = 0; k < t.omega.size(); ++k) {
    if (t.omega[k] > 5.0) {
      EXPECT_LT(t.coherence[k], 0.5) << t.omega[k];
    }
  }
}

// A unit-gain delay: x(t) = eta(t - tau) has |H| = 1, phase = -omega tau:
// the sign convention of the phase (a lag is negative).
TEST(TransferFunctionTest, DelayHasNegativePhase) {
  const int n = 1 << 14;
  const double dt = 0.1, tau = 0.3;  // 3 samples
  const std::vector<double> eta = Gaussian(n, 1.0, 9);
  std::vector<double> x(n, 0.0);
  for (int i = 3; i < n; ++i) x[i] = eta[i - 3];
  WelchOptions o;
  o.segment_samples = 256;
  const TransferFunction t = EstimateTransferFunction(eta, x, dt, o);
  for (size_t k = 1; k < 40; ++k) {  // omega < 9.8 rad/s, phase > -170 deg
    // the delay loses 3 of 256 samples of each segment's overlap: |H| and
    // coherence ~ 1 - 3/256 x (window weight at the ends, ~0) within 2 %
    EXPECT_NEAR(t.amplitude[k], 1.0, 0.02) << t.omega[k];
    EXPECT_NEAR(t.phase[k], -t.omega[k] * tau, 0.02) << t.omega[k];
    EXPECT_GT(t.coherence[k], 0.95);
  }
}

// ------------------------------------------------------------ statistics

// A sine of amplitude A and period T over exactly 40 periods: mean, std
// A / sqrt(2), extremes +- A at known times, 40 up-crossings, the period T.
// Linear interpolation of a crossing of a sine errs by ~ (omega dt)^3 / 12
// / omega ~ 6e-5 s here, the same sign at every crossing to first order,
// so the period (last - first) / 39 is within 1e-5 s. Sampled extremes are
// within A (1 - cos(omega dt / 2)) ~ 1.4e-3 of +- A.
TEST(StatisticsTest, SineOfKnownAmplitudeAndPeriod) {
  const double a = 1.5, period = 7.3, dt = 0.1, offset = 0.3, phase = 0.4;
  const double w = 2.0 * kPi / period;
  std::vector<double> t, x;
  for (int i = 0; i * dt <= 40 * period; ++i) {
    t.push_back(i * dt);
    x.push_back(offset + a * std::sin(w * i * dt + phase));
  }
  const SignalStatistics s = ComputeStatistics(t, x);
  EXPECT_EQ(s.samples, x.size());
  EXPECT_NEAR(s.mean, offset, 1e-3);
  EXPECT_NEAR(s.std, a / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(s.max, offset + a, 1.5e-3);
  EXPECT_NEAR(s.min, offset - a, 1.5e-3);
  // the first maximum: w t + phase = pi / 2, the first minimum at 3 pi / 2
  EXPECT_NEAR(std::remainder(s.time_of_max - (kPi / 2 - phase) / w, period),
              0.0, dt / 2 + 1e-9);
  EXPECT_NEAR(std::remainder(s.time_of_min - (1.5 * kPi - phase) / w, period),
              0.0, dt / 2 + 1e-9);
  // up-crossings at w t + phase = 2 pi m, m = 1 .. 40
  EXPECT_EQ(s.up_crossings, 40);
  EXPECT_EQ(s.waves, 39);
  EXPECT_NEAR(s.zero_crossing_period, period, 1e-5);
  EXPECT_NEAR(s.significant_double_amplitude, 2.0 * a, 3e-3);
  EXPECT_NEAR(s.max_wave_height, 2.0 * a, 3e-3);
  EXPECT_LE(s.max_wave_height, 2.0 * a + 1e-12);

  // the spectrum of the same sine: Tp = T within the parabolic refinement's
  // error (a sine between bins: up to ~0.1 bin for Hann), Tz = T exactly
  // up to leakage
  WelchOptions o;
  o.segment_samples = 1024;
  const SpectralMoments m = ComputeSpectralMoments(WelchPsd(x, dt, o));
  EXPECT_NEAR(m.omega_peak, w, 0.1 * 2.0 * kPi / (1024 * dt));
  EXPECT_NEAR(m.tz / period, 1.0, 0.01);
  EXPECT_NEAR(m.hs, 4.0 * a / std::sqrt(2.0), 0.02 * 4.0 * a / std::sqrt(2.0));
}

TEST(StatisticsTest, ConstantAndShortSignals) {
  const SignalStatistics s =
      ComputeStatistics({0.0, 1.0, 2.0}, {2.0, 2.0, 2.0});
  EXPECT_EQ(s.mean, 2.0);
  EXPECT_EQ(s.std, 0.0);
  EXPECT_EQ(s.up_crossings, 0);
  EXPECT_TRUE(std::isnan(s.zero_crossing_period));
  EXPECT_TRUE(std::isnan(s.significant_double_amplitude));
  const SignalStatistics one = ComputeStatistics({5.0}, {-1.0});
  EXPECT_EQ(one.min, -1.0);
  EXPECT_EQ(one.time_of_max, 5.0);
  // a zero density has no peak and no periods
  const SpectralMoments m =
      ComputeSpectralMoments({0.0, 0.1, 0.2}, {0.0, 0.0, 0.0});
  EXPECT_EQ(m.m0, 0.0);
  EXPECT_TRUE(std::isnan(m.tp));
  EXPECT_TRUE(std::isnan(m.tz));
}

// WhitenessOf: by hand on 1..5 (mean 3, c0 = 10, c1 = 4, r1 = 0.4,
// Q = 5 * 7 * 0.16 / 4 = 1.4, p = P(chi2(1) > 1.4) = erfc(sqrt(0.7)));
// over 400 white Gaussian series of 500 samples, p < 0.05 for 5 % of them
// (binomial: 20 +- 4.4, accepted 5-35, 3.5 sigma) and |r1| within
// 4 / sqrt(500) every time; AR(1) with rho 0.8 (1000 samples): r1 within
// 3 sigma, sqrt((1 - rho^2) / n) = 0.019, of 0.8, and p below 1e-10.
TEST(StatisticsTest, WhitenessOfResiduals) {
  const Whiteness by_hand = WhitenessOf({1, 2, 3, 4, 5}, 1);
  EXPECT_NEAR(by_hand.lag1_autocorrelation, 0.4, 1e-15);
  EXPECT_NEAR(by_hand.ljung_box_q, 1.4, 1e-13);
  EXPECT_NEAR(by_hand.p_value, std::erfc(std::sqrt(0.7)), 1e-12);
  EXPECT_EQ(by_hand.lags, 1);
  const Whiteness constant = WhitenessOf({2, 2, 2, 2});
  EXPECT_EQ(constant.p_value, 1.0);
  EXPECT_EQ(constant.lags, 0);

  std::mt19937_64 gen(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  int rejected = 0;
  for (int seed = 0; seed < 400; ++seed) {
    std::vector<double> x(500);
    for (double& v : x) v = normal(gen);
    const Whiteness w = WhitenessOf(x);
    EXPECT_EQ(w.lags, 20);
    EXPECT_LT(std::abs(w.lag1_autocorrelation), 4.0 / std::sqrt(500.0));
    rejected += w.p_value < 0.05;
  }
  EXPECT_GE(rejected, 5);
  EXPECT_LE(rejected, 35);

  std::vector<double> ar(1000);
  double prev = 0.0;
  for (double& v : ar) {
    v = 0.8 * prev + std::sqrt(1.0 - 0.64) * normal(gen);
    prev = v;
  }
  const Whiteness w = WhitenessOf(ar);
  EXPECT_NEAR(w.lag1_autocorrelation, 0.8, 3.0 * std::sqrt(0.36 / 1000.0));
  EXPECT_LT(w.p_value, 1e-10);
}

// ------------------------------------------------------------ sampling

TEST(SamplingTest, UniformStepAndResampling) {
  std::vector<double> t;
  for (int i = 0; i < 100; ++i) t.push_back(10.0 + 0.02 * i);
  EXPECT_NEAR(UniformTimeStep(t), 0.02, 1e-14);
  // linear interpolation is exact for a straight line
  std::vector<double> uneven, x;
  std::mt19937_64 gen(1);
  double time = 0.0;
  for (int i = 0; i < 500; ++i) {
    uneven.push_back(time);
    x.push_back(2.0 - 3.0 * time);
    time += 0.05 + 0.1 * Uniform(&gen);
  }
  const UniformRecord r = ResampleLinear(uneven, {x}, 0.1);
  EXPECT_EQ(r.dt, 0.1);
  ASSERT_EQ(r.time.size(),
            static_cast<size_t>(std::floor(uneven.back() / 0.1 + 1e-9)) + 1);
  for (size_t i = 0; i < r.time.size(); ++i) {
    EXPECT_NEAR(r.time[i], 0.1 * i, 1e-12);
    EXPECT_NEAR(r.channels[0][i], 2.0 - 3.0 * r.time[i], 1e-11);
  }
  EXPECT_NEAR(UniformTimeStep(r.time), 0.1, 1e-12);
  // the default step is the mean step
  const UniformRecord d = ResampleLinear(uneven, {x});
  EXPECT_NEAR(d.dt, uneven.back() / 499.0, 1e-12);
  EXPECT_EQ(d.time.size(), 500u);
}

// ------------------------------------------------------------ errors

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(SignalErrorsTest, MessagesNameTheProblem) {
  std::vector<double> t;
  for (int i = 0; i < 20; ++i) t.push_back(0.5 * i);
  t[6] += 0.1;  // samples 6, 7 are 0.6 s apart, 7, 8 0.4 s
  std::string m =
      ErrorOf([&] { UniformTimeStep(t, 1e-3, "rec.csv: column 'time'"); });
  EXPECT_NE(m.find("rec.csv: column 'time': the sampling is not uniform"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("samples 6 and 7 (t = 2.5 s and 3.1 s) are 0.6 s apart"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("expected the mean step 0.5 s within 0.1 %"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("--resample"), std::string::npos) << m;

  t[6] = t[5];
  m = ErrorOf([&] { UniformTimeStep(t, 1e-3, "rec.csv"); });
  EXPECT_NE(m.find("times do not ascend at sample 7: got 2.5 s then 2.5 s"),
            std::string::npos)
      << m;
  m = ErrorOf([&] { ResampleLinear(t, {std::vector<double>(20)}); });
  EXPECT_NE(m.find("do not ascend"), std::string::npos) << m;
  m = ErrorOf([&] { ResampleLinear({0.0, 1.0}, {std::vector<double>(3)}); });
  EXPECT_NE(m.find("channel 1 has 3 samples; expected 2"), std::string::npos)
      << m;

  const std::vector<double> x(100, 1.0);
  WelchOptions o;
  o.segment_samples = 101;
  m = ErrorOf([&] { WelchPsd(x, 0.5, o); });
  EXPECT_NE(m.find("segment: got 101 samples (50.5 s), longer than the "
                   "record; expected at most its 100 samples (50 s at dt = "
                   "0.5 s)"),
            std::string::npos)
      << m;
  o.segment_samples = 0;
  o.segment_duration = 60.0;
  m = ErrorOf([&] { WelchPsd(x, 0.5, o); });
  EXPECT_NE(m.find("got 120 samples (60 s), longer than the record"),
            std::string::npos)
      << m;
  o.segment_duration = 1.0;
  m = ErrorOf([&] { WelchPsd(x, 0.5, o); });
  EXPECT_NE(m.find("got 2 samples (1 s), expected at least 4 samples"),
            std::string::npos)
      << m;
  o = WelchOptions();
  o.overlap = 1.0;
  m = ErrorOf([&] { WelchPsd(x, 0.5, o); });
  EXPECT_NE(m.find("overlap: got 1, expected a fraction in [0, 0.95]"),
            std::string::npos)
      << m;
  std::vector<double> bad = x;
  bad[3] = std::nan("");
  m = ErrorOf([&] { WelchPsd(bad, 0.5); });
  EXPECT_NE(m.find("sample 4: got nan, expected a finite number"),
            std::string::npos)
      << m;
  m = ErrorOf([&] { WelchCrossSpectrum(x, std::vector<double>(99), 0.5); });
  EXPECT_NE(m.find("100 and 99 samples"), std::string::npos) << m;
  // the default segment: 8 segments at 50 % overlap
  EXPECT_EQ(DefaultSegmentSamples(900, 0.5), 200);
  EXPECT_EQ(WelchPsd(std::vector<double>(900, 0.0), 0.1).info.segments, 8);
}

}  // namespace
}  // namespace signal
}  // namespace hydrofit

namespace hydrofit {
namespace signal {
namespace {

TEST(LowPassTest, KeepsTheSlowSineWithoutDelayAndRemovesTheFastOne) {
  // 0.5 Hz (amplitude 1) + 8 Hz (0.3) + a linear trend, 20 s at 100 Hz,
  // cut-off 2 Hz: the output is the slow sine plus the trend, with no phase
  // shift, within 1e-3 everywhere but the first and last 2 s (4 / cutoff:
  // the reflection pins the end samples, and the last one carries -0.145 of
  // the fast sine, which rings out over those seconds); at the ends within
  // that 0.145.
  const double dt = 0.01, pi = 3.14159265358979323846;
  std::vector<double> x, slow;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * dt;
    slow.push_back(std::sin(2.0 * pi * 0.5 * t) + 0.05 * t);
    x.push_back(slow.back() + 0.3 * std::sin(2.0 * pi * 8.0 * t));
  }
  const std::vector<double> y = LowPassZeroPhase(x, dt, 2.0);
  ASSERT_EQ(y.size(), x.size());
  double interior = 0.0, ends = 0.0;
  for (size_t i = 0; i < y.size(); ++i) {
    const double e = std::abs(y[i] - slow[i]);
    if (i >= 200 && i + 200 < y.size()) {
      interior = std::max(interior, e);
    } else {
      ends = std::max(ends, e);
    }
  }
  std::printf("low-pass error: interior %.3g, ends %.3g\n", interior, ends);
  EXPECT_LT(interior, 1e-3);
  EXPECT_LT(ends, 0.15);
  // above Nyquist: unchanged
  EXPECT_EQ(LowPassZeroPhase(x, dt, 60.0), x);
}

}  // namespace
}  // namespace signal
}  // namespace hydrofit
