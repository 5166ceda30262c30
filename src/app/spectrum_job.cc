// The spectrum job: a record's channels through the signal-analysis module
// into DIR/spectrum.csv, DIR/spectrum.json and DIR/rao.csv.

#include "hydrofit/spectrum_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/output.h"
#include "io/json.h"
#include "util/format.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kCoherent = 0.9;  // coherence above which an RAO is trusted

using util::Num;

// A CSV field: %.10g (independent of the C locale, no "-0"), "nan" when
// not finite.
std::string Field(double x) {
  return std::isfinite(x) ? json::NumberText(x) : "nan";
}

// A unit as a factor of a product: "m" stays, "m/s" becomes "(m/s)".
std::string Factor(const std::string& u) {
  if (u.find_first_of(" /^*-") == std::string::npos) return u;
  return "(" + u + ")";
}

bool Dimensionless(const std::string& u) { return u.empty() || u == "-"; }

// The unit of the density of a channel in unit u: u^2 s/rad.
std::string DensityUnit(const std::string& u) {
  if (Dimensionless(u)) return "s/rad";
  return Factor(u) + "^2 s/rad";
}

// The unit of an RAO of x [ux] per eta [ue]: "ux/ue" ("m/m", "deg/m",
// "(m/s)/m"), "-" when both are dimensionless.
std::string RaoUnit(const std::string& ux, const std::string& ue) {
  if (Dimensionless(ux) && Dimensionless(ue)) return "-";
  if (Dimensionless(ue)) return ux;
  if (Dimensionless(ux)) return "1/" + Factor(ue);
  return Factor(ux) + "/" + Factor(ue);
}

