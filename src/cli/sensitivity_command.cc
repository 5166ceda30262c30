// `hydrofit sensitivity CASE --params PARAMS.yaml --out DIR`: derivatives,
// elasticities, rankings and sweeps of response statistics
// (include/hydrofit/sensitivity_job.h, docs/sensitivity.md).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/sensitivity_job.h"

namespace {

int Sensitivity(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "sensitivity",
      "Sensitivity of response statistics of a case to its parameters: the "
      "local derivative dS/dp of every statistic S (mean, std, max, min, "
      "range, sda, peak_period, peak_value of a channel over a window) with "
      "respect to every parameter p (named as in a fit file: C_d, C_a per "
      "group, damping entries, current, tau_max, A_inf scale, initial "
      "displacement) by automatic differentiation through the simulation, "
      "the elasticity (p / S) dS/dp, a ranking of the parameters per "
      "statistic, and one-at-a-time sweeps (default +-50 %, 9 points) that "
      "show where the response is nonlinear. Nominal values: the case's.");
  std::string case_path, params, out_dir;
  bool report = false, quiet = false, no_sweep = false;
  hydrofit::SensitivityJobOptions o;
  cl.Positional("CASE.yaml", "case file", "the case (docs/case_reference.md)",
                &case_path);
  cl.Text("--params", "PARAMS.yaml",
          "parameters, statistics and sweeps (docs/sensitivity.md)", &params,
          true);
  cl.Out(&out_dir, "DIR", "output directory (created if missing)");
  cl.Set(&o.overrides, "the case");
  cl.Flag("--no-sweep",
          "derivatives only (one double run and one Jet run, of one "
          "derivative slot per parameter, up to 8 a run); no DIR/sweeps.csv",
          &no_sweep);
  cl.Threads(&o.threads,
             "run the sweep points on N threads (default: all cores; the "
             "results are a serial run's)");
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
      "outputs (docs/sensitivity.md explains every column and key; SI, rad):\n"
      "  DIR/sensitivity.json parameters (nominal, unit, sweep), statistics\n"
      "                       (nominal, derivatives, elasticities, ranking,\n"
      "                       sweep values, nonlinearity), warnings\n"
      "  DIR/sensitivity.csv  one row per (statistic, parameter)\n"
      "  DIR/sweeps.csv       the sweeps in long format (statistic, parameter,\n"
      "                       factor, parameter value, statistic value)\n");
  if (const auto status = cl.Parse(args)) return *status;
  o.sweep = !no_sweep;
  o.progress = !quiet;
  o.stop = hydrofit::cli::InstallStopSignals();  // Ctrl-C: a clean stop
  const hydrofit::SensitivityJobResult j =
      hydrofit::RunSensitivityJob(case_path, params, out_dir, o);
  const hydrofit::SensitivityResult& r = j.result;
  std::printf(
      "hydrofit sensitivity: %zu statistics x %zu parameters; %d Jet "
      "pass(es), %d double runs, %.1f s\n",
      j.statistics.size(), j.parameters.size(), r.jet_passes, r.double_runs,
      j.wall_time);
  for (size_t s = 0; s < j.statistics.size(); ++s) {
    std::printf("  %s = %.6g %s\n", j.statistics[s].name.c_str(), r.nominal[s],
                j.statistic_units[s].c_str());
    const size_t shown = std::min<size_t>(3, j.parameters.size());
    for (size_t k = 0; k < shown; ++k) {
      const int p = r.ranking[s][k];
      const double e = r.elasticity(s, p) + 0.0;  // no "-0"
      std::printf("    %zu. %-28s elasticity %s", k + 1,
                  j.parameters[p].name.c_str(),
                  std::isfinite(e) ? "" : "undefined");
      if (std::isfinite(e)) std::printf("%+.4g", e);
      if (!r.sweeps.empty() && !r.sweeps[p].values.empty()) {
        // the first clause; the notes are in the JSON and CSV
        const std::string& a = r.assessment[s][p];
        const size_t cut = a.find(';');
        std::printf("  (%s%s)", a.substr(0, cut).c_str(),
                    cut == std::string::npos ? "" : "; ...");
      }
      std::printf("\n");
    }
  }
  for (const std::string& w : r.warnings) {
    std::printf("  warning: %s\n", w.c_str());
  }
  std::printf("  results: %s\n           %s\n", j.json.c_str(), j.csv.c_str());
  if (!j.sweeps_csv.empty())
    std::printf("           %s\n", j.sweeps_csv.c_str());
  if (report) hydrofit::cli::ReportAfter("sensitivity", out_dir);
  return 0;
}

const hydrofit::cli::Registrar kSensitivity{
    {"sensitivity",
     "derivatives, elasticities, rankings and\nsweeps of response "
     "statistics;\nDIR/sensitivity.json, DIR/sensitivity.csv,\n"
     "DIR/sweeps.csv",
     Sensitivity}};

}  // namespace
