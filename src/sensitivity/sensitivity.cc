// A sensitivity study on the identification layer's differentiated
// simulator: statistics of the simulated channels, their derivatives by
// Jets, elasticities, rankings and one-at-a-time sweeps (sensitivity.h).

#include "hydrofit/sensitivity.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "app/progress_line.h"
#include "hydrofit/errors.h"
#include "util/format.h"

namespace hydrofit {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Num(double x, int significant = 4) {
  return util::Num(x, significant);
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since)
      .count();
}

bool SameQuantity(const QuantitySpec& a, const QuantitySpec& b) {
  return a.name == b.name && a.tendon == b.tendon &&
         a.load_kind == b.load_kind && a.component == b.component;
}

// Statistics whose value may be 0 by symmetry (signed ones): their
// elasticity is undefined when they are zero at the channel's scale.
bool Signed(StatisticKind k) {
  return k == StatisticKind::kMean || k == StatisticKind::kMax ||
         k == StatisticKind::kMin;
}

}  // namespace

std::vector<double> OutputTimes(const Model& model) {
  std::vector<double> t;
  for (int i = 0; i <= model.n_steps; i += model.output_every) {
    t.push_back(i * model.time_step);
  }
  return t;
}

std::vector<int> WindowSamples(const Model& model,
                               const ResponseStatistic& statistic) {
  const std::vector<double> t = OutputTimes(model);
  std::vector<int> out;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= statistic.window_start - 1e-9 &&
        t[i] <= statistic.window_end + 1e-9) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

template <typename T>
std::vector<T> EvaluateStatistics(const Model& model,
                                  const std::vector<FitParameter>& parameters,
                                  const std::vector<T>& values,
                                  const std::vector<ResponseStatistic>& stats,
                                  std::vector<double>* magnitude,
                                  const std::atomic<int>* stop) {
  // one channel per distinct quantity, sampled at every output time
  const std::vector<double> times = OutputTimes(model);
  std::vector<RecordChannel> channels;
  std::vector<int> channel_of(stats.size());
  for (size_t s = 0; s < stats.size(); ++s) {
    int c = -1;
    for (size_t k = 0; k < channels.size(); ++k) {
      if (SameQuantity(channels[k].quantity, stats[s].quantity)) c = k;
    }
    if (c < 0) {
      RecordChannel ch;
      ch.quantity = stats[s].quantity;
      ch.time = times;
      channels.push_back(std::move(ch));
      c = static_cast<int>(channels.size()) - 1;
    }
    channel_of[s] = c;
  }
  Parameters<T> p = Parameters<T>::FromModel(model);
  ApplyFitParameters(model, parameters, values, 0, &p);
  std::vector<std::vector<T>> sim;
  // a stop request ends the run at the next progress tick (100 steps)
  const std::function<void(double)> tick = [stop](double t) {
    if (stop != nullptr && stop->load() != 0) {
      char at[48];
      std::snprintf(at, sizeof(at), "%.6g", t);
      throw InterruptedError(std::string("sensitivity: interrupted at t = ") +
                                 at + " s; nothing was written",
                             stop->load());
    }
  };
  SimulateChannels(model, p, channels, &sim, T(0.0),
                   stop != nullptr ? &tick : nullptr);

  const double dt = model.output_every * model.time_step;
  std::vector<T> out;
  if (magnitude != nullptr) magnitude->clear();
  for (size_t s = 0; s < stats.size(); ++s) {
    const std::vector<int> window = WindowSamples(model, stats[s]);
    std::vector<T> x;
    x.reserve(window.size());
    double largest = 0.0;
    for (int i : window) {
      x.push_back(sim[channel_of[s]][i]);
      largest = std::max(largest, std::abs(Value(x.back())));
    }
    out.push_back(ComputeStatistic(stats[s].kind, x, dt));
    if (magnitude != nullptr) magnitude->push_back(largest);
  }
  return out;
}

template std::vector<double> EvaluateStatistics(
    const Model&, const std::vector<FitParameter>&, const std::vector<double>&,
    const std::vector<ResponseStatistic>&, std::vector<double>*,
    const std::atomic<int>*);
