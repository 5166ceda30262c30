// Helpers shared by the tests: small cases built in code.

#ifndef HYDROFIT_TESTS_TEST_UTIL_H_
#define HYDROFIT_TESTS_TEST_UTIL_H_

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "hydrofit/case_config.h"

namespace hydrofit {
namespace testing {

constexpr double kPi = 3.14159265358979323846;

inline std::string SourcePath(const std::string& relative) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/" + relative;
}

/// A directory of this test process for the files a test file writes
/// (temp/hydrofit_NAME_PID), created on first use and removed at exit.
inline std::filesystem::path ScratchDir(const std::string& name) {
  struct Dir {
    std::filesystem::path path;
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir = [&] {
    Dir d{std::filesystem::temp_directory_path() /
          ("hydrofit_" + name + "_" + std::to_string(::getpid()))};
    std::filesystem::create_directories(d.path);
    return d;
  }();
  return dir.path;
}

/// A file's whole text ("" if it cannot be read).
inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// What a run of the command line gave.
struct CliResult {
  int status;          ///< exit status (-1 when killed by a signal)
  std::string output;  ///< stdout and stderr together
};

/// Runs the built hydrofit with `args` (a shell word list), with `env`
/// ("NAME=value " assignments) before it.
inline CliResult RunCli(const std::string& args, const std::string& env = "") {
  const std::string cmd =
      env + std::string(HYDROFIT_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// A vertical circular cylinder of diameter d from z = z_bottom to z_top at
/// (0, 0), in water of depth h; mass and CG free to set.
inline CaseConfig VerticalCylinderCase(double d, double z_bottom, double z_top,
                                       double h, int elements) {
  CaseConfig c;
  c.source_file = "test-case";
  c.name = "vertical cylinder";
  c.environment.water_depth = h;
  c.platform.mass = 1.0;
  c.platform.cog = Eigen::Vector3d(0, 0, 0.5 * (z_bottom + std::min(z_top, 0.0)));
  c.platform.radii_of_gyration = Eigen::Vector3d(1.0, 1.0, 1.0);
  MemberConfig m;
  m.name = "cylinder";
  m.group = "cylinder";
  m.end_a = Eigen::Vector3d(0, 0, z_bottom);
  m.end_b = Eigen::Vector3d(0, 0, z_top);
  m.diameter = d;
  m.cd = {0.0, 0.0};
  m.ca = {0.0, 0.0};
  m.elements = elements;
  m.end_loads = {true, false};
  c.members.push_back(m);
  c.simulation.duration = 10.0;
  c.simulation.time_step = 0.01;
  return c;
}

/// The freely floating vertical cylinder of the dynamics tests: D = 10 m,
/// draft 5 m, in 100 m of water, in equilibrium (mass = rho V with rho =
/// 1025 kg/m^3), CG 3 m below the SWL (0.5 m below the centre of buoyancy,
/// so upright is stable), radii of gyration (3, 3, 3.5) m; 20 elements,
/// C_d = C_a = 0 (set them as the test needs).
inline CaseConfig FloatingCylinderCase() {
  CaseConfig c = VerticalCylinderCase(10.0, -5.0, 5.0, 100.0, 20);
  c.platform.mass = 1025.0 * 0.25 * kPi * 100.0 * 5.0;
  c.platform.cog = Eigen::Vector3d(0.0, 0.0, -3.0);
  c.platform.radii_of_gyration = Eigen::Vector3d(3.0, 3.0, 3.5);
  return c;
}

/// Zero crossings (upward) of a sampled signal, linearly interpolated.
inline std::vector<double> UpCrossings(const std::vector<double>& t,
                                       const std::vector<double>& x,
                                       double level) {
  std::vector<double> out;
  for (size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < level && x[i] >= level) {
      const double f = (level - x[i - 1]) / (x[i] - x[i - 1]);
      out.push_back(t[i - 1] + f * (t[i] - t[i - 1]));
    }
  }
  return out;
}

/// Mean period from upward crossings (first to last).
inline double MeanPeriod(const std::vector<double>& t,
                         const std::vector<double>& x, double level) {
  const std::vector<double> c = UpCrossings(t, x, level);
  if (c.size() < 2) return 0.0;
  return (c.back() - c.front()) / static_cast<double>(c.size() - 1);
}

}  // namespace testing
}  // namespace hydrofit

#endif  // HYDROFIT_TESTS_TEST_UTIL_H_
