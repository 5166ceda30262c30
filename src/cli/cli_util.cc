#include "cli/cli_util.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace hydrofit {
namespace cli {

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
