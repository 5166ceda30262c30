// The fit and record jobs, and what the fit and compare jobs share
// (app/fit_records.h): loading a fit file's records and parameters, one
// simulation of a record, the case with values, channel errors, the
// comparison CSV.

#include "hydrofit/fit_job.h"
#include "hydrofit/signal.h"

#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include <glog/logging.h>

#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/output.h"
#include "app/fit_records.h"
#include "app/fit_setup.h"
#include "app/root_failure.h"
#include "io/json.h"
#include "util/format.h"

namespace hydrofit {

namespace {

using app_internal::CaseWithValues;
using app_internal::ChannelErrors;
using app_internal::CheckParameterOnModel;
using app_internal::CompareChannel;
using app_internal::ComparisonCsv;
using app_internal::KnownQuantities;
using app_internal::QuantityNames;
using app_internal::LoadedFit;
using app_internal::LoadedRecord;
using app_internal::LoadFit;
using app_internal::MakeFitParameter;
using app_internal::ParameterUnit;
using app_internal::ParseQuantity;
using app_internal::QuantityInfo;
using app_internal::SimulateRecord;

constexpr double kPi = 3.14159265358979323846;
// residuals whose Ljung-Box p-value is below this are warned about as not
// white (1 %: a correct model with white noise trips it once in a hundred
// channels)
constexpr double kWhitenessLevel = 0.01;

// a residual spectrum's peak at least this many times its median density
// is named as the frequency where the model misses structure. For white
// residuals the 8-segment Welch density over its median exceeds 2.6 in
// about 0.1 % of the frequencies (chi^2 with 16 degrees of freedom over
// 16); 4 leaves room for the overlap of the segments, which lowers the
// degrees of freedom.
constexpr double kPeakOverMedian = 4.0;

// The residuals' spectrum against the measured one, for a uniformly
// sampled channel of at least 32 samples (else ok false): Welch PSDs (8
// Hann segments, half overlap), per Hz, and the frequency where the
// residuals' density peaks, with how far the peak stands above their median
// density (about 1-3 for white residuals, whose spectrum is flat) and its
// share of the measured density there.
struct ResidualSpectrum {
  bool ok = false;
  std::vector<double> frequency_hz, residual, measured;  ///< SI^2 / Hz
  int segments = 0;
  double peak_hz = 0.0, peak_over_median = 0.0, peak_share = 0.0;
};

ResidualSpectrum ResidualSpectrumOf(const std::vector<double>& time,
                                    const std::vector<double>& residual,
                                    const std::vector<double>& measured) {
  ResidualSpectrum out;
  const size_t n = time.size();
  if (n < 32) return out;
  const double dt = (time.back() - time.front()) / (n - 1);
  for (size_t i = 1; i < n; ++i) {
    if (std::abs(time[i] - time[i - 1] - dt) > 1e-6 * dt) return out;
  }
  const signal::PowerSpectrum r = signal::WelchPsd(residual, dt);
  const signal::PowerSpectrum m = signal::WelchPsd(measured, dt);
  out.segments = r.info.segments;
  for (size_t k = 0; k < r.omega.size(); ++k) {
    out.frequency_hz.push_back(r.omega[k] / (2.0 * kPi));
    out.residual.push_back(2.0 * kPi * r.density[k]);
    out.measured.push_back(2.0 * kPi * m.density[k]);
  }
  if (out.residual.size() < 3) return out;
  size_t peak = 1;
  for (size_t k = 1; k < out.residual.size(); ++k) {
    if (out.residual[k] > out.residual[peak]) peak = k;
  }
  std::vector<double> rest(out.residual.begin() + 1, out.residual.end());
  std::nth_element(rest.begin(), rest.begin() + rest.size() / 2, rest.end());
  const double median = rest[rest.size() / 2];
  out.peak_hz = out.frequency_hz[peak];
  out.peak_over_median = median > 0.0 ? out.residual[peak] / median : 0.0;
  out.peak_share =
      out.measured[peak] > 0.0 ? out.residual[peak] / out.measured[peak] : 0.0;
  out.ok = true;
  return out;
}

using util::Num;

[[noreturn]] void Fail(const FitConfig& f, int line, const std::string& key,
                       const std::string& what) {
  throw InputError(f.source_file + (line > 0 ? ":" + std::to_string(line) : "") +
                   ": " + key + ": " + what);
}

// The channel map of a record's column x (SI): scale (lowpass(x) - offset),
// the offset a number or the mean over a calm window (signal.h, ChannelMap).
std::vector<double> MapChannel(const FitConfig& fc, const std::string& key,
                               const FitChannelConfig& ch,
                               const std::vector<double>& time,
                               std::vector<double> x) {
  std::string what = fc.source_file;
  if (ch.line > 0) what += ":" + std::to_string(ch.line);
  return signal::ApplyChannelMap(ch.map, time, std::move(x),
                                 what + ": " + key + ".channels ('" +
                                     ch.column + "')");
}

// A planned record (no file yet, hydrofit design): the simulation's output
// times and a column of zeros per channel, in SI, for LoadFit to window and
// map like a measured one (the design job fills in the simulated values).
RecordTable PlannedTable(const FitRecordConfig& rc, const Model& model) {
  RecordTable t;
  t.source = "(planned record " + rc.name + ")";
  t.names.push_back(rc.time_column);
  t.units.push_back("s");
  t.si_factor.push_back(1.0);
  std::vector<double> times;
  for (int i = 0; i <= model.n_steps; i += model.output_every) {
    times.push_back(i * model.time_step);
  }
  t.columns.push_back(times);
  for (const FitChannelConfig& ch : rc.channels) {
    if (std::find(t.names.begin(), t.names.end(), ch.column) != t.names.end()) {
      continue;
    }
    t.names.push_back(ch.column);
    t.units.push_back("");
    t.si_factor.push_back(1.0);
    t.columns.emplace_back(times.size(), 0.0);
  }
  return t;
}

// The noise std [SI] a channel's noise key states or the record shows:
// noise.std as given; noise.calm the std of the mapped channel over those
// record times; noise.highpass_hz the std over the window [w0, w1] of what
// a zero-phase low-pass at f takes out of the mapped channel, divided by
// sqrt(1 - f / f_Nyquist) (white noise's share of variance above f).
double NoiseStdOf(const FitConfig& fc, const std::string& key,
                  const FitChannelConfig& ch, const std::vector<double>& t,
                  const std::vector<double>& mapped, double w0, double w1) {
  const std::string at = key + ".channels ('" + ch.column + "').noise";
  if (ch.noise_std) return *ch.noise_std;
  // the sample std (n - 1) of x over the times in [t0, t1]
  auto std_over = [&](const std::vector<double>& x, double t0, double t1,
                      int* count) {
    ChannelStats stats;
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i] >= t0 - 1e-9 && t[i] <= t1 + 1e-9) stats.Add(x[i]);
    }
    *count = static_cast<int>(stats.count);
    if (*count < 2) return 0.0;
    return stats.std() * std::sqrt(*count / (*count - 1.0));
  };
  int count = 0;
  if (ch.noise_calm) {
    const auto [t0, t1] = *ch.noise_calm;
    const double sigma = std_over(mapped, t0, t1, &count);
    if (count < 10) {
      Fail(fc, ch.line, at + ".calm",
           "only " + std::to_string(count) + " samples of '" + ch.column +
               "' in [" + Num(t0) + ", " + Num(t1) + "] s; expected at least "
               "10 to estimate a noise std");
    }
    if (!(sigma > 0.0)) {
      Fail(fc, ch.line, at + ".calm",
           "'" + ch.column + "' is constant over [" + Num(t0) + ", " +
               Num(t1) + "] s, so its noise std is 0; expected a calm window "
               "with noise, or noise: {std: V}");
    }
    return sigma;
  }
  const double f = *ch.noise_highpass_hz;
  const double dt = (t.back() - t.front()) / (t.size() - 1);
  const double nyquist = 0.5 / dt;
  if (!(f < 0.8 * nyquist)) {
    Fail(fc, ch.line, at + ".highpass_hz",
         "got " + Num(f) + " Hz, expected below 0.8 x the record's Nyquist "
         "frequency " + Num(nyquist) + " Hz (a band above f is needed to see "
         "the noise)");
  }
  for (size_t i = 1; i < t.size(); ++i) {
    if (std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt) {
      Fail(fc, ch.line, at + ".highpass_hz",
           "needs a uniformly sampled record; got a step of " +
               Num(t[i] - t[i - 1]) + " s at t = " + Num(t[i]) +
               " s against " + Num(dt) + " s (expected noise: {std: V} or "
               "{calm: [t0, t1]} for this record)");
    }
  }
  const std::vector<double> low = signal::LowPassZeroPhase(mapped, dt, f);
  std::vector<double> high(mapped.size());
  for (size_t i = 0; i < high.size(); ++i) high[i] = mapped[i] - low[i];
  const double sigma = std_over(high, w0, w1, &count) /
                       std::sqrt(1.0 - f / nyquist);
  if (!(sigma > 0.0)) {
    Fail(fc, ch.line, at + ".highpass_hz",
         "'" + ch.column + "' has no content above " + Num(f) +
             " Hz in the window, so its noise std is 0; expected a lower "
             "cut-off, or noise: {std: V}");
  }
  return sigma;
}

}  // namespace

