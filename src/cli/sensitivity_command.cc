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
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/sensitivity_job.h"

namespace {

const char kSensitivityHelp[] =
    "usage: hydrofit sensitivity CASE.yaml --params PARAMS.yaml --out DIR\n"
    "                            [--no-sweep] [--threads N] [--quiet]\n"
    "\n"
    "Sensitivity of response statistics of a case to its parameters: the\n"
    "local derivative dS/dp of every statistic S (mean, std, max, min,\n"
    "range, sda, peak_period, peak_value of a channel over a window) with\n"
    "respect to every parameter p (named as in a fit file: C_d, C_a per\n"
    "group, damping entries, current, tau_max, A_inf scale, initial\n"
    "displacement) by automatic differentiation through the simulation,\n"
    "the elasticity (p / S) dS/dp, a ranking of the parameters per\n"
    "statistic, and one-at-a-time sweeps (default +-50 %, 9 points) that\n"
    "show where the response is nonlinear. Nominal values: the case's.\n"
    "\n"
    "arguments:\n"
    "  CASE.yaml            the case (docs/case_reference.md)\n"
    "  --params PARAMS.yaml parameters, statistics and sweeps\n"
    "                       (docs/sensitivity.md)\n"
    "  --out DIR            output directory (created if missing)\n"
    "  --no-sweep           derivatives only (one double run and one Jet\n"
    "                       run, of one derivative slot per parameter, up\n"
    "                       to 8 a run); no DIR/sweeps.csv\n"
    "  --threads N          run the sweep points on N threads (default: all\n"
    "                       cores; the results are a serial run's)\n"
    "  --quiet              no progress lines on stderr\n"
    "  --report             also write DIR/report.html and DIR/plots/*.png\n"
    "                       (as 'hydrofit report DIR'; plots need gnuplot)\n"
    "\n"
    "outputs (docs/sensitivity.md explains every column and key; SI, rad):\n"
    "  DIR/sensitivity.json parameters (nominal, unit, sweep), statistics\n"
    "                       (nominal, derivatives, elasticities, ranking,\n"
    "                       sweep values, nonlinearity), warnings\n"
    "  DIR/sensitivity.csv  one row per (statistic, parameter)\n"
    "  DIR/sweeps.csv       the sweeps in long format (statistic, parameter,\n"
    "                       factor, parameter value, statistic value)\n";

int Sensitivity(const std::vector<std::string>& args) {
  std::string case_path, params, out_dir;
  bool report = false;
  hydrofit::SensitivityJobOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrofit sensitivity: %s needs a value\n",
                     a.c_str());
        return false;
      }
      *v = args[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kSensitivityHelp, stdout);
      return 0;
    } else if (a == "--out") {
      if (!value(&out_dir)) return 1;
    } else if (a.rfind("--out=", 0) == 0) {
      out_dir = a.substr(6);
    } else if (a == "--params") {
      if (!value(&params)) return 1;
    } else if (a.rfind("--params=", 0) == 0) {
      params = a.substr(9);
    } else if (a == "--no-sweep") {
      o.sweep = false;
    } else if (a == "--threads" || a.rfind("--threads=", 0) == 0) {
      std::string v;
      if (a == "--threads") {
        if (!value(&v)) return 1;
      } else {
        v = a.substr(10);
      }
      if (!hydrofit::cli::ParseThreads("sensitivity", v, &o.threads)) return 1;
    } else if (a == "--quiet") {
      o.progress = false;
    } else if (a == "--report") {
      report = true;
    } else if (!hydrofit::cli::TakePositional("sensitivity", a, "case file", &case_path)) {
      return 1;
    }
  }
  if (case_path.empty() || params.empty() || out_dir.empty()) {
    std::fprintf(stderr,
                 "hydrofit sensitivity: expected a case file, --params "
                 "PARAMS.yaml and --out DIR; see 'hydrofit sensitivity "
                 "--help'\n");
    return 1;
  }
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
    {"sensitivity", "sensitivity CASE.yaml --params PARAMS.yaml --out DIR",
     "derivatives, elasticities, rankings and\nsweeps of response "
     "statistics;\nDIR/sensitivity.json, DIR/sensitivity.csv,\n"
     "DIR/sweeps.csv",
     Sensitivity}};

}  // namespace
