// `hydrofit compare FIT.yaml --out DIR`: a prediction against records,
// without fitting (include/hydrofit/compare_job.h, docs/compare.md).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/compare_job.h"

namespace {

int Compare(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "compare",
      "Simulates the case of every record of a fit file once and compares it "
      "with the record, without fitting: the records, windows, channels and "
      "channel maps as 'hydrofit fit' reads them (docs/fit_reference.md; the "
      "parameters may be missing or []). Every parameter takes its start "
      "value, or with --values the value of the parameter of the same name "
      "in a fit.json; the names not matched either way are listed (stderr "
      "and compare.json).");
  std::string fit_path, out_dir;
  bool quiet = false, report = false;
  hydrofit::CompareJobOptions o;
  cl.Positional("FIT.yaml", "fit file", "the fit file", &fit_path);
  cl.Out(&out_dir, "DIR", "output directory (created if missing)");
  cl.Set(&o.overrides, "the fit file");
  cl.Text("--values", "FIT_JSON",
          "parameter values by name from a fit.json of 'hydrofit fit' (SI, "
          "angles in rad)",
          &o.values_path);
  cl.Number("--max-lag", "S",
            "also search the lag in [-S, S] s (record step, refined by a "
            "parabola) that maximises the record's mean R^2 over its "
            "channels; reported, not applied (default 0: no search)",
            &o.max_lag, [](double x) {
              return x >= 0.0 ? std::string() : "a lag bound >= 0 [s]";
            });
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
      "outputs (docs/compare.md):\n"
      "  DIR/compare.json               values used and their source; per\n"
      "                                 record and channel RMSE, NRMSE, R^2,\n"
      "                                 correlation, std ratio, mean error;\n"
      "                                 the best lag and the errors there\n"
      "  DIR/comparison_<record>.csv    measured and simulated channels at the\n"
      "                                 record times (and at the best lag)\n"
      "  DIR/case_<record>.yaml         the record's case with the values,\n"
      "                                 runnable by hydrofit simulate\n");
  if (const auto status = cl.Parse(args)) return *status;
  o.progress = !quiet;
  o.stop = hydrofit::cli::InstallStopSignals();  // Ctrl-C: a clean stop
  const hydrofit::CompareJobResult r =
      hydrofit::RunCompareJob(fit_path, out_dir, o);
  // what was not matched is printed even with --quiet: a name that differs
  // between the files silently keeps its start value otherwise
  for (const std::string& n : r.not_in_values) {
    std::fprintf(stderr, "hydrofit compare: %s is not in %s: its start value "
                 "is used\n", n.c_str(), o.values_path.c_str());
  }
  for (const std::string& n : r.not_in_fit_file) {
    std::fprintf(stderr, "hydrofit compare: %s of %s is not a parameter of "
                 "%s: not used\n", n.c_str(), o.values_path.c_str(),
                 fit_path.c_str());
  }
  int from_values = 0;
  for (const hydrofit::CompareParameter& p : r.parameters) {
    from_values += p.from_values ? 1 : 0;
  }
  std::printf("hydrofit compare: %zu record%s, %zu parameter%s (%d from "
              "--values, %zu at their start), %.2f s wall time\n",
              r.records.size(), r.records.size() == 1 ? "" : "s",
              r.parameters.size(), r.parameters.size() == 1 ? "" : "s",
              from_values,
              r.parameters.size() - from_values, r.wall_time);
  for (const hydrofit::CompareParameter& p : r.parameters) {
    std::printf("  %-28s %.6g%s%s (%s)\n", p.name.c_str(), p.value,
                p.unit == "-" ? "" : " ", p.unit == "-" ? "" : p.unit.c_str(),
                p.from_values ? "from --values" : "start");
  }
  for (const hydrofit::CompareRecordResult& rec : r.records) {
    std::printf("  record %s: %d samples, %.6g to %.6g s\n", rec.name.c_str(),
                rec.channels.empty() ? 0 : rec.channels[0].samples,
                rec.window_start, rec.window_end);
    for (const hydrofit::CompareChannelResult& c : rec.channels) {
      std::printf("    %-12s RMSE %.4g %-3s NRMSE %.3f  R2 %.3f  corr %.3f  "
                  "std ratio %.3f  mean error %.3g\n",
                  c.column.c_str(), c.rmse, c.unit.c_str(), c.nrmse, c.r2,
                  c.correlation, c.std_ratio, c.mean_error);
    }
    if (rec.lag_searched) {
      std::printf("    best lag %.4g s (searched +-%g s, step %g s): mean R2 "
                  "%.3f -> %.3f%s\n",
                  rec.best_lag, o.max_lag, rec.lag_step, rec.r2_mean,
                  rec.r2_mean_at_lag, rec.lag_at_bound ? " (at the bound)" : "");
      for (const hydrofit::CompareChannelResult& c : rec.channels) {
        std::printf("    %-12s at the lag: RMSE %.4g %-3s NRMSE %.3f  R2 "
                    "%.3f\n",
                    c.column.c_str(), c.rmse_at_lag, c.unit.c_str(),
                    c.nrmse_at_lag, c.r2_at_lag);
      }
    }
  }
  for (const std::string& w : r.warnings) {
    std::printf("  warning: %s\n", w.c_str());
  }
  std::printf("  results:  %s\n", r.compare_json.c_str());
  for (const std::string& f : r.cases) std::printf("  case:     %s\n", f.c_str());
  for (const std::string& f : r.comparisons) {
    std::printf("  compared: %s\n", f.c_str());
  }
  if (report) hydrofit::cli::ReportAfter("compare", out_dir);
  return 0;
}

const hydrofit::cli::Registrar kCompare{
    {"compare",
     "a prediction against records, without\nfitting; DIR/compare.json,\n"
     "DIR/comparison_<record>.csv,\nDIR/case_<record>.yaml",
     Compare}};

}  // namespace
