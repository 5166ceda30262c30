// `hydrofit design`: the predicted standard errors of a planned set of
// records and the D-optimal ranking of candidate records, before the tests
// are run (include/hydrofit/design_job.h, docs/design.md).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_registry.h"
#include "hydrofit/design_job.h"

namespace {

const char kDesignHelp[] =
    "usage: hydrofit design FIT.yaml --out DIR [--quiet]\n"
    "\n"
    "Before any test is run: what the fit file's records would determine.\n"
    "Each record (its file may be missing: it is planned) and each of\n"
    "design.candidates is simulated from its case at the parameters' start\n"
    "values; with the noise of the design section (a fraction of each\n"
    "channel's std, white or AR(1)), the Jacobian gives the information each\n"
    "record carries. Printed and written: the predicted standard error of\n"
    "every parameter from the planned records, the Jacobian's rank, and the\n"
    "candidates ranked by D-optimality (the rise of log det of the\n"
    "information when each is added to the planned records).\n"
    "\n"
    "  --out DIR   output directory (created if missing)\n"
    "  --quiet     no progress lines on stderr\n"
    "\n"
    "outputs (docs/design.md):\n"
    "  DIR/design.json  the prediction for the planned records and for each\n"
    "                   candidate added to them; warnings in words\n"
    "  DIR/design.csv   one row per set: rank, set, Jacobian rank, log det\n"
    "                   gain, predicted standard error of each parameter\n";

int Design(const std::vector<std::string>& args) {
  std::string fit_path, out_dir;
  bool quiet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kDesignHelp, stdout);
      return 0;
    } else if (a == "--out" && i + 1 < args.size()) {
      out_dir = args[++i];
    } else if (a.rfind("--out=", 0) == 0) {
      out_dir = a.substr(6);
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!hydrofit::cli::TakePositional("design", a, "fit file",
                                              &fit_path)) {
      return 1;
    }
  }
  if (fit_path.empty() || out_dir.empty()) {
    std::fprintf(stderr, "hydrofit design: expected a fit file and --out DIR; "
                 "see 'hydrofit design --help'\n");
    return 1;
  }
  hydrofit::DesignJobOptions o;
  o.progress = !quiet;
  const hydrofit::DesignResult r = hydrofit::RunDesignJob(fit_path, out_dir, o);
  std::printf("hydrofit design: %zu planned records, Jacobian rank %d of %zu\n",
              r.planned.size(), r.prediction.rank, r.parameters.size());
  for (size_t i = 0; i < r.parameters.size(); ++i) {
    if (std::isnan(r.prediction.std_error[i])) {
      std::printf("  %-28s start %-10.6g predicted +- undetermined\n",
                  r.parameters[i].c_str(), r.start[i]);
    } else {
      std::printf("  %-28s start %-10.6g predicted +- %.3g %s\n",
                  r.parameters[i].c_str(), r.start[i],
                  r.prediction.std_error[i], r.units[i].c_str());
    }
  }
  for (size_t k = 0; k < r.candidates.size(); ++k) {
    const hydrofit::DesignCandidate& c = r.candidates[k];
    std::printf("  candidate %zu: %-20s rank %d, log det gain %s\n", k + 1,
                c.name.c_str(), c.with.rank,
                std::isfinite(c.log_det_gain)
                    ? std::to_string(c.log_det_gain).c_str()
                    : "(rank rises)");
  }
  for (const std::string& w : r.warnings) {
    std::printf("  warning: %s\n", w.c_str());
  }
  std::printf("  results:  %s\n            %s\n", r.design_json.c_str(),
              r.design_csv.c_str());
  return 0;
}

const hydrofit::cli::Registrar kDesign{
    {"design", "design FIT.yaml --out DIR",
     "predicted standard errors of planned records; candidates ranked\n"
     "by D-optimality (before the tests are run)",
     Design}};

}  // namespace