namespace app_internal {

LoadedFit LoadFit(const FitConfig& config, const LoadFitOptions& options) {
  LoadedFit out;
  out.config = config;
  const FitConfig& fc = out.config;

  // records with their models and measured channels
  std::vector<LoadedRecord>& loaded = out.loaded;
  std::vector<FitRecord>& records = out.records;
  loaded.resize(fc.records.size());
  records.resize(fc.records.size());
  for (size_t r = 0; r < fc.records.size(); ++r) {
    const FitRecordConfig& rc = fc.records[r];
    const std::string key = "records[" + std::to_string(r) + "] ('" + rc.name + "')";
    LoadedRecord& lr = loaded[r];
    lr.name = rc.name;
    lr.case_config = ReadCase(rc.case_file);
    lr.model = std::make_unique<Model>(BuildModel(lr.case_config));
    const Model& model = *lr.model;
    const RecordTable table =
        rc.file.empty() ? PlannedTable(rc, model) : ReadRecordCsv(rc.file);
    auto column = [&](const std::string& name, int line,
                      const std::string& what) -> int {
      for (size_t i = 0; i < table.names.size(); ++i) {
        if (table.names[i] == name) return static_cast<int>(i);
      }
      std::string all;
      for (const std::string& n : table.names) all += (all.empty() ? "" : ", ") + n;
      Fail(fc, line, key + "." + what,
           "no column '" + name + "' in " + rc.file + "; expected one of " + all);
    };
    const int tcol = column(rc.time_column, rc.line, "time_column");
    const std::vector<double>& t_all = table.columns[tcol];
    const double sim_end = model.n_steps * model.time_step;
    for (size_t i = 1; i < t_all.size(); ++i) {
      if (!(t_all[i] > t_all[i - 1])) {
        Fail(fc, rc.line, key + ".time_column",
             "the times of " + rc.file + " do not ascend at row " +
                 std::to_string(i + 1) + " (" + Num(t_all[i - 1]) + " then " +
                 Num(t_all[i]) + " s); expected strictly increasing times");
      }
    }
    // the simulation starts at t = 0
    const double w0 = std::max(rc.window_start.value_or(t_all.front()), 0.0);
    const double w1 = std::min(rc.window_end.value_or(t_all.back()), sim_end);
    if (!(w1 > w0)) {
      // the window as given (w0, w1 are already clipped to the simulation)
      const std::string given =
          rc.window_start || rc.window_end
              ? "the window [" +
                    (rc.window_start ? Num(*rc.window_start) : std::string("start")) +
                    ", " +
                    (rc.window_end ? Num(*rc.window_end) : std::string("end")) +
                    "] s"
              : std::string("the whole record");
      Fail(fc, rc.line, key + ".window",
           "no overlap between " + given + ", the record (" + Num(t_all.front()) + " to " +
               Num(t_all.back()) + " s) and the simulation (0 to " +
               Num(sim_end) + " s of " + rc.case_file +
               "); expected a window inside both");
    }
    FitRecord& fr = records[r];
    fr.name = rc.name;
    fr.model = lr.model.get();
    fr.kind = rc.residual == ResidualKind::kSpectrum
                  ? FitResidualKind::kSpectrum
                  : (rc.residual == ResidualKind::kStatistics
                         ? FitResidualKind::kStatistics
                         : FitResidualKind::kTimeSeries);
    fr.bands = rc.bands;
    fr.log_spectrum = rc.log_spectrum;
    if (!rc.statistics.empty()) fr.statistics = rc.statistics;
    for (const FitChannelConfig& ch : rc.channels) {
      const int col = column(ch.column, ch.line, "channels");
      QuantityInfo q;
      const std::string quantity = ch.quantity.empty() ? ch.column : ch.quantity;
      if (quantity == "accelerometer") {
        // fit_reader requires its position; the body axes are the case's
        // at rest, so the offset from the CG is the same in b
        q.spec.name = quantity;
        q.spec.point_b = *ch.position - model.cog_g;
        q.spec.axis_b = ch.axis;
        q.spec.gravity = ch.gravity;
        q.unit = "m/s^2";
      } else if (!ParseQuantity(quantity, model, &q)) {
        Fail(fc, ch.line, key + ".channels",
             "unknown quantity '" + quantity + "'; expected one of " +
                 KnownQuantities(model));
      }
      RecordChannel rch;
      rch.quantity = q.spec;
      const std::vector<double> mapped =
          MapChannel(fc, key, ch, t_all, table.columns[col]);
      for (size_t i = 0; i < t_all.size(); ++i) {
        if (t_all[i] >= w0 - 1e-9 && t_all[i] <= w1 + 1e-9) {
          rch.time.push_back(t_all[i]);
          rch.value.push_back(mapped[i]);
        }
      }
      if (rch.time.size() < 3) {
        Fail(fc, ch.line, key + ".channels",
             "only " + std::to_string(rch.time.size()) +
                 " samples of '" + ch.column + "' in the window; expected at "
                 "least 3");
      }
      using Rule = FitChannelConfig::WeightRule;
      if (!options.fit) {
        rch.weight = 1.0;  // compare uses no weights
        lr.weight_sources.push_back("none");
      } else if (fr.kind == FitResidualKind::kSpectrum &&
                 ch.weight_rule == Rule::kAuto) {
        rch.weight = 1.0;  // log band powers are dimensionless
        lr.weight_sources.push_back("spectrum");
      } else if (fr.kind == FitResidualKind::kSpectrum &&
                 ch.weight_rule == Rule::kNoise) {
        Fail(fc, ch.line, key + ".channels",
             "'" + ch.column + "': noise applies to time_series and "
             "statistics records; a spectrum record compares band powers "
             "(weight auto there is 1); expected no noise key");
      } else if (ch.weight_rule == Rule::kAuto ||
                 ch.weight_rule == Rule::kSignal) {
        // 1 / std of the measured signal: the weight of kSignal, and the
        // start of kAuto's noise passes (fit.h, RecordChannel)
        double mean = 0.0, var = 0.0;
        for (double v : rch.value) mean += v / rch.value.size();
        for (double v : rch.value) var += (v - mean) * (v - mean) / rch.value.size();
        // constant: no spread beyond the round-off of its mean (a channel
        // at a nonzero constant has a variance of ~1e-32 of its square)
        const auto [lo, hi] =
            std::minmax_element(rch.value.begin(), rch.value.end());
        if (!std::isfinite(mean) || !std::isfinite(var)) {
          // finite values whose squares overflow (1e308): the weight would
          // be 1 / inf = 0 and the record silently ignored
          Fail(fc, ch.line, key + ".channels",
               "'" + ch.column + "' has values too large for their spread to "
                   "be computed (from " + Num(*lo) + " to " + Num(*hi) +
                   " SI); expected the values of a physical record (check "
                   "its units)");
        }
        const bool constant =
            *hi - *lo <= 1e-12 * std::max(std::abs(*hi), std::abs(*lo));
        if (var > 0.0 && !constant) {
          rch.weight = 1.0 / std::sqrt(var);
        } else {
          Fail(fc, ch.line, key + ".channels",
               "'" + ch.column + "' is constant in the window, so weight " +
                   (ch.weight_rule == Rule::kAuto ? "auto" : "signal") +
                   " (which starts from 1 / std) is undefined; expected a "
                   "given weight or noise");
        }
        rch.estimate_noise = ch.weight_rule == Rule::kAuto &&
                             fr.kind == FitResidualKind::kTimeSeries;
        lr.weight_sources.push_back(
            rch.estimate_noise ? "residuals" : "signal");
      } else if (ch.weight_rule == Rule::kNoise) {
        const double sigma = NoiseStdOf(fc, key, ch, t_all, mapped, w0, w1);
        rch.weight = 1.0 / sigma;
        lr.weight_sources.push_back(
            ch.noise_std ? "noise.std"
                         : (ch.noise_calm ? "noise.calm" : "noise.highpass_hz"));
      } else {
        rch.weight = ch.weight;
        lr.weight_sources.push_back("given");
      }
      if (options.fit && fr.kind == FitResidualKind::kSpectrum) {
        const double dt = (rch.time.back() - rch.time.front()) / (rch.time.size() - 1);
        for (size_t i = 1; i < rch.time.size(); ++i) {
          if (std::abs(rch.time[i] - rch.time[i - 1] - dt) > 1e-6 * dt) {
            Fail(fc, rc.line, key + ".residual",
                 "spectrum needs uniformly sampled records; " + rc.file +
                     " has a step of " + Num(rch.time[i] - rch.time[i - 1]) +
                     " s at t = " + Num(rch.time[i]) + " s against " +
                     Num(dt) + " s");
          }
        }
        const double span = (rch.time.size()) * dt;
        for (const auto& [lo, hi] : fr.bands) {
          const double first = std::ceil(lo * span / (2 * kPi)) * 2 * kPi / span;
          if (!(first < hi)) {
            Fail(fc, rc.line, key + ".bands",
                 "the band [" + Num(lo) + ", " + Num(hi) +
                     "] rad/s holds no frequency of the record's spectrum "
                     "(resolution 2 pi / " + Num(span) + " s = " +
                     Num(2 * kPi / span) + " rad/s); expected wider bands or "
                     "a longer window");
          }
        }
      }
      if (options.fit && fr.kind == FitResidualKind::kSpectrum) {
        FitRecord probe;
        probe.kind = fr.kind;
        probe.bands = fr.bands;
        probe.log_spectrum = false;
        probe.channels = {rch};
        std::vector<double> res;
        // residuals of the record against itself are 0 unless a band power
        // of the measurement is 0 (then not finite)
        RecordResiduals(probe, {rch.value}, &res);
        for (double e : res) {
          if (!std::isfinite(e)) {
            Fail(fc, ch.line, key + ".channels",
                 "'" + ch.column + "' has no power in one of the bands "
                 "(constant in the window?); expected a channel whose "
                 "spectrum the bands can compare");
          }
        }
      }
      fr.channels.push_back(std::move(rch));
      lr.quantities.push_back(q);
      lr.columns.push_back(ch.column);
    }
  }

  // parameters
  std::vector<FitParameter>& params = out.parameters;
  for (size_t i = 0; i < fc.parameters.size(); ++i) {
    const FitParameterConfig& pc = fc.parameters[i];
    FitParameter p = MakeFitParameter(pc);
    for (const std::string& name : pc.records) {
      for (size_t r = 0; r < fc.records.size(); ++r) {
        if (fc.records[r].name == name) p.records.push_back(static_cast<int>(r));
      }
    }
    // the parameter must act on something in each record it applies to
    for (size_t r = 0; r < records.size(); ++r) {
      if (!p.records.empty() &&
          std::find(p.records.begin(), p.records.end(), static_cast<int>(r)) ==
              p.records.end()) {
        continue;
      }
      const Model& m = *records[r].model;
      const std::string key = "parameters[" + std::to_string(i) + "] ('" + p.name + "')";
      if (const auto problem =
              CheckParameterOnModel(p, pc.kind, m, fc.records[r].name)) {
        Fail(fc, pc.line, key + problem->key, problem->what);
      }
    }
    params.push_back(p);
  }
  return out;
}

CaseConfig CaseWithValues(CaseConfig c,
                          const std::vector<FitParameter>& params,
                          const std::vector<double>& values, int r) {
  for (size_t k = 0; k < params.size(); ++k) {
    const FitParameter& p = params[k];
    if (!p.records.empty() &&
        std::find(p.records.begin(), p.records.end(), r) == p.records.end()) {
      continue;
    }
    const double v = values[k];
    switch (p.kind) {
      case FitParameterKind::kDrag:
      case FitParameterKind::kAddedMass:
        for (MemberConfig& m : c.members) {
          if (m.group != p.group) continue;
          auto& co = p.kind == FitParameterKind::kDrag ? m.cd : m.ca;
          if (p.direction < 0 || p.direction == 0) co[0] = v;
          if (p.direction < 0 || p.direction == 1) co[1] = v;
        }
        break;
      case FitParameterKind::kLinearDamping:
        c.restoring.linear_damping(p.row, p.col) = v;
        break;
      case FitParameterKind::kQuadraticDamping:
        c.restoring.quadratic_damping(p.row, p.col) = v;
        break;
      case FitParameterKind::kCurrentSpeed:
        c.current.speed = v;
        break;
      case FitParameterKind::kCurrentDirection:
        c.current.direction_rad = v;
        break;
      case FitParameterKind::kTauMax:
        c.potential.tau_max = v;
        if (c.potential.kernel_extent > 0.0 && c.potential.kernel_extent < v) {
          c.potential.kernel_extent = v;
        }
        break;
      case FitParameterKind::kAddedMassScale:
        for (int i = 0; i < 6; ++i) {
          if (p.row < 0 || p.row == i) c.potential.added_mass_scale(i) = v;
        }
        break;
      case FitParameterKind::kInitialDisplacement:
        c.simulation.initial_displacement(p.row) = v;
        break;
      case FitParameterKind::kTimeShift:
        break;  // a property of the record, not of the case
    }
  }
  return c;
}

void SimulateRecord(const LoadedFit& fit, int r,
                    const std::vector<double>& values,
                    const std::vector<RecordChannel>& channels,
                    std::vector<std::vector<double>>* simulated,
                    const std::function<void(double)>* progress) {
  const Model& model = *fit.records[r].model;
  Parameters<double> p = Parameters<double>::FromModel(model);
  ApplyFitParameters(model, fit.parameters, values, r, &p);
  SimulateChannels(model, p, channels, simulated,
                   RecordTimeShift(fit.parameters, values, r), progress);
}

ChannelErrors CompareChannel(const std::vector<double>& measured,
                             const std::vector<double>& simulated) {
  CHECK_EQ(measured.size(), simulated.size());
  CHECK(!measured.empty());
  ChannelErrors e;
  const double n = static_cast<double>(measured.size());
  e.samples = static_cast<int>(measured.size());
  double mean_m = 0.0, mean_s = 0.0, lo = measured[0], hi = measured[0];
  for (size_t i = 0; i < measured.size(); ++i) {
    mean_m += measured[i] / n;
    mean_s += simulated[i] / n;
    lo = std::min(lo, measured[i]);
    hi = std::max(hi, measured[i]);
  }
  double ss_res = 0.0, ss_m = 0.0, ss_s = 0.0, ss_ms = 0.0, sum_err = 0.0;
  for (size_t i = 0; i < measured.size(); ++i) {
    const double err = simulated[i] - measured[i];
    const double dm = measured[i] - mean_m, ds = simulated[i] - mean_s;
    ss_res += err * err;
    sum_err += err;
    ss_m += dm * dm;
    ss_s += ds * ds;
    ss_ms += dm * ds;
  }
  e.rmse = std::sqrt(ss_res / n);
  e.nrmse = hi > lo ? e.rmse / (hi - lo) : 0.0;
  e.r2 = ss_m > 0 ? 1.0 - ss_res / ss_m : 0.0;
  e.correlation = ss_m > 0 && ss_s > 0 ? ss_ms / std::sqrt(ss_m * ss_s) : NAN;
  e.std_ratio = ss_m > 0 ? std::sqrt(ss_s / ss_m) : NAN;
  e.mean_error = sum_err / n;
  return e;
}

std::string ComparisonCsv(const FitRecord& record, const LoadedRecord& loaded,
                          const std::vector<ComparisonSeries>& series) {
  std::ostringstream csv;
  csv << std::setprecision(9) << "time [s]";
  for (size_t c = 0; c < record.channels.size(); ++c) {
    const std::string& u = loaded.quantities[c].unit;
    csv << "," << loaded.columns[c] << "_measured [" << u << "]";
    for (const ComparisonSeries& s : series) {
      csv << "," << loaded.columns[c] << s.suffix << " [" << u << "]";
    }
  }
  csv << "\n";
  // the channels of a record share its time column and window
  const RecordChannel& first = record.channels[0];
  for (size_t i = 0; i < first.time.size(); ++i) {
    csv << first.time[i];
    for (size_t c = 0; c < record.channels.size(); ++c) {
      const double d = loaded.quantities[c].display;
      const bool has = i < record.channels[c].time.size();
      csv << "," << (has ? record.channels[c].value[i] * d : NAN);
      for (const ComparisonSeries& s : series) {
        csv << "," << (has ? (*s.values)[c][i] * d : NAN);
      }
    }
    csv << "\n";
  }
  return csv.str();
}

}  // namespace app_internal

