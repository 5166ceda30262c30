// Commands of the hydrofit front end that live in files of their own
// (src/cli/<name>_command.cc) register themselves here, so that main.cc
// dispatches to them and lists them in its help without knowing each one.
//
//   namespace {
//   int Decay(const std::vector<std::string>& args) {
//     hydrofit::cli::CommandLine cl("decay", "...");  // command_line.h
//     ...
//     if (const auto status = cl.Parse(args)) return *status;
//     ...
//   }
//   const hydrofit::cli::Registrar kDecay{{"decay", "what it does", Decay}};
//   }  // namespace
//
// A command returns the process's exit status (0 success, 1 bad input); an
// InputError, DivergenceError or other exception it throws is reported by
// main.cc with status 1, 2 or 3.

#ifndef HYDROFIT_CLI_COMMAND_REGISTRY_H_
#define HYDROFIT_CLI_COMMAND_REGISTRY_H_

#include <string>
#include <vector>

namespace hydrofit {
namespace cli {

struct Command {
  const char* name;     ///< the word after `hydrofit`
  const char* summary;  ///< what it writes, for the main help (may wrap with \n)
  int (*run)(const std::vector<std::string>& args);  ///< args after the name
};

/// The registered commands, in registration order (file order at link time;
/// main.cc puts simulate, irf, fit and record first, then the others by
/// name).
std::vector<Command>& RegisteredCommands();

/// Registers a command at static-initialisation time.
struct Registrar {
  explicit Registrar(const Command& command) {
    RegisteredCommands().push_back(command);
  }
};

}  // namespace cli
}  // namespace hydrofit

#endif  // HYDROFIT_CLI_COMMAND_REGISTRY_H_
