// The compare job: the records of a fit file against one simulation each,
// at the start values or the values of a fit.json, without fitting. The
// records, channel maps, models and parameters are loaded as for the fit
// (app/fit_records.h), and each record is simulated by the fit's own
// SimulateRecord, so the comparison is what the fit's residuals would see.

#include "hydrofit/compare_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/fit_records.h"
#include "app/progress_line.h"
#include "app/fit_setup.h"
#include "io/json.h"
#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/output.h"
#include "hydrofit/report.h"
#include "util/format.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using app_internal::CaseWithValues;
using app_internal::ChannelErrors;
using app_internal::CompareChannel;
using app_internal::ComparisonCsv;
using app_internal::LoadedFit;
using app_internal::LoadedRecord;
using app_internal::ParameterUnit;

using util::Num;

const char kValuesExpected[] =
    "expected a fit.json written by hydrofit fit: {\"parameters\": "
    "[{\"name\": ..., \"value\": ...}, ...]}";

struct ValueEntry {
  std::string name, unit;
  double value = 0.0;
};

// The parameters of a fit.json (--values), in its order.
std::vector<ValueEntry> ReadValues(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw InputError("--values " + path + ": file not found; " +
                     kValuesExpected);
  }
  if (!fs::is_regular_file(path, ec)) {
    throw InputError("--values " + path + ": a directory, not a file; " +
                     kValuesExpected);
  }
  report::JsonValue json;
  try {
    json = report::ReadJsonFile(path);
  } catch (const InputError& e) {
    throw InputError("--values " + std::string(e.what()) +
                     " (the file must be a fit.json written by hydrofit fit)");
  }
  const report::JsonValue* params = json.Find("parameters");
  if (params == nullptr || !params->is_array()) {
    throw InputError("--values " + path + ": " +
                     (params == nullptr ? std::string("no \"parameters\"")
                                        : "\"parameters\" is not a list") +
                     "; " + kValuesExpected);
  }
  std::vector<ValueEntry> out;
  for (size_t i = 0; i < params->items().size(); ++i) {
    const report::JsonValue& p = params->items()[i];
    const std::string where =
        "--values " + path + ": parameters[" + std::to_string(i) + "]";
    const report::JsonValue* name = p.Find("name");
    const report::JsonValue* value = p.Find("value");
    if (name == nullptr || !name->is_string() || name->string().empty()) {
      throw InputError(where + ": no \"name\" string; got " + p.ToText() +
                       ", " + kValuesExpected);
    }
    if (value == nullptr || !value->is_number() ||
        !std::isfinite(value->number())) {
      throw InputError(where + " ('" + name->string() +
                       "'): no finite \"value\" number; got " +
                       (value == nullptr ? std::string("none")
                                         : value->ToText()) +
                       ", " + kValuesExpected);
    }
    for (size_t j = 0; j < out.size(); ++j) {
      if (out[j].name == name->string()) {
        throw InputError(where + ": duplicate parameter name; got '" +
                         name->string() + "' again (parameters[" +
                         std::to_string(j) +
                         "] has it), expected each name once");
      }
    }
    ValueEntry e;
    e.name = name->string();
    e.value = value->number();
    e.unit = p.StringAt("unit", "");
    out.push_back(e);
  }
  return out;
}

// Linear interpolation of x(t) at `at`, clamped to the span of t (the same
// rule as SimulateChannels, fit.cc).
double Interpolate(const std::vector<double>& t, const std::vector<double>& x,
                   double at) {
  at = std::min(std::max(at, t.front()), t.back());
  size_t i = std::upper_bound(t.begin(), t.end(), at) - t.begin();
  i = std::min(std::max<size_t>(i, 1), t.size() - 1);
  const double f = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return x[i - 1] + f * (x[i] - x[i - 1]);
}

}  // namespace

