// `hydrofit decay RECORD --channel NAME --out DIR`: free-decay analysis of
// one channel of a record (include/hydrofit/decay_job.h, docs/decay.md).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/decay_job.h"

namespace {

int Decay(const std::vector<std::string>& args) {
  using hydrofit::cli::NonNegative;
  using hydrofit::cli::Positive;
  hydrofit::cli::CommandLine cl(
      "decay",
      "Free-decay analysis of one channel of a record file (a measured "
      "record, 'hydrofit record' output, or DIR/timeseries.csv of 'hydrofit "
      "simulate'): crossings of the equilibrium, one extremum per half cycle "
      "(refined by a least-squares parabola), period and logarithmic "
      "decrement per cycle, damping ratio zeta = delta / sqrt(4 pi^2 + "
      "delta^2), and the p-q fit zeta = p + q X of the equivalent "
      "linearisation of (M + A) x'' + B1 x' + B2 x'|x'| + C x = 0. With a "
      "mass (or a stiffness) also B1 = 2 m w_n p and B2 = 3 pi m w_n q / "
      "(4 w_d).");
  std::string record, out_dir;
  bool report = false, quiet = false, full_cycles = false;
  hydrofit::DecayJobOptions o;
  cl.Positional("RECORD", "record file",
                "record file, header 'name [unit]' (docs/decay.md)", &record);
  cl.Text("--channel", "NAME", "the column analysed (e.g. heave, pitch)",
          &o.channel, true);
  cl.Out(&out_dir, "DIR", "output directory (created if missing)");
  cl.Number("--from", "T0", "start of the window [s] (default: the record's)",
            &o.t_start, hydrofit::cli::AnyNumber());
  cl.Number("--to", "T1", "end of the window [s] (default: the record's)",
            &o.t_end, hydrofit::cli::AnyNumber());
  cl.Number("--mass", "KG", "M [kg; kg m^2 for roll, pitch, yaw], or M + A",
            &o.mass, Positive());
  cl.Number("--added-mass", "KG", "A [same unit]; m = M + A (needs --mass)",
            &o.added_mass, NonNegative());
  cl.Number("--stiffness", "N/M",
            "C [N/m; N m/rad]: without --mass gives m = C / w_n^2 from the "
            "measured period; with it, a check",
            &o.stiffness, Positive());
  cl.Option("--dof", "DOF",
            "surge, sway, heave, roll, pitch or yaw (default: the channel's "
            "name if it is one); names fit_seed.yaml's entries",
            [&o](const std::string& v) {
              for (const char* d :
                   {"surge", "sway", "heave", "roll", "pitch", "yaw"}) {
                if (v == d) {
                  o.dof = v;
                  return std::string();
                }
              }
              return "got '" + v +
                     "', expected surge, sway, heave, roll, pitch or yaw";
            });
  cl.Number("--min-amplitude", "A",
            "smallest extremum used, in the channel's unit (default: 10 x "
            "the estimated noise std)",
            &o.min_amplitude, NonNegative());
  cl.Number("--equilibrium", "X",
            "the rest value, in the channel's unit (default: the mean over "
            "whole cycles at the end of the window)",
            &o.equilibrium, hydrofit::cli::AnyNumber());
  cl.Flag("--full-cycles",
          "decrements peak to peak and trough to trough (default: successive "
          "extrema, half cycles)",
          &full_cycles);
  cl.Text("--time-column", "NAME", "the time column (default time)",
          &o.time_column);
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
      "outputs (docs/decay.md):\n"
      "  DIR/decay_cycles.csv  per cycle: time, amplitude, periods, log\n"
      "                        decrement, damping ratio, natural period\n"
      "  DIR/decay.json        mean period and spread, p, q and standard\n"
      "                        errors, B1, B2, counts, settings, warnings\n"
      "  DIR/fit_seed.yaml     linear_damping and quadratic_damping entries\n"
      "                        with B1, B2 as start values, for a fit file\n");
  if (const auto status = cl.Parse(args)) return *status;
  if (full_cycles) o.basis = hydrofit::DecrementBasis::kFullCycle;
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
    {"decay",
     "free-decay analysis of a record channel:\nDIR/decay_cycles.csv, "
     "DIR/decay.json,\nDIR/fit_seed.yaml (B1, B2 for a fit file)",
     Decay}};

}  // namespace
