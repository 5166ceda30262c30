#include "cli/cli_util.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace {

std::atomic<int> g_stop_signal{0};

extern "C" void OnStopSignal(int signal) {
  int none = 0;
  if (!g_stop_signal.compare_exchange_strong(none, signal)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

namespace hydrofit {
namespace cli {

const std::atomic<int>* InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return &g_stop_signal;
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
