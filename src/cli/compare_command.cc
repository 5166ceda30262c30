// `hydrofit compare FIT.yaml --out DIR`: a prediction against records,
// without fitting (include/hydrofit/compare_job.h, docs/compare.md).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/compare_job.h"

namespace {

const char kCompareHelp[] =
    "usage: hydrofit compare FIT.yaml --out DIR [--values FIT_JSON]\n"
    "                        [--max-lag SECONDS] [--report] [--quiet]\n"
    "\n"
    "Simulates the case of every record of a fit file once and compares it\n"
    "with the record, without fitting: the records, windows, channels and\n"
    "channel maps as 'hydrofit fit' reads them (docs/fit_reference.md; the\n"
    "parameters may be missing or []). Every parameter takes its start value,\n"
    "or with --values the value of the parameter of the same name in a\n"
    "fit.json; the names not matched either way are listed (stderr and\n"
    "compare.json).\n"
    "\n"
    "arguments:\n"
    "  FIT.yaml           the fit file; exactly one\n"
    "  --out DIR          output directory (created if missing)\n"
    "  --values FIT_JSON  parameter values by name from a fit.json of\n"
    "                     'hydrofit fit' (SI, angles in rad)\n"
    "  --max-lag S        also search the lag in [-S, S] s (record step,\n"
    "                     refined by a parabola) that maximises the record's\n"
    "                     mean R^2 over its channels; reported, not applied\n"
    "                     (default 0: no search)\n"
    "  --report           also write DIR/report.html and DIR/plots/*.png\n"
    "                     (as 'hydrofit report DIR'; plots need gnuplot)\n"
    "  --quiet            no progress lines on stderr\n"
    "\n"
    "outputs (docs/compare.md):\n"
    "  DIR/compare.json               values used and their source; per\n"
    "                                 record and channel RMSE, NRMSE, R^2,\n"
    "                                 correlation, std ratio, mean error;\n"
    "                                 the best lag and the errors there\n"
    "  DIR/comparison_<record>.csv    measured and simulated channels at the\n"
    "                                 record times (and at the best lag)\n"
    "  DIR/case_<record>.yaml         the record's case with the values,\n"
    "                                 runnable by hydrofit simulate\n";

int Compare(const std::vector<std::string>& args) {
  std::string fit_path, out_dir;
  bool quiet = false, report = false;
  hydrofit::CompareJobOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    // --flag VALUE or --flag=VALUE
    auto value = [&](const char* flag, std::string* v, bool* error) {
      const std::string f = flag;
      if (a == f) {
        if (i + 1 >= args.size()) {
          std::fprintf(stderr, "hydrofit compare: %s needs a value; see "
                       "'hydrofit compare --help'\n", flag);
          *error = true;
          return true;
        }
        *v = args[++i];
        return true;
      }
      if (a.rfind(f + "=", 0) == 0) {
        *v = a.substr(f.size() + 1);
        return true;
      }
      return false;
    };
    bool error = false;
    std::string lag;
    if (a == "--help" || a == "-h") {
      std::fputs(kCompareHelp, stdout);
      return 0;
    } else if (value("--out", &out_dir, &error)) {
      if (error) return 1;
    } else if (value("--values", &o.values_path, &error)) {
      if (error) return 1;
    } else if (value("--max-lag", &lag, &error)) {
      if (error) return 1;
      double x = NAN;
      size_t used = 0;
      try {
        x = std::stod(lag, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != lag.size() || !std::isfinite(x) || x < 0.0) {
        std::fprintf(stderr, "hydrofit compare: --max-lag: got '%s', "
                     "expected a lag bound >= 0 [s]\n", lag.c_str());
        return 1;
      }
      o.max_lag = x;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--report") {
      report = true;
    } else if (!hydrofit::cli::TakePositional("compare", a, "fit file",
                                               &fit_path)) {
      return 1;
    }
  }
  if (fit_path.empty() || out_dir.empty()) {
    std::fprintf(stderr, "hydrofit compare: expected a fit file and --out "
                 "DIR; see 'hydrofit compare --help'\n");
    return 1;
  }
  o.progress = !quiet;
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
    {"compare", "compare FIT.yaml --out DIR",
     "a prediction against records, without\nfitting; DIR/compare.json,\n"
     "DIR/comparison_<record>.csv,\nDIR/case_<record>.yaml",
     Compare}};

}  // namespace