#define HYDROFIT_INSTANTIATE_STATISTICS(N)                                \
  template std::vector<JetN<N>> EvaluateStatistics(                       \
      const Model&, const std::vector<FitParameter>&,                     \
      const std::vector<JetN<N>>&, const std::vector<ResponseStatistic>&, \
      std::vector<double>*, const std::atomic<int>*);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_INSTANTIATE_STATISTICS)
#undef HYDROFIT_INSTANTIATE_STATISTICS

namespace {

// One pass of StatisticDerivatives on JetN<W>: slots for parameters
// [first, last).
template <int W>
void DerivativePass(const Model& model,
                    const std::vector<FitParameter>& parameters,
                    const std::vector<double>& values,
                    const std::vector<ResponseStatistic>& stats, int first,
                    int last, Eigen::MatrixXd* d,
                    std::vector<double>* nominal,
                    const std::atomic<int>* stop) {
  using J = JetN<W>;
  const int n = static_cast<int>(parameters.size());
  std::vector<J> x(n);
  for (int k = 0; k < n; ++k) {
    x[k] = (k >= first && k < last) ? J(values[k], k - first) : J(values[k]);
  }
  const std::vector<J> s =
      EvaluateStatistics(model, parameters, x, stats, nullptr, stop);
  for (size_t i = 0; i < stats.size(); ++i) {
    for (int k = first; k < last; ++k) (*d)(i, k) = s[i].v[k - first];
  }
  if (nominal != nullptr) {
    nominal->clear();
    for (const J& j : s) nominal->push_back(j.a);
  }
}

}  // namespace

int JetPasses(int n_parameters) {
  const int width = JetWidthFor(n_parameters);
  return (n_parameters + width - 1) / width;
}

Eigen::MatrixXd StatisticDerivatives(
    const Model& model, const std::vector<FitParameter>& parameters,
    const std::vector<double>& values,
    const std::vector<ResponseStatistic>& stats,
    std::vector<double>* nominal_from_jets, bool progress,
    const std::atomic<int>* stop,
    const std::function<void(const std::string&)>& on_progress) {
  const int n = static_cast<int>(parameters.size());
  // the narrowest compiled Jet with a slot per parameter (8, in several
  // passes, beyond)
  const int width = JetWidthFor(n);
  const int passes = JetPasses(n);
  Eigen::MatrixXd d(stats.size(), n);
  for (int pass = 0; pass < passes; ++pass) {
    const int first = pass * width;
    const int last = std::min(n, first + width);
    const auto start = std::chrono::steady_clock::now();
    app_internal::ProgressLine(
        on_progress, progress,
        "sensitivity: derivatives, Jet pass %d of %d (parameters %d to %d, "
        "%d derivative slots)...",
        pass + 1, passes, first + 1, last, width);
    std::vector<double>* nominal = pass == 0 ? nominal_from_jets : nullptr;
    WithJetWidth(n, [&](auto w) {
      DerivativePass<decltype(w)::value>(model, parameters, values, stats,
                                         first, last, &d, nominal, stop);
    });
    app_internal::ProgressLine(on_progress, progress,
                               "sensitivity: Jet pass %d done in %.1f s",
                               pass + 1, Seconds(start));
  }
  return d;
}

std::vector<double> SweepValues(double low, double high, int points,
                                double nominal) {
  std::vector<double> v;
  if (points < 2 || !(high > low)) return {nominal};
  const double step = (high - low) / (points - 1);
  bool has_nominal = false;
  for (int i = 0; i < points; ++i) {
    double x = i + 1 == points ? high : low + i * step;
    if (std::abs(x - nominal) <= 1e-9 * step) {
      x = nominal;
      has_nominal = true;
    }
    v.push_back(x);
  }
  if (!has_nominal && nominal > low && nominal < high) {
    v.insert(std::upper_bound(v.begin(), v.end(), nominal), nominal);
  }
  return v;
}

