#include "cli/command_registry.h"

namespace hydrofit {
namespace cli {

std::vector<Command>& RegisteredCommands() {
  static std::vector<Command> commands;  // constructed on first use
  return commands;
}

}  // namespace cli
}  // namespace hydrofit
