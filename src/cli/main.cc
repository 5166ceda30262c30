// The hydrofit command-line front end.

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/simulate.h"

namespace {

const char kMainHelp[] =
    "hydrofit " HYDROFIT_VERSION
    " - time-domain simulation and identification of floating platforms\n"
    "\n"
    "usage: hydrofit COMMAND [ARGS] [--help]\n"
    "\n"
    "commands:\n"
    "  simulate CASE.yaml --out DIR   forward simulation of a case (Morison\n"
    "                                 method); writes DIR/timeseries.csv,\n"
    "                                 DIR/summary.json, DIR/case.resolved.yaml\n"
    "\n"
    "options:\n"
    "  --help, -h     this help; 'hydrofit COMMAND --help' for a command\n"
    "  --version      print the version\n"
    "\n"
    "Exit status: 0 on success, 1 for bad input (the message names the file,\n"
    "key, value and what was expected), 2 for a diverged simulation, 3 for\n"
    "other failures. Documentation: docs/ (docs/cli.md, docs/case_reference.md).\n";

const char kSimulateHelp[] =
    "usage: hydrofit simulate CASE.yaml --out DIR [--quiet]\n"
    "\n"
    "Runs the forward simulation of CASE.yaml (see docs/case_reference.md for\n"
    "every key) with the Morison method: nonlinear 6-DOF rigid body, Morison\n"
    "loads (Froude-Krylov + hydrostatic, added mass, relative-velocity drag)\n"
    "over the instantaneous wetted length, tendons, extra restoring and\n"
    "damping, fixed-step RK4.\n"
    "\n"
    "arguments:\n"
    "  CASE.yaml      the case file; paths inside it are relative to it\n"
    "  --out DIR      output directory (created if missing; files in it are\n"
    "                 replaced only when the run succeeds)\n"
    "  --quiet        no progress lines on stderr\n"
    "\n"
    "outputs (docs/outputs.md explains every column):\n"
    "  DIR/timeseries.csv     one row per output step; header 'name [unit]',\n"
    "                         first column 'time [s]'; motions (surge, sway,\n"
    "                         heave [m], roll, pitch, yaw [deg]), velocities,\n"
    "                         accelerations, wave elevation at the CG, tendon\n"
    "                         tensions and slack flags, loads by kind (fk,\n"
    "                         inertia, drag, tendon, damping, stiffness,\n"
    "                         constant), added-mass diagonal, wetted volume\n"
    "  DIR/summary.json       per channel mean, std, min, max; run metadata\n"
    "                         (wall time, steps, sea, natural periods, static\n"
    "                         imbalance, tendon pretension and slack)\n"
    "  DIR/case.resolved.yaml the case with every default filled in\n"
    "\n"
    "If the simulation diverges, the message names the time, degree of\n"
    "freedom and value, and the partial time series is left as\n"
    "DIR/timeseries.csv.partial (exit status 2).\n";

int Simulate(const std::vector<std::string>& args) {
  std::string case_path, out_dir;
  bool quiet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kSimulateHelp, stdout);
      return 0;
    } else if (a == "--out") {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrofit simulate: --out needs a directory\n");
        return 1;
      }
      out_dir = args[++i];
    } else if (a.rfind("--out=", 0) == 0) {
      out_dir = a.substr(6);
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr,
                   "hydrofit simulate: unknown option '%s'; see 'hydrofit "
                   "simulate --help'\n",
                   a.c_str());
      return 1;
    } else if (case_path.empty()) {
      case_path = a;
    } else {
      std::fprintf(stderr,
                   "hydrofit simulate: unexpected argument '%s' (the case "
                   "file is '%s')\n",
                   a.c_str(), case_path.c_str());
      return 1;
    }
  }
  if (case_path.empty() || out_dir.empty()) {
    std::fprintf(stderr,
                 "hydrofit simulate: expected a case file and --out DIR; "
                 "see 'hydrofit simulate --help'\n");
    return 1;
  }
  hydrofit::SimulateOptions options;
  options.progress = !quiet;
  const hydrofit::SimulateResult r =
      hydrofit::RunSimulate(case_path, out_dir, options);
  std::printf("hydrofit simulate: %ld samples in %.2f s wall time\n", r.samples,
              r.wall_time);
  std::printf("  time series: %s\n  summary:     %s\n  resolved:    %s\n",
              r.timeseries_path.c_str(), r.summary_path.c_str(),
              r.resolved_path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" ||
      args[0] == "help") {
    std::fputs(kMainHelp, args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  if (args[0] == "--version") {
    std::printf("hydrofit %s\n", HYDROFIT_VERSION);
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "simulate") return Simulate(args);
    std::fprintf(stderr,
                 "hydrofit: unknown command '%s'; expected one of: simulate. "
                 "See 'hydrofit --help'\n",
                 command.c_str());
    return 1;
  } catch (const hydrofit::InputError& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const hydrofit::DivergenceError& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 3;
  }
}
