#include "hydrofit/batch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/fit_job.h"
#include "hydrofit/output.h"
#include "hydrofit/simulate.h"
#include "app/root_failure.h"
#include "io/json.h"
#include "io/text_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string RunFolder(const std::string& out_dir, size_t i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04zu", i + 1);
  return (fs::path(out_dir) / "runs" / name).string();
}

// The overrides of run i: the batch's own, then its variation.
std::vector<KeyOverride> RunOverrides(const BatchConfig& c,
                                      const std::vector<std::string>& values,
                                      const std::vector<KeyOverride>& common) {
  std::vector<KeyOverride> overrides = common;
  const std::vector<std::string> keys = BatchKeys(c);
  for (size_t k = 0; k < keys.size(); ++k) {
    KeyOverride o;
    std::string error;
    if (!ParseKeyOverride(keys[k] + "=" + values[k], &o, &error)) {
      throw InputError((k < c.table_keys.size() ? c.table_file + ": "
                                                : c.source + ": vary: ") +
                       error);
    }
    overrides.push_back(o);
  }
  return overrides;
}

std::vector<std::string> OverrideTexts(const std::vector<KeyOverride>& o) {
  std::vector<std::string> texts;
  for (const KeyOverride& k : o) texts.push_back(k.text);
  return texts;
}

// The statistics of a finished run from its summary.json, with their units;
// InputError naming a statistic whose channel the run does not have.
void ReadStatistics(const BatchConfig& c, const std::string& folder,
                    std::vector<double>* values,
                    std::vector<std::string>* units, double* wall_time) {
  const json::Json summary =
      json::ReadFile((fs::path(folder) / "summary.json").string());
  const json::Json& channels = summary.at("channels");
  values->assign(c.statistics.size(),
                 std::numeric_limits<double>::quiet_NaN());
  units->assign(c.statistics.size(), "");
  for (size_t s = 0; s < c.statistics.size(); ++s) {
    const std::string& name = c.statistics[s];
    const size_t dot = name.rfind('.');
    const std::string channel = name.substr(0, dot);
    const std::string stat = name.substr(dot + 1);
    if (!channels.contains(channel)) {
      std::vector<std::string> names;
      for (auto it = channels.begin(); it != channels.end(); ++it) {
        names.push_back(it.key());
      }
      throw InputError(c.source + ": statistics: no channel '" + channel +
                       "' in the run (" + name + "); expected one of " +
                       io_internal::Join(names));
    }
    const json::Json& v = channels.at(channel).at(stat);
    (*values)[s] = v.is_number() ? v.get<double>()
                                 : std::numeric_limits<double>::quiet_NaN();
    (*units)[s] = channels.at(channel).value("unit", "");
  }
  if (wall_time != nullptr) *wall_time = summary.value("wall_time_s", 0.0);
}

// The statistics of a finished fit from its fit.json, with their units:
// a parameter's value or std_error, or the fit's cost_after or iterations;
// InputError naming a parameter the fit does not have. *wall_time (when
// given): the fit's own, from the same file.
void ReadFitStatistics(const BatchConfig& c, const std::string& folder,
                       std::vector<double>* values,
                       std::vector<std::string>* units, double* wall_time) {
  const json::Json fit = json::ReadFile((fs::path(folder) / "fit.json").string());
  if (wall_time != nullptr) *wall_time = fit.value("wall_time_s", 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  values->assign(c.statistics.size(), nan);
  units->assign(c.statistics.size(), "");
  auto number = [nan](const json::Json& v) {
    return v.is_number() ? v.get<double>() : nan;
  };
  for (size_t s = 0; s < c.statistics.size(); ++s) {
    const std::string& name = c.statistics[s];
    if (name == "fit.cost") {
      (*values)[s] = number(fit.at("cost_after"));
      (*units)[s] = "-";
      continue;
    }
    if (name == "fit.iterations") {
      (*values)[s] = number(fit.at("iterations"));
      (*units)[s] = "-";
      continue;
    }
    const size_t dot = name.rfind('.');
    const std::string parameter = name.substr(0, dot);
    const std::string stat = name.substr(dot + 1);
    std::vector<std::string> names;
    bool found = false;
    for (const json::Json& p : fit.at("parameters")) {
      names.push_back(p.at("name").get<std::string>());
      if (names.back() != parameter) continue;
      (*values)[s] = number(p.at(stat));
      (*units)[s] = p.value("unit", "");
      found = true;
    }
    if (!found) {
      throw InputError(c.source + ": statistics: no parameter '" + parameter +
                       "' in the fit (" + name + "); expected one of " +
                       io_internal::Join(names));
    }
  }
}

// Whether folder holds a complete run of these overrides (a fit's: its
// fit.json, a case's: its summary.json).
bool Finished(const std::string& folder,
              const std::vector<KeyOverride>& overrides, bool fit) {
  const fs::path f(folder);
  const char* const summary_file = fit ? "fit.json" : "summary.json";
  if (!fs::exists(f / "complete.json") || !fs::exists(f / summary_file)) {
    return false;
  }
  try {
    const json::Json summary = json::ReadFile((f / summary_file).string());
    return summary.at("overrides") == json::Json(OverrideTexts(overrides));
  } catch (const std::exception&) {
    return false;  // unreadable: run it again
  }
}

// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string Cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += '"';
    q += ch == '\n' || ch == '\r' ? ' ' : ch;
  }
  return q + "\"";
}

}  // namespace

