#include "cli/cli_util.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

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

bool OutputIsTheInput(const char* command, const std::string& output,
                      const std::string& input, const char* input_noun) {
  namespace fs = std::filesystem;
  std::error_code ec;
  bool same = fs::exists(output, ec) && fs::exists(input, ec) &&
              fs::equivalent(output, input, ec);
  if (!same) {
    // not there yet, or not comparable: the paths as they resolve
    same = fs::weakly_canonical(output, ec) == fs::weakly_canonical(input, ec) &&
           !ec;
  }
  if (same) {
    std::fprintf(stderr,
                 "hydrofit %s: --out %s is the %s given (%s); expected "
                 "another path, so that the input is not replaced\n",
                 command, output.c_str(), input_noun, input.c_str());
  }
  return same;
}

}  // namespace cli
}  // namespace hydrofit
