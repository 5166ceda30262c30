// Welch estimates of auto- and cross-spectral densities, and the H1
// transfer function with its coherence. The FFT is Dft (fft.cc: Eigen's
// kissfft, or Bluestein's algorithm for lengths with a large prime factor).

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/signal.h"
#include "util/format.h"

namespace hydrofit {
namespace signal {
namespace {

constexpr double kPi = 3.14159265358979323846;

using util::Num;

void CheckSamples(const std::vector<double>& x, double dt, const char* name) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError(std::string("Welch spectrum: time step: got ") + Num(dt) +
                     " s, expected a positive step");
  }
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      throw InputError(std::string("Welch spectrum: ") + name + " sample " +
                       std::to_string(i + 1) + ": got " + Num(x[i]) +
                       ", expected a finite number");
    }
  }
}

// Removes the mean or the least-squares line from a segment.
void RemoveTrend(Detrend d, std::vector<double>* seg) {
  std::vector<double>& s = *seg;
  const double n = static_cast<double>(s.size());
  if (d == Detrend::kNone || s.empty()) return;
  double mean = 0.0;
  for (double v : s) mean += v;
  mean /= n;
  if (d == Detrend::kMean) {
    for (double& v : s) v -= mean;
    return;
  }
  // x = mean + b (i - ic), ic = (n - 1) / 2
  const double ic = 0.5 * (n - 1.0);
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double u = static_cast<double>(i) - ic;
    sxy += u * (s[i] - mean);
    sxx += u * u;
  }
  const double b = sxx > 0.0 ? sxy / sxx : 0.0;
  for (size_t i = 0; i < s.size(); ++i) {
    s[i] -= mean + b * (static_cast<double>(i) - ic);
  }
}

// The segment plan and the scaled, averaged (cross) periodograms of one or
// two channels; b may be null.
struct Accumulated {
  std::vector<double> s_aa, s_bb;
  std::vector<std::complex<double>> s_ab;
  WelchInfo info;
};

Accumulated Accumulate(const std::vector<double>& a,
                       const std::vector<double>* b, double dt,
                       const WelchOptions& options) {
  CheckSamples(a, dt, b ? "input" : "signal");
  if (b) {
    CheckSamples(*b, dt, "output");
    if (b->size() != a.size()) {
      throw InputError("Welch cross spectrum: the channels have " +
                       std::to_string(a.size()) + " and " +
                       std::to_string(b->size()) +
                       " samples; expected the same number");
    }
  }
  const size_t n = a.size();
  const int L = SegmentSamples(options, n, dt);
  WelchInfo info;
  info.window = options.window;
  info.detrend = options.detrend;
  info.segment_samples = L;
  info.segment_duration = L * dt;
  info.overlap = options.overlap;
  info.step_samples =
      std::max(1, L - static_cast<int>(std::lround(options.overlap * L)));
  info.segments = 1 + static_cast<int>((n - L) / info.step_samples);
  info.samples_used =
      static_cast<size_t>(info.segments - 1) * info.step_samples + L;
  info.dt = dt;
  info.delta_omega = 2.0 * kPi / (L * dt);

  const std::vector<double> w = WindowCoefficients(options.window, L);
  double sum_w = 0.0, sum_w2 = 0.0;
  for (double v : w) {
    sum_w += v;
    sum_w2 += v * v;
  }
  info.noise_bandwidth = L * sum_w2 / (sum_w * sum_w) * info.delta_omega;

  const int n_freq = L / 2 + 1;
  Accumulated acc;
  acc.s_aa.assign(n_freq, 0.0);
  if (b) {
    acc.s_bb.assign(n_freq, 0.0);
    acc.s_ab.assign(n_freq, 0.0);
  }
  std::vector<double> seg(L);
  std::vector<std::complex<double>> fa, fb;
  auto transform = [&](const std::vector<double>& x, size_t start,
                       std::vector<std::complex<double>>* out) {
    std::copy(x.begin() + start, x.begin() + start + L, seg.begin());
    RemoveTrend(options.detrend, &seg);
    for (int i = 0; i < L; ++i) seg[i] *= w[i];
    *out = Dft(seg);
  };
  for (int s = 0; s < info.segments; ++s) {
    const size_t start = static_cast<size_t>(s) * info.step_samples;
    transform(a, start, &fa);
    for (int k = 0; k < n_freq; ++k) acc.s_aa[k] += std::norm(fa[k]);
    if (b) {
      transform(*b, start, &fb);
      for (int k = 0; k < n_freq; ++k) {
        acc.s_bb[k] += std::norm(fb[k]);
        acc.s_ab[k] += std::conj(fa[k]) * fb[k];
      }
    }
  }
  // one-sided, per rad/s: dt / (pi U K), halved at 0 and at Nyquist
  const double scale = dt / (kPi * sum_w2 * info.segments);
  for (int k = 0; k < n_freq; ++k) {
    const double c = (k == 0 || (L % 2 == 0 && k == L / 2)) ? 0.5 : 1.0;
    acc.s_aa[k] *= c * scale;
    if (b) {
      acc.s_bb[k] *= c * scale;
      acc.s_ab[k] *= c * scale;
    }
  }
  acc.info = info;
  return acc;
}

std::vector<double> Omegas(const WelchInfo& info) {
  std::vector<double> omega(info.segment_samples / 2 + 1);
  for (size_t k = 0; k < omega.size(); ++k) omega[k] = k * info.delta_omega;
  return omega;
}

}  // namespace

