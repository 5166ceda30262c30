// `hydrofit design`: the predicted standard errors of a planned set of
// records and the D-optimal ranking of candidate records, before the tests
// are run (include/hydrofit/design_job.h, docs/design.md).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "hydrofit/design_job.h"

namespace {

int Design(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "design",
      "Before any test is run: what the fit file's records would determine. "
      "Each record (its file may be missing: it is planned) and each of "
      "design.candidates is simulated from its case at the parameters' start "
      "values; with the noise of the design section (a fraction of each "
      "channel's std, white or AR(1)), the Jacobian gives the information "
      "each record carries. Printed and written: the predicted standard "
      "error of every parameter from the planned records, the Jacobian's "
      "rank, and the candidates ranked by D-optimality (the rise of log det "
      "of the information when each is added to the planned records).");
  std::string fit_path, out_dir;
  bool quiet = false;
  hydrofit::DesignJobOptions o;
  cl.Positional("FIT.yaml", "fit file",
                "the fit file, with a design section (docs/design.md)",
                &fit_path);
  cl.Out(&out_dir, "DIR", "output directory (created if missing)");
  cl.Set(&o.overrides, "the fit file");
  cl.Quiet(&quiet);
  cl.Epilog(
      "outputs (docs/design.md):\n"
      "  DIR/design.json  the prediction for the planned records and for each\n"
      "                   candidate added to them; warnings in words\n"
      "  DIR/design.csv   one row per set: rank, set, Jacobian rank, log det\n"
      "                   gain, predicted standard error of each parameter\n");
  if (const auto status = cl.Parse(args)) return *status;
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
    {"design",
     "predicted standard errors of planned records; candidates ranked\n"
     "by D-optimality (before the tests are run)",
     Design}};

}  // namespace
