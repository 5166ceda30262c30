// `hydrofit decay RECORD --channel NAME --out DIR`: free-decay analysis of
// one channel of a record (include/hydrofit/decay_job.h, docs/decay.md).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/decay_job.h"

namespace {

const char kDecayHelp[] =
    "usage: hydrofit decay RECORD --channel NAME --out DIR [options]\n"
    "\n"
    "Free-decay analysis of one channel of a record file (a measured record,\n"
    "'hydrofit record' output, or DIR/timeseries.csv of 'hydrofit simulate'):\n"
    "crossings of the equilibrium, one extremum per half cycle (refined by a\n"
    "least-squares parabola), period and logarithmic decrement per cycle,\n"
    "damping ratio zeta = delta / sqrt(4 pi^2 + delta^2), and the p-q fit\n"
    "zeta = p + q X of the equivalent linearisation of\n"
    "(M + A) x'' + B1 x' + B2 x'|x'| + C x = 0. With a mass (or a stiffness)\n"
    "also B1 = 2 m w_n p and B2 = 3 pi m w_n q / (4 w_d).\n"
    "\n"
    "arguments:\n"
    "  RECORD              record file, header 'name [unit]' (docs/decay.md)\n"
    "  --channel NAME      the column analysed (e.g. heave, pitch)\n"
    "  --out DIR           output directory (created if missing)\n"
    "  --from T0, --to T1  window [s] (default: the whole record)\n"
    "  --mass KG           M [kg; kg m^2 for roll, pitch, yaw], or M + A\n"
    "  --added-mass KG     A [same unit]; m = M + A (needs --mass)\n"
    "  --stiffness N/M     C [N/m; N m/rad]: without --mass gives m = C / w_n^2\n"
    "                      from the measured period; with it, a check\n"
    "  --dof DOF           surge|sway|heave|roll|pitch|yaw (default: the\n"
    "                      channel's name if it is one); names fit_seed.yaml\n"
    "  --min-amplitude A   smallest extremum used, in the channel's unit\n"
    "                      (default: 10 x the estimated noise std)\n"
    "  --equilibrium X     the rest value, in the channel's unit (default: the\n"
    "                      mean over whole cycles at the end of the window)\n"
    "  --full-cycles       decrements peak to peak and trough to trough\n"
    "                      (default: successive extrema, half cycles)\n"
    "  --time-column NAME  the time column (default time)\n"
    "  --report            also write DIR/report.html and DIR/plots/*.png\n"
    "                      (as 'hydrofit report DIR'; plots need gnuplot)\n"
    "\n"
    "outputs (docs/decay.md):\n"
    "  DIR/decay_cycles.csv  per cycle: time, amplitude, periods, log\n"
    "                        decrement, damping ratio, natural period\n"
    "  DIR/decay.json        mean period and spread, p, q and standard\n"
    "                        errors, B1, B2, counts, settings, warnings\n"
    "  DIR/fit_seed.yaml     linear_damping and quadratic_damping entries\n"
    "                        with B1, B2 as start values, for a fit file\n";

bool Number(const std::string& flag, const std::string& text, double* x) {
  try {
    size_t used = 0;
    *x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(*x)) return true;
  } catch (const std::exception&) {
  }
  std::fprintf(stderr, "hydrofit decay: %s: got '%s', expected a number\n",
               flag.c_str(), text.c_str());
  return false;
}