namespace {
FitJobResult FitOnRoot(const std::string& fit_path, const std::string& out_dir,
                       const FitJobOptions& options, const LoadedFit& problem,
                       std::chrono::steady_clock::time_point start_time);
}  // namespace

FitJobResult RunFitJob(const std::string& fit_path, const std::string& out_dir,
                       const FitJobOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start_time = Clock::now();
  FitReadOptions read;
  read.overrides = options.overrides;
  FitRanks* const ranks = options.ranks;
  std::optional<LoadedFit> loaded_fit;
  if (ranks == nullptr) {
    loaded_fit.emplace(LoadFit(ReadFitConfig(fit_path, read)));
  } else {
    // every rank reads the fit (the records it will simulate are built
    // from it); an error on any stops all
    std::exception_ptr own;
    std::string message;
    try {
      loaded_fit.emplace(LoadFit(ReadFitConfig(fit_path, read)));
    } catch (const std::exception& e) {
      own = std::current_exception();
      message = e.what();
    }
    const std::string errors = ranks->Agree(message);
    if (own) std::rethrow_exception(own);
    if (!errors.empty()) throw InputError(errors);
    if (ranks->rank() != 0) {
      app_internal::ThrowRootFailure(json::Json::parse(
          ServeFitRanks(loaded_fit->records, loaded_fit->parameters, ranks,
                        options.threads)));
      return FitJobResult();
    }
  }
  if (ranks == nullptr) {
    return FitOnRoot(fit_path, out_dir, options, *loaded_fit, start_time);
  }
  // the root ends the others' service however it ends, and tells them how
  // (so that every rank exits with the root's status)
  FitJobResult out;
  try {
    out = FitOnRoot(fit_path, out_dir, options, *loaded_fit, start_time);
  } catch (const std::exception& e) {
    EndFitRanks(ranks, app_internal::RootFailure(e).dump());
    throw;
  } catch (...) {
    EndFitRanks(ranks, json::Json({{"error", "other"}}).dump());
    throw;
  }
  EndFitRanks(ranks, json::Json::object().dump());
  return out;
}

