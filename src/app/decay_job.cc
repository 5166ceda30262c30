// The decay job (include/hydrofit/decay_job.h).

#include "hydrofit/decay_job.h"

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

const char* const kDofs[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

using util::Num;

std::string Csv(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", x);
  return buf;
}

int DofIndex(const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (name == kDofs[i]) return i;
  }
  return -1;
}

// The SI unit of a record column: m for lengths, rad for angles, else the
// unit as written when it is already SI, or "SI".
std::string SiUnit(const std::string& unit, double factor) {
  if (unit == "m" || unit == "mm" || unit == "cm" || unit == "km") return "m";
  if (unit == "deg" || unit == "rad") return "rad";
  if (unit.empty()) return "";
  return factor == 1.0 ? unit : "SI";
}

json::Json JsonOpt(const std::optional<double>& x) {
  return x ? json::Number(*x) : json::Json();
}

}  // namespace

DecayJobResult RunDecayJob(const std::string& record_path,
                           const std::string& out_dir,
                           const DecayJobOptions& options) {
  if (options.channel.empty()) {
    throw InputError("decay: no channel given; expected --channel NAME, a "
                     "column of " + record_path);
  }
  const RecordTable table = ReadRecordCsv(record_path);
  auto column = [&](const std::string& name, const char* what) {
    for (size_t i = 0; i < table.names.size(); ++i) {
      if (table.names[i] == name) return i;
    }
    std::string known;
    for (const std::string& n : table.names) {
      known += (known.empty() ? "" : ", ") + n;
    }
    throw InputError(table.source + ": no " + what + " column '" + name +
                     "'; expected one of " + known);
  };
  const size_t it = column(options.time_column, "time");
  const size_t ic = column(options.channel, "channel");
  const std::string& record_unit = table.units[ic];
  const double factor = table.si_factor[ic];

  DecayJobResult out;
  out.unit = SiUnit(record_unit, factor);
  out.dof = options.dof.empty() && DofIndex(options.channel) >= 0
                ? options.channel
                : options.dof;
  int dof = -1;
  if (!out.dof.empty()) {
    dof = DofIndex(out.dof);
    if (dof < 0) {
      throw InputError("decay: --dof: unknown degree of freedom; got '" +
                       out.dof +
                       "', expected surge, sway, heave, roll, pitch or yaw");
    }
    const bool rotation = dof >= 3;
    const std::string expected = rotation ? "rad" : "m";
    if (out.unit.empty()) {
      out.unit = expected;
    } else if (out.unit != expected) {
      throw InputError(table.source + ": column '" + options.channel +
                       "' is in '" + record_unit + "', but degree of freedom " +
                       out.dof + " is " +
                       (rotation ? "a rotation" : "a translation") +
                       "; expected a column in " +
                       (rotation ? "deg or rad" : "m (or mm, cm, km)") +
                       " or another --dof");
    }
  }
  const bool rotation = out.unit == "rad";

  DecayOptions o;
  o.t_start = options.t_start;
  o.t_end = options.t_end;
  o.basis = options.basis;
  o.source = table.source + " column '" + options.channel + "'";
  if (options.equilibrium) o.equilibrium = *options.equilibrium * factor;
  if (options.min_amplitude) {
    if (!(*options.min_amplitude >= 0.0)) {
      throw InputError("decay: --min-amplitude: must be >= 0; got " +
                       Num(*options.min_amplitude) + ", expected an amplitude "
                       "in the channel's unit '" + record_unit + "'");
    }
    o.min_amplitude = *options.min_amplitude * factor;
  }
  if (options.added_mass && !options.mass) {
    throw InputError("decay: --added-mass " + Num(*options.added_mass) +
                     " given without --mass; expected --mass M as well "
                     "(m = M + A), or the total as --mass");
  }
  if (options.added_mass && !(*options.added_mass >= 0.0)) {
    throw InputError("decay: --added-mass: must be >= 0; got " +
                     Num(*options.added_mass) + ", expected A >= 0");
  }
  if (options.mass) o.mass = *options.mass + options.added_mass.value_or(0.0);
  o.stiffness = options.stiffness;
  const std::vector<double>& t = table.columns[it];
  const std::vector<double>& x = table.columns[ic];
  out.decay = AnalyseDecay(t, x, o);
  const DecayResult& r = out.decay;

  const std::string u = out.unit.empty() ? "SI" : out.unit;
  const std::string b1_unit = rotation ? "N m s/rad" : "N s/m";
  const std::string b2_unit = rotation ? "N m s^2/rad^2" : "N s^2/m^2";
  const std::string mass_unit = rotation ? "kg m^2" : "kg";
  const std::string stiffness_unit = rotation ? "N m/rad" : "N/m";

  MakeDirectories(out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(out_dir, "decay");
  const fs::path dir(out_dir);
  out.cycles_csv = (dir / "decay_cycles.csv").string();
  out.summary_json = (dir / "decay.json").string();

  // decay_cycles.csv
  {
    std::ostringstream cs;
    cs << "# hydrofit decay " << record_path << " --channel "
       << options.channel << " (" << DecrementBasisName(r.basis)
       << " decrements; amplitudes about the equilibrium " << Csv(r.equilibrium)
       << " " << u << ")\n";
    cs << "cycle [-],time [s],amplitude [" << u << "],amplitude_first [" << u
       << "],amplitude_second [" << u
       << "],time_first [s],time_second [s],period_crossings [s],"
          "period_extrema [s],log_decrement [-],damping_ratio [-],"
          "natural_period [s],pq_residual [-]\n";
    for (size_t k = 0; k < r.cycles.size(); ++k) {
      const DecayCycle& c = r.cycles[k];
      cs << k << ',' << Csv(c.time) << ',' << Csv(c.amplitude) << ','
         << Csv(c.amplitude_first) << ',' << Csv(c.amplitude_second) << ','
         << Csv(r.extrema[c.first].time) << ','
         << Csv(r.extrema[c.second].time) << ',' << Csv(c.period_crossings)
         << ',' << Csv(c.period_extrema) << ',' << Csv(c.log_decrement) << ','
         << Csv(c.damping_ratio) << ',' << Csv(c.natural_period) << ','
         << Csv(c.pq_residual) << '\n';
    }
    WriteFileAtomically(out.cycles_csv, cs.str());
  }

  // fit_seed.yaml
  std::vector<std::string> notes;
  if (r.has_dimensional && dof >= 0) {
    out.fit_seed = (dir / "fit_seed.yaml").string();
    std::ostringstream ys;
    const std::string d = kDofs[dof];
    ys << "# Fit seed from hydrofit decay: record " << record_path
       << ", channel " << options.channel << ", degree of freedom " << d
       << ".\n"
       << "# p = " << Num(r.p) << " +- " << Num(r.p_std_error) << ", q = "
       << Num(r.q) << " +- " << Num(r.q_std_error) << " 1/" << u
       << ", m = M + A = " << Num(r.mass) << " " << mass_unit
       << (r.mass_from_stiffness ? " (from the stiffness and the period)" : "")
       << ", natural period " << Num(r.natural_period) << " s.\n"
       << "# The total damping of the decay: if the case already models part "
          "of it\n# (members' drag, radiation), the extra damping to fit is "
          "smaller. Paste the\n# entries under the parameters: of a fit file "
          "(docs/decay.md).\n"
       << "parameters:\n";
    auto entry = [&](const char* kind, double value, double se,
                     const std::string& unit) {
      ys << "  - kind: " << kind << "\n    dofs: [" << d << ", " << d
         << "]\n    start: " << Num(std::max(value, 0.0)) << "    # " << unit
         << ", +- " << Num(se);
      if (value < 0.0) {
        ys << "; the estimate " << Num(value)
           << " is negative, so 0 (the lower bound)";
        notes.push_back(std::string(kind) + " estimate " + Num(value) +
                        " < 0 written to fit_seed.yaml as start 0");
      }
      ys << "\n";
    };
    entry("linear_damping", r.b1, r.b1_std_error, b1_unit);
    entry("quadratic_damping", r.b2, r.b2_std_error, b2_unit);
    WriteFileAtomically(out.fit_seed, ys.str());
  } else if (!r.has_dimensional) {
    notes.push_back("no fit_seed.yaml: B1 and B2 need --mass (and "
                    "--added-mass) or --stiffness");
  } else {
    notes.push_back("no fit_seed.yaml: the degree of freedom is unknown "
                    "(channel '" + options.channel + "'); give --dof");
  }

  // decay.json
  double x_min = r.cycles.front().amplitude, x_max = x_min;
  for (const DecayCycle& c : r.cycles) {
    x_min = std::min(x_min, c.amplitude);
    x_max = std::max(x_max, c.amplitude);
  }
  json::Json js = {
      {"hydrofit_version", HYDROFIT_VERSION},
      {"record_file", record_path},
      {"channel", options.channel},
      {"record_unit", record_unit},
      {"unit", u},
      {"dof", out.dof.empty() ? json::Json() : json::Json(out.dof)},
      {"settings",
       {{"time_column", options.time_column},
        {"from_s", JsonOpt(options.t_start)},
        {"to_s", JsonOpt(options.t_end)},
        {"equilibrium", JsonOpt(o.equilibrium)},
        {"min_amplitude", options.min_amplitude ? json::Number(o.min_amplitude)
                                                : json::Json()},
        {"tail_fraction", json::Number(o.tail_fraction)},
        {"basis", DecrementBasisName(r.basis)},
        {"peak_fit_fraction", json::Number(o.peak_fit_fraction)},
        {"weighted_fit", o.weighted_fit},
        {"mass", JsonOpt(options.mass)},
        {"added_mass", JsonOpt(options.added_mass)},
        {"stiffness", JsonOpt(options.stiffness)}}},
      {"window_s", json::Json::array({json::Number(r.window_start),
                                      json::Number(r.window_end)})},
      {"samples", r.samples},
      {"equilibrium", json::Number(r.equilibrium)},
      {"equilibrium_method", r.equilibrium_method},
      {"noise_std", json::Number(r.noise_std)},
      {"amplitude_threshold", json::Number(r.amplitude_threshold)},
      {"hysteresis", json::Number(r.hysteresis)},
      {"extrema_found", r.extrema.size()},
      {"extrema_used", r.extrema_used},
      {"extrema_below_threshold", r.extrema_below_threshold},
      {"cycles_used", r.cycles.size()},
      {"damped_period_s",
       {{"mean", json::Number(r.damped_period)},
        {"std", json::Number(r.damped_period_std)}}},
      {"damped_period_extrema_s",
       {{"mean", json::Number(r.damped_period_extrema)},
        {"std", json::Number(r.damped_period_extrema_std)}}},
      {"natural_period_s", json::Number(r.natural_period)},
      {"natural_frequency_rad_s",
       json::Number(2.0 * 3.14159265358979323846 / r.natural_period)},
      {"damping_ratio_mean", json::Number(r.damping_ratio_mean)},
      {"pq",
       {{"p", json::Number(r.p)},
        {"p_std_error", json::Number(r.p_std_error)},
        {"q", json::Number(r.q)},
        {"q_std_error", json::Number(r.q_std_error)},
        {"q_unit", "1/" + u},
        {"rms_residual", json::Number(r.pq_rms_residual)},
        {"amplitude_min", json::Number(x_min)},
        {"amplitude_max", json::Number(x_max)}}}};
  json::Json dimensional;  // null without the mass or stiffness
  if (r.has_dimensional) {
    dimensional = {
        {"mass", json::Number(r.mass)},
        {"mass_unit", mass_unit},
        {"mass_from_stiffness", r.mass_from_stiffness},
        {"stiffness", JsonOpt(options.stiffness)},
        {"stiffness_unit", stiffness_unit},
        {"model_natural_period_s", r.model_natural_period > 0.0
                                       ? json::Number(r.model_natural_period)
                                       : json::Json()},
        {"b1", json::Number(r.b1)},
        {"b1_std_error", json::Number(r.b1_std_error)},
        {"b1_unit", b1_unit},
        {"b2", json::Number(r.b2)},
        {"b2_std_error", json::Number(r.b2_std_error)},
        {"b2_unit", b2_unit}};
  }
  js["dimensional"] = dimensional;
  js["fit_seed"] =
      out.fit_seed.empty() ? json::Json() : json::Json(out.fit_seed);
  js["notes"] = notes;
  js["warnings"] = r.warnings;
  WriteFileAtomically(out.summary_json, json::Dump(js));
  directory_lock.Publish();  // the set is complete
  return out;
}

}  // namespace hydrofit
