#include "cli/report_after.h"

#include <cstdio>
#include <exception>

#include "hydrofit/report.h"

namespace hydrofit {
namespace cli {

void ReportAfter(const char* command, const std::string& dir) {
  try {
    const ReportResult r = RunReportJob(dir, ReportOptions());
    if (!r.plots_note.empty()) {
      std::fprintf(stderr, "hydrofit %s: %s\n", command, r.plots_note.c_str());
    }
    std::printf("  report:      %s (%zu figures)\n", r.report_path.c_str(),
                r.figures.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "hydrofit %s: warning: the report was not written (the "
                 "results are): %s\n",
                 command, e.what());
  }
}

}  // namespace cli
}  // namespace hydrofit