CompareJobResult RunCompareJob(const std::string& fit_path,
                               const std::string& out_dir,
                               const CompareJobOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start_time = Clock::now();
  if (!(options.max_lag >= 0.0) || !std::isfinite(options.max_lag)) {
    throw InputError("--max-lag: got " + Num(options.max_lag) +
                     ", expected a lag bound >= 0 [s]");
  }
  FitReadOptions read;
  read.allow_no_parameters = true;
  read.overrides = options.overrides;
  app_internal::LoadFitOptions load;
  load.fit = false;  // no weights, no spectrum checks: nothing is fitted
  const LoadedFit problem = app_internal::LoadFit(ReadFitConfig(fit_path, read), load);
  const FitConfig& fc = problem.config;
  const std::vector<FitParameter>& params = problem.parameters;

  // the values: start, or by name from --values
  CompareJobResult out;
  std::vector<double> values;
  std::vector<ValueEntry> given;
  if (!options.values_path.empty()) given = ReadValues(options.values_path);
  std::vector<bool> used(given.size(), false);
  for (size_t k = 0; k < params.size(); ++k) {
    CompareParameter cp;
    cp.name = params[k].name;
    cp.unit = ParameterUnit(params[k]);
    cp.start = params[k].start;
    cp.value = params[k].start;
    for (size_t j = 0; j < given.size(); ++j) {
      if (given[j].name != cp.name) continue;
      if (!given[j].unit.empty() && given[j].unit != cp.unit) {
        throw InputError(
            fc.source_file + ":" + std::to_string(fc.parameters[k].line) +
            ": parameters[" + std::to_string(k) + "] ('" + cp.name +
            "'): --values " + options.values_path + " gives it in '" +
            given[j].unit + "'; expected '" + cp.unit +
            "' (the same parameter kind: name the parameters apart)");
      }
      cp.value = given[j].value;
      cp.from_values = true;
      used[j] = true;
    }
    if (!options.values_path.empty() && !cp.from_values) {
      out.not_in_values.push_back(cp.name);
    }
    values.push_back(cp.value);
    out.parameters.push_back(cp);
  }
  for (size_t j = 0; j < given.size(); ++j) {
    if (!used[j]) out.not_in_fit_file.push_back(given[j].name);
  }
  const int from_values = static_cast<int>(std::count_if(
      out.parameters.begin(), out.parameters.end(),
      [](const CompareParameter& p) { return p.from_values; }));
  if (options.values_path.empty()) {
    app_internal::ProgressLine(
        options.on_progress, options.progress,
        "compare: %zu parameter%s at their start, %zu record%s", params.size(),
        params.size() == 1 ? "" : "s", problem.records.size(),
        problem.records.size() == 1 ? "" : "s");
  } else {
    app_internal::ProgressLine(
        options.on_progress, options.progress,
        "compare: %zu parameter%s (%d from %s, %zu at their start), "
        "%zu record%s",
        params.size(), params.size() == 1 ? "" : "s", from_values,
        options.values_path.c_str(), params.size() - from_values,
        problem.records.size(), problem.records.size() == 1 ? "" : "s");
  }

  // a lag beyond a window's length compares the record with none of the
  // simulation it overlaps; the bound also keeps the lag count in range
  // (1e9 s overflowed it)
  for (const FitRecord& fr : problem.records) {
    const std::vector<double>& t = fr.channels[0].time;
    if (options.max_lag > t.back() - t.front()) {
      throw InputError("--max-lag: got " + Num(options.max_lag) +
                       " s, expected at most the length of record " +
                       fr.name + "'s window, " + Num(t.back() - t.front()) +
                       " s (a larger lag compares nothing)");
    }
  }
  // the output directory before the work, so that an unusable --out is
  // reported before the simulations and not after them
  MakeDirectories(out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(out_dir, "compare");

  // one simulation per record; the outputs are written after all of them
  const fs::path dir(out_dir);
  struct File {
    std::string path, text;
  };
  std::vector<File> files;
  json::Json records_json = json::Json::array();
  for (size_t r = 0; r < problem.records.size(); ++r) {
    const FitRecord& fr = problem.records[r];
    const LoadedRecord& lr = problem.loaded[r];
    const FitRecordConfig& rc = fc.records[r];
    const Model& model = *fr.model;
    const int ri = static_cast<int>(r);
    CompareRecordResult res;
    res.name = fr.name;
    res.time_shift = RecordTimeShift(params, values, ri);
    const std::vector<double>& t_rec = fr.channels[0].time;
    res.window_start = t_rec.front();
    res.window_end = t_rec.back();
    // the record's channels at their times (+ time shift), and with a lag
    // search the same quantities at the simulation's own output times: one
    // run gives both (those are asked at t_k - shift, so that the run's
    // samples come back as they are)
    std::vector<RecordChannel> channels = fr.channels;
    std::vector<double> grid;
    const bool search = options.max_lag > 0.0;
    if (search) {
      for (int i = 0; i <= model.n_steps; i += model.output_every) {
        grid.push_back(i * model.time_step);
      }
      for (const RecordChannel& ch : fr.channels) {
        RecordChannel g;
        g.quantity = ch.quantity;
        for (double t : grid) g.time.push_back(t - res.time_shift);
        channels.push_back(g);
      }
    }
    const auto sim_start = Clock::now();
    app_internal::ProgressLine(
        options.on_progress, options.progress,
        "compare: record '%s' (%zu of %zu): simulating %s (%g s)",
        fr.name.c_str(), r + 1, problem.records.size(), rc.case_file.c_str(),
        model.n_steps * model.time_step);
    std::vector<std::vector<double>> all;
    const std::function<void(double)> tick = [&options, &fr](double t) {
      if (options.stop != nullptr && options.stop->load() != 0) {
        throw InterruptedError("compare: interrupted in record '" + fr.name +
                                   "' at t = " + Num(t) +
                                   " s; nothing was written",
                               options.stop->load());
      }
    };
    app_internal::SimulateRecord(problem, ri, values, channels, &all,
                                 options.stop != nullptr ? &tick : nullptr);
    const size_t nc = fr.channels.size();
    const std::vector<std::vector<double>> sim(all.begin(), all.begin() + nc);
    std::vector<std::vector<double>> samples(all.begin() + nc, all.end());

    double r2_sum = 0.0;
    for (size_t c = 0; c < nc; ++c) {
      const ChannelErrors e = CompareChannel(fr.channels[c].value, sim[c]);
      const double d = lr.quantities[c].display;
      CompareChannelResult ch;
      ch.column = lr.columns[c];
      ch.quantity = rc.channels[c].quantity.empty() ? rc.channels[c].column
                                                    : rc.channels[c].quantity;
      ch.unit = lr.quantities[c].unit;
      ch.samples = e.samples;
      ch.rmse = e.rmse * d;
      ch.nrmse = e.nrmse;
      ch.r2 = e.r2;
      ch.correlation = e.correlation;
      ch.std_ratio = e.std_ratio;
      ch.mean_error = e.mean_error * d;
      r2_sum += e.r2;
      res.channels.push_back(ch);
    }
    res.r2_mean = r2_sum / nc;

    // the lag search: the mean over the channels of R^2 with the simulation
    // at t + shift + lag, on a grid of the record's median sample step, then
    // refined by a parabola through the best grid lag and its neighbours
    std::vector<std::vector<double>> at_lag;
    if (search) {
      std::vector<double> steps;
      for (size_t i = 1; i < t_rec.size(); ++i) {
        steps.push_back(t_rec[i] - t_rec[i - 1]);
      }
      std::nth_element(steps.begin(), steps.begin() + steps.size() / 2,
                       steps.end());
      double step = std::min(steps[steps.size() / 2], options.max_lag);
      const int n_lags =
          static_cast<int>(std::floor(options.max_lag / step + 1e-9));
      auto series = [&](double lag) {
        std::vector<std::vector<double>> s(nc);
        for (size_t c = 0; c < nc; ++c) {
          s[c].reserve(fr.channels[c].time.size());
          for (double t : fr.channels[c].time) {
            s[c].push_back(
                Interpolate(grid, samples[c], t + res.time_shift + lag));
          }
        }
        return s;
      };
      auto mean_r2 = [&](double lag) {
        const std::vector<std::vector<double>> s = series(lag);
        double sum = 0.0;
        for (size_t c = 0; c < nc; ++c) {
          sum += CompareChannel(fr.channels[c].value, s[c]).r2;
        }
        return sum / nc;
      };
      std::vector<double> r2(2 * n_lags + 1);
      int best = n_lags;  // lag 0 wins ties
      for (int k = -n_lags; k <= n_lags; ++k) {
        r2[k + n_lags] = mean_r2(k * step);
      }
      for (int k = -n_lags; k <= n_lags; ++k) {
        if (r2[k + n_lags] > r2[best]) best = k + n_lags;
      }
      double lag = (best - n_lags) * step;
      double best_r2 = r2[best];
      if (best > 0 && best < 2 * n_lags) {
        const double a = r2[best - 1], b = r2[best], c = r2[best + 1];
        const double denom = a - 2.0 * b + c;
        if (denom < 0.0) {
          const double refined = lag + 0.5 * (a - c) / denom * step;
          const double r2_refined = mean_r2(refined);
          if (r2_refined > best_r2) {
            lag = refined;
            best_r2 = r2_refined;
          }
        }
      }
      res.lag_searched = true;
      res.lag_step = step;
      res.best_lag = lag;
      res.r2_mean_at_lag = best_r2;
      res.lag_at_bound = best == 0 || best == 2 * n_lags;
      at_lag = series(lag);
      for (size_t c = 0; c < nc; ++c) {
        const ChannelErrors e = CompareChannel(fr.channels[c].value, at_lag[c]);
        res.channels[c].rmse_at_lag = e.rmse * lr.quantities[c].display;
        res.channels[c].nrmse_at_lag = e.nrmse;
        res.channels[c].r2_at_lag = e.r2;
      }
      if (res.lag_at_bound) {
        out.warnings.push_back(
            "record '" + fr.name + "': the best lag " + Num(lag) +
            " s is at the bound of the search (--max-lag " +
            Num(options.max_lag) +
            " s), so the best may lie beyond it; raise --max-lag (a "
            "periodic record is ambiguous by whole periods)");
      }
    }
    {
      char lag[96] = "";
      if (res.lag_searched) {
        std::snprintf(lag, sizeof(lag), ", %.4g at the best lag %.4g s",
                      res.r2_mean_at_lag, res.best_lag);
      }
      app_internal::ProgressLine(
          options.on_progress, options.progress,
          "compare: record '%s': %zu samples, mean R2 %.4g%s (%.2f s)",
          fr.name.c_str(), t_rec.size(), res.r2_mean, lag,
          std::chrono::duration<double>(Clock::now() - sim_start).count());
    }

    // the files of the record
    std::vector<app_internal::ComparisonSeries> cols = {{"_simulated", &sim}};
    if (search) cols.push_back({"_at_lag", &at_lag});
    const std::string cmp = (dir / ("comparison_" + fr.name + ".csv")).string();
    files.push_back({cmp, ComparisonCsv(fr, lr, cols)});
    out.comparisons.push_back(cmp);
    std::string source = "the fit file's start values";
    if (!options.values_path.empty()) {
      source = std::to_string(from_values) + " from " + options.values_path +
               ", " + std::to_string(params.size() - from_values) +
               " at their start";
    }
    const std::string case_path =
        (dir / ("case_" + fr.name + ".yaml")).string();
    files.push_back(
        {case_path, "# hydrofit compare " + fit_path + " (record " + fr.name +
                        "): its case with the parameter values used (" +
                        source + ")\n" +
                        WriteCaseYaml(CaseWithValues(lr.case_config, params,
                                                     values, ri))});
    out.cases.push_back(case_path);

    json::Json channels_json = json::Json::array();
    for (const CompareChannelResult& ch : res.channels) {
      channels_json.push_back({{"column", ch.column},
                               {"quantity", ch.quantity},
                               {"unit", ch.unit},
                               {"samples", ch.samples},
                               {"rmse", json::Number(ch.rmse)},
                               {"nrmse", json::Number(ch.nrmse)},
                               {"r2", json::Number(ch.r2)},
                               {"correlation", json::Number(ch.correlation)},
                               {"std_ratio", json::Number(ch.std_ratio)},
                               {"mean_error", json::Number(ch.mean_error)}});
    }
    json::Json lag_json;  // null without a lag search
    if (res.lag_searched) {
      json::Json lag_channels = json::Json::array();
      for (const CompareChannelResult& ch : res.channels) {
        lag_channels.push_back({{"column", ch.column},
                                {"rmse", json::Number(ch.rmse_at_lag)},
                                {"nrmse", json::Number(ch.nrmse_at_lag)},
                                {"r2", json::Number(ch.r2_at_lag)}});
      }
      lag_json = {{"max_lag_s", json::Number(options.max_lag)},
                  {"step_s", json::Number(res.lag_step)},
                  {"best_lag_s", json::Number(res.best_lag)},
                  {"at_bound", res.lag_at_bound},
                  {"r2_mean_at_lag", json::Number(res.r2_mean_at_lag)},
                  {"channels", lag_channels}};
    }
    records_json.push_back(
        {{"name", fr.name},
         {"case", rc.case_file},
         {"record_file", rc.file},
         {"time_column", rc.time_column},
         {"case_written", fs::path(case_path).filename().string()},
         {"comparison", fs::path(cmp).filename().string()},
         {"window_s", json::Json::array({json::Number(res.window_start),
                                         json::Number(res.window_end)})},
         {"samples", t_rec.size()},
         {"time_shift_s", json::Number(res.time_shift)},
         {"r2_mean", json::Number(res.r2_mean)},
         {"channels", channels_json},
         {"lag", lag_json}});
    out.records.push_back(res);
  }

  json::Json parameters_json = json::Json::array();
  for (const CompareParameter& p : out.parameters) {
    parameters_json.push_back({{"name", p.name},
                               {"unit", p.unit},
                               {"value", json::Number(p.value)},
                               {"start", json::Number(p.start)},
                               {"source", p.from_values ? "values" : "start"}});
  }
  json::Json js = {
      {"hydrofit_version", HYDROFIT_VERSION},
      {"fit_file", fit_path},
      {"overrides", json::Overrides(options.overrides)},
      {"name", fc.name},
      {"values_file", options.values_path.empty()
                          ? json::Json()
                          : json::Json(options.values_path)},
      {"max_lag_s", json::Number(options.max_lag)},
      {"parameters", parameters_json},
      {"not_in_values", json::Json(out.not_in_values)},
      {"not_in_fit_file", json::Json(out.not_in_fit_file)},
      {"warnings", json::Json(out.warnings)},
      {"records", records_json}};

  MakeDirectories(out_dir);
  for (const File& f : files) WriteFileAtomically(f.path, f.text);
  out.wall_time =
      std::chrono::duration<double>(Clock::now() - start_time).count();
  out.compare_json = (dir / "compare.json").string();
  js["wall_time_s"] = json::Number(out.wall_time);
  WriteFileAtomically(out.compare_json, json::Dump(js));
  directory_lock.Publish();  // the set is complete
  return out;
}

}  // namespace hydrofit
