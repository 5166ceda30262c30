#include "cli/cli_util.h"

#include <cstdio>
#include <cstdlib>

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

bool ParseThreads(const char* command, const std::string& value,
                  int* threads) {
  char* end = nullptr;
  const long n = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || n < 1 || n > 1024) {
    std::fprintf(stderr,
                 "hydrofit %s: --threads: got '%s', expected a whole number "
                 "of threads from 1 to 1024\n",
                 command, value.c_str());
    return false;
  }
  *threads = static_cast<int>(n);
  return true;
}

}  // namespace cli
}  // namespace hydrofit
