// `hydrofit report DIR`: plots and a self-contained report.html for the
// output directory of any hydrofit command (include/hydrofit/report.h,
// docs/report.md).

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_registry.h"
#include "hydrofit/report.h"

namespace {

const char kReportHelp[] =
    "usage: hydrofit report DIR [--out FILE.html] [--no-plots] [--title T]\n"
    "                       [--width PX]\n"
    "\n"
    "Reads the outputs that a hydrofit command wrote into DIR and writes\n"
    "PNG figures and one self-contained HTML page (figures embedded, inline\n"
    "CSS, no scripts, no network) with the tables of parameters and\n"
    "statistics and the inputs as text. It recognises, in DIR:\n"
    "  simulate  timeseries.csv, summary.json, case.resolved.yaml\n"
    "  irf       kernel.csv, reconstruction.csv, irf.json\n"
    "  fit       fit.json, comparison_<record>.csv, fitted_case*.yaml\n"
    "  spectrum  spectrum.csv, spectrum.json, rao.csv\n"
    "  decay     decay.json, decay_cycles.csv (and the record, if found)\n"
    "  sensitivity  sensitivity.json (and sensitivity.csv, sweeps.csv)\n"
    "\n"
    "arguments:\n"
    "  DIR              an output directory of hydrofit simulate, irf, fit,\n"
    "                   spectrum, decay or sensitivity\n"
    "  --out FILE.html  the report (default DIR/report.html); the figures go\n"
    "                   into the folder plots/ beside it\n"
    "  --no-plots       tables only: no figures, gnuplot not run\n"
    "  --title T        the page title (default from the case or fit name)\n"
    "  --width PX       width of the figures in pixels, 300 to 4000 (default\n"
    "                   900); heights scale with it\n"
    "\n"
    "Figures are drawn by gnuplot (Debian package gnuplot-nox), found on PATH\n"
    "or given by the environment variable HYDROFIT_GNUPLOT. Without it the\n"
    "report is written with its tables and a note in place of each figure,\n"
    "and the command still succeeds. docs/report.md lists every figure.\n"
    "\n"
    "Exit status: 0 on success (also without gnuplot), 1 for bad input (no\n"
    "such directory, no hydrofit outputs in it, a malformed file), 3 when\n"
    "gnuplot fails (its messages are shown) or a file cannot be written.\n";

int Report(const std::vector<std::string>& args) {
  std::string dir;
  hydrofit::ReportOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr,
                     "hydrofit report: %s needs a value; see "
                     "'hydrofit report --help'\n",
                     a.c_str());
        return false;
      }
      *v = args[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kReportHelp, stdout);
      return 0;
    } else if (a == "--out") {
      if (!value(&o.out_path)) return 1;
    } else if (a.rfind("--out=", 0) == 0) {
      o.out_path = a.substr(6);
    } else if (a == "--title") {
      if (!value(&o.title)) return 1;
    } else if (a.rfind("--title=", 0) == 0) {
      o.title = a.substr(8);
    } else if (a == "--width") {
      std::string v;
      if (!value(&v)) return 1;
      size_t used = 0;
      int w = 0;
      try {
        w = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || v.empty()) {
        std::fprintf(stderr,
                     "hydrofit report: --width: got '%s', expected a "
                     "whole number of pixels\n",
                     v.c_str());
        return 1;
      }
      o.width_px = w;
    } else if (a == "--no-plots") {
      o.plots = false;
    } else if (!hydrofit::cli::TakePositional("report", a, "directory", &dir)) {
      return 1;
    }
  }
  if (dir.empty()) {
    std::fprintf(stderr,
                 "hydrofit report: expected an output directory; "
                 "see 'hydrofit report --help'\n");
    return 1;
  }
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
    {"report", "report DIR [--out FILE.html] [--no-plots]",
     "plots (DIR/plots/*.png, gnuplot) and a self-\ncontained DIR/report.html "
     "for the outputs\nof simulate, irf, fit, spectrum, decay or sensitivity",
     Report}};

}  // namespace
