// Small pieces every command's argument loop shares.

#ifndef HYDROFIT_CLI_CLI_UTIL_H_
#define HYDROFIT_CLI_CLI_UTIL_H_

#include <string>

namespace hydrofit {
namespace cli {

/// The common end of an argument loop: `arg` is not one of the command's
/// options, so it is either an unknown option (an error), the command's one
/// positional argument (stored in *positional) or a second one (an error).
/// Prints the error on stderr ("hydrofit COMMAND: unknown option 'X' (or a
/// missing value); see 'hydrofit COMMAND --help'", or "... unexpected
/// argument 'X' (the NOUN is 'Y')") and returns false for the errors.
/// Reads a --threads value: a whole number from 1 to 1024; otherwise prints
/// "hydrofit COMMAND: --threads: got 'V', expected ..." and returns false.
bool ParseThreads(const char* command, const std::string& value,
                  int* threads);

bool TakePositional(const char* command, const std::string& arg,
                    const char* noun, std::string* positional);

/// True (after printing "hydrofit COMMAND: --out OUT is the INPUT_NOUN
/// given (IN); expected another path, so that the input is not replaced")
/// when `output` names the same file as `input` (the same path, or the same
/// file by another path or link).
bool OutputIsTheInput(const char* command, const std::string& output,
                      const std::string& input, const char* input_noun);

}  // namespace cli
}  // namespace hydrofit

#endif  // HYDROFIT_CLI_CLI_UTIL_H_
