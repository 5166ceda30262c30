// The sensitivity job: a case and a sensitivity file into a study and its
// output files (sensitivity_job.h, docs/sensitivity.md).

#include "hydrofit/sensitivity_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "app/fit_setup.h"
#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "hydrofit/output.h"
#include "hydrofit/sensitivity_config.h"
#include "io/json.h"
#include "util/format.h"

namespace hydrofit {

namespace {

using app_internal::CheckParameterOnModel;
using app_internal::KnownQuantities;
using app_internal::MakeFitParameter;
using app_internal::ParameterUnit;
using app_internal::ParseQuantity;
using app_internal::QuantityInfo;

using util::Num;

[[noreturn]] void Fail(const SensitivityConfig& c, int line,
                       const std::string& key, const std::string& what) {
  throw InputError(c.source_file +
                   (line > 0 ? ":" + std::to_string(line) : "") + ": " + key +
                   ": " + what);
}

// The case's value of a parameter, or "" and the value; a message when the
// case has no single value for it.
std::string CaseValue(const FitParameter& f, const Model& model,
                      double* value) {
  const Parameters<double> p = Parameters<double>::FromModel(model);
  switch (f.kind) {
    case FitParameterKind::kDrag:
    case FitParameterKind::kAddedMass: {
      double lo = INFINITY, hi = -INFINITY;
      std::string lo_name, hi_name;
      for (size_t i = 0; i < model.members.size(); ++i) {
        if (model.members[i].group != f.group) continue;
        const auto& c = f.kind == FitParameterKind::kDrag ? p.cd[i] : p.ca[i];
        for (int d = 0; d < 2; ++d) {
          if (f.direction >= 0 && f.direction != d) continue;
          if (c[d] < lo) lo = c[d], lo_name = model.config.members[i].name;
          if (c[d] > hi) hi = c[d], hi_name = model.config.members[i].name;
        }
      }
      *value = lo;
      if (lo != hi) {
        const char* what = f.kind == FitParameterKind::kDrag ? "cd" : "ca";
        return std::string("the members of group '") + f.group + "' have " +
               what + " from " + Num(lo) + " (" + lo_name + ") to " + Num(hi) +
               " (" + hi_name + ")" +
               (f.direction < 0 ? " over both section directions" : "") +
               ", and the parameter sets them all to one value; expected a "
               "start: value (or a direction: y or z, or groups of equal "
               "coefficients in the case)";
      }
      return "";
    }
    case FitParameterKind::kLinearDamping:
      *value = p.linear_damping(f.row, f.col);
      return "";
    case FitParameterKind::kQuadraticDamping:
      *value = p.quadratic_damping(f.row, f.col);
      return "";
    case FitParameterKind::kCurrentSpeed:
      *value = p.current_speed;
      return "";
    case FitParameterKind::kCurrentDirection:
      *value = p.current_direction;
      return "";
    case FitParameterKind::kTauMax:
      *value = p.tau_max;
      return "";
    case FitParameterKind::kAddedMassScale: {
      if (f.row >= 0) {
        *value = p.added_mass_scale(f.row);
        return "";
      }
      *value = p.added_mass_scale(0);
      if (p.added_mass_scale.minCoeff() != p.added_mass_scale.maxCoeff()) {
        return "the case's potential.added_mass_scale differs between modes "
               "(" +
               Num(p.added_mass_scale.minCoeff()) + " to " +
               Num(p.added_mass_scale.maxCoeff()) +
               ") and dof all sets them to one value; expected a start: "
               "value or one dof";
      }
      return "";
    }
    case FitParameterKind::kInitialDisplacement:
      *value = p.initial_displacement(f.row);
      return "";
    case FitParameterKind::kTimeShift:
      break;
  }
  *value = 0.0;
  return "";
}

std::string Csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string CsvNumber(double x) {
  if (!std::isfinite(x)) return "";
  std::ostringstream os;
  os << std::setprecision(10) << x;
  return os.str();
}

std::string PerUnit(const std::string& s, const std::string& p) {
  if (p == "-" || p.empty()) return s;
  const bool compound = p.find_first_of(" /^") != std::string::npos;
  return s + " / " + (compound ? "(" + p + ")" : p);
}

}  // namespace

SensitivityJobResult RunSensitivityJob(const std::string& case_path,
                                       const std::string& params_path,
                                       const std::string& out_dir,
                                       const SensitivityJobOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start_time = Clock::now();
  const SensitivityConfig sc = ReadSensitivityConfig(params_path);
  const CaseConfig case_config = ReadCase(case_path, options.overrides);
  const Model model = BuildModel(case_config);
  const double duration = model.n_steps * model.time_step;
  SensitivityJobResult out;

  // parameters at their nominal values, and their sweeps
  std::vector<double> nominal;
  std::vector<std::vector<double>> sweep_values;
  std::vector<std::string> sources;
  std::vector<std::string> warnings;
  const bool sweep = options.sweep && sc.sweep_enabled;
  for (size_t i = 0; i < sc.parameters.size(); ++i) {
    const SensitivityParameterConfig& spc = sc.parameters[i];
    FitParameter p = MakeFitParameter(spc.parameter);
    const std::string key =
        "parameters[" + std::to_string(i) + "] ('" + p.name + "')";
    p.lower = -1e300;
    p.upper = 1e300;
    // that it acts on the case (tau_max against the kernel: below, for the
    // nominal value and the sweep)
    {
      FitParameter check = p;
      check.start = 0.0;
      if (const auto problem =
              CheckParameterOnModel(check, spc.parameter.kind, model, "")) {
        Fail(sc, spc.line, key + problem->key, problem->what);
      }
    }
    double value = spc.parameter.start;
    if (!spc.start_given) {
      const std::string problem = CaseValue(p, model, &value);
      if (!problem.empty()) Fail(sc, spc.line, key, problem);
    }
    p.start = value;
    const double kernel_extent =
        model.potential.kernel.empty()
            ? 0.0
            : model.potential.kernel_dt * (model.potential.kernel.size() - 1);
    if (p.kind == FitParameterKind::kTauMax && value > kernel_extent + 1e-9) {
      Fail(sc, spc.line, key + ".start",
           "tau_max = " + Num(value) + " s but the case's kernel extends to " +
               Num(kernel_extent) + " s; expected potential.kernel_extent >= " +
               Num(value) + " in the case, or a smaller start");
    }
    std::vector<double> values;
    if (sweep) {
      const SweepConfig& s = spc.sweep;
      double lo, hi;
      if (s.values) {
        lo = s.values->first;
        hi = s.values->second;
      } else {
        lo = s.low_factor * value;
        hi = s.high_factor * value;
        if (lo > hi) std::swap(lo, hi);
      }
      if (!s.values && value == 0.0) {
        warnings.push_back(p.name +
                           " is 0 at the nominal point, so factors on it "
                           "give no sweep; not swept (give values: [low, "
                           "high] to sweep it)");
      } else {
        values = SweepValues(lo, hi, s.points, value);
      }
      const bool diagonal = (p.kind == FitParameterKind::kLinearDamping ||
                             p.kind == FitParameterKind::kQuadraticDamping) &&
                            p.row == p.col;
      if (diagonal && !values.empty() && values.front() < 0.0) {
        Fail(sc, spc.line, key + (s.values ? ".values" : ".range"),
             "the sweep reaches " + Num(values.front()) +
                 ", a negative damping diagonal (the case requires >= 0); "
                 "expected a sweep of values >= 0");
      }
      if (p.kind == FitParameterKind::kTauMax && !values.empty()) {
        if (values.back() > kernel_extent + 1e-9) {
          Fail(sc, spc.line, key + (s.values ? ".values" : ".range"),
               "the sweep reaches tau_max = " + Num(values.back()) +
                   " s but the case's kernel extends to " + Num(kernel_extent) +
                   " s; expected potential.kernel_extent >= " +
                   Num(values.back()) + " in the case, or a smaller range");
        }
      }
    }
    out.parameters.push_back(p);
    out.parameter_units.push_back(ParameterUnit(p));
    nominal.push_back(value);
    sweep_values.push_back(values);
    sources.push_back(spc.start_given ? "start" : "case");
  }

  // statistics
  const std::vector<double> times = OutputTimes(model);
  for (size_t i = 0; i < sc.statistics.size(); ++i) {
    const SensitivityStatisticConfig& c = sc.statistics[i];
    const std::string key =
        "statistics[" + std::to_string(i) + "] ('" + c.name + "')";
    QuantityInfo q;
    if (!ParseQuantity(c.channel, model, &q)) {
      Fail(sc, c.line, key + ".channel",
           "unknown channel '" + c.channel + "' for the case " + case_path +
               "; expected one of " + KnownQuantities(model));
    }
    ResponseStatistic rs;
    rs.name = c.name;
    rs.quantity = q.spec;
    ParseStatisticKind(c.statistic, &rs.kind);
    rs.window_start = c.window ? c.window->first : 0.0;
    rs.window_end = c.window ? c.window->second : duration;
    if (c.window &&
        (rs.window_start >= duration || rs.window_end > duration + 1e-9)) {
      Fail(sc, c.line, key + ".window",
           "the window [" + Num(rs.window_start) + ", " + Num(rs.window_end) +
               "] s is not inside the simulation (0 to " + Num(duration) +
               " s of " + case_path +
               "); expected a window inside it (or a longer "
               "simulation.duration)");
    }
    const size_t samples = WindowSamples(model, rs).size();
    const bool spectral = rs.kind == StatisticKind::kPeakPeriod ||
                          rs.kind == StatisticKind::kPeakValue;
    const size_t needed = spectral ? 8 : 3;
    if (samples < needed) {
      Fail(sc, c.line, key + ".window",
           "holds " + std::to_string(samples) +
               " output samples (simulation.output_step " +
               Num(model.output_every * model.time_step) +
               " s); expected at least " + std::to_string(needed) + " for " +
               c.statistic);
    }
    out.statistics.push_back(rs);
    const std::string unit = q.unit == "deg" ? "rad" : q.unit;
    out.statistic_units.push_back(StatisticUnit(rs.kind, unit));
  }

  if (options.progress) {
    int runs = 0;
    for (const auto& v : sweep_values) runs += static_cast<int>(v.size());
    std::fprintf(
        stderr,
        "sensitivity: %zu parameters, %zu statistics, %.0f s "
        "simulated per run; 1 double run, %zu Jet pass(es), %d "
        "sweep runs\n",
        out.parameters.size(), out.statistics.size(), duration,
        static_cast<size_t>(JetPasses(static_cast<int>(out.parameters.size()))),
        runs);
  }
  SensitivityOptions so;
  so.sweep = sweep;
  so.progress = options.progress;
  so.threads = options.threads;
  so.stop = options.stop;
  so.on_progress = options.on_progress;
  // the output directory before the work (an unusable --out is reported
  // before the runs, not after them)
  MakeDirectories(out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(out_dir, "sensitivity");
  out.result = RunSensitivity(model, out.parameters, nominal, out.statistics,
                              sweep_values, so);
  SensitivityResult& r = out.result;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  r.warnings = warnings;

  // outputs
  const std::filesystem::path dir(out_dir);
  const size_t ns = out.statistics.size(), np = out.parameters.size();

  std::ostringstream csv;
  csv << "statistic,channel,kind,window_start [s],window_end [s],unit,"
         "nominal_statistic,parameter,parameter_unit,nominal_parameter,"
         "derivative,derivative_unit,elasticity [-],rank,sweep_low,"
         "sweep_high,sweep_min,sweep_max,local_slope,nonlinearity [-],"
         "assessment\n";
  for (size_t s = 0; s < ns; ++s) {
    const ResponseStatistic& st = out.statistics[s];
    for (size_t p = 0; p < np; ++p) {
      const bool swept = sweep && !r.sweeps[p].values.empty();
      csv << Csv(st.name) << "," << Csv(sc.statistics[s].channel) << ","
          << StatisticKindName(st.kind) << "," << CsvNumber(st.window_start)
          << "," << CsvNumber(st.window_end) << ","
          << Csv(out.statistic_units[s]) << "," << CsvNumber(r.nominal[s])
          << "," << Csv(out.parameters[p].name) << ","
          << Csv(out.parameter_units[p]) << "," << CsvNumber(nominal[p]) << ","
          << CsvNumber(r.derivative(s, p)) << ","
          << Csv(PerUnit(out.statistic_units[s], out.parameter_units[p])) << ","
          << CsvNumber(r.elasticity(s, p)) << "," << r.rank(s, p) << ","
          << (swept ? CsvNumber(r.sweeps[p].values.front()) : "") << ","
          << (swept ? CsvNumber(r.sweeps[p].values.back()) : "") << ","
          << CsvNumber(r.sweep_min(s, p)) << "," << CsvNumber(r.sweep_max(s, p))
          << "," << CsvNumber(r.local_slope(s, p)) << ","
          << CsvNumber(r.nonlinearity(s, p)) << "," << Csv(r.assessment[s][p])
          << "\n";
    }
  }
  out.csv = (dir / "sensitivity.csv").string();
  WriteFileAtomically(out.csv, csv.str());

  if (sweep) {
    std::ostringstream sw;
    sw << "statistic,unit,parameter,parameter_unit,point,factor [-],"
          "parameter_value,statistic_value\n";
    for (size_t s = 0; s < ns; ++s) {
      for (size_t p = 0; p < np; ++p) {
        const ParameterSweep& ps = r.sweeps[p];
        for (size_t i = 0; i < ps.values.size(); ++i) {
          sw << Csv(out.statistics[s].name) << ","
             << Csv(out.statistic_units[s]) << ","
             << Csv(out.parameters[p].name) << ","
             << Csv(out.parameter_units[p]) << "," << i << ","
             << CsvNumber(ps.factors[i]) << "," << CsvNumber(ps.values[i])
             << "," << CsvNumber(ps.statistic[s][i]) << "\n";
        }
      }
    }
    out.sweeps_csv = (dir / "sweeps.csv").string();
    WriteFileAtomically(out.sweeps_csv, sw.str());
  }

  out.wall_time =
      std::chrono::duration<double>(Clock::now() - start_time).count();
  json::Json parameters_js = json::Json::array();
  for (size_t p = 0; p < np; ++p) {
    const FitParameter& f = out.parameters[p];
    json::Json sweep_js;  // null when not swept
    if (sweep && !r.sweeps[p].values.empty()) {
      sweep_js = {{"values", json::Numbers(r.sweeps[p].values)},
                  {"factors", json::Numbers(r.sweeps[p].factors)},
                  {"nominal_index", r.sweeps[p].nominal_index}};
    }
    parameters_js.push_back({{"name", f.name},
                             {"kind", sc.parameters[p].parameter.kind},
                             {"unit", out.parameter_units[p]},
                             {"nominal", json::Number(nominal[p])},
                             {"nominal_from", sources[p]},
                             {"sweep", std::move(sweep_js)}});
  }
  json::Json statistics_js = json::Json::array();
  for (size_t s = 0; s < ns; ++s) {
    const ResponseStatistic& st = out.statistics[s];
    json::Json ranking = json::Json::array();
    for (size_t k = 0; k < np; ++k) {
      ranking.push_back(out.parameters[r.ranking[s][k]].name);
    }
    json::Json sensitivities = json::Json::array();
    for (size_t p = 0; p < np; ++p) {
      json::Json sweep_js;  // null when not swept
      if (sweep && !r.sweeps[p].values.empty()) {
        sweep_js = {{"statistic", json::Numbers(r.sweeps[p].statistic[s])},
                    {"min", json::Number(r.sweep_min(s, p))},
                    {"max", json::Number(r.sweep_max(s, p))},
                    {"local_slope", json::Number(r.local_slope(s, p))},
                    {"nonlinearity", json::Number(r.nonlinearity(s, p))},
                    {"assessment", r.assessment[s][p]}};
      }
      sensitivities.push_back(
          {{"parameter", out.parameters[p].name},
           {"derivative", json::Number(r.derivative(s, p))},
           {"derivative_unit",
            PerUnit(out.statistic_units[s], out.parameter_units[p])},
           {"elasticity", json::Number(r.elasticity(s, p))},
           {"rank", r.rank(s, p)},
           {"sweep", std::move(sweep_js)}});
    }
    statistics_js.push_back(
        {{"name", st.name},
         {"channel", sc.statistics[s].channel},
         {"statistic", StatisticKindName(st.kind)},
         {"unit", out.statistic_units[s]},
         {"window", json::Json::array({json::Number(st.window_start),
                                       json::Number(st.window_end)})},
         {"samples", WindowSamples(model, st).size()},
         {"nominal", json::Number(r.nominal[s])},
         {"ranking", std::move(ranking)},
         {"sensitivities", std::move(sensitivities)}});
  }
  const json::Json js = {
      {"hydrofit_version", HYDROFIT_VERSION},
      {"case_file", case_path},
      {"overrides", json::Overrides(options.overrides)},
      {"params_file", params_path},
      {"name", sc.name},
      {"derivatives", "automatic"},
      {"jet_passes", r.jet_passes},
      {"double_runs", r.double_runs},
      {"jet_double_mismatch", json::Number(r.jet_double_mismatch)},
      {"simulated_duration_s", json::Number(duration)},
      {"output_step_s", json::Number(model.output_every * model.time_step)},
      {"swept", sweep},
      {"parameters", std::move(parameters_js)},
      {"statistics", std::move(statistics_js)},
      {"warnings", json::Json(r.warnings)},
      {"wall_time_s", json::Number(out.wall_time)}};
  out.json = (dir / "sensitivity.json").string();
  WriteFileAtomically(out.json, json::Dump(js));
  directory_lock.Publish();  // the set is complete
  return out;
}

}  // namespace hydrofit