std::string List(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

int ColumnIndex(const RecordTable& table, const std::string& name) {
  for (size_t i = 0; i < table.names.size(); ++i) {
    if (table.names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// Runs f; an InputError from the signal module gets the file (and what was
// being done) in front of its message.
template <typename F>
auto WithContext(const std::string& context, F f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(context + ": " + e.what());
  }
}

json::Json StatisticsJson(const signal::SignalStatistics& s) {
  return {{"samples", s.samples},
          {"mean", json::Number(s.mean)},
          {"std", json::Number(s.std)},
          {"min", json::Number(s.min)},
          {"max", json::Number(s.max)},
          {"time_of_min_s", json::Number(s.time_of_min)},
          {"time_of_max_s", json::Number(s.time_of_max)},
          {"up_crossings", s.up_crossings},
          {"zero_crossing_period_s", json::Number(s.zero_crossing_period)},
          {"waves", s.waves},
          {"max_wave_height", json::Number(s.max_wave_height)},
          {"significant_double_amplitude",
           json::Number(s.significant_double_amplitude)}};
}

json::Json MomentsJson(const signal::SpectralMoments& m, double variance) {
  return {{"m0", json::Number(m.m0)},
          {"m1", json::Number(m.m1)},
          {"m2", json::Number(m.m2)},
          {"m4", json::Number(m.m4)},
          {"hs", json::Number(m.hs)},
          {"tp_s", json::Number(m.tp)},
          {"omega_peak_rad_s", json::Number(m.omega_peak)},
          {"omega_peak_bin_rad_s", json::Number(m.omega_peak_bin)},
          {"tz_s", json::Number(m.tz)},
          {"tm01_s", json::Number(m.tm01)},
          {"bandwidth", json::Number(m.bandwidth)},
          {"m0_over_variance",
           json::Number(variance > 0.0 ? m.m0 / variance : std::nan(""))}};
}

}  // namespace

SpectrumJobResult RunSpectrumJob(const std::string& record_path,
                                 const std::string& out_dir,
                                 const SpectrumJobOptions& options) {
  const RecordTable table = ReadRecordCsv(record_path);
  const std::string& file = record_path;

  // the time column and the channels
  const int tcol = ColumnIndex(table, options.time_column);
  if (tcol < 0) {
    throw InputError(file + ": time column: no column '" + options.time_column +
                     "'; expected one of " + List(table.names) +
                     " (name another with --time-column NAME)");
  }
  std::vector<std::string> names = options.channels;
  if (names.empty()) {
    for (size_t i = 0; i < table.names.size(); ++i) {
      if (static_cast<int>(i) != tcol) names.push_back(table.names[i]);
    }
    if (names.empty()) {
      throw InputError(file +
                       ": no channels: the record has only the time "
                       "column '" +
                       options.time_column +
                       "'; expected at least one more column");
    }
  }
  std::vector<int> cols;
  for (size_t i = 0; i < names.size(); ++i) {
    const int c = ColumnIndex(table, names[i]);
    if (c < 0) {
      throw InputError(file + ": --channels: no column '" + names[i] +
                       "'; expected one of " + List(table.names));
    }
    if (c == tcol) {
      throw InputError(file + ": --channels: '" + names[i] +
                       "' is the time column; expected a channel");
    }
    if (std::find(cols.begin(), cols.end(), c) != cols.end()) {
      throw InputError(file + ": --channels: '" + names[i] +
                       "' is named twice; expected each channel once");
    }
    cols.push_back(c);
  }
  std::vector<std::string> channels;  // every column but time, for messages
  for (size_t i = 0; i < table.names.size(); ++i) {
    if (static_cast<int>(i) != tcol) channels.push_back(table.names[i]);
  }
  int input = -1;  // index into cols of the RAO input
  if (!options.rao_input.empty()) {
    const int c = ColumnIndex(table, options.rao_input);
    if (c < 0 || c == tcol) {
      throw InputError(
          file + ": --rao-input: " +
          (c < 0 ? "no column '" + options.rao_input + "'"
                 : "'" + options.rao_input + "' is the time column") +
          "; expected one of the channels " + List(channels));
    }
    const auto it = std::find(cols.begin(), cols.end(), c);
    if (it == cols.end()) {
      cols.push_back(c);
      names.push_back(options.rao_input);
    }
    input =
        static_cast<int>(std::find(cols.begin(), cols.end(), c) - cols.begin());
  }

  // the window [from, to]
  const std::vector<double>& t_all = table.columns[tcol];
  const double eps = 1e-9 * std::max(1.0, std::abs(t_all.back()));
  const double from = options.from.value_or(t_all.front());
  const double to = options.to.value_or(t_all.back());
  if (options.from && options.to && !(to > from)) {
    throw InputError(file + ": --from " + Num(from) + " s, --to " + Num(to) +
                     " s: expected --to after --from");
  }
  size_t i0 = 0, i1 = t_all.size();
  while (i0 < t_all.size() && t_all[i0] < from - eps) ++i0;
  while (i1 > i0 && t_all[i1 - 1] > to + eps) --i1;
  if (i1 - i0 < 4) {
    throw InputError(file + ": window " + Num(from) + " s to " + Num(to) +
                     " s: " + std::to_string(i1 - i0) +
                     " samples in it; expected at least 4 (the record's "
                     "times run from " +
                     Num(t_all.front()) + " s to " + Num(t_all.back()) + " s)");
  }
  std::vector<double> time(t_all.begin() + i0, t_all.begin() + i1);
  std::vector<std::vector<double>> x(cols.size());
  std::vector<std::string> units(cols.size());
  for (size_t c = 0; c < cols.size(); ++c) {
    const std::vector<double>& all = table.columns[cols[c]];
    const double to_unit = 1.0 / table.si_factor[cols[c]];
    x[c].reserve(time.size());
    for (size_t i = i0; i < i1; ++i) {
      x[c].push_back(all[i] * to_unit);
      // the spectra square the values: a finite 1e308 wrote rows of nan
      if (std::abs(x[c].back()) > 1e150) {
        throw InputError(file + ": column '" + table.names[cols[c]] +
                         "', t = " + Num(t_all[i]) + " s: " +
                         Num(x[c].back()) + " is too large to square; "
                         "expected the values of a physical record (check "
                         "its units)");
      }
    }
    units[c] = table.units[cols[c]];
  }

  // uniform sampling
  SpectrumJobResult result;
  const std::string time_what = file + ": column '" + options.time_column + "'";
  double dt = 0.0;
  try {
    dt = signal::UniformTimeStep(time, options.uniform_tolerance, time_what);
  } catch (const InputError&) {
    if (!options.resample) throw;
    signal::UniformRecord r = signal::ResampleLinear(time, x, 0.0, time_what);
    time = std::move(r.time);
    x = std::move(r.channels);
    dt = r.dt;
    result.resampled = true;
  }

  // the analysis
  const std::string window_what =
      file + " (" + Num(time.front()) + " s to " + Num(time.back()) + " s)";
  const int segment_samples = WithContext(window_what, [&] {
    return signal::SegmentSamples(options.welch, time.size(), dt);
  });
  if (options.progress) {
    std::fprintf(stderr,
                 "hydrofit spectrum: %zu samples at %g s, %zu channel(s), "
                 "segments of %d samples (%g s)%s\n",
                 time.size(), dt, cols.size(), segment_samples,
                 segment_samples * dt,
                 result.resampled ? ", resampled to a uniform step" : "");
  }
  // the output directory before the work (the inputs are checked)
  MakeDirectories(out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(out_dir, "spectrum");
  std::vector<signal::PowerSpectrum> psd(cols.size());
  for (size_t c = 0; c < cols.size(); ++c) {
    const std::string what = file + ": column '" + names[c] + "'";
    psd[c] = WithContext(
        what, [&] { return signal::WelchPsd(x[c], dt, options.welch); });
    result.moments.push_back(signal::ComputeSpectralMoments(psd[c]));
    result.statistics.push_back(signal::ComputeStatistics(time, x[c]));
  }
  std::vector<signal::TransferFunction> rao(cols.size());
  if (input >= 0) {
    if (!(result.statistics[input].std > 0.0)) {
      throw InputError(file + ": --rao-input: column '" + names[input] +
                       "' is constant (" + Num(result.statistics[input].mean) +
                       ") over the window; expected a varying input");
    }
    for (size_t c = 0; c < cols.size(); ++c) {
      if (static_cast<int>(c) == input) continue;
      rao[c] =
          signal::EstimateTransferFunction(x[input], x[c], dt, options.welch);
    }
  }

  // the files
  const signal::WelchInfo& info = psd[0].info;
  const std::vector<double>& omega = psd[0].omega;
  {
    std::ostringstream csv;
    csv << "omega [rad/s],frequency [Hz]";
    for (size_t c = 0; c < cols.size(); ++c) {
      csv << ",S_" << names[c] << " [" << DensityUnit(units[c]) << "]";
    }
    csv << "\n";
    for (size_t k = 0; k < omega.size(); ++k) {
      csv << Field(omega[k]) << "," << Field(omega[k] / (2.0 * kPi));
      for (size_t c = 0; c < cols.size(); ++c) {
        csv << "," << Field(psd[c].density[k]);
      }
      csv << "\n";
    }
    result.spectrum_csv = (fs::path(out_dir) / "spectrum.csv").string();
    WriteFileAtomically(result.spectrum_csv, csv.str());
  }
  if (input >= 0) {
    std::ostringstream csv;
    csv << "omega [rad/s],frequency [Hz]";
    for (size_t c = 0; c < cols.size(); ++c) {
      if (static_cast<int>(c) == input) continue;
      csv << ",rao_" << names[c] << " [" << RaoUnit(units[c], units[input])
          << "],phase_" << names[c] << " [deg],coherence_" << names[c]
          << " [-]";
    }
    csv << "\n";
    for (size_t k = 0; k < omega.size(); ++k) {
      csv << Field(omega[k]) << "," << Field(omega[k] / (2.0 * kPi));
      for (size_t c = 0; c < cols.size(); ++c) {
        if (static_cast<int>(c) == input) continue;
        csv << "," << Field(rao[c].amplitude[k]) << ","
            << Field(rao[c].phase[k] * 180.0 / kPi) << ","
            << Field(rao[c].coherence[k]);
      }
      csv << "\n";
    }
    result.rao_csv = (fs::path(out_dir) / "rao.csv").string();
    WriteFileAtomically(result.rao_csv, csv.str());
  }
  {
    json::Json channels_js = json::Json::object();
    for (size_t c = 0; c < cols.size(); ++c) {
      const double sd = result.statistics[c].std;
      channels_js[names[c]] = {
          {"unit", units[c]},
          {"spectrum_column",
           "S_" + names[c] + " [" + DensityUnit(units[c]) + "]"},
          {"statistics", StatisticsJson(result.statistics[c])},
          {"spectrum", MomentsJson(result.moments[c], sd * sd)}};
    }
    json::Json js = {
        {"hydrofit_version", HYDROFIT_VERSION},
        {"record", record_path},
        {"time_column", options.time_column},
        {"window_s", json::Json::array({json::Number(time.front()),
                                        json::Number(time.back())})},
        {"samples", time.size()},
        {"time_step_s", json::Number(dt)},
        {"resampled", result.resampled},
        {"density", "one-sided, per rad/s: S(f) [per Hz] = 2 pi S(omega)"},
        {"welch",
         {{"window", signal::WindowName(info.window)},
          {"detrend", signal::DetrendName(info.detrend)},
          {"segment_samples", info.segment_samples},
          {"segment_s", json::Number(info.segment_duration)},
          {"overlap", json::Number(info.overlap)},
          {"step_samples", info.step_samples},
          {"segments", info.segments},
          {"samples_used", info.samples_used},
          {"delta_omega_rad_s", json::Number(info.delta_omega)},
          {"delta_frequency_hz", json::Number(info.delta_omega / (2.0 * kPi))},
          {"noise_bandwidth_rad_s", json::Number(info.noise_bandwidth)}}},
        {"channels", std::move(channels_js)}};
    if (input >= 0) {
      json::Json rao_channels = json::Json::object();
      for (size_t c = 0; c < cols.size(); ++c) {
        if (static_cast<int>(c) == input) continue;
        const signal::TransferFunction& t = rao[c];
        int coherent = 0;
        double peak = std::nan(""), omega_peak = std::nan(""),
               phase_peak = std::nan("");
        for (size_t k = 1; k < t.omega.size(); ++k) {
          if (!(t.coherence[k] > kCoherent)) continue;
          ++coherent;
          if (!(t.amplitude[k] <= peak)) {  // also the first (peak is NaN)
            peak = t.amplitude[k];
            omega_peak = t.omega[k];
            phase_peak = t.phase[k] * 180.0 / kPi;
          }
        }
        rao_channels[names[c]] = {
            {"unit", RaoUnit(units[c], units[input])},
            {"coherent_bins", coherent},
            {"peak_amplitude", json::Number(peak)},
            {"omega_at_peak_rad_s", json::Number(omega_peak)},
            {"phase_at_peak_deg", json::Number(phase_peak)}};
      }
      js["rao"] = {{"input", names[input]},
                   {"input_unit", units[input]},
                   {"coherence_threshold", json::Number(kCoherent)},
                   {"channels", std::move(rao_channels)}};
    }
    result.spectrum_json = (fs::path(out_dir) / "spectrum.json").string();
    WriteFileAtomically(result.spectrum_json, json::Dump(js));
  }

  result.channels = names;
  result.units = units;
  result.samples = time.size();
  result.dt = dt;
  result.welch = info;
  directory_lock.Publish();  // the set is complete
  return result;
}

}  // namespace hydrofit