GumbelFit FitGumbel(const std::vector<double>& x, bool minima) {
  GumbelFit f;
  const size_t n = x.size();
  if (n < 2) return f;
  double mean = 0.0, ss = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  for (double v : x) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / (n - 1));
  // mean = mu +- gamma beta, variance = pi^2 beta^2 / 6
  constexpr double kEulerGamma = 0.57721566490153286;
  constexpr double kPi = 3.14159265358979323846;
  f.scale = sd * std::sqrt(6.0) / kPi;
  f.location = minima ? mean + kEulerGamma * f.scale
                      : mean - kEulerGamma * f.scale;
  // mu = mean -+ c s with c = gamma sqrt(6) / pi: var(mu) = var(mean) + c^2
  // var(s) -+ 2 c cov(mean, s), with var(s) = sigma^2 (kurtosis - 1) /
  // (4 n) and cov(mean, s) = skewness sigma^2 / (2 n) (the sign of the
  // skewness and of the term flip together for minima): sigma^2 / n (1 +
  // c^2 1.1 - c 1.13955) = 1.16782 beta^2 / n
  const double c = kEulerGamma * std::sqrt(6.0) / kPi;
  constexpr double kSkewness = 1.1395470994046486;  // 12 sqrt(6) zeta(3) / pi^3
  constexpr double kKurtosis = 5.4;
  const double factor = kPi * kPi / 6.0 *
                        (1.0 + c * c * (kKurtosis - 1.0) / 4.0 - c * kSkewness);
  f.location_std_error = std::sqrt(factor / n) * f.scale;
  const double t = StudentT975(static_cast<int>(n) - 1);
  f.location_ci95_low = f.location - t * f.location_std_error;
  f.location_ci95_high = f.location + t * f.location_std_error;
  return f;
}

double StudentT975(int dof) {
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  // the tabulated values up to 10 degrees of freedom, then the
  // Cornish-Fisher expansion about the normal quantile (Abramowitz and
  // Stegun 26.7.5), within 1e-5 of the exact value from 11 on (2.228139 at
  // 10: the expansion there gives 2.22810)
  static const double kTable[] = {12.706205, 4.302653, 3.182446, 2.776445,
                                  2.570582,  2.446912, 2.364624, 2.306004,
                                  2.262157,  2.228139};
  if (dof <= 10) return kTable[dof - 1];
  const double z = 1.959963985, v = dof;
  const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2,
               z9 = z7 * z2;
  return z + (z3 + z) / (4.0 * v) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) /
                                        (96.0 * v * v) +
         (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * v * v * v) +
         (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z) /
             (92160.0 * v * v * v * v);
}

