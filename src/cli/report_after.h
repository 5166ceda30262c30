// `--report` of the commands that write an output directory: after the
// command's own outputs are written, the report of that directory
// (hydrofit report, docs/report.md). A failing report never fails the
// computation: its error is printed as a warning and the status stays 0.

#ifndef HYDROFIT_CLI_REPORT_AFTER_H_
#define HYDROFIT_CLI_REPORT_AFTER_H_

#include <string>

namespace hydrofit {
namespace cli {

/// Writes the report of `dir` and prints where it is (stdout) or why it
/// could not be written (stderr, prefixed "hydrofit COMMAND: warning:").
void ReportAfter(const char* command, const std::string& dir);

}  // namespace cli
}  // namespace hydrofit

#endif  // HYDROFIT_CLI_REPORT_AFTER_H_
