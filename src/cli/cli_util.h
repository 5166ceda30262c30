// Small pieces the commands share (their arguments: command_line.h).

#ifndef HYDROFIT_CLI_CLI_UTIL_H_
#define HYDROFIT_CLI_CLI_UTIL_H_

#include <atomic>
#include <string>

namespace hydrofit {
namespace cli {

/// Installs handlers of SIGINT and SIGTERM: the first signal is stored in
/// the flag returned (a run checks it at its next output step and stops;
/// SimulateOptions::stop, BatchOptions::stop), a second one kills the
/// process at once by the default action (outputs are written under
/// temporary names and renamed, so none is left looking complete).
const std::atomic<int>* InstallStopSignals();

/// True (after printing "hydrofit COMMAND: --out OUT is the INPUT_NOUN
/// given (IN); expected another path, so that the input is not replaced")
/// when `output` names the same file as `input` (the same path, or the same
/// file by another path or link).
bool OutputIsTheInput(const char* command, const std::string& output,
                      const std::string& input, const char* input_noun);

}  // namespace cli
}  // namespace hydrofit

#endif  // HYDROFIT_CLI_CLI_UTIL_H_
