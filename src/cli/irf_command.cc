// `hydrofit irf DATABASE --out DIR`: the radiation kernels of a BEM
// database (include/hydrofit/irf.h, docs/cli.md#hydrofit-irf).

#include <cstdio>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/irf.h"

namespace {

using hydrofit::cli::Positive;

int Irf(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "irf",
      "Radiation kernels L(tau) = (2/pi) int B(w) cos(w tau) dw of a BEM "
      "database (WAMIT: DATABASE.1 required, .3, .hst read and checked if "
      "present; Capytaine .nc; NEMOH run folder; BEMIO .h5), the "
      "infinite-frequency added mass by Ogilvie's relation (mean over the "
      "database frequencies) beside the database's own limit, and A(w), B(w) "
      "rebuilt from (A_inf, L) beside the database with their errors.");
  hydrofit::IrfOptions o;
  bool report = false, quiet = false;
  o.wamit.require_excitation = false;  // the kernel needs only .1
  o.wamit.require_hydrostatics = false;
  bool rho_or_g_given = false;
  cl.Positional("DATABASE", "database",
                "a WAMIT path without extension, e.g. "
                "data/issc_tlp/issc_tlp_h450; a Capytaine .nc; a NEMOH run's "
                "folder or Nemoh.cal; a BEMIO .h5",
                &o.database);
  cl.Out(&o.out_dir, "DIR", "output directory (created if missing)");
  cl.Option("--format", "F",
            "auto (default: from the path), wamit, capytaine, nemoh or bemio "
            "(docs/bem_formats.md)",
            [&o](const std::string& v) {
              return hydrofit::ParseDatabaseFormat(v, &o.format)
                         ? std::string()
                         : "got '" + v +
                               "', expected auto, wamit, capytaine, nemoh or "
                               "bemio";
            });
  auto rho_g = [&](double* target) {
    return [&, target](const std::string& v) {
      double x = 0.0;
      if (!hydrofit::cli::ParseNumber(v, &x)) {
        return "got '" + v + "', expected a number";
      }
      if (!(x > 0.0)) return "got " + v + ", expected a positive number";
      *target = x;
      rho_or_g_given = true;
      return std::string();
    };
  };
  cl.Option("--rho", "R",
            "water density [kg/m^3]: WAMIT's files are dimensionalised by it "
            "(1025); the other formats are rescaled to it from their run's "
            "(default: kept)",
            rho_g(&o.wamit.rho));
  cl.Option("--g", "G", "gravity [m/s^2] (9.80665), the same way",
            rho_g(&o.wamit.g));
  cl.Number("--ulen", "L", "WAMIT length scale ULEN [m] (1)", &o.wamit.ulen,
            Positive("m"));
  cl.Option("--frequency-column", "C",
            "period (default) or omega: what column 1 of a WAMIT file holds",
            [&o](const std::string& v) {
              if (v == "period") {
                o.wamit.frequency_column =
                    hydrofit::WamitFrequencyColumn::kPeriod;
              } else if (v == "omega") {
                o.wamit.frequency_column =
                    hydrofit::WamitFrequencyColumn::kAngularFrequency;
              } else {
                return "got '" + v + "', expected period or omega";
              }
              return std::string();
            });
  cl.Number("--dt", "S", "kernel time step [s] (0.05)", &o.kernel.dt,
            Positive("s"));
  cl.Number("--extent", "S", "kernel extent [s] (60)", &o.kernel.tau_extent,
            Positive("s"));
  cl.Number("--cutoff-factor", "F",
            "B extended to zero at F x the last frequency (1.5)",
            &o.kernel.cutoff_factor, Positive());
  cl.Option("--point", "X,Y,Z",
            "move the coefficients to this point from the database reference "
            "point [m] (e.g. the CG)",
            [&o](const std::string& v) {
              std::vector<double> xyz;
              for (const std::string& part : hydrofit::cli::SplitCommas(v)) {
                double x = 0.0;
                if (!hydrofit::cli::ParseNumber(part, &x)) {
                  return "got '" + v + "', expected X,Y,Z [m]";
                }
                xyz.push_back(x);
              }
              if (xyz.size() != 3) return "got '" + v + "', expected X,Y,Z [m]";
              o.point = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
              return std::string();
            });
  cl.Flag("--state-space",
          "also realise the kernel tapered at --tau-max as a state-space "
          "filter (potential.memory state_space) at --dt and report it",
          &o.state_space);
  cl.Number("--tau-max", "S",
            "memory truncation of the taper [s] (30); the kernel's decay "
            "there is reported (irf.json) and warned",
            &o.tau_max, Positive("s"));
  cl.Number("--taper-fraction", "F", "taper over the last F x tau_max (0.2)",
            &o.taper_fraction, hydrofit::cli::InRange(0, true, 1, false));
  cl.Number("--state-space-tolerance", "E",
            "relative error per entry (1e-3)", &o.realization.tolerance,
            hydrofit::cli::InRange(0, true, 1, false));
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
      "outputs (docs/outputs.md):\n"
      "  DIR/kernel.csv          tau [s], L_ij for every pair the database gives\n"
      "  DIR/reconstruction.csv  omega, period, A_ij and B_ij of the database and\n"
      "                          of the kernel, and their error relative to\n"
      "                          max_w |A_ij|, max_w |B_ij|\n"
      "  DIR/irf.json            A_inf (Ogilvie, its spread, the database's),\n"
      "                          the numerics used, tail shares, warnings;\n"
      "                          with --state-space its orders, errors and\n"
      "                          passivity check (state_space)\n"
      "  DIR/state_space.csv     with --state-space: tau, the tapered L_ij and\n"
      "                          its approximation, per realised entry\n");
  if (const auto status = cl.Parse(args)) return *status;

  // the dimensional formats keep their run's rho and g unless told
  o.wamit.keep_bem_rho_g = !rho_or_g_given;
  const hydrofit::IrfResult r = hydrofit::RunIrf(o);
  for (const std::string& n : r.database_notes) {
    std::fprintf(stderr, "hydrofit irf: note: %s\n", n.c_str());
  }
  for (const std::string& w : r.kernel.metadata.warnings) {
    std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
  }
  if (r.realization) {
    for (const std::string& w : r.realization->warnings) {
      std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
    }
  }
  for (const std::string& w : r.kernel_decay_notes) {
    std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
  }
  for (const std::string& w : r.passivity_warnings) {
    std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
  }
  std::printf("hydrofit irf: %zu lags of %g s, %zu frequencies\n",
              r.kernel.tau.size(), r.kernel.dt,
              r.check.database.omega.size());
  std::printf("  kernel:         %s\n  reconstruction: %s\n  summary:        "
              "%s\n",
              r.kernel_path.c_str(), r.reconstruction_path.c_str(),
              r.summary_path.c_str());
  if (r.realization) {
    const hydrofit::KernelRealization& ss = *r.realization;
    std::printf("  state space:    %s\n  realization: %zu entries, total "
                "order %d, max relative error %.3g (tolerance %g); orders",
                r.state_space_path.c_str(), ss.entries.size(), ss.total_order,
                ss.max_error, ss.tolerance);
    for (const hydrofit::RealizedEntry& e : ss.entries) {
      std::printf(" L%d%d:%d", e.row + 1, e.col + 1, e.order);
    }
    std::printf("\n");
  }
  if (report) hydrofit::cli::ReportAfter("irf", o.out_dir);
  return 0;
}

const hydrofit::cli::Registrar kIrf{
    {"irf",
     "radiation kernels, A_inf and the A(w)/B(w) reconstruction of a\n"
     "BEM database; DIR/kernel.csv, DIR/reconstruction.csv, DIR/irf.json",
     Irf}};

}  // namespace
