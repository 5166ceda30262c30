// Small pieces the commands share (their arguments: command_line.h).

#ifndef HYDROFIT_CLI_CLI_UTIL_H_
#define HYDROFIT_CLI_CLI_UTIL_H_

#include <string>

namespace hydrofit {
namespace cli {

/// True (after printing "hydrofit COMMAND: --out OUT is the INPUT_NOUN
/// given (IN); expected another path, so that the input is not replaced")
/// when `output` names the same file as `input` (the same path, or the same
/// file by another path or link).
bool OutputIsTheInput(const char* command, const std::string& output,
                      const std::string& input, const char* input_noun);

}  // namespace cli
}  // namespace hydrofit

#endif  // HYDROFIT_CLI_CLI_UTIL_H_