namespace {

// The fit itself, on the root (the only process without MPI): the solve,
// the standard errors and checks, and the output set.
FitJobResult FitOnRoot(const std::string& fit_path, const std::string& out_dir,
                       const FitJobOptions& options, const LoadedFit& problem,
                       std::chrono::steady_clock::time_point start_time) {
  using Clock = std::chrono::steady_clock;
  FitRanks* const ranks = options.ranks;
  const FitConfig& fc = problem.config;
  const std::vector<LoadedRecord>& loaded = problem.loaded;
  const std::vector<FitRecord>& records = problem.records;
  const std::vector<FitParameter>& params = problem.parameters;

  // solve
  FitOptions fo;
  fo.max_iterations = fc.solver.max_iterations;
  fo.numeric_derivatives = fc.solver.numeric_derivatives;
  fo.loss = fc.solver.loss;
  fo.loss_scale = fc.solver.loss_scale;
  fo.function_tolerance = fc.solver.function_tolerance;
  fo.gradient_tolerance = fc.solver.gradient_tolerance;
  fo.parameter_tolerance = fc.solver.parameter_tolerance;
  fo.dogleg = fc.solver.dogleg;
  fo.initial_trust_region_radius = fc.solver.initial_trust_region_radius;
  fo.starts = fc.solver.starts;
  fo.start_seed = static_cast<std::uint64_t>(fc.solver.start_seed);
  fo.progress = options.progress;
  fo.on_iteration = options.on_iteration;
  fo.stop = options.stop;
  fo.threads = options.threads;
  fo.ranks = ranks;
  if (options.progress) {
    int m = 0;
    for (const FitRecord& r : records) m += NumRecordResiduals(r);
    std::fprintf(stderr, "fit: %zu parameters, %zu records, %d residuals, %s "
                 "derivatives\n", params.size(), records.size(), m,
                 fo.numeric_derivatives ? "numeric" : "automatic");
  }
  // the parameters to profile, checked before the work
  std::vector<int> to_profile;
  for (const std::string& name : options.profile) {
    bool found = false;
    for (size_t i = 0; i < params.size(); ++i) {
      if (name == "all" || params[i].name == name) {
        if (std::find(to_profile.begin(), to_profile.end(),
                      static_cast<int>(i)) == to_profile.end()) {
          to_profile.push_back(static_cast<int>(i));
        }
        found = true;
      }
    }
    if (!found) {
      std::string names;
      for (const FitParameter& p : params) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError("--profile: no parameter '" + name + "' in " + fit_path +
                       "; expected one of " + names + " or all");
    }
  }
  std::sort(to_profile.begin(), to_profile.end());
  // the output directory before the work, so that an unusable --out is
  // reported before the fit and not after it
  MakeDirectories(out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(out_dir, "fit");
  FitJobResult out;
  out.fit = Fit(records, params, fo);
  const FitResult& f = out.fit;
  // a fitted tau_max truncates the kernel elsewhere than the case did: is
  // the memory passive there?
  for (size_t i = 0; i < params.size() && !f.interrupted; ++i) {
    if (params[i].kind != FitParameterKind::kTauMax) continue;
    for (size_t r = 0; r < records.size(); ++r) {
      const bool applies =
          params[i].records.empty() ||
          std::find(params[i].records.begin(), params[i].records.end(),
                    static_cast<int>(r)) != params[i].records.end();
      if (!applies) continue;
      const PotentialModel& pm = records[r].model->potential;
      const KernelPassivity pass =
          CheckKernelPassivity(pm.kernel, pm.kernel_dt, f.value[i],
                               pm.taper_fraction, pm.database_omega_max);
      for (const std::string& w : KernelPassivityWarnings(pass)) {
        out.fit.warnings.push_back(params[i].name + " fitted to " +
                                   Num(f.value[i]) + " s, record " +
                                   records[r].name + ": " + w);
      }
    }
  }
  if (!f.interrupted) {
    for (int i : to_profile) {
      out.profiles.push_back(ProfileParameter(records, params, f, i, fo));
      const ProfileInterval& pr = out.profiles.back();
      const double half = 1.96 * f.std_error[i];
      const double lo = f.value[i] - half, hi = f.value[i] + half;
      if (pr.least < -0.05) {
        out.fit.warnings.push_back(
            "the profile of " + params[i].name + " found a lower cost than "
            "the fit (2 delta cost / s^2 = " + Num(pr.least) + "): the fit "
            "had not converged, or another minimum lies near; try "
            "solver.starts");
      }
      // which ends differ by more than a quarter of the half-width, and
      // whether a bound explains each
      const bool lower_off = std::abs(pr.lower - lo) > 0.25 * half;
      const bool upper_off = std::abs(pr.upper - hi) > 0.25 * half;
      if (std::isfinite(half) && (lower_off || upper_off)) {
        const bool by_bound = (!lower_off || pr.lower_at_bound) &&
                              (!upper_off || pr.upper_at_bound);
        out.fit.warnings.push_back(
            params[i].name + ": the profile-likelihood 95 % interval [" +
            Num(pr.lower) + ", " + Num(pr.upper) + "] differs from value +- "
            "1.96 std_error [" + Num(lo) + ", " + Num(hi) + "]: " +
            (by_bound ? "a bound cuts it (the standard error ignores "
                        "bounds)"
                      : "the cost is not quadratic there") +
            ", so believe the profile");
      }
    }
  }

  // outputs
  const std::filesystem::path dir(out_dir);
  json::Json solver = {
      {"max_iterations", fo.max_iterations},
      {"loss", fo.loss},
      {"loss_scale", json::Number(fo.loss_scale)},
      {"trust_region", fo.dogleg ? "dogleg" : "levenberg_marquardt"},
      {"initial_trust_region_radius",
       json::Number(fo.initial_trust_region_radius)},
      {"function_tolerance", json::Number(fo.function_tolerance)},
      {"gradient_tolerance", json::Number(fo.gradient_tolerance)},
      {"parameter_tolerance", json::Number(fo.parameter_tolerance)},
      {"starts", fo.starts},
      {"start_seed", fo.start_seed}};
  // multi-start: every start and the distinct minima
  json::Json multi_start;  // null with a single start
  if (!f.start_runs.empty()) {
    json::Json runs = json::Json::array(), minima = json::Json::array();
    for (const FitResult::StartRun& run : f.start_runs) {
      runs.push_back({{"start", json::NamedNumbers(f.names, run.start)},
                      {"value", json::NamedNumbers(f.names, run.value)},
                      {"cost", json::Number(run.cost)},
                      {"termination", run.termination},
                      {"minimum", run.minimum}});
    }
    for (const FitResult::Minimum& m : f.minima) {
      minima.push_back({{"value", json::NamedNumbers(f.names, m.value)},
                        {"cost", json::Number(m.cost)},
                        {"runs", m.runs}});
    }
    multi_start = {{"runs", runs}, {"minima", minima}};
  }
  // Ceres' iteration summaries: the solver's cost (robustified, priors
  // included) per iteration, 0 being the start
  json::Json history = json::Json::array();
  for (const FitResult::Iteration& h : f.history) {
    history.push_back(
        {{"iteration", h.iteration},
         {"cost", json::Number(h.cost)},
         {"cost_change", json::Number(h.cost_change)},
         {"gradient_max_norm", json::Number(h.gradient_max_norm)},
         {"step_norm", json::Number(h.step_norm)},
         {"trust_region_radius", json::Number(h.trust_region_radius)},
         {"step_is_successful", h.step_is_successful},
         {"pass", h.pass}});
  }
  json::Json parameters = json::Json::array();
  for (size_t i = 0; i < params.size(); ++i) {
    const ProfileInterval* pr = nullptr;
    for (const ProfileInterval& q : out.profiles) {
      if (q.parameter == static_cast<int>(i)) pr = &q;
    }
    json::Json profile;  // null when not profiled
    if (pr != nullptr) {
      json::Json points = json::Json::array();
      for (const auto& [x, y] : pr->points) {
        points.push_back(json::Json::array({json::Number(x), json::Number(y)}));
      }
      profile = {{"ci95", json::Json::array({json::Number(pr->lower),
                                             json::Number(pr->upper)})},
                 {"lower_at_bound", pr->lower_at_bound},
                 {"upper_at_bound", pr->upper_at_bound},
                 {"points", points}};
    }
    const double half = 1.96 * f.std_error[i];
    const double half_robust = 1.96 * f.std_error_robust[i];
    parameters.push_back(
        {{"name", f.names[i]},
         {"unit", ParameterUnit(params[i])},
         {"start", json::Number(f.start[i])},
         {"value", json::Number(f.value[i])},
         {"std_error", json::Number(f.std_error[i])},
         {"ci95", json::Json::array({json::Number(f.value[i] - half),
                                     json::Number(f.value[i] + half)})},
         {"std_error_robust", json::Number(f.std_error_robust[i])},
         {"ci95_robust",
          json::Json::array({json::Number(f.value[i] - half_robust),
                             json::Number(f.value[i] + half_robust)})},
         {"lower", params[i].lower > -1e299 ? json::Number(params[i].lower)
                                            : json::Json()},
         {"upper", params[i].upper < 1e299 ? json::Number(params[i].upper)
                                           : json::Json()},
         {"at_bound", f.at_bound[i] < 0   ? json::Json("lower")
                      : f.at_bound[i] > 0 ? json::Json("upper")
                                          : json::Json()},
         {"profile", profile}});
  }
  json::Json determined = json::Json::array();
  for (const FitResult::Combination& c : f.determined) {
    determined.push_back(
        {{"coefficients", json::NamedNumbers(f.names, c.coefficients)},
         {"value", json::Number(c.value)},
         {"std_error", json::Number(c.std_error)}});
  }
  json::Json js = {
      {"hydrofit_version", HYDROFIT_VERSION},
      {"fit_file", fit_path},
      {"overrides", json::Overrides(options.overrides)},
      {"name", fc.name},
      {"interrupted", f.interrupted},
      {"termination", f.termination},
      {"iterations", f.iterations},
      {"cost_before", json::Number(f.initial_cost)},
      {"cost_after", json::Number(f.final_cost)},
      {"residuals", f.residuals},
      {"parameters_count", params.size()},
      {"residual_variance", json::Number(f.residual_variance)},
      {"jacobian_rank", f.rank},
      {"robust_lags", f.robust_lags},
      // which standard error the printed summary and ci95 use (the robust
      // one is beside it in every parameter)
      {"summary_std_error", "classical"},
      {"noise_passes", f.noise_passes},
      {"noise_converged", f.noise_converged},
      {"derivatives", fo.numeric_derivatives ? "numeric" : "automatic"},
      {"solver", solver},
      {"multi_start", multi_start},
      {"iterations_history", history},
      {"parameters", parameters},
      {"correlation", json::Matrix(f.correlation)},
      {"determined_combinations", determined}};
  if (ranks != nullptr && ranks->size() > 1) {
    // under MPI: how the records were shared (docs/fit_reference.md)
    js["ranks"] = {{"size", ranks->size()},
                   {"results_from_other_ranks", f.results_from_other_ranks}};
  }

  // every record at the start values and at the fitted ones, and the
  // whiteness of each time-series channel's residuals at the fitted ones:
  // correlated residuals (a model missing structure, or correlated noise)
  // make the standard errors above too small, and are warned about
  std::vector<std::vector<std::vector<double>>> before_all(records.size()),
      after_all(records.size());
  std::vector<std::vector<signal::Whiteness>> whiteness(records.size());
  std::vector<std::vector<ResidualSpectrum>> spectra(records.size());
  for (size_t r = 0; r < records.size(); ++r) {
    const FitRecord& fr = records[r];
    SimulateRecord(problem, static_cast<int>(r), f.start, fr.channels,
                   &before_all[r]);
    SimulateRecord(problem, static_cast<int>(r), f.value, fr.channels,
                   &after_all[r]);
    if (fr.kind != FitResidualKind::kTimeSeries) continue;
    for (size_t c = 0; c < fr.channels.size(); ++c) {
      std::vector<double> residual(fr.channels[c].value.size());
      for (size_t i = 0; i < residual.size(); ++i) {
        residual[i] = after_all[r][c][i] - fr.channels[c].value[i];
      }
      const signal::Whiteness w = signal::WhitenessOf(residual);
      whiteness[r].push_back(w);
      spectra[r].push_back(ResidualSpectrumOf(fr.channels[c].time, residual,
                                              fr.channels[c].value));
      const ResidualSpectrum& sp = spectra[r].back();
      if (w.p_value < kWhitenessLevel) {
        std::string where = "the model misses structure";
        if (sp.ok) {
          char peak[200];
          if (sp.peak_over_median >= kPeakOverMedian) {
            std::snprintf(peak, sizeof(peak),
                          " at %.3g Hz (residual spectrum there %.0f x its "
                          "median, %.2g %% of the measured)",
                          sp.peak_hz, sp.peak_over_median,
                          100.0 * sp.peak_share);
          } else {
            std::snprintf(peak, sizeof(peak),
                          " spread over frequencies (no peak in the residual "
                          "spectrum: its highest, at %.3g Hz, is %.1f x its "
                          "median)",
                          sp.peak_hz, sp.peak_over_median);
          }
          where += peak;
        }
        out.fit.warnings.push_back(
            "record " + fr.name + ", channel " + loaded[r].columns[c] +
            ": residuals not white (lag-1 autocorrelation " +
            json::NumberText(std::round(100.0 * w.lag1_autocorrelation) /
                             100.0) +
            ", Ljung-Box Q = " + json::NumberText(std::round(w.ljung_box_q)) +
            " over " + std::to_string(w.lags) + " lags, p = " +
            json::NumberText(w.p_value) + "): " + where +
            ", or the noise is correlated; the standard errors assume "
            "independent residuals and are then too small "
            "(std_error_robust allows for it)");
      }
    }
  }
  js["warnings"] = json::Json(f.warnings);

  json::Json records_json = json::Json::array();
  for (size_t r = 0; r < records.size(); ++r) {
    const FitRecord& fr = records[r];
    const LoadedRecord& lr = loaded[r];
    // before and after
    const std::vector<std::vector<double>>& before = before_all[r];
    const std::vector<std::vector<double>>& after = after_all[r];
    json::Json channels = json::Json::array();
    for (size_t c = 0; c < fr.channels.size(); ++c) {
      // NRMSE (by the measured range) and R^2 of the time series, after
      const RecordChannel& ch = fr.channels[c];
      const ChannelErrors e = CompareChannel(ch.value, after[c]);
      json::Json cj = {
          {"column", lr.columns[c]},
          {"weight", json::Number(f.weights[r][c])},
          {"weight_source", lr.weight_sources[c]},
          {"noise_std",
           json::Number(f.noise_std[r][c] * lr.quantities[c].display)},
          {"samples", ch.value.size()},
          {"rmse", json::Number(e.rmse * lr.quantities[c].display)},
          {"unit", lr.quantities[c].unit},
          {"nrmse", json::Number(e.nrmse)},
          {"r2", json::Number(e.r2)}};
      if (c < whiteness[r].size()) {
        const signal::Whiteness& w = whiteness[r][c];
        cj["residual_lag1_autocorrelation"] =
            json::Number(w.lag1_autocorrelation);
        cj["ljung_box"] = {{"lags", w.lags},
                           {"q", json::Number(w.ljung_box_q)},
                           {"p_value", json::Number(w.p_value)}};
        const ResidualSpectrum& sp = spectra[r][c];
        json::Json spectrum;  // null when the channel has none
        if (sp.ok) {
          const double d2 = lr.quantities[c].display * lr.quantities[c].display;
          auto scaled = [d2](std::vector<double> v) {
            for (double& x : v) x *= d2;
            return json::Numbers(v);
          };
          // the unit squared per Hz: (m/s^2)^2/Hz for a compound unit
          const std::string& u = lr.quantities[c].unit;
          const bool compound = u.find_first_of("/^ ") != std::string::npos;
          spectrum = {{"unit", (compound ? "(" + u + ")" : u) + "^2/Hz"},
                      {"segments", sp.segments},
                      {"peak_hz", json::Number(sp.peak_hz)},
                      {"peak_over_median", json::Number(sp.peak_over_median)},
                      {"peak_share_of_measured", json::Number(sp.peak_share)},
                      {"frequency_hz", json::Numbers(sp.frequency_hz)},
                      {"residual", scaled(sp.residual)},
                      {"measured", scaled(sp.measured)}};
        }
        cj["residual_spectrum"] = spectrum;
      }
      channels.push_back(std::move(cj));
    }
    records_json.push_back(
        {{"name", fr.name},
         {"residual", fr.kind == FitResidualKind::kSpectrum
                          ? "spectrum"
                          : (fr.kind == FitResidualKind::kStatistics
                                 ? "statistics"
                                 : "time_series")},
         {"channels", channels}});
    const std::string csv =
        ComparisonCsv(fr, lr, {{"_before", &before}, {"_after", &after}});
    const std::string cmp = (dir / ("comparison_" + fr.name + ".csv")).string();
    WriteFileAtomically(cmp, csv);
    out.comparisons.push_back(cmp);
    // the fitted case, runnable by hydrofit simulate
    CaseConfig fitted = CaseWithValues(lr.case_config, params, f.value, static_cast<int>(r));
    std::string yaml = "# fitted by hydrofit fit " + fit_path + " (record " +
                       fr.name + ")\n" + WriteCaseYaml(fitted);
    const std::string path = (dir / ("fitted_case_" + fr.name + ".yaml")).string();
    WriteFileAtomically(path, yaml);
    out.fitted_cases.push_back(path);
    if (records.size() == 1) {
      const std::string single = (dir / "fitted_case.yaml").string();
      WriteFileAtomically(single, yaml);
      out.fitted_cases.push_back(single);
    }
  }
  out.wall_time = std::chrono::duration<double>(Clock::now() - start_time).count();
  js["records"] = records_json;
  js["wall_time_s"] = json::Number(out.wall_time);
  out.fit_json = (dir / "fit.json").string();
  WriteFileAtomically(out.fit_json, json::Dump(js));
  directory_lock.Publish();  // the set is complete
  return out;
}

// A 64-bit seed for channel `name` of a record made with `seed`: FNV-1a of
// the name, mixed with the seed by SplitMix64's finaliser (so that seeds 1
// and 2 give unrelated streams for every channel).
std::uint64_t ChannelSeed(std::uint64_t seed, const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (h | 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

long RunRecordJob(const std::string& case_path, const std::string& out_file,
                  const RecordJobOptions& options) {
  // the file's folder first, so that a path that cannot be written fails
  // before the simulation
  const std::filesystem::path folder = std::filesystem::path(out_file).parent_path();
  if (!folder.empty()) MakeDirectories(folder.string());
  const CaseConfig c = ReadCase(case_path, options.overrides);
  const Model model = BuildModel(c);
  std::vector<QuantityInfo> qs;
  std::vector<RecordChannel> channels;
  // shell globs (tendon_*_tension) stand for the model's quantities they
  // match, in the model's order, each once
  std::vector<std::string> names;
  for (const std::string& pattern : options.channels) {
    if (pattern.find_first_of("*?[") == std::string::npos) {
      names.push_back(pattern);
      continue;
    }
    bool matched = false;
    for (const std::string& n : QuantityNames(model)) {
      if (fnmatch(pattern.c_str(), n.c_str(), 0) != 0) continue;
      matched = true;
      if (std::find(names.begin(), names.end(), n) == names.end()) {
        names.push_back(n);
      }
    }
    if (!matched) {
      throw InputError("--channels: '" + pattern +
                       "' matches no quantity of this case; expected a name "
                       "or a glob (* ? [...]) of " + KnownQuantities(model));
    }
  }
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string& name = names[k];
    QuantityInfo q;
    if (!ParseQuantity(name, model, &q)) {
      throw InputError("--channels: unknown quantity '" + name +
                       "'; expected one of " + KnownQuantities(model) +
                       " (or a glob of them)");
    }
    for (size_t j = 0; j < k; ++j) {
      if (names[j] == name) {
        throw InputError("--channels: '" + name +
                         "' is listed twice; expected each channel once");
      }
    }
    qs.push_back(q);
    RecordChannel ch;
    ch.quantity = q.spec;
    channels.push_back(ch);
  }
  for (const auto& [name, sigma] : options.noise_std) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError("--noise-std: '" + name + "=" + Num(sigma) +
                       "' names a channel that is not recorded; expected one "
                       "of the --channels");
    }
  }
  std::vector<double> times;
  for (int i = 0; i <= model.n_steps; i += model.output_every) {
    times.push_back(i * model.time_step);
  }
  double w0 = times.front(), w1 = times.back();
  if (options.noise_window) {
    w0 = options.noise_window->first;
    w1 = options.noise_window->second;
    if (!(w1 > w0) || w0 < times.front() - 1e-9 || w1 > times.back() + 1e-9) {
      throw InputError("--noise-window: [" + Num(w0) + ", " + Num(w1) +
                       "] s; expected t0 < t1 inside the record (0 to " +
                       Num(times.back()) + " s of " + case_path + ")");
    }
  }
  for (RecordChannel& ch : channels) ch.time = times;
  std::vector<std::vector<double>> sim;
  SimulateChannels(model, Parameters<double>::FromModel(model), channels, &sim);
  const double rho = options.noise_correlation;
  const double innovation = std::sqrt(1.0 - rho * rho);
  for (size_t c = 0; c < sim.size(); ++c) {
    const std::string& name = names[c];
    double sigma = 0.0;  // SI
    if (const auto it = options.noise_std.find(name); it != options.noise_std.end()) {
      sigma = it->second / qs[c].display;
    } else if (options.noise_std_all) {
      sigma = *options.noise_std_all / qs[c].display;
    } else if (options.noise > 0.0) {
      ChannelStats window;
      for (size_t i = 0; i < times.size(); ++i) {
        if (times[i] >= w0 - 1e-9 && times[i] <= w1 + 1e-9) window.Add(sim[c][i]);
      }
      if (window.count < 2 || !(window.std() > 0.0)) {
        throw InputError("--noise: '" + name + "' is constant over [" +
                         Num(w0) + ", " + Num(w1) +
                         "] s, so noise relative to its std is 0; expected "
                         "--noise-std for it or another --noise-window");
      }
      sigma = options.noise * window.std();
    }
    // Gaussian noise by Box-Muller on a 64-bit Mersenne twister
    // (portable), a stationary AR(1) sequence of std sigma
    std::mt19937_64 gen(ChannelSeed(options.seed, name));
    auto uniform = [&]() { return ((gen() >> 11) + 0.5) * 0x1.0p-53; };
    double e = 0.0;
    for (size_t i = 0; i < sim[c].size(); ++i) {
      const double z = std::sqrt(-2.0 * std::log(uniform())) *
                       std::cos(2.0 * kPi * uniform());
      e = i == 0 ? sigma * z : rho * e + innovation * sigma * z;
      sim[c][i] += e;
    }
  }
  std::ostringstream os;
  os << std::setprecision(10);
  os << "# synthetic record: hydrofit record " << case_path << " (noise ";
  if (options.noise_std_all || !options.noise_std.empty()) {
    os << "std";
    if (options.noise_std_all) os << " " << *options.noise_std_all;
    for (const auto& [name, sigma] : options.noise_std) {
      os << " " << name << "=" << sigma;
    }
    os << " in the file's units";
  } else {
    os << options.noise << " x std per channel";
    if (options.noise_window) os << " over [" << w0 << ", " << w1 << "] s";
  }
  if (rho > 0.0) os << ", AR(1) correlation " << rho;
  os << ", seed " << options.seed << ")\n";
  os << "time [s]";
  for (size_t c = 0; c < qs.size(); ++c) {
    os << "," << names[c] << " [" << qs[c].unit << "]";
  }
  os << "\n";
  for (size_t i = 0; i < times.size(); ++i) {
    os << times[i];
    for (size_t c = 0; c < qs.size(); ++c) os << "," << sim[c][i] * qs[c].display;
    os << "\n";
  }
  WriteFileAtomically(out_file, os.str());
  return static_cast<long>(times.size());
}

}  // namespace hydrofit
