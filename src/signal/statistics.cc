// Time-domain statistics: moments, extremes, mean up-crossings and the
// heights of the waves between them.

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <unsupported/Eigen/SpecialFunctions>

#include "hydrofit/errors.h"
#include "hydrofit/signal.h"

namespace hydrofit {
namespace signal {

SignalStatistics ComputeStatistics(const std::vector<double>& time,
                                   const std::vector<double>& x) {
  if (time.size() != x.size() || x.empty()) {
    throw InputError("statistics: got " + std::to_string(time.size()) +
                     " times and " + std::to_string(x.size()) +
                     " samples; expected the same number, at least 1");
  }
  const size_t n = x.size();
  SignalStatistics s;
  s.samples = n;
  // Welford: no loss of digits when the mean is large against the spread
  double mean = 0.0, m2 = 0.0;
  size_t i_min = 0, i_max = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = x[i] - mean;
    mean += d / static_cast<double>(i + 1);
    m2 += d * (x[i] - mean);
    if (x[i] < x[i_min]) i_min = i;
    if (x[i] > x[i_max]) i_max = i;
  }
  s.mean = mean;
  s.std = std::sqrt(std::max(0.0, m2) / static_cast<double>(n));
  s.min = x[i_min];
  s.max = x[i_max];
  s.time_of_min = time[i_min];
  s.time_of_max = time[i_max];

  // up-crossings of the mean and the waves between them
  std::vector<double> crossing_time;
  std::vector<size_t> crossing_index;  // the first sample at or above
  for (size_t i = 1; i < n; ++i) {
    if (x[i - 1] < mean && x[i] >= mean) {
      const double f = (mean - x[i - 1]) / (x[i] - x[i - 1]);
      crossing_time.push_back(time[i - 1] + f * (time[i] - time[i - 1]));
      crossing_index.push_back(i);
    }
  }
  const double nan = std::nan("");
  s.up_crossings = static_cast<int>(crossing_time.size());
  s.zero_crossing_period =
      s.up_crossings >= 2 ? (crossing_time.back() - crossing_time.front()) /
                                (s.up_crossings - 1)
                          : nan;
  std::vector<double> heights;
  for (size_t c = 1; c < crossing_index.size(); ++c) {
    const auto begin = x.begin() + crossing_index[c - 1];
    const auto end = x.begin() + crossing_index[c];
    const auto [lo, hi] = std::minmax_element(begin, end);
    heights.push_back(*hi - *lo);
  }
  s.waves = static_cast<int>(heights.size());
  if (heights.empty()) {
    s.max_wave_height = s.significant_double_amplitude = nan;
    return s;
  }
  std::sort(heights.begin(), heights.end(), std::greater<double>());
  s.max_wave_height = heights.front();
  const size_t third = std::max<size_t>(1, heights.size() / 3);
  double sum = 0.0;
  for (size_t i = 0; i < third; ++i) sum += heights[i];
  s.significant_double_amplitude = sum / static_cast<double>(third);
  return s;
}

Whiteness WhitenessOf(const std::vector<double>& x, int lags) {
  Whiteness w;
  const int n = static_cast<int>(x.size());
  w.samples = n;
  if (n < 3) return w;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  double c0 = 0.0;
  for (double v : x) c0 += (v - mean) * (v - mean);
  if (!(c0 > 0.0)) return w;
  if (lags <= 0) lags = std::min(20, n / 5);
  lags = std::max(1, std::min(lags, n - 1));
  w.lags = lags;
  double q = 0.0;
  for (int k = 1; k <= lags; ++k) {
    double ck = 0.0;
    for (int i = 0; i + k < n; ++i) ck += (x[i] - mean) * (x[i + k] - mean);
    const double r = ck / c0;
    if (k == 1) w.lag1_autocorrelation = r;
    q += r * r / (n - k);
  }
  w.ljung_box_q = static_cast<double>(n) * (n + 2.0) * q;
  // P(chi2(lags) > Q) = Q(lags / 2, Q / 2), the regularised upper gamma
  w.p_value = Eigen::numext::igammac(0.5 * lags, 0.5 * w.ljung_box_q);
  return w;
}

}  // namespace signal
}  // namespace hydrofit
