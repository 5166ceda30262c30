// `hydrofit report DIR`: plots and a self-contained report.html for the
// output directory of any hydrofit command (include/hydrofit/report.h,
// docs/report.md).

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "hydrofit/report.h"

namespace {

int Report(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "report",
      "Reads the outputs that a hydrofit command wrote into DIR and writes "
      "PNG figures and one self-contained HTML page (figures embedded, "
      "inline CSS, no scripts, no network) with the tables of parameters and "
      "statistics and the inputs as text. It recognises in DIR the outputs "
      "of simulate (timeseries.csv, summary.json, case.resolved.yaml), irf "
      "(kernel.csv, reconstruction.csv, irf.json), fit (fit.json, "
      "comparison_<record>.csv, fitted_case*.yaml), compare (compare.json), "
      "spectrum (spectrum.csv, spectrum.json, rao.csv), decay (decay.json, "
      "decay_cycles.csv and the record, if found), sensitivity "
      "(sensitivity.json, sensitivity.csv, sweeps.csv) and batch "
      "(batch.json, batch.csv).");
  std::string dir;
  bool quiet = false;
  hydrofit::ReportOptions o;
  cl.Positional("DIR", "directory",
                "an output directory of hydrofit simulate, irf, fit, compare, "
                "spectrum, decay, sensitivity or batch",
                &dir);
  cl.Text("-o,--out", "FILE.html",
          "the report (default DIR/report.html); the figures go into the "
          "folder plots/ beside it",
          &o.out_path);
  bool no_plots = false;
  cl.Flag("--no-plots", "tables only: no figures, gnuplot not run",
          &no_plots);
  cl.Text("--title", "T", "the page title (default from the case or fit name)",
          &o.title);
  cl.Option("--width", "PX",
            "width of the figures in pixels, 300 to 4000 (default 900); "
            "heights scale with it",
            [&o](const std::string& v) {
              double w = 0.0;
              if (!hydrofit::cli::ParseNumber(v, &w) || w != std::floor(w) ||
                  std::fabs(w) > 1e9) {
                return "got '" + v + "', expected a whole number of pixels";
              }
              o.width_px = static_cast<int>(w);
              return std::string();
            });
  cl.Quiet(&quiet);
  cl.Epilog(
      "Figures are drawn by gnuplot (Debian package gnuplot-nox), found on PATH\n"
      "or given by the environment variable HYDROFIT_GNUPLOT. Without it the\n"
      "report is written with its tables and a note in place of each figure,\n"
      "and the command still succeeds. docs/report.md lists every figure.\n"
      "\n"
      "Exit status: 0 on success (also without gnuplot), 1 for bad input (no\n"
      "such directory, no hydrofit outputs in it, a malformed file), 3 when\n"
      "gnuplot fails (its messages are shown) or a file cannot be written.\n");
  if (const auto status = cl.Parse(args)) return *status;
  o.plots = !no_plots;
  if (o.out_path.empty() == false && o.out_path.back() == '/') {
    std::fprintf(stderr,
                 "hydrofit report: --out: got '%s', expected a file "
                 "name (e.g. %sreport.html)\n",
                 o.out_path.c_str(), o.out_path.c_str());
    return 1;
  }
  const hydrofit::ReportResult r = hydrofit::RunReportJob(dir, o);
  if (!r.plots_note.empty() && o.plots) {
    std::fprintf(stderr, "hydrofit report: %s\n", r.plots_note.c_str());
  }
  std::string sections;
  for (const std::string& s : r.sections) {
    sections += (sections.empty() ? "" : ", ") + s;
  }
  std::printf(
      "hydrofit report: %s; %zu figures%s\n", sections.c_str(),
      r.figures.size(),
      r.figures_skipped > 0
          ? (" (" + std::to_string(r.figures_skipped) + " not drawn)").c_str()
          : "");
  for (const std::string& n : r.notes) {
    std::printf("  note: %s\n", n.c_str());
  }
  if (!r.figures.empty()) std::printf("  plots:  %s/\n", r.plots_dir.c_str());
  std::printf("  report: %s\n", r.report_path.c_str());
  return 0;
}

const hydrofit::cli::Registrar kReport{
    {"report",
     "plots (DIR/plots/*.png, gnuplot) and a self-contained DIR/report.html "
     "for the outputs\nof simulate, irf, fit, spectrum, decay, sensitivity or "
     "batch",
     Report}};

}  // namespace