namespace {

// The sweep of statistic s against the tangent line at the nominal point.
void Assess(const SensitivityResult& r, const ParameterSweep& sw, int s, int p,
            double p0, std::string* words, double* nonlinearity,
            double* local_slope, double* lo, double* hi) {
  const double s0 = r.nominal[s];
  const double d = r.derivative(s, p);
  const std::vector<double>& y = sw.statistic[s];
  double dev = 0.0, span = 0.0;
  *lo = std::numeric_limits<double>::infinity();
  *hi = -*lo;
  int valid = 0, diverged = 0;
  for (size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      ++diverged;
      continue;
    }
    ++valid;
    *lo = std::min(*lo, y[i]);
    *hi = std::max(*hi, y[i]);
    dev = std::max(dev, std::abs(y[i] - (s0 + d * (sw.values[i] - p0))));
    span = std::max(span, std::abs(y[i] - s0));
  }
  if (valid == 0) {
    *lo = *hi = *nonlinearity = *local_slope = kNaN;
    *words = "not assessed: every run of the sweep failed";
    return;
  }
  // the local slope at the nominal point
  *local_slope = kNaN;
  const int j = sw.nominal_index;
  if (j >= 0) {
    const int a = j > 0 && std::isfinite(y[j - 1]) ? j - 1 : j;
    const int b = j + 1 < static_cast<int>(y.size()) && std::isfinite(y[j + 1])
                      ? j + 1
                      : j;
    if (b > a) *local_slope = (y[b] - y[a]) / (sw.values[b] - sw.values[a]);
  }
  const double scale = std::max({std::abs(s0), r.magnitude[s], 1e-300});
  if (span <= 1e-9 * scale) {
    *nonlinearity = 0.0;
    *words = "insensitive over the range";
  } else {
    *nonlinearity = dev / span;
    const double q = *nonlinearity;
    *words = q <= 0.02  ? "linear over the range"
             : q <= 0.1 ? "nearly linear"
             : q <= 0.3 ? "mildly nonlinear"
                        : "nonlinear";
    // a change of direction: an extreme of S inside the range
    int sign = 0;
    for (size_t i = 1; i < y.size(); ++i) {
      if (!std::isfinite(y[i]) || !std::isfinite(y[i - 1])) continue;
      const double dy = y[i] - y[i - 1];
      if (std::abs(dy) <= 1e-9 * span) continue;
      const int now = dy > 0 ? 1 : -1;
      if (sign != 0 && now != sign) {
        *words += "; not monotonic: S turns near " +
                  (std::isfinite(sw.factors[i - 1])
                       ? "factor " + Num(sw.factors[i - 1], 3)
                       : "p = " + Num(sw.values[i - 1]));
        break;
      }
      sign = now;
    }
    if (std::isfinite(*local_slope)) {
      const double ref = std::max(std::abs(d), std::abs(*local_slope));
      if (std::abs(*local_slope - d) > 0.1 * ref &&
          std::abs(*local_slope - d) * (sw.values.back() - sw.values.front()) >
              1e-6 * span) {
        *words += "; the sweep's local slope (" + Num(*local_slope) +
                  ") differs from the derivative (" + Num(d) +
                  ") by more than 10 %: S is not smooth here (a sampled "
                  "extreme, a wave or a spectral bin that jumps) or curves "
                  "strongly within one sweep step";
      }
    }
  }
  if (diverged > 0) {
    *words += "; " + std::to_string(diverged) + " of " +
              std::to_string(y.size()) + " runs diverged (not used)";
  }
}

}  // namespace

