// The simulate job and its output files.

#include "hydrofit/simulate.h"

#include <fnmatch.h>

#include <charconv>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "hydrofit/output.h"
#include "hydrofit/parameters.h"
#include "io/json.h"
#include "io/netcdf_series.h"
#include "io/output_json.h"
#include "io/text_util.h"

namespace hydrofit {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
const char* kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const char* kLoadSuffix[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

std::string UtcNow() {
  std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

}  // namespace

std::vector<Channel> TimeSeriesChannels(const Model& model) {
  std::vector<Channel> ch;
  ch.push_back({"time", "s"});
  for (int i = 0; i < 6; ++i) ch.push_back({kDofNames[i], i < 3 ? "m" : "deg"});
  for (int i = 0; i < 6; ++i) {
    ch.push_back({std::string(kDofNames[i]) + "_vel", i < 3 ? "m/s" : "deg/s"});
  }
  for (int i = 0; i < 6; ++i) {
    ch.push_back(
        {std::string(kDofNames[i]) + "_acc", i < 3 ? "m/s^2" : "deg/s^2"});
  }
  ch.push_back({"wave_elevation", "m"});
  for (size_t i = 0; i < model.probes.size(); ++i) {
    ch.push_back({"probe_" + std::to_string(i + 1) + "_elevation", "m"});
  }
  for (const TendonModel& t : model.tendons) {
    ch.push_back({"tendon_" + t.name + "_tension", "N"});
    ch.push_back({"tendon_" + t.name + "_slack", "-"});
  }
  for (int kind : OutputLoadKinds(model)) {
    for (int i = 0; i < 6; ++i) {
      ch.push_back({std::string(LoadKindName(kind)) + "_" + kLoadSuffix[i],
                    i < 3 ? "N" : "N m"});
    }
  }
  for (int i = 0; i < 6; ++i) {
    ch.push_back({std::string("added_mass_") + kDofNames[i],
                  i < 3 ? "kg" : "kg m^2"});
  }
  ch.push_back({"wetted_volume", "m^3"});
  return ch;
}

void ChannelValues(const Model& model, const StepRecord<double>& r,
                   std::vector<double>* values) {
  std::vector<double>& v = *values;
  v.clear();
  const State<double>& y = r.state;
  const Details<double>& d = r.details;
  v.push_back(r.time);
  for (int i = 0; i < 3; ++i) v.push_back(y(kPos + i) - model.cog_g(i));
  for (int i = 0; i < 3; ++i) v.push_back(y(kAngle + i) * kRadToDeg);
  for (int i = 0; i < 3; ++i) v.push_back(y(kVel + i));
  const Eigen::Vector3d rates = EulerRates<double>(
      y.segment<3>(kAngle), y.segment<3>(kOmega));
  for (int i = 0; i < 3; ++i) v.push_back(rates(i) * kRadToDeg);
  for (int i = 0; i < 3; ++i) v.push_back(d.acceleration(i));
  for (int i = 3; i < 6; ++i) v.push_back(d.acceleration(i) * kRadToDeg);
  v.push_back(r.wave_elevation);
  for (double e : r.probe_elevation) v.push_back(e);
  for (size_t i = 0; i < model.tendons.size(); ++i) {
    v.push_back(d.tendon_tension[i]);
    v.push_back(d.tendon_slack[i] ? 1.0 : 0.0);
  }
  for (int kind : OutputLoadKinds(model)) {
    for (int i = 0; i < 6; ++i) v.push_back(d.loads[kind](i));
  }
  for (int i = 0; i < 6; ++i) v.push_back(d.added_mass(i, i));
  v.push_back(d.wetted_volume);
}

std::vector<size_t> SelectChannels(const std::vector<Channel>& channels,
                                   const std::vector<std::string>& patterns,
                                   const std::string& where) {
  std::vector<size_t> out;
  if (patterns.empty()) {
    for (size_t i = 0; i < channels.size(); ++i) out.push_back(i);
    return out;
  }
  std::vector<bool> chosen(channels.size(), false);
  chosen[0] = true;  // time
  for (const std::string& p : patterns) {
    bool any = false;
    for (size_t i = 0; i < channels.size(); ++i) {
      if (fnmatch(p.c_str(), channels[i].name.c_str(), 0) == 0) {
        chosen[i] = true;
        any = true;
      }
    }
    if (!any) {
      std::string list, closest;
      size_t best = std::string::npos;
      for (const Channel& c : channels) {
        list += (list.empty() ? "" : ", ") + c.name;
        const size_t d = io_internal::EditDistance(p, c.name);
        if (d < best) {
          best = d;
          closest = c.name;
        }
      }
      throw InputError(where + ": '" + p +
                       "' matches no channel of this case; expected a "
                       "channel name or a glob (* ? [...]) of: " + list +
                       (best <= 3 ? "; did you mean '" + closest + "'?" : ""));
    }
  }
  for (size_t i = 0; i < channels.size(); ++i) {
    if (chosen[i]) out.push_back(i);
  }
  return out;
}

namespace {

// One row of the chosen columns: values[columns[k]] separated by `sep`,
// by to_chars (the C locale's format, many times faster than a stream's;
// + 0.0: no "-0"), and a newline.
void AppendRow(const std::vector<double>& values,
               const std::vector<size_t>& columns, char sep,
               std::chars_format format, int precision, std::string* line) {
  char num[40];
  for (size_t k = 0; k < columns.size(); ++k) {
    if (k) *line += sep;
    const auto end = std::to_chars(num, num + sizeof(num),
                                   values[columns[k]] + 0.0, format,
                                   precision);
    line->append(num, end.ptr);
  }
  *line += '\n';
}

}  // namespace

std::string OpenFastUnit(const std::string& unit) {
  std::string u = unit;
  for (char& c : u) {
    if (c == ' ') c = '-';
  }
  return u;
}

SimulateResult RunSimulate(const std::string& case_path,
                           const std::string& out_dir,
                           const SimulateOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const std::string started_at = UtcNow();

  const CaseConfig config = ReadCase(case_path, options.overrides);
  const Model model = BuildModel(config);
  const NaturalPeriods& periods = model.natural_periods;
  const Vector6d imbalance = StaticImbalance(model);

  for (const std::string& w : model.warnings) {
    std::fprintf(stderr, "hydrofit simulate: warning: %s\n", w.c_str());
  }
  const std::vector<Channel> channels = TimeSeriesChannels(model);
  // the statistics window (--stats-from), checked before anything is
  // written: it must hold a row
  const double stats_from =
      options.stats_from < 0.0 ? model.ramp_time : options.stats_from;
  {
    const double last_row =
        std::floor(static_cast<double>(model.n_steps) / model.output_every) *
        model.output_every * model.time_step;
    if (stats_from > last_row + 1e-9 * std::max(1.0, last_row)) {
      throw InputError("--stats-from: got " + json::NumberText(stats_from) +
                       " s" +
                       (options.stats_from < 0.0 ? " (the case's ramp_time)"
                                                 : "") +
                       ", expected at most the last output time, " +
                       json::NumberText(last_row) +
                       " s (statistics over no row)");
    }
  }
  // the columns written (--channels), checked before anything is written;
  // every channel's statistics are kept
  const std::vector<size_t> columns =
      SelectChannels(channels, options.channel_patterns, "--channels");
  MakeDirectories(out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(out_dir, "simulate");
  const std::filesystem::path dir(out_dir);
  SimulateResult result;
  result.timeseries_path = (dir / "timeseries.csv").string();
  result.summary_path = (dir / "summary.json").string();
  result.resolved_path = (dir / "case.resolved.yaml").string();

  std::vector<ChannelStats> stats(channels.size());
  AtomicFile csv(result.timeseries_path);
  std::ostream& os = csv.stream();
  for (size_t k = 0; k < columns.size(); ++k) {
    os << (k ? "," : "") << channels[columns[k]].header();
  }
  os << "\n";
  // --openfast: the same columns as OpenFAST's text output
  std::unique_ptr<AtomicFile> out_file;
  if (options.openfast) {
    result.openfast_path = (dir / "timeseries.out").string();
    out_file = std::make_unique<AtomicFile>(result.openfast_path);
    std::ostream& of = out_file->stream();
    of << "\nPredictions were generated on " << started_at
       << " using hydrofit " << HYDROFIT_VERSION
       << " (hydrofit simulate --openfast)\n\nDescription: "
       << (config.name.empty() ? std::string("(no case name)") : config.name)
       << ", from " << case_path << "\n\n";
    for (size_t k = 0; k < columns.size(); ++k) {
      of << (k ? "\t" : "") << (k == 0 ? std::string("Time")
                                       : channels[columns[k]].name);
    }
    of << "\n";
    for (size_t k = 0; k < columns.size(); ++k) {
      of << (k ? "\t" : "") << "(" << OpenFastUnit(channels[columns[k]].unit)
         << ")";
    }
    of << "\n";
  }
  // --netcdf: the same columns as a NetCDF file, written by the library
  // into the atomic file's temporary name
  std::unique_ptr<AtomicFile> nc_file;
  std::unique_ptr<io_internal::NetCdfSeries> nc_series;
  std::vector<double> nc_row(columns.size());
  if (options.netcdf) {
    result.netcdf_path = (dir / "timeseries.nc").string();
    nc_file = std::make_unique<AtomicFile>(result.netcdf_path);
    nc_file->ReleaseStream();
    std::vector<std::string> names, units;
    for (size_t k : columns) {
      names.push_back(channels[k].name);
      units.push_back(channels[k].unit);
    }
    nc_series = std::make_unique<io_internal::NetCdfSeries>(
        nc_file->temporary_path(), names, units,
        std::vector<std::pair<std::string, std::string>>{
            {"title", config.name.empty() ? std::string("hydrofit simulate")
                                          : config.name},
            {"source", std::string("hydrofit ") + HYDROFIT_VERSION +
                           " (hydrofit simulate --netcdf)"},
            {"case_file", case_path},
            {"history", started_at + ": hydrofit simulate"}});
  }
  std::string out_line;

  std::vector<long> slack_samples(model.tendons.size(), 0);
  std::vector<double> first_slack(model.tendons.size(), -1.0);
  std::vector<double> values;
  std::string line;
  auto observer = [&](const StepRecord<double>& r) {
    ChannelValues(model, r, &values);
    // the CSV's %.9g
    line.clear();
    if (r.time >= stats_from - 1e-9 * std::max(1.0, stats_from)) {
      for (size_t i = 0; i < values.size(); ++i) stats[i].Add(values[i]);
    }
    AppendRow(values, columns, ',', std::chars_format::general, 9, &line);
    os.write(line.data(), static_cast<std::streamsize>(line.size()));
    if (nc_series) {
      for (size_t k = 0; k < columns.size(); ++k) {
        nc_row[k] = values[columns[k]];
      }
      nc_series->AddRow(nc_row);
    }
    if (out_file) {
      // OpenFAST's rows: tab-separated, scientific with 9 digits
      out_line.clear();
      AppendRow(values, columns, '\t', std::chars_format::scientific, 8,
                &out_line);
      out_file->stream().write(out_line.data(),
                               static_cast<std::streamsize>(out_line.size()));
    }
    for (size_t i = 0; i < model.tendons.size(); ++i) {
      if (r.details.tendon_slack[i]) {
        if (slack_samples[i]++ == 0) first_slack[i] = r.time;
      }
    }
    ++result.samples;
    if (options.stop != nullptr && options.stop->load() != 0) {
      const int signal = options.stop->load();
      std::ostringstream when;
      when.precision(6);
      when << "at t = " << r.time << " s of " << model.duration << " s";
      throw InterruptedError(
          std::string("interrupted by ") +
              (signal == SIGTERM ? "SIGTERM" : "SIGINT (Ctrl-C)") + " " +
              when.str() +
              "; nothing was written (outputs of an earlier run in the "
              "directory, if any, were left as they were)",
          signal);
    }
  };

  auto last_report = start;
  auto progress = [&](double t) {
    if (!options.progress) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_report).count();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (since < 2.0) return;
    last_report = now;
    const double rate = t / elapsed;
    const double eta = (model.duration - t) / std::max(rate, 1e-12);
    std::fprintf(stderr,
                 "simulate: t = %.1f / %.1f s (%3.0f%%), %.1f simulated s per "
                 "wall s, about %.0f s left\n",
                 t, model.duration, 100.0 * t / model.duration, rate, eta);
  };

  Parameters<double> params = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, params);
  sim.SetThreads(options.threads);
  try {
    sim.Run(observer, progress, 20);
  } catch (const DivergenceError& e) {
    csv.Keep();
    throw DivergenceError(
        std::string(e.what()) + ". The time series up to the divergence is in " +
            csv.partial_path() + "; no other output was written (outputs of an earlier run in the "
            "directory, if any, were left as they were)",
        e.time());
  }
  csv.Commit();
  if (out_file) out_file->Commit();
  if (nc_series) {
    nc_series->Close();
    nc_file->Commit();
  }
  result.wall_time =
      std::chrono::duration<double>(Clock::now() - start).count();

  // summary.json
  json::Json js = {
      {"hydrofit_version", HYDROFIT_VERSION},
      {"case_file", case_path},
      {"overrides", json::Overrides(options.overrides)},
      {"case_name", config.name},
      {"method", model.potential.enabled ? "potential" : "morison"}};
  if (model.potential.enabled) {
    const PotentialModel& pm = model.potential;
    json::Json p = {
        {"database", pm.database},
        {"database_format", pm.database_format},
        {"radiation", pm.radiation == RadiationFormulation::kBodyFrame
                          ? "body_frame"
                          : "small_rotations"},
        {"tau_max_s", json::Number(pm.tau_max)},
        {"taper", "half-cosine from " +
                      json::NumberText((1.0 - pm.taper_fraction) * pm.tau_max) +
                      " s to " + json::NumberText(pm.tau_max) + " s"},
        {"memory", pm.memory == RadiationMemory::kStateSpace ? "state_space"
                                                              : "convolution"}};
    if (pm.memory == RadiationMemory::kStateSpace) {
      const KernelRealization& r = pm.realization;
      p["state_space"] = {{"tolerance", json::Number(r.tolerance)},
                          {"total_order", r.total_order},
                          {"max_error", json::Number(r.max_error)},
                          {"entries", r.entries.size()}};
    }
    p["kernel_dt_s"] = json::Number(pm.kernel_dt);
    p["kernel_extent_s"] = json::Number(pm.kernel_dt * (pm.kernel.size() - 1));
    p["excitation"] = pm.excitation_used;
    p["diffraction_position"] =
        pm.diffraction_follows_body ? "instantaneous" : "mean";
    p["hydrostatics"] = {
        {"source", pm.linear_hydrostatics ? "database" : "members"},
        {"rest_load_at_reference", json::Numbers(pm.hydrostatic_rest_load)},
        {"members_stiffness_at_reference",
         json::Matrix(pm.members_hydrostatic_stiffness)},
        {"database_stiffness_at_reference",
         pm.has_database_hydrostatics
             ? json::Matrix(pm.database_hydrostatic_stiffness)
             : json::Json()}};
    p["kernel_decay_at_tau_max"] = json::Numbers(pm.kernel_decay);
    p["passivity"] = PassivityJson(pm.passivity);
    p["froude_krylov_share"] = json::Numbers(pm.froude_krylov_share);
    p["coefficients"] = pm.constant_coefficients ? "constant" : "database";
    if (pm.constant_coefficients) {
      p["constant_frequency_rad_s"] = json::Number(pm.constant_omega);
      p["radiation_damping"] = json::Matrix(pm.radiation_damping);
    }
    Matrix6d scaled = pm.added_mass_infinite;
    const Vector6d& s = model.config.potential.added_mass_scale;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) scaled(i, j) *= std::sqrt(s(i) * s(j));
    }
    p["added_mass_infinite_used"] = json::Matrix(scaled);
    p["added_mass_infinite_ogilvie"] =
        json::Matrix(pm.added_mass_infinite_ogilvie);
    p["added_mass_infinite_database"] =
        pm.has_database_added_mass_infinite
            ? json::Matrix(pm.added_mass_infinite_database)
            : json::Json();
    p["notes"] = pm.notes;
    js["potential"] = std::move(p);
  }
  js["started_at"] = started_at;
  js["wall_time_s"] = json::Number(result.wall_time);
  js["simulated_s_per_wall_s"] =
      json::Number(model.n_steps * model.time_step / result.wall_time);
  js["duration_s"] = json::Number(model.n_steps * model.time_step);
  js["time_step_s"] = json::Number(model.time_step);
  js["output_step_s"] = json::Number(model.time_step * model.output_every);
  js["steps"] = model.n_steps;
  js["samples"] = result.samples;
  js["statistics_from_s"] = json::Number(stats_from);
  js["members"] = model.members.size();
  int n_elements = 0;
  for (const MemberModel& m : model.members) n_elements += m.n_elements;
  js["elements"] = n_elements;
  json::Json waves = {
      {"type", WaveTypeName(config.waves.type)},
      {"components", model.linear_waves->components().size()},
      {"stretching", StretchingName(config.waves.stretching)}};
  if (model.irregular_sea) {
    const IrregularSeaInfo& info = model.irregular_info;
    waves["omega_min_rad_s"] = json::Number(info.omega_min);
    waves["omega_max_rad_s"] = json::Number(info.omega_max);
    waves["delta_omega_rad_s"] = json::Number(info.delta_omega);
    waves["repetition_period_s"] = json::Number(info.repetition_period);
    waves["variance_target_m2"] = json::Number(info.variance_target);
    waves["variance_discrete_m2"] = json::Number(info.variance_discrete);
  }
  if (model.measured_sea) {
    const MeasuredElevationInfo& info = model.measured_info;
    waves["record"] = config.waves.record;
    waves["time_origin_s"] = json::Number(model.measured_time_origin);
    waves["samples"] = info.samples;
    waves["time_step_s"] = json::Number(info.time_step);
    waves["window_s"] = json::Number(info.window);
    waves["delta_omega_rad_s"] = json::Number(info.delta_omega);
    waves["omega_max_rad_s"] = json::Number(info.omega_max);
    waves["mean_removed_m"] = json::Number(info.mean_removed);
    waves["variance_record_m2"] = json::Number(info.variance_record);
    waves["variance_retained_m2"] = json::Number(info.variance_retained);
    waves["probe_rms_error"] = json::Number(info.probe_rms_error);
    if (model.measured_check_rms_error >= 0.0) {
      waves["check_probe_rms_error"] =
          json::Number(model.measured_check_rms_error);
      waves["check_excluded_s"] = json::Number(model.measured_check_excluded);
    }
  }
  js["waves"] = std::move(waves);
  js["kinematics"] = KinematicsJson(model);
  js["static_imbalance_at_rest"] = json::Numbers(imbalance);
  json::Json uncoupled = json::Json::object();
  for (int i = 0; i < 6; ++i) {
    uncoupled[kDofNames[i]] = json::Number(periods.uncoupled(i));
  }
  json::Json natural = {{"uncoupled", std::move(uncoupled)},
                        {"coupled", json::Numbers(periods.coupled)}};
  if (periods.frequency_dependent) {
    json::Json uncoupled_fd = json::Json::object();
    for (int i = 0; i < 6; ++i) {
      uncoupled_fd[kDofNames[i]] =
          json::Number(periods.uncoupled_frequency_dependent(i));
    }
    natural["uncoupled_frequency_dependent"] = std::move(uncoupled_fd);
    natural["coupled_frequency_dependent"] =
        json::Numbers(periods.coupled_frequency_dependent);
  }
  js["natural_periods_s"] = std::move(natural);
  js["warnings"] = model.warnings;
  json::Json tendons = json::Json::array();
  for (size_t i = 0; i < model.tendons.size(); ++i) {
    const TendonModel& t = model.tendons[i];
    tendons.push_back(
        {{"name", t.name},
         {"pretension_N", json::Number(t.pretension)},
         {"pretension_auto", model.pretension_auto},
         {"stiffness_N_m", json::Number(t.stiffness)},
         {"slack_samples", slack_samples[i]},
         {"first_slack_time_s",
          first_slack[i] >= 0 ? json::Number(first_slack[i]) : json::Json()}});
  }
  js["tendons"] = std::move(tendons);
  // the columns of timeseries.csv (all, or those --channels chose)
  json::Json timeseries_columns = json::Json::array();
  for (size_t k : columns) timeseries_columns.push_back(channels[k].name);
  js["timeseries_columns"] = std::move(timeseries_columns);
  json::Json channel_stats = json::Json::object();
  for (size_t i = 0; i < channels.size(); ++i) {
    const ChannelStats& s = stats[i];
    channel_stats[channels[i].name] = {{"unit", channels[i].unit},
                                       {"mean", json::Number(s.mean())},
                                       {"std", json::Number(s.std())},
                                       {"min", json::Number(s.min)},
                                       {"max", json::Number(s.max)}};
  }
  js["channels"] = std::move(channel_stats);

  WriteFileAtomically(result.resolved_path, WriteCaseYaml(config));
  WriteFileAtomically(result.summary_path, json::Dump(js));
  directory_lock.Publish();  // the set is complete
  return result;
}

}  // namespace hydrofit
