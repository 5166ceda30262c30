// The response statistics of a sensitivity study, templated on the scalar
// so that a Jet time series gives their derivatives (sensitivity.h states
// each definition and how its derivative is taken). Instantiated here for
// double and Jet.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/scalar.h"
#include "hydrofit/sensitivity.h"
#include "hydrofit/signal.h"

namespace hydrofit {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct KindName {
  StatisticKind kind;
  const char* name;
};

constexpr KindName kKindNames[] = {
    {StatisticKind::kMean, "mean"},
    {StatisticKind::kStd, "std"},
    {StatisticKind::kMax, "max"},
    {StatisticKind::kMin, "min"},
    {StatisticKind::kRange, "range"},
    {StatisticKind::kSda, "sda"},
    {StatisticKind::kPeakPeriod, "peak_period"},
    {StatisticKind::kPeakValue, "peak_value"},
};

template <typename T>
T Mean(const std::vector<T>& x) {
  T sum = T(0.0);
  for (const T& v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

template <typename T>
size_t ArgExtremum(const std::vector<T>& x, bool largest) {
  size_t best = 0;
  for (size_t i = 1; i < x.size(); ++i) {
    const bool better =
        largest ? Value(x[i]) > Value(x[best]) : Value(x[i]) < Value(x[best]);
    if (better) best = i;
  }
  return best;
}

// Significant double amplitude as signal::ComputeStatistics: up-crossings of
// the mean found on the values (the mean by Welford, as there), heights
// carry the scalar.
template <typename T>
T SignificantDoubleAmplitude(const std::vector<T>& x) {
  const size_t n = x.size();
  double mean = 0.0;
  for (size_t i = 0; i < n; ++i) {
    mean += (Value(x[i]) - mean) / static_cast<double>(i + 1);
  }
  std::vector<size_t> crossing;  // the first sample at or above the mean
  for (size_t i = 1; i < n; ++i) {
    if (Value(x[i - 1]) < mean && Value(x[i]) >= mean) crossing.push_back(i);
  }
  std::vector<T> heights;
  for (size_t c = 1; c < crossing.size(); ++c) {
    size_t lo = crossing[c - 1], hi = crossing[c - 1];
    for (size_t i = crossing[c - 1]; i < crossing[c]; ++i) {
      if (Value(x[i]) < Value(x[lo])) lo = i;
      if (Value(x[i]) > Value(x[hi])) hi = i;
    }
    heights.push_back(x[hi] - x[lo]);
  }
  if (heights.empty()) return T(std::nan(""));
  std::stable_sort(heights.begin(), heights.end(),
                   [](const T& a, const T& b) { return Value(a) > Value(b); });
  const size_t third = std::max<size_t>(1, heights.size() / 3);
  T sum = T(0.0);
  for (size_t i = 0; i < third; ++i) sum += heights[i];
  return sum / static_cast<double>(third);
}

// The one-sided PSD per rad/s at bin k of x as one Hann-tapered Welch
// segment of L = n samples, mean removed: c_k dt / (pi U) |X_k|^2 with
// X_k = sum_n w_n (x_n - mean) exp(-i 2 pi k n / L), U = sum w_n^2, c_k =
// 1/2 at k = 0 and k = L/2 (signal::WelchPsd's scaling).
template <typename T>
T DensityAtBin(const std::vector<T>& x, const T& mean,
               const std::vector<double>& w, double u, double dt, size_t k) {
  const size_t n = x.size();
  T re = T(0.0), im = T(0.0);
  for (size_t i = 0; i < n; ++i) {
    // the phase reduced modulo L first: exact integer arithmetic
    const double phase =
        2.0 * kPi * static_cast<double>((k * i) % n) / static_cast<double>(n);
    const T v = (x[i] - mean) * w[i];
    re += v * std::cos(phase);
    im -= v * std::sin(phase);
  }
  const double c = (k == 0 || 2 * k == n) ? 0.5 : 1.0;
  return (re * re + im * im) * (c * dt / (kPi * u));
}

// Peak period or peak value of the refined PSD peak.
template <typename T>
T SpectralPeak(const std::vector<T>& x, double dt, bool period) {
  const size_t n = x.size();
  std::vector<double> values(n);
  for (size_t i = 0; i < n; ++i) values[i] = Value(x[i]);
  signal::WelchOptions options;
  options.window = signal::Window::kHann;
  options.detrend = signal::Detrend::kMean;
  options.segment_samples = static_cast<int>(n);
  options.overlap = 0.0;
  const signal::PowerSpectrum psd = signal::WelchPsd(values, dt, options);
  const std::vector<double>& s = psd.density;
  const size_t bins = s.size();
  size_t peak = 1;
  for (size_t k = 2; k < bins; ++k) {
    if (s[k] > s[peak]) peak = k;
  }
  if (!(s[peak] > 0.0)) return T(std::nan(""));
  const std::vector<double> w =
      signal::WindowCoefficients(signal::Window::kHann, static_cast<int>(n));
  double u = 0.0;
  for (double v : w) u += v * v;
  const T mean = Mean(x);
  const T s0 = DensityAtBin(x, mean, w, u, dt, peak);
  T d = T(0.0), top = s0;
  if (peak + 1 < bins) {
    const T sm = DensityAtBin(x, mean, w, u, dt, peak - 1);
    const T sp = DensityAtBin(x, mean, w, u, dt, peak + 1);
    const T curvature = sm - 2.0 * s0 + sp;
    if (Value(curvature) < 0.0) d = 0.5 * (sm - sp) / curvature;
    if (Value(d) > 0.5) d = T(0.5);
    if (Value(d) < -0.5) d = T(-0.5);
    top = s0 - 0.25 * (sm - sp) * d;
  }
  if (!period) return top;
  const double dw = 2.0 * kPi / (static_cast<double>(n) * dt);
  const T omega = (static_cast<double>(peak) + d) * dw;
  return 2.0 * kPi / omega;
}

}  // namespace

const char* StatisticKindName(StatisticKind kind) {
  for (const KindName& k : kKindNames) {
    if (k.kind == kind) return k.name;
  }
  return "";
}

bool ParseStatisticKind(const std::string& name, StatisticKind* kind) {
  for (const KindName& k : kKindNames) {
    if (name == k.name) {
      *kind = k.kind;
      return true;
    }
  }
  return false;
}

std::string StatisticUnit(StatisticKind kind, const std::string& unit) {
  if (kind == StatisticKind::kPeakPeriod) return "s";
  if (kind == StatisticKind::kPeakValue) {
    if (unit.empty() || unit == "-") return "s/rad";
    const bool compound = unit.find_first_of(" /") != std::string::npos;
    return (compound ? "(" + unit + ")" : unit) + "^2 s/rad";
  }
  return unit;
}

template <typename T>
T ComputeStatistic(StatisticKind kind, const std::vector<T>& x, double dt) {
  using std::sqrt;
  const bool spectral =
      kind == StatisticKind::kPeakPeriod || kind == StatisticKind::kPeakValue;
  const size_t needed = spectral ? 8 : 3;
  if (x.size() < needed) {
    throw InputError(std::string("statistic ") + StatisticKindName(kind) +
                     ": got " + std::to_string(x.size()) +
                     " samples, expected at least " + std::to_string(needed) +
                     " (a longer window)");
  }
  switch (kind) {
    case StatisticKind::kMean:
      return Mean(x);
    case StatisticKind::kStd: {
      const T mean = Mean(x);
      T var = T(0.0);
      for (const T& v : x) var += (v - mean) * (v - mean);
      var /= static_cast<double>(x.size());
      // sqrt has no derivative at 0: a constant signal has std 0, and so
      // does every nearby one to first order here
      if (!(Value(var) > 0.0)) return T(0.0);
      return sqrt(var);
    }
    case StatisticKind::kMax:
      return x[ArgExtremum(x, true)];
    case StatisticKind::kMin:
      return x[ArgExtremum(x, false)];
    case StatisticKind::kRange:
      return x[ArgExtremum(x, true)] - x[ArgExtremum(x, false)];
    case StatisticKind::kSda:
      return SignificantDoubleAmplitude(x);
    case StatisticKind::kPeakPeriod:
      return SpectralPeak(x, dt, true);
    case StatisticKind::kPeakValue:
      return SpectralPeak(x, dt, false);
  }
  return T(0.0);
}

template double ComputeStatistic(StatisticKind, const std::vector<double>&,
                                 double);
#define HYDROFIT_INSTANTIATE_STATISTIC(N)                             \
  template JetN<N> ComputeStatistic(StatisticKind,                    \
                                    const std::vector<JetN<N>>&, double);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_INSTANTIATE_STATISTIC)
#undef HYDROFIT_INSTANTIATE_STATISTIC

}  // namespace hydrofit
