// Sampling checks and linear resampling onto a uniform grid.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/signal.h"
#include "util/format.h"

namespace hydrofit {
namespace signal {
namespace {

std::string Num(double x) { return util::Num(x, 9); }

// Throws unless the times ascend strictly (and there are at least two).
void CheckAscending(const std::vector<double>& time, const std::string& what) {
  if (time.size() < 2) {
    throw InputError(what + ": " + std::to_string(time.size()) +
                     " sample(s); expected at least 2");
  }
  for (size_t i = 1; i < time.size(); ++i) {
    if (!(time[i] > time[i - 1])) {
      throw InputError(what + ": times do not ascend at sample " +
                       std::to_string(i + 1) + ": got " + Num(time[i - 1]) +
                       " s then " + Num(time[i]) +
                       " s, expected strictly increasing times");
    }
  }
}

}  // namespace

double UniformTimeStep(const std::vector<double>& time,
                       double relative_tolerance, const std::string& what) {
  CheckAscending(time, what);
  const size_t n = time.size();
  const double dt = (time.back() - time.front()) / static_cast<double>(n - 1);
  for (size_t i = 1; i < n; ++i) {
    const double step = time[i] - time[i - 1];
    if (std::abs(step - dt) > relative_tolerance * dt) {
      throw InputError(
          what + ": the sampling is not uniform: samples " + std::to_string(i) +
          " and " + std::to_string(i + 1) + " (t = " + Num(time[i - 1]) +
          " s and " + Num(time[i]) + " s) are " + Num(step) +
          " s apart; expected the mean step " + Num(dt) + " s within " +
          Num(100.0 * relative_tolerance) +
          " %. Spectra need uniform sampling: resample the record linearly "
          "(hydrofit spectrum --resample)");
    }
  }
  return dt;
}

UniformRecord ResampleLinear(const std::vector<double>& time,
                             const std::vector<std::vector<double>>& channels,
                             double dt, const std::string& what) {
  CheckAscending(time, what);
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].size() != time.size()) {
      throw InputError(what + ": channel " + std::to_string(c + 1) + " has " +
                       std::to_string(channels[c].size()) +
                       " samples; expected " + std::to_string(time.size()) +
                       ", one per time");
    }
  }
  const size_t n = time.size();
  const double t0 = time.front();
  const double span = time.back() - t0;
  if (!(dt > 0.0)) dt = span / static_cast<double>(n - 1);
  // a grid point within 1e-9 dt of the last time still counts
  const size_t m = static_cast<size_t>(std::floor(span / dt + 1e-9)) + 1;
  UniformRecord out;
  out.dt = dt;
  out.time.resize(m);
  out.channels.assign(channels.size(), std::vector<double>(m));
  size_t j = 0;  // time[j] <= t < time[j + 1]
  for (size_t i = 0; i < m; ++i) {
    const double t = std::min(t0 + static_cast<double>(i) * dt, time.back());
    out.time[i] = t0 + static_cast<double>(i) * dt;
    while (j + 2 < n && time[j + 1] <= t) ++j;
    const double f = (t - time[j]) / (time[j + 1] - time[j]);
    for (size_t c = 0; c < channels.size(); ++c) {
      const std::vector<double>& x = channels[c];
      out.channels[c][i] = x[j] + f * (x[j + 1] - x[j]);
    }
  }
  return out;
}

}  // namespace signal
}  // namespace hydrofit