int Decay(const std::vector<std::string>& args) {
  std::string record, out_dir;
  bool report = false;
  hydrofit::DecayJobOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrofit decay: %s needs a value; see "
                     "'hydrofit decay --help'\n", a.c_str());
        return false;
      }
      *v = args[++i];
      return true;
    };
    std::string v;
    double x;
    if (a == "--help" || a == "-h") {
      std::fputs(kDecayHelp, stdout);
      return 0;
    } else if (a == "--out") {
      if (!value(&out_dir)) return 1;
    } else if (a == "--channel") {
      if (!value(&o.channel)) return 1;
    } else if (a == "--time-column") {
      if (!value(&o.time_column)) return 1;
    } else if (a == "--dof") {
      if (!value(&o.dof)) return 1;
      const char* dofs[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
      bool known = false;
      for (const char* d : dofs) known = known || o.dof == d;
      if (!known) {
        std::fprintf(stderr, "hydrofit decay: --dof: got '%s', expected "
                     "surge, sway, heave, roll, pitch or yaw\n", o.dof.c_str());
        return 1;
      }
    } else if (a == "--full-cycles") {
      o.basis = hydrofit::DecrementBasis::kFullCycle;
    } else if (a == "--report") {
      report = true;
    } else if (a == "--from" || a == "--to" || a == "--equilibrium") {
      if (!value(&v) || !Number(a, v, &x)) return 1;
      if (a == "--from") o.t_start = x;
      if (a == "--to") o.t_end = x;
      if (a == "--equilibrium") o.equilibrium = x;
    } else if (a == "--mass" || a == "--stiffness") {
      if (!value(&v) || !Number(a, v, &x)) return 1;
      if (!(x > 0.0)) {
        std::fprintf(stderr, "hydrofit decay: %s: got %s, expected a "
                     "positive number\n", a.c_str(), v.c_str());
        return 1;
      }
      if (a == "--mass") o.mass = x;
      if (a == "--stiffness") o.stiffness = x;
    } else if (a == "--added-mass" || a == "--min-amplitude") {
      if (!value(&v) || !Number(a, v, &x)) return 1;
      if (!(x >= 0.0)) {
        std::fprintf(stderr, "hydrofit decay: %s: got %s, expected a "
                     "number >= 0\n", a.c_str(), v.c_str());
        return 1;
      }
      if (a == "--added-mass") o.added_mass = x;
      if (a == "--min-amplitude") o.min_amplitude = x;
    } else if (!hydrofit::cli::TakePositional("decay", a, "record", &record)) {
      return 1;
    }
  }
  if (record.empty() || o.channel.empty() || out_dir.empty()) {
    std::fprintf(stderr, "hydrofit decay: expected a record file, --channel "
                 "NAME and --out DIR; see 'hydrofit decay --help'\n");
    return 1;
  }
  if (o.t_start && o.t_end && !(*o.t_end > *o.t_start)) {
    std::fprintf(stderr, "hydrofit decay: --from %g --to %g: expected "
                 "--from < --to\n", *o.t_start, *o.t_end);
    return 1;
  }
  const hydrofit::DecayJobResult r = hydrofit::RunDecayJob(record, out_dir, o);
  const hydrofit::DecayResult& d = r.decay;
  const std::string u = r.unit.empty() ? "SI" : r.unit;
  std::printf("hydrofit decay: %zu cycles (%s) of '%s' from %d extrema, "
              "%.6g to %.6g s\n", d.cycles.size(),
              hydrofit::DecrementBasisName(d.basis), o.channel.c_str(),
              d.extrema_used, d.window_start, d.window_end);
  std::printf("  damped period   %.6g s (std %.3g), natural period %.6g s\n",
              d.damped_period, d.damped_period_std, d.natural_period);
  std::printf("  damping ratio   p = %.6g +- %.3g, q = %.6g +- %.3g 1/%s\n",
              d.p, d.p_std_error, d.q, d.q_std_error, u.c_str());
  if (d.has_dimensional) {
    const bool rot = u == "rad";
    std::printf("  damping         B1 = %.6g +- %.3g %s, B2 = %.6g +- %.3g %s\n",
                d.b1, d.b1_std_error, rot ? "N m s/rad" : "N s/m", d.b2,
                d.b2_std_error, rot ? "N m s^2/rad^2" : "N s^2/m^2");
  }
  for (const std::string& w : d.warnings) {
    std::printf("  warning: %s\n", w.c_str());
  }
  std::printf("  cycles:   %s\n  summary:  %s\n", r.cycles_csv.c_str(),
              r.summary_json.c_str());
  if (!r.fit_seed.empty()) std::printf("  fit seed: %s\n", r.fit_seed.c_str());
  if (report) hydrofit::cli::ReportAfter("decay", out_dir);
  return 0;
}

const hydrofit::cli::Registrar kDecay{
    {"decay", "decay RECORD --channel NAME --out DIR",
     "free-decay analysis of a record channel:\nDIR/decay_cycles.csv, "
     "DIR/decay.json,\nDIR/fit_seed.yaml (B1, B2 for a fit file)",
     Decay}};

}  // namespace