SensitivityResult RunSensitivity(
    const Model& model, const std::vector<FitParameter>& parameters,
    const std::vector<double>& nominal,
    const std::vector<ResponseStatistic>& stats,
    const std::vector<std::vector<double>>& sweep_values,
    const SensitivityOptions& options) {
  const int ns = static_cast<int>(stats.size());
  const int np = static_cast<int>(parameters.size());
  SensitivityResult r;
  auto start = std::chrono::steady_clock::now();
  app_internal::ProgressLine(options.on_progress, options.progress,
                             "sensitivity: nominal run (%d statistics)...", ns);
  r.nominal =
      EvaluateStatistics(model, parameters, nominal, stats, &r.magnitude,
                         options.stop);
  r.double_runs = 1;
  const double one_run = Seconds(start);
  app_internal::ProgressLine(options.on_progress, options.progress,
                             "sensitivity: nominal run done in %.1f s",
                             one_run);

  std::vector<double> from_jets;
  r.derivative = StatisticDerivatives(model, parameters, nominal, stats,
                                      &from_jets, options.progress,
                                      options.stop, options.on_progress);
  r.jet_passes = JetPasses(np);
  for (int s = 0; s < ns; ++s) {
    if (std::isnan(r.nominal[s]) && std::isnan(from_jets[s])) continue;
    const double scale = std::max(std::abs(r.nominal[s]), 1e-300);
    r.jet_double_mismatch = std::max(
        r.jet_double_mismatch, std::abs(from_jets[s] - r.nominal[s]) / scale);
  }

  // elasticities and rankings
  r.elasticity.resize(ns, np);
  r.rank.resize(ns, np);
  r.ranking.assign(ns, {});
  for (int s = 0; s < ns; ++s) {
    const double S = r.nominal[s];
    const bool zero = S == 0.0 || (Signed(stats[s].kind) &&
                                   std::abs(S) <= 1e-9 * r.magnitude[s]);
    if (!std::isfinite(S)) {
      r.warnings.push_back(stats[s].name +
                           " is not defined at the nominal "
                           "values (" +
                           (stats[s].kind == StatisticKind::kSda
                                ? std::string("fewer than two up-crossings of "
                                              "the mean in the window")
                                : std::string("a flat spectrum")) +
                           "): no derivatives");
    } else if (zero) {
      r.warnings.push_back(
          stats[s].name + " = " + Num(S) +
          " is zero at the channel's scale (largest |value| " +
          Num(r.magnitude[s]) +
          "): its elasticities are undefined (null); the ranking uses "
          "|p dS/dp|");
    }
    // a derivative that came out non-finite is said, not left as a bare
    // null in the outputs
    for (int p = 0; p < np && std::isfinite(S); ++p) {
      if (std::isfinite(r.derivative(s, p))) continue;
      r.warnings.push_back(
          "d " + stats[s].name + " / d " + parameters[p].name +
          " is not finite (" + Num(r.derivative(s, p)) +
          ") although the statistic is (" + Num(S) +
          "): the derivative through the simulation is undefined there "
          "(a term not differentiable at the nominal values, such as a drag "
          "at exactly zero relative velocity); it and its elasticity are "
          "null in the outputs; check it with a sweep");
    }
    std::vector<double> influence(np);
    for (int p = 0; p < np; ++p) {
      r.elasticity(s, p) = (zero || !std::isfinite(S))
                               ? kNaN
                               : nominal[p] / S * r.derivative(s, p);
      influence[p] = std::abs(nominal[p] * r.derivative(s, p));
      if (!std::isfinite(influence[p])) influence[p] = -1.0;
    }
    std::vector<int> order(np);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return influence[a] > influence[b]; });
    r.ranking[s] = order;
    for (int k = 0; k < np; ++k) r.rank(s, order[k]) = k + 1;
  }
  for (int p = 0; p < np; ++p) {
    if (nominal[p] == 0.0) {
      r.warnings.push_back(
          parameters[p].name +
          " is 0 at the nominal point: its elasticities are 0 by "
          "definition and it ranks last; read its derivatives instead");
    }
  }
  if (r.jet_double_mismatch > 1e-8) {
    r.warnings.push_back(
        "the Jet and double runs differ by " + Num(r.jet_double_mismatch) +
        " (relative) in a statistic's value: more than round-off; the "
        "derivatives may be unreliable");
  }

  // sweeps
  r.sweep_min = r.sweep_max = r.local_slope = r.nonlinearity =
      Eigen::MatrixXd::Constant(ns, np, kNaN);
  r.assessment.assign(ns, std::vector<std::string>(np, "not swept"));
  if (!options.sweep) return r;
  int total = 0, done = 0;
  for (const auto& v : sweep_values) total += static_cast<int>(v.size());
  r.sweeps.resize(np);
  start = std::chrono::steady_clock::now();
  // every sweep point, run on options.threads threads (each writes its own
  // slot, so the results are those of a serial run)
  struct Point {
    int p = 0;
    size_t i = 0;
  };
  std::vector<Point> points;
  for (int p = 0; p < np; ++p) {
    ParameterSweep& sw = r.sweeps[p];
    if (p >= static_cast<int>(sweep_values.size()) || sweep_values[p].empty()) {
      continue;
    }
    sw.values = sweep_values[p];
    sw.statistic.assign(ns, std::vector<double>(sw.values.size(), kNaN));
    sw.diverged.assign(sw.values.size(), false);
    for (size_t i = 0; i < sw.values.size(); ++i) {
      sw.factors.push_back(nominal[p] != 0.0 ? sw.values[i] / nominal[p]
                                             : kNaN);
      if (sw.values[i] == nominal[p]) sw.nominal_index = static_cast<int>(i);
      points.push_back({p, i});
    }
  }
  std::vector<std::string> errors(points.size());
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0};
  std::mutex print;
  auto worker = [&] {
    for (size_t k = next++; k < points.size(); k = next++) {
      const int p = points[k].p;
      const size_t i = points[k].i;
      ParameterSweep& sw = r.sweeps[p];
      std::vector<double> x = nominal;
      x[p] = sw.values[i];
      try {
        const std::vector<double> y =
            EvaluateStatistics(model, parameters, x, stats, nullptr,
                               options.stop);
        for (int s = 0; s < ns; ++s) sw.statistic[s][i] = y[s];
      } catch (const DivergenceError& e) {
        sw.diverged[i] = true;
        errors[k] = e.what();
      } catch (const InterruptedError&) {
        return;  // the others stop too; thrown after the join
      }
      const int d = ++finished;
      if (options.progress || options.on_progress) {
        std::lock_guard<std::mutex> lock(print);
        const double left = Seconds(start) / d * (total - d);
        app_internal::ProgressLine(
            options.on_progress, options.progress,
            "sensitivity: sweep %s %zu of %zu (%s = %.6g) done, run %d of %d, "
            "about %.0f s left",
            parameters[p].name.c_str(), i + 1, sw.values.size(),
            parameters[p].name.c_str(), sw.values[i], d, total, left);
      }
    }
  };
  const int threads = std::max(
      1, std::min<int>(options.threads > 0
                           ? options.threads
                           : static_cast<int>(std::max(
                                 1u, std::thread::hardware_concurrency())),
                       static_cast<int>(points.size())));
  if (threads > 1) {
    app_internal::ProgressLine(options.on_progress, options.progress,
                               "sensitivity: %zu sweep runs on %d threads",
                               points.size(), threads);
  }
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
  }
  if (options.stop != nullptr && options.stop->load() != 0) {
    throw InterruptedError("sensitivity: interrupted during the sweeps; "
                           "nothing was written",
                           options.stop->load());
  }
  for (size_t k = 0; k < points.size(); ++k) {
    ++r.double_runs;
    ++done;
    if (errors[k].empty()) continue;
    const ParameterSweep& sw = r.sweeps[points[k].p];
    r.warnings.push_back("sweep of " + parameters[points[k].p].name +
                         ": the run at " + Num(sw.values[points[k].i], 6) +
                         " diverged (" + errors[k] + "); its point is left out");
  }
  for (int p = 0; p < np; ++p) {
    const ParameterSweep& sw = r.sweeps[p];
    if (sw.values.empty()) continue;
    for (int s = 0; s < ns; ++s) {
      if (!std::isfinite(r.nominal[s])) {
        r.assessment[s][p] =
            "not assessed: the statistic is undefined at "
            "the nominal values";
        continue;
      }
      double lo, hi, q, slope;
      std::string words;
      Assess(r, sw, s, p, nominal[p], &words, &q, &slope, &lo, &hi);
      r.sweep_min(s, p) = lo;
      r.sweep_max(s, p) = hi;
      r.nonlinearity(s, p) = q;
      r.local_slope(s, p) = slope;
      r.assessment[s][p] = words;
    }
  }
  if (total > 0) {
    app_internal::ProgressLine(options.on_progress, options.progress,
                               "sensitivity: %d sweep runs done in %.1f s",
                               total, Seconds(start));
  }
  return r;
}

}  // namespace hydrofit
