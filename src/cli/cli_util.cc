#include "cli/cli_util.h"

#include <cstdio>

namespace hydrofit {
namespace cli {

bool TakePositional(const char* command, const std::string& arg,
                    const char* noun, std::string* positional) {
  if (!arg.empty() && arg[0] == '-') {
    std::fprintf(stderr,
                 "hydrofit %s: unknown option '%s' (or a missing value); see "
                 "'hydrofit %s --help'\n",
                 command, arg.c_str(), command);
    return false;
  }
  if (positional->empty()) {
    *positional = arg;
    return true;
  }
  std::fprintf(stderr, "hydrofit %s: unexpected argument '%s' (the %s is '%s')\n",
               command, arg.c_str(), noun, positional->c_str());
  return false;
}

}  // namespace cli
}  // namespace hydrofit