std::string WindowName(Window w) {
  switch (w) {
    case Window::kHann:
      return "hann";
    case Window::kHamming:
      return "hamming";
    case Window::kRectangular:
      return "rectangular";
  }
  return "?";
}

bool ParseWindow(const std::string& name, Window* w) {
  for (Window c : {Window::kHann, Window::kHamming, Window::kRectangular}) {
    if (name == WindowName(c)) {
      *w = c;
      return true;
    }
  }
  return false;
}

std::string WindowNames() { return "hann, hamming, rectangular"; }

std::vector<double> WindowCoefficients(Window w, int length) {
  std::vector<double> c(std::max(length, 0), 1.0);
  for (int i = 0; i < length; ++i) {
    const double x = std::cos(2.0 * kPi * i / length);
    if (w == Window::kHann) c[i] = 0.5 * (1.0 - x);
    if (w == Window::kHamming) c[i] = 0.54 - 0.46 * x;
  }
  return c;
}

std::string DetrendName(Detrend d) {
  switch (d) {
    case Detrend::kNone:
      return "none";
    case Detrend::kMean:
      return "mean";
    case Detrend::kLinear:
      return "linear";
  }
  return "?";
}

bool ParseDetrend(const std::string& name, Detrend* d) {
  for (Detrend c : {Detrend::kNone, Detrend::kMean, Detrend::kLinear}) {
    if (name == DetrendName(c)) {
      *d = c;
      return true;
    }
  }
  return false;
}

int DefaultSegmentSamples(size_t n, double overlap) {
  const double per = 1.0 + 7.0 * (1.0 - overlap);
  const int l = static_cast<int>(std::floor(static_cast<double>(n) / per));
  return std::max(l, static_cast<int>(std::min<size_t>(n, 16)));
}

int SegmentSamples(const WelchOptions& o, size_t n, double dt) {
  if (!(o.overlap >= 0.0 && o.overlap <= 0.95)) {
    throw InputError("Welch spectrum: overlap: got " + Num(o.overlap) +
                     ", expected a fraction in [0, 0.95]");
  }
  if (o.segment_samples < 0 || !(o.segment_duration >= 0.0)) {
    throw InputError("Welch spectrum: segment: got " +
                     (o.segment_samples < 0
                          ? std::to_string(o.segment_samples) + " samples"
                          : Num(o.segment_duration) + " s") +
                     ", expected a positive length (or 0 for the default)");
  }
  int l = o.segment_samples;
  if (l == 0 && o.segment_duration > 0.0) {
    const double samples = std::round(o.segment_duration / dt);
    l = samples > 1e9 ? 1000000000 : static_cast<int>(samples);
  }
  if (l == 0) l = DefaultSegmentSamples(n, o.overlap);
  if (l < 4) {
    throw InputError("Welch spectrum: segment: got " + std::to_string(l) +
                     " samples (" + Num(l * dt) +
                     " s), expected at least 4 samples (" + Num(4 * dt) +
                     " s at dt = " + Num(dt) + " s)");
  }
  if (static_cast<size_t>(l) > n) {
    throw InputError("Welch spectrum: segment: got " + std::to_string(l) +
                     " samples (" + Num(l * dt) +
                     " s), longer than the record; expected at most its " +
                     std::to_string(n) + " samples (" + Num(n * dt) +
                     " s at dt = " + Num(dt) + " s)");
  }
  return l;
}

PowerSpectrum WelchPsd(const std::vector<double>& x, double dt,
                       const WelchOptions& options) {
  Accumulated acc = Accumulate(x, nullptr, dt, options);
  PowerSpectrum out;
  out.info = acc.info;
  out.omega = Omegas(acc.info);
  out.density = std::move(acc.s_aa);
  return out;
}

CrossSpectrum WelchCrossSpectrum(const std::vector<double>& a,
                                 const std::vector<double>& b, double dt,
                                 const WelchOptions& options) {
  Accumulated acc = Accumulate(a, &b, dt, options);
  CrossSpectrum out;
  out.info = acc.info;
  out.omega = Omegas(acc.info);
  out.s_aa = std::move(acc.s_aa);
  out.s_bb = std::move(acc.s_bb);
  out.s_ab = std::move(acc.s_ab);
  return out;
}

TransferFunction TransferFromCrossSpectrum(const CrossSpectrum& c) {
  TransferFunction t;
  t.info = c.info;
  t.omega = c.omega;
  const size_t n = c.omega.size();
  t.h.resize(n);
  t.amplitude.resize(n);
  t.phase.resize(n);
  t.coherence.resize(n);
  const double nan = std::nan("");
  for (size_t k = 0; k < n; ++k) {
    const double saa = c.s_aa[k], sbb = c.s_bb[k];
    t.h[k] = saa > 0.0 ? c.s_ab[k] / saa : std::complex<double>(nan, nan);
    t.amplitude[k] = std::abs(t.h[k]);
    t.phase[k] = std::arg(t.h[k]);
    t.coherence[k] = saa > 0.0 && sbb > 0.0
                         ? std::min(1.0, std::norm(c.s_ab[k]) / (saa * sbb))
                         : 0.0;
  }
  return t;
}

TransferFunction EstimateTransferFunction(const std::vector<double>& eta,
                                          const std::vector<double>& x,
                                          double dt,
                                          const WelchOptions& options) {
  return TransferFromCrossSpectrum(WelchCrossSpectrum(eta, x, dt, options));
}

}  // namespace signal
}  // namespace hydrofit