namespace {

// A run's result between ranks, every number exact (nlohmann's shortest
// round trip; NaN as null), so that the root's tables are a serial batch's.
std::string RunText(const BatchRunResult& r,
                    const std::vector<std::string>& units) {
  json::Json stats = json::Json::array();
  for (double v : r.statistics) {
    stats.push_back(std::isfinite(v) ? json::Json(v) : json::Json());
  }
  return json::Json({{"status", r.status},
                     {"error", r.error},
                     {"wall_time", r.wall_time},
                     {"statistics", stats},
                     {"units", units}})
      .dump();
}

void ReadRunText(const std::string& text, BatchRunResult* r,
                 std::vector<std::string>* units) {
  const json::Json j = json::Json::parse(text);
  r->status = j.at("status").get<std::string>();
  r->error = j.at("error").get<std::string>();
  r->wall_time = j.at("wall_time").get<double>();
  const json::Json& stats = j.at("statistics");
  for (size_t s = 0; s < r->statistics.size() && s < stats.size(); ++s) {
    r->statistics[s] = stats[s].is_number()
                           ? stats[s].get<double>()
                           : std::numeric_limits<double>::quiet_NaN();
  }
  *units = j.at("units").get<std::vector<std::string>>();
}

// DIR/batch.csv and DIR/batch.json from the runs' results (the root's).
void WriteBatchFiles(const std::string& batch_path, const std::string& out_dir,
                     const std::vector<std::vector<std::string>>& plan,
                     const BatchOptions& options, Clock::time_point start,
                     BatchResult* out) {
  BatchResult& result = *out;
  const BatchConfig& c = result.config;
  const std::vector<std::string> keys = BatchKeys(c);
  // batch.csv: a row per run, in the plan's order (whatever order the
  // threads finished in)
  std::ostringstream csv;
  csv << "run [-],status [-]";
  for (const std::string& k : keys) csv << "," << Cell(k + " [-]");
  for (size_t s = 0; s < c.statistics.size(); ++s) {
    const std::string& u = result.statistic_units[s];
    csv << "," << Cell(c.statistics[s] + " [" + (u.empty() ? "-" : u) + "]");
  }
  csv << ",wall_time [s],error [-]\n";
  json::Json runs = json::Json::array();
  for (size_t i = 0; i < plan.size(); ++i) {
    const BatchRunResult& r = result.runs[i];
    if (r.status == "failed") ++result.failed;
    csv << (i + 1) << "," << r.status;
    for (const std::string& v : r.values) csv << "," << Cell(v);
    json::Json stats = json::Json::object();
    for (size_t s = 0; s < c.statistics.size(); ++s) {
      csv << ","
          << (std::isfinite(r.statistics[s]) ? json::NumberText(r.statistics[s])
                                             : "nan");
      stats[c.statistics[s]] = json::Number(r.statistics[s]);
    }
    csv << "," << json::NumberText(r.wall_time) << "," << Cell(r.error)
        << "\n";
    json::Json values = json::Json::object();
    for (size_t k = 0; k < keys.size(); ++k) values[keys[k]] = r.values[k];
    runs.push_back({{"run", i + 1},
                    {"folder", fs::relative(r.folder, out_dir).string()},
                    {"status", r.status},
                    {"values", values},
                    {"statistics", stats},
                    {"wall_time_s", json::Number(r.wall_time)},
                    {"error", r.error.empty() ? json::Json() : json::Json(r.error)}});
  }
  // The spread over seeds: the runs grouped by the values of every varied
  // key but waves.seed (a seed study is one group, a matrix without seeds
  // a group per run), and per group and statistic over its runs that
  // finished: count, mean, std (n - 1), min, max, the mean's standard error
  // and 95 % interval, and for a max or min the Gumbel fit.
  std::vector<size_t> group_keys;  // indices into keys
  for (size_t k = 0; k < keys.size(); ++k) {
    if (keys[k] != "waves.seed") group_keys.push_back(k);
  }
  std::vector<std::vector<std::string>> group_values;
  std::vector<std::vector<size_t>> group_runs;
  for (size_t i = 0; i < plan.size(); ++i) {
    std::vector<std::string> key;
    for (size_t k : group_keys) key.push_back(plan[i][k]);
    size_t g = std::find(group_values.begin(), group_values.end(), key) -
               group_values.begin();
    if (g == group_values.size()) {
      group_values.push_back(key);
      group_runs.emplace_back();
    }
    group_runs[g].push_back(i);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  json::Json summary = json::Json::array();
  for (size_t g = 0; g < group_values.size(); ++g) {
    json::Json values = json::Json::object();
    for (size_t j = 0; j < group_keys.size(); ++j) {
      values[keys[group_keys[j]]] = group_values[g][j];
    }
    json::Json stats = json::Json::object();
    for (size_t s = 0; s < c.statistics.size(); ++s) {
      std::vector<double> x;
      for (size_t i : group_runs[g]) {
        const BatchRunResult& r = result.runs[i];
        if ((r.status == "ok" || r.status == "resumed") &&
            std::isfinite(r.statistics[s])) {
          x.push_back(r.statistics[s]);
        }
      }
      const size_t n = x.size();
      double mean = 0.0, ss = 0.0;
      for (double v : x) mean += v;
      mean = n > 0 ? mean / n : nan;
      for (double v : x) ss += (v - mean) * (v - mean);
      const double sd = n > 1 ? std::sqrt(ss / (n - 1)) : nan;
      // the runs as independent samples: Student's t with n - 1 degrees
      // of freedom
      const double se = n > 1 ? sd / std::sqrt(double(n)) : nan;
      const double t = StudentT975(static_cast<int>(n) - 1);
      json::Json st = {
          {"unit", result.statistic_units[s]},
          {"runs", n},
          {"mean", json::Number(mean)},
          {"std", json::Number(sd)},
          {"min", n ? json::Number(*std::min_element(x.begin(), x.end()))
                    : json::Json()},
          {"max", n ? json::Number(*std::max_element(x.begin(), x.end()))
                    : json::Json()},
          {"std_error_of_mean", json::Number(se)},
          {"ci95_of_mean", n > 1 ? json::Json::array(
                                       {json::Number(mean - t * se),
                                        json::Number(mean + t * se)})
                                 : json::Json()}};
      const std::string& name = c.statistics[s];
      const std::string kind = name.substr(name.rfind('.') + 1);
      if ((kind == "max" || kind == "min") && n >= 3) {
        const GumbelFit fit = FitGumbel(x, kind == "min");
        st["gumbel"] = {
            {"most_probable", json::Number(fit.location)},
            {"most_probable_std_error", json::Number(fit.location_std_error)},
            {"most_probable_ci95",
             json::Json::array({json::Number(fit.location_ci95_low),
                                json::Number(fit.location_ci95_high)})},
            {"scale", json::Number(fit.scale)},
            {"method", "moments"}};
      }
      stats[name] = std::move(st);
    }
    summary.push_back({{"values", values},
                       {"runs", group_runs[g].size()},
                       {"statistics", stats}});
  }
  size_t finished = 0;
  for (const BatchRunResult& r : result.runs) {
    finished += r.status == "ok" || r.status == "resumed" || r.status == "failed";
  }
  const bool complete = finished == plan.size();
  result.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  json::Json vary = json::Json::object();
  for (const BatchVariation& v : c.vary) vary[v.key] = v.values;
  const json::Json js = {
      {"hydrofit_version", HYDROFIT_VERSION},
      {"batch_file", batch_path},
      {"name", c.name},
      {"case_file", c.case_file.empty() ? json::Json() : json::Json(c.case_file)},
      {"fit_file", c.fit_file.empty() ? json::Json() : json::Json(c.fit_file)},
      {"overrides", json::Overrides(options.overrides)},
      {"combine", c.zip ? "zip" : "product"},
      {"vary", vary},
      {"table", c.table_file.empty()
                    ? json::Json()
                    : json::Json({{"file", c.table_file},
                                  {"keys", c.table_keys},
                                  {"rows", c.table_rows.size()}})},
      {"keys", keys},
      {"statistics_from_s", json::Number(c.statistics_from)},
      {"runs_planned", plan.size()},
      {"runs_finished", finished},
      {"runs_failed", result.failed},
      {"complete", complete},
      {"summary", summary},
      {"runs", runs},
      {"ranks", result.ranks},
      {"threads_per_rank", result.threads},
      {"wall_time_s", json::Number(result.wall_time)}};
  result.csv = (fs::path(out_dir) / "batch.csv").string();
  result.json = (fs::path(out_dir) / "batch.json").string();
  WriteFileAtomically(result.csv, csv.str());
  WriteFileAtomically(result.json, json::Dump(js));
}
}  // namespace

BatchResult RunBatch(const std::string& batch_path, const std::string& out_dir,
                     const BatchOptions& options) {
  const auto start = Clock::now();
  BatchRanks* const ranks = options.ranks;
  const bool root = ranks == nullptr || ranks->rank() == 0;
  BatchResult result;
  std::vector<std::vector<std::string>> plan;
  std::vector<std::vector<KeyOverride>> overrides;
  std::unique_ptr<DirectoryLock> directory_lock;
  // Every rank reads the batch and checks every run's overrides before any
  // work (a bad key path or value is found by the first run, but a
  // malformed override now); the root takes DIR. Under MPI the ranks then
  // agree: an error on any stops all of them.
  std::exception_ptr setup_error;
  std::string setup_message;
  try {
    result.config = ReadBatchConfig(batch_path);
    plan = BatchRuns(result.config);
    for (const auto& values : plan) {
      overrides.push_back(RunOverrides(result.config, values, options.overrides));
    }
    if (root) {
      MakeDirectories(out_dir);
      directory_lock = std::make_unique<DirectoryLock>(out_dir, "batch");
    }
  } catch (const std::exception& e) {
    if (ranks == nullptr) throw;
    setup_error = std::current_exception();
    setup_message = e.what();
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned share =
      ranks == nullptr
          ? cores
          : std::max(1u, cores / static_cast<unsigned>(
                                     std::max(1, ranks->local_size())));
  const size_t threads = std::max<size_t>(
      1, std::min<size_t>(plan.size(),
                          options.threads > 0
                              ? static_cast<size_t>(options.threads)
                              : share));
  int remote_threads = 0;
  if (ranks != nullptr) {
    const std::string errors = ranks->Start(
        setup_message, static_cast<int>(threads), &remote_threads);
    if (setup_error) std::rethrow_exception(setup_error);
    if (!errors.empty()) throw InputError(errors);
  }
  const BatchConfig& c = result.config;
  result.ranks = ranks != nullptr ? ranks->size() : 1;
  result.threads = static_cast<int>(threads);

  result.runs.resize(plan.size());
  result.statistic_units.assign(c.statistics.size(), "");
  for (size_t i = 0; i < plan.size(); ++i) {
    result.runs[i].values = plan[i];
    result.runs[i].folder = RunFolder(out_dir, i);
    result.runs[i].status = "not_run";
    result.runs[i].statistics.assign(c.statistics.size(),
                                     std::numeric_limits<double>::quiet_NaN());
  }

  const bool progress = options.progress && root;
  const bool fit_batch = !c.fit_file.empty();
  // a fit stops on a flag of its own kind: set from the batch's while the
  // runs go on
  std::atomic<bool> fit_stop{false};
  std::atomic<bool> runs_done{false};
  std::thread stop_watch;
  if (fit_batch && options.stop != nullptr) {
    stop_watch = std::thread([&]() {
      while (!runs_done.load()) {
        if (options.stop->load() != 0) fit_stop.store(true);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }
  struct JoinOnExit {
    std::atomic<bool>* done;
    std::thread* t;
    ~JoinOnExit() {
      done->store(true);
      if (t->joinable()) t->join();
    }
  } join_stop_watch{&runs_done, &stop_watch};
  std::mutex mutex;  // result.statistic_units, done, progress lines
  size_t done = 0;
  // a finished run's units and line (under the mutex)
  auto note = [&](size_t i, const std::vector<std::string>& units, int rank) {
    const BatchRunResult& r = result.runs[i];
    for (size_t s = 0; s < units.size() && s < c.statistics.size(); ++s) {
      if (result.statistic_units[s].empty()) {
        result.statistic_units[s] = units[s];
      }
    }
    ++done;
    if (progress) {
      const std::string where =
          rank > 0 ? " on rank " + std::to_string(rank) : "";
      std::fprintf(stderr,
                   "hydrofit batch: run %zu of %zu %s%s (%zu done)%s%s\n",
                   i + 1, plan.size(), r.status.c_str(), where.c_str(), done,
                   r.error.empty() ? "" : ": ", r.error.c_str());
    }
  };
  std::vector<std::vector<std::string>> run_units(plan.size());
  auto run_one = [&](size_t i) {
    BatchRunResult& r = result.runs[i];
    const auto t0 = Clock::now();
    std::vector<std::string>& units = run_units[i];
    try {
      if (options.resume && Finished(r.folder, overrides[i], fit_batch)) {
        if (fit_batch) {
          ReadFitStatistics(c, r.folder, &r.statistics, &units, &r.wall_time);
        } else {
          ReadStatistics(c, r.folder, &r.statistics, &units, &r.wall_time);
        }
        r.status = "resumed";
      } else if (fit_batch) {
        FitJobOptions fo;
        fo.progress = false;
        fo.threads = 1;  // the batch runs its fits in parallel instead
        fo.stop = &fit_stop;
        fo.overrides = overrides[i];
        const FitJobResult fit = RunFitJob(c.fit_file, r.folder, fo);
        ReadFitStatistics(c, r.folder, &r.statistics, &units, nullptr);
        // a fit stopped by Ctrl-C wrote its best estimate: not a finished run
        r.status = fit.fit.interrupted ? "interrupted" : "ok";
        r.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
      } else {
        SimulateOptions so;
        so.progress = false;
        so.threads = 1;  // the batch runs its runs in parallel instead
        so.stop = options.stop;
        so.overrides = overrides[i];
        so.channel_patterns = c.timeseries_channels;
        so.stats_from = c.statistics_from;
        RunSimulate(c.case_file, r.folder, so);
        ReadStatistics(c, r.folder, &r.statistics, &units, nullptr);
        r.status = "ok";
        r.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
      }
    } catch (const InterruptedError&) {
      r.status = "interrupted";
    } catch (const std::exception& e) {
      // bad input or a divergence: recorded, the others go on
      r.status = "failed";
      r.error = e.what();
      r.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    std::lock_guard<std::mutex> lock(mutex);
    note(i, units, 0);
  };
  auto stopped = [&]() {
    return options.stop != nullptr && options.stop->load() != 0;
  };

  std::atomic<size_t> next{0};
  // the root's workers take the runs from `next`, as do (through Serve)
  // the other ranks'
  auto worker = [&]() {
    while (!stopped()) {
      const size_t i = next.fetch_add(1);
      if (i >= plan.size()) return;
      run_one(i);
    }
  };
  // another rank's worker: each exchange sends its last run's result and
  // asks for the next
  auto remote_worker = [&]() {
    long last = -1;
    std::string text;
    while (true) {
      const bool more = !stopped();
      const long i = ranks->Exchange(last, text, more);
      if (!more || i < 0 || static_cast<size_t>(i) >= plan.size()) return;
      run_one(static_cast<size_t>(i));
      last = i;
      text = RunText(result.runs[i], run_units[i]);
    }
  };
  if (ranks == nullptr && threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (size_t t = 0; t < threads; ++t) {
      pool.emplace_back(root ? std::function<void()>(worker)
                             : std::function<void()>(remote_worker));
    }
    if (ranks != nullptr && root) {
      ranks->Serve(
          &next, plan.size(), remote_threads,
          [&](int rank, long i, const std::string& text) {
            if (i < 0 || static_cast<size_t>(i) >= plan.size()) return;
            std::vector<std::string> units;
            ReadRunText(text, &result.runs[i], &units);
            std::lock_guard<std::mutex> lock(mutex);
            note(static_cast<size_t>(i), units, rank);
          },
          options.stop);
    }
    for (std::thread& t : pool) t.join();
  }
  if (!root) {
    // the root writes the files and says how the batch ended
    const json::Json outcome = json::Json::parse(ranks->Finish(""));
    result.failed = outcome.value("failed", 0);
    result.wall_time =
        std::chrono::duration<double>(Clock::now() - start).count();
    app_internal::ThrowRootFailure(outcome);
    if (!outcome.value("complete", false)) {
      throw InterruptedError("stopped; rank 0 wrote what finished",
                             outcome.value("signal", 0));
    }
    return result;
  }
  // the root: the files, then (under MPI) how it ended to every rank
  try {
    WriteBatchFiles(batch_path, out_dir, plan, options, start, &result);
  } catch (const std::exception& e) {
    if (ranks != nullptr) {
      ranks->Finish(app_internal::RootFailure(e).dump());
    }
    throw;
  }
  size_t finished = 0;
  for (const BatchRunResult& r : result.runs) {
    finished += r.status == "ok" || r.status == "resumed" || r.status == "failed";
  }
  const bool complete = finished == plan.size();
  const int signal = options.stop != nullptr ? options.stop->load() : 0;
  if (ranks != nullptr) {
    ranks->Finish(json::Json({{"complete", complete},
                              {"failed", result.failed},
                              {"signal", signal}})
                      .dump());
  }
  if (!complete) {
    // what finished is written; no complete.json: the set is not whole
    throw InterruptedError(
        "stopped with " + std::to_string(finished) + " of " +
            std::to_string(plan.size()) + " runs finished; " + result.csv +
            " and batch.json list them (complete: false); rerun with "
            "--resume to run the rest",
        signal);
  }
  directory_lock->Publish();
  return result;
}

}  // namespace hydrofit
