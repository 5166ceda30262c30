// The hydrofit command-line front end.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <atomic>
#include <csignal>

#include "hydrofit/errors.h"
#include "hydrofit/fit_job.h"
#include "hydrofit/irf.h"
#include "hydrofit/simulate.h"
#include "cli/cli_util.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"

namespace {

const char kMainHelp[] =
    "hydrofit " HYDROFIT_VERSION
    " - time-domain simulation and identification of floating platforms\n"
    "\n"
    "usage: hydrofit COMMAND [ARGS] [--help]\n"
    "\n"
    "commands:\n"
    "  simulate CASE.yaml --out DIR   forward simulation of a case; writes\n"
    "                                 DIR/timeseries.csv,\n"
    "                                 DIR/summary.json, DIR/case.resolved.yaml\n"
    "                                 (method: morison or potential)\n"
    "  irf DATABASE --out DIR         radiation kernels, A_inf and the\n"
    "                                 A(w)/B(w) reconstruction of a WAMIT-format\n"
    "                                 database; DIR/kernel.csv,\n"
    "                                 DIR/reconstruction.csv, DIR/irf.json\n"
    "  fit FIT.yaml --out DIR         fit coefficients to records; DIR/fit.json,\n"
    "                                 DIR/fitted_case_<record>.yaml,\n"
    "                                 DIR/comparison_<record>.csv\n"
    "  record CASE.yaml --channels A,B --out FILE.csv\n"
    "                                 a synthetic record (simulation + noise)\n";

// After the registered commands (src/cli/command_registry.h).
const char kMainHelpTail[] =
    "\n"
    "options:\n"
    "  --help, -h     this help; 'hydrofit COMMAND --help' for a command\n"
    "  --version      print the version\n"
    "\n"
    "Exit status: 0 on success, 1 for bad input (the message names the file,\n"
    "key, value and what was expected), 2 for a diverged simulation, 3 for\n"
    "other failures. Documentation: docs/ (docs/cli.md, docs/case_reference.md).\n";

const char kSimulateHelp[] =
    "usage: hydrofit simulate CASE.yaml --out DIR [--channels A,B,...]\n"
    "                         [--openfast] [--netcdf] [--stats-from T|ramp]\n"
    "                         [--threads N] [--quiet] [--report]\n"
    "\n"
    "Runs the forward simulation of CASE.yaml (see docs/case_reference.md for\n"
    "every key): nonlinear 6-DOF rigid body, loads over the instantaneous\n"
    "wetted length of the members (Froude-Krylov + hydrostatic, relative-\n"
    "velocity drag, and with method morison the members' added mass; with\n"
    "method potential radiation (A_inf + memory) and diffraction from a BEM\n"
    "database instead), tendons, extra restoring and damping, fixed-step RK4.\n"
    "\n"
    "arguments:\n"
    "  CASE.yaml      the case file; paths inside it are relative to it\n"
    "  --out DIR      output directory (created if missing; files in it are\n"
    "                 replaced only when the run succeeds)\n"
    "  --channels A,B the columns of timeseries.csv: channel names or shell\n"
    "                 globs (* ? [...]), e.g. heave,pitch,tendon_*_tension;\n"
    "                 time always comes first; default every channel\n"
    "                 (summary.json has every channel's statistics either way)\n"
    "  --openfast     also write DIR/timeseries.out: the same columns in\n"
    "                 OpenFAST's text output format (Time, tab-separated,\n"
    "                 units in parentheses) for OpenFAST's post-processing\n"
    "  --netcdf       also write DIR/timeseries.nc: the same columns as a\n"
    "                 NetCDF file (time coordinate, units) for xarray\n"
    "  --stats-from T summary.json's channel statistics over t >= T [s] only\n"
    "                 ('ramp': the case's ramp_time); default the whole run\n"
    "  --threads N    threads (default: all cores) for filling a precomputed\n"
    "                 sea and, when no DOF is free (all prescribed or held),\n"
    "                 for the output steps, shared out in time; the results\n"
    "                 are the same to the last bit for any N\n"
    "  --quiet        no progress lines on stderr\n"
    "  --report       also write DIR/report.html and DIR/plots/*.png (as\n"
    "                 'hydrofit report DIR'; plots need gnuplot)\n"
    "\n"
    "outputs (docs/outputs.md explains every column):\n"
    "  DIR/timeseries.csv     one row per output step; header 'name [unit]',\n"
    "                         first column 'time [s]'; motions (surge, sway,\n"
    "                         heave [m], roll, pitch, yaw [deg]), velocities,\n"
    "                         accelerations, wave elevation at the CG, tendon\n"
    "                         tensions and slack flags, loads by kind (fk,\n"
    "                         inertia, drag, tendon, damping, stiffness,\n"
    "                         constant; radiation, diffraction with method\n"
    "                         potential), added-mass diagonal, wetted volume\n"
    "  DIR/summary.json       per channel mean, std, min, max; run metadata\n"
    "                         (wall time, steps, sea, natural periods, static\n"
    "                         imbalance, tendon pretension and slack)\n"
    "  DIR/case.resolved.yaml the case with every default filled in\n"
    "\n"
    "If the simulation diverges, the message names the time, degree of\n"
    "freedom and value, and the partial time series is left as\n"
    "DIR/timeseries.csv.partial (exit status 2). Ctrl-C or SIGTERM stops\n"
    "the run at its next output step and writes nothing (exit status 130\n"
    "or 143).\n";

const char kIrfHelp[] =
    "usage: hydrofit irf DATABASE --out DIR [options]\n"
    "\n"
    "Radiation kernels L(tau) = (2/pi) int B(w) cos(w tau) dw of a BEM\n"
    "database (WAMIT: DATABASE.1 required, .3, .hst read and checked if\n"
    "present; Capytaine .nc; NEMOH run folder; BEMIO .h5), the\n"
    "infinite-frequency added mass by Ogilvie's relation (mean over the\n"
    "database frequencies) beside the database's own limit, and A(w), B(w)\n"
    "rebuilt from (A_inf, L) beside the database with their errors.\n"
    "\n"
    "arguments:\n"
    "  DATABASE             a WAMIT path without extension, e.g.\n"
    "                       data/issc_tlp/issc_tlp_h450; a Capytaine .nc;\n"
    "                       a NEMOH run's folder or Nemoh.cal; a BEMIO .h5\n"
    "  --out DIR            output directory (created if missing)\n"
    "  --format F           auto (default: from the path), wamit, capytaine,\n"
    "                       nemoh or bemio (docs/bem_formats.md)\n"
    "  --rho R              water density [kg/m^3]: WAMIT's files are\n"
    "                       dimensionalised by it (1025); the other formats\n"
    "                       are rescaled to it from their run's (default:\n"
    "                       kept)\n"
    "  --g G                gravity [m/s^2] (9.80665), the same way\n"
    "  --ulen L             WAMIT length scale ULEN [m] (1)\n"
    "  --frequency-column C period (default) or omega: what column 1 of a\n"
    "                       WAMIT file holds\n"
    "  --dt S               kernel time step [s] (0.05)\n"
    "  --extent S           kernel extent [s] (60)\n"
    "  --cutoff-factor F    B extended to zero at F x the last frequency (1.5)\n"
    "  --point X,Y,Z        move the coefficients to this point from the\n"
    "                       database reference point [m] (e.g. the CG)\n"
    "  --state-space        also realise the kernel tapered at --tau-max as\n"
    "                       a state-space filter (potential.memory\n"
    "                       state_space) at --dt and report it\n"
    "  --tau-max S          memory truncation of the taper [s] (30); the kernel's\n"
    "                       decay there is reported (irf.json) and warned\n"
    "  --taper-fraction F   taper over the last F x tau_max (0.2)\n"
    "  --state-space-tolerance E  relative error per entry (1e-3)\n"
    "  --report             also write DIR/report.html and DIR/plots/*.png\n"
    "                       (as 'hydrofit report DIR'; plots need gnuplot)\n"
    "\n"
    "outputs (docs/outputs.md):\n"
    "  DIR/kernel.csv          tau [s], L_ij for every pair the database gives\n"
    "  DIR/reconstruction.csv  omega, period, A_ij and B_ij of the database and\n"
    "                          of the kernel, and their error relative to\n"
    "                          max_w |A_ij|, max_w |B_ij|\n"
    "  DIR/irf.json            A_inf (Ogilvie, its spread, the database's),\n"
    "                          the numerics used, tail shares, warnings;\n"
    "                          with --state-space its orders, errors and\n"
    "                          passivity check (state_space)\n"
    "  DIR/state_space.csv     with --state-space: tau, the tapered L_ij and\n"
    "                          its approximation, per realised entry\n";

bool ParseNumberArg(const std::string& flag, const std::string& text,
                    double* x, const char* command = "irf") {
  try {
    size_t used = 0;
    *x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(*x)) return true;
  } catch (const std::exception&) {
  }
  std::fprintf(stderr, "hydrofit %s: %s: got '%s', expected a number\n",
               command, flag.c_str(), text.c_str());
  return false;
}

int Irf(const std::vector<std::string>& args) {
  hydrofit::IrfOptions o;
  bool report = false;
  bool rho_or_g_given = false;
  o.wamit.require_excitation = false;     // the kernel needs only .1
  o.wamit.require_hydrostatics = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrofit irf: %s needs a value\n", a.c_str());
        return false;
      }
      *out = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kIrfHelp, stdout);
      return 0;
    } else if (a == "--out") {
      if (!value(&o.out_dir)) return 1;
    } else if (a == "--rho" || a == "--g" || a == "--ulen" || a == "--dt" ||
               a == "--extent" || a == "--cutoff-factor") {
      double x;
      if (!value(&v) || !ParseNumberArg(a, v, &x)) return 1;
      if (!(x > 0.0)) {
        std::fprintf(stderr, "hydrofit irf: %s: got %s, expected a positive "
                     "number\n", a.c_str(), v.c_str());
        return 1;
      }
      if (a == "--rho") o.wamit.rho = x;
      if (a == "--g") o.wamit.g = x;
      if (a == "--rho" || a == "--g") rho_or_g_given = true;
      if (a == "--ulen") o.wamit.ulen = x;
      if (a == "--dt") o.kernel.dt = x;
      if (a == "--extent") o.kernel.tau_extent = x;
      if (a == "--cutoff-factor") o.kernel.cutoff_factor = x;
    } else if (a == "--state-space") {
      o.state_space = true;
    } else if (a == "--tau-max" || a == "--taper-fraction" ||
               a == "--state-space-tolerance") {
      double x;
      if (!value(&v) || !ParseNumberArg(a, v, &x)) return 1;
      if (!(x > 0.0) || (a != "--tau-max" && !(x <= 1.0))) {
        std::fprintf(stderr, "hydrofit irf: %s: got %s, expected %s\n",
                     a.c_str(), v.c_str(),
                     a == "--tau-max" ? "a positive number [s]"
                                      : "a number in (0, 1]");
        return 1;
      }
      if (a == "--tau-max") o.tau_max = x;
      if (a == "--taper-fraction") o.taper_fraction = x;
      if (a == "--state-space-tolerance") o.realization.tolerance = x;
    } else if (a == "--format") {
      if (!value(&v)) return 1;
      if (!hydrofit::ParseDatabaseFormat(v, &o.format)) {
        std::fprintf(stderr, "hydrofit irf: --format: got '%s', expected "
                     "auto, wamit, capytaine, nemoh or bemio\n", v.c_str());
        return 1;
      }
    } else if (a == "--frequency-column") {
      if (!value(&v)) return 1;
      if (v == "period") {
        o.wamit.frequency_column = hydrofit::WamitFrequencyColumn::kPeriod;
      } else if (v == "omega") {
        o.wamit.frequency_column =
            hydrofit::WamitFrequencyColumn::kAngularFrequency;
      } else {
        std::fprintf(stderr, "hydrofit irf: --frequency-column: got '%s', "
                     "expected period or omega\n", v.c_str());
        return 1;
      }
    } else if (a == "--point") {
      if (!value(&v)) return 1;
      std::vector<double> xyz;
      size_t start = 0;
      while (start <= v.size()) {
        const size_t comma = v.find(',', start);
        const std::string part = v.substr(
            start, comma == std::string::npos ? std::string::npos : comma - start);
        double x;
        if (!ParseNumberArg("--point", part, &x)) return 1;
        xyz.push_back(x);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (xyz.size() != 3) {
        std::fprintf(stderr, "hydrofit irf: --point: got '%s', expected "
                     "X,Y,Z [m]\n", v.c_str());
        return 1;
      }
      o.point = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    } else if (a == "--report") {
      report = true;
    } else if (!hydrofit::cli::TakePositional("irf", a, "database",
                                              &o.database)) {
      return 1;
    }
  }
  if (o.database.empty() || o.out_dir.empty()) {
    std::fprintf(stderr, "hydrofit irf: expected a database path and --out "
                 "DIR; see 'hydrofit irf --help'\n");
    return 1;
  }
  // the dimensional formats keep their run's rho and g unless told
  o.wamit.keep_bem_rho_g = !rho_or_g_given;
  const hydrofit::IrfResult r = hydrofit::RunIrf(o);
  for (const std::string& n : r.database_notes) {
    std::fprintf(stderr, "hydrofit irf: note: %s\n", n.c_str());
  }
  for (const std::string& w : r.kernel.metadata.warnings) {
    std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
  }
  if (r.realization) {
    for (const std::string& w : r.realization->warnings) {
      std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
    }
  }
  for (const std::string& w : r.kernel_decay_notes) {
    std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
  }
  for (const std::string& w : r.passivity_warnings) {
    std::fprintf(stderr, "hydrofit irf: warning: %s\n", w.c_str());
  }
  std::printf("hydrofit irf: %zu lags of %g s, %zu frequencies\n",
              r.kernel.tau.size(), r.kernel.dt,
              r.check.database.omega.size());
  std::printf("  kernel:         %s\n  reconstruction: %s\n  summary:        "
              "%s\n",
              r.kernel_path.c_str(), r.reconstruction_path.c_str(),
              r.summary_path.c_str());
  if (r.realization) {
    const hydrofit::KernelRealization& ss = *r.realization;
    std::printf("  state space:    %s\n  realization: %zu entries, total "
                "order %d, max relative error %.3g (tolerance %g); orders",
                r.state_space_path.c_str(), ss.entries.size(), ss.total_order,
                ss.max_error, ss.tolerance);
    for (const hydrofit::RealizedEntry& e : ss.entries) {
      std::printf(" L%d%d:%d", e.row + 1, e.col + 1, e.order);
    }
    std::printf("\n");
  }
  if (report) hydrofit::cli::ReportAfter("irf", o.out_dir);
  return 0;
}

const char kFitHelp[] =
    "usage: hydrofit fit FIT.yaml --out DIR [--profile NAME,...|all]\n"
    "                    [--threads N] [--quiet] [--report]\n"
    "\n"
    "Fits the parameters of FIT.yaml (docs/fit_reference.md: records, each\n"
    "with the case that reproduces it and the channels compared; parameters\n"
    "with start, bounds and priors; solver options) by Ceres least squares\n"
    "with the forward simulator as the residual model, derivatives by\n"
    "automatic differentiation through the whole simulation.\n"
    "\n"
    "  --out DIR     output directory (created if missing)\n"
    "  --profile P   after the fit, the profile-likelihood 95 % interval of\n"
    "                each named parameter (or all): the values where the\n"
    "                cost, the others solved for, rises by 3.84 s^2 / 2;\n"
    "                it respects the bounds (fit.json parameters[].profile)\n"
    "  --threads N   simulate the records on N threads (default: all cores)\n"
    "  --quiet       no progress lines on stderr\n"
    "  --report      also write DIR/report.html and DIR/plots/*.png (as\n"
    "                'hydrofit report DIR'; plots need gnuplot)\n"
    "\n"
    "Ctrl-C or SIGTERM stops after the current iteration and still writes\n"
    "the best estimate so far (fit.json says interrupted: true); a second\n"
    "one aborts at once and writes nothing.\n"
    "\n"
    "outputs (docs/outputs.md):\n"
    "  DIR/fit.json                  start, value, standard error, 95 % interval\n"
    "                                of every parameter; correlation matrix;\n"
    "                                termination, iterations, cost before and\n"
    "                                after; per channel RMSE, NRMSE, R^2;\n"
    "                                warnings in words\n"
    "  DIR/fitted_case_<record>.yaml the record's case with the fitted values,\n"
    "                                runnable by hydrofit simulate (and\n"
    "                                DIR/fitted_case.yaml for one record)\n"
    "  DIR/comparison_<record>.csv   time, measured, simulated before and after\n"
    "                                for every fitted channel\n";

const char kRecordHelp[] =
    "usage: hydrofit record CASE.yaml --channels A,B,... --out FILE.csv\n"
    "                       [--noise F | --noise-std V | --noise-std A=V,...]\n"
    "                       [--noise-window T0,T1] [--noise-correlation RHO]\n"
    "                       [--seed N]\n"
    "\n"
    "Simulates CASE.yaml and writes the channels as a record file (header\n"
    "'name [unit]', time first, angles in deg) with Gaussian noise, from a\n"
    "seeded generator per channel (same seed and channel name, same noise,\n"
    "whatever the other channels and their order). Channels: surge, sway,\n"
    "heave, roll, pitch, yaw, surge_vel, sway_vel, heave_vel, surge_acc,\n"
    "sway_acc, heave_acc, tendon_<name>_tension and the case's load columns\n"
    "KIND_fx ... KIND_mz (an unknown name lists the case's). Use it to make\n"
    "reference records and to check what a planned test can identify.\n"
    "\n"
    "  --noise F              noise std F times each channel's std over the\n"
    "                         noise window (default 0)\n"
    "  --noise-std V          noise std V for every channel, or A=V,... per\n"
    "                         channel (others 0), in the file's units (deg\n"
    "                         for angles); instead of --noise\n"
    "  --noise-window T0,T1   the window [s] of --noise's std (the fit window,\n"
    "                         without the ramp); default the whole record\n"
    "  --noise-correlation RHO  AR(1) noise: neighbouring samples correlated\n"
    "                         by RHO in [0, 1) (default 0, white)\n"
    "  --seed N               the generator's seed (default 1)\n";

std::atomic<bool> g_stop{false};
// The first Ctrl-C or SIGTERM (a batch scheduler's wall-time limit) asks the
// solver to stop after its iteration; a second one kills the process at once
// by the default action (outputs are written under temporary names and
// renamed, so none is left looking complete).
extern "C" void OnInterrupt(int signal) {
  if (g_stop.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

std::atomic<int> g_signal{0};
// simulate: the first SIGINT or SIGTERM stops the run at its next output
// step (InterruptedError: nothing written, exit 128 + the signal); a second
// one kills the process at once.
extern "C" void OnStopSignal(int signal) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, signal)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

int Fit(const std::vector<std::string>& args) {
  std::string fit_path, out_dir;
  std::vector<std::string> profile;
  bool quiet = false, report = false;
  int threads = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kFitHelp, stdout);
      return 0;
    } else if (a == "--out" && i + 1 < args.size()) {
      out_dir = args[++i];
    } else if (a.rfind("--out=", 0) == 0) {
      out_dir = a.substr(6);
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--report") {
      report = true;
    } else if (a == "--profile" || a.rfind("--profile=", 0) == 0) {
      const std::string v = a == "--profile"
                                ? (i + 1 < args.size() ? args[++i] : "")
                                : a.substr(10);
      if (v.empty()) {
        std::fprintf(stderr, "hydrofit fit: --profile needs parameter names "
                     "(NAME,... as in fit.json) or all\n");
        return 1;
      }
      size_t start = 0;
      while (start <= v.size()) {
        const size_t comma = v.find(',', start);
        profile.push_back(v.substr(
            start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (a == "--threads" || a.rfind("--threads=", 0) == 0) {
      const std::string v = a == "--threads"
                                ? (i + 1 < args.size() ? args[++i] : "")
                                : a.substr(10);
      if (!hydrofit::cli::ParseThreads("fit", v, &threads)) return 1;
    } else if (!hydrofit::cli::TakePositional("fit", a, "fit file", &fit_path)) {
      return 1;
    }
  }
  if (fit_path.empty() || out_dir.empty()) {
    std::fprintf(stderr, "hydrofit fit: expected a fit file and --out DIR; "
                 "see 'hydrofit fit --help'\n");
    return 1;
  }
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  hydrofit::FitJobOptions o;
  o.progress = !quiet;
  o.stop = &g_stop;
  o.threads = threads;
  o.profile = profile;
  const hydrofit::FitJobResult r = hydrofit::RunFitJob(fit_path, out_dir, o);
  std::printf("hydrofit fit: %s after %d iterations, cost %.6g -> %.6g%s\n",
              r.fit.termination.substr(0, r.fit.termination.find(':')).c_str(),
              r.fit.iterations, r.fit.initial_cost, r.fit.final_cost,
              r.fit.interrupted ? " (interrupted: best estimate so far)" : "");
  for (size_t i = 0; i < r.fit.names.size(); ++i) {
    if (std::isnan(r.fit.std_error[i])) {
      // on an undetermined direction (see the warnings)
      std::printf("  %-28s %.6g +- undetermined (start %.6g)\n",
                  r.fit.names[i].c_str(), r.fit.value[i], r.fit.start[i]);
    } else {
      std::printf("  %-28s %.6g +- %.3g (start %.6g)\n", r.fit.names[i].c_str(),
                  r.fit.value[i], r.fit.std_error[i], r.fit.start[i]);
    }
  }
  for (const hydrofit::ProfileInterval& p : r.profiles) {
    std::printf("  %-28s profile 95 %% interval [%.6g%s, %.6g%s]\n",
                r.fit.names[p.parameter].c_str(), p.lower,
                p.lower_at_bound ? " (bound)" : "", p.upper,
                p.upper_at_bound ? " (bound)" : "");
  }
  if (!r.fit.start_runs.empty()) {
    std::printf("  multi-start: %zu starts, %zu distinct minim%s (fit.json "
                "multi_start)\n", r.fit.start_runs.size(), r.fit.minima.size(),
                r.fit.minima.size() == 1 ? "um" : "a");
  }
  for (const std::string& w : r.fit.warnings) {
    std::printf("  warning: %s\n", w.c_str());
  }
  std::printf("  results:  %s\n", r.fit_json.c_str());
  for (const std::string& f : r.fitted_cases) std::printf("  case:     %s\n", f.c_str());
  for (const std::string& f : r.comparisons) std::printf("  compared: %s\n", f.c_str());
  if (report) hydrofit::cli::ReportAfter("fit", out_dir);
  return 0;
}

int Record(const std::vector<std::string>& args) {
  std::string case_path, out;
  hydrofit::RecordJobOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--help" || a == "-h") {
      std::fputs(kRecordHelp, stdout);
      return 0;
    } else if (a == "--out" && has_value) {
      out = args[++i];
    } else if (a == "--channels" && has_value) {
      std::string list = args[++i];
      size_t start = 0;
      while (start <= list.size()) {
        const size_t comma = list.find(',', start);
        o.channels.push_back(list.substr(
            start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (a == "--noise" && has_value) {
      if (!ParseNumberArg("--noise", args[++i], &o.noise, "record")) return 1;
      if (o.noise < 0.0) {
        std::fprintf(stderr, "hydrofit record: --noise: expected >= 0\n");
        return 1;
      }
    } else if (a == "--noise-std" && has_value) {
      // V, or NAME=V,NAME=V
      const std::string list = args[++i];
      size_t start = 0;
      while (start <= list.size()) {
        const size_t comma = list.find(',', start);
        const std::string item = list.substr(
            start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t eq = item.find('=');
        double v;
        if (!ParseNumberArg("--noise-std", eq == std::string::npos
                                               ? item
                                               : item.substr(eq + 1),
                            &v, "record")) {
          return 1;
        }
        if (v < 0.0) {
          std::fprintf(stderr, "hydrofit record: --noise-std: got '%s', "
                       "expected a std >= 0\n", item.c_str());
          return 1;
        }
        if (eq == std::string::npos) {
          if (list.find(',') != std::string::npos || list.find('=') != std::string::npos) {
            std::fprintf(stderr, "hydrofit record: --noise-std: got '%s' in "
                         "'%s', expected NAME=V for every channel of a list\n",
                         item.c_str(), list.c_str());
            return 1;
          }
          o.noise_std_all = v;
        } else {
          o.noise_std[item.substr(0, eq)] = v;
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (a == "--noise-window" && has_value) {
      const std::string w = args[++i];
      const size_t comma = w.find(',');
      double t0, t1;
      if (comma == std::string::npos) {
        std::fprintf(stderr, "hydrofit record: --noise-window: got '%s', "
                     "expected T0,T1 [s]\n", w.c_str());
        return 1;
      }
      if (!ParseNumberArg("--noise-window", w.substr(0, comma), &t0, "record") ||
          !ParseNumberArg("--noise-window", w.substr(comma + 1), &t1, "record")) {
        return 1;
      }
      o.noise_window = std::make_pair(t0, t1);
    } else if (a == "--noise-correlation" && has_value) {
      if (!ParseNumberArg("--noise-correlation", args[++i],
                          &o.noise_correlation, "record")) {
        return 1;
      }
      if (!(o.noise_correlation >= 0.0 && o.noise_correlation < 1.0)) {
        std::fprintf(stderr, "hydrofit record: --noise-correlation: got %g, "
                     "expected a correlation in [0, 1)\n", o.noise_correlation);
        return 1;
      }
    } else if (a == "--seed" && has_value) {
      double seed;
      if (!ParseNumberArg("--seed", args[++i], &seed, "record")) return 1;
      if (seed < 0 || seed != std::floor(seed)) {
        std::fprintf(stderr, "hydrofit record: --seed: expected a "
                     "non-negative integer\n");
        return 1;
      }
      o.seed = static_cast<std::uint64_t>(seed);
    } else if (!hydrofit::cli::TakePositional("record", a, "case file", &case_path)) {
      return 1;
    }
  }
  if (case_path.empty() || out.empty() || o.channels.empty()) {
    std::fprintf(stderr, "hydrofit record: expected a case file, --channels "
                 "and --out FILE; see 'hydrofit record --help'\n");
    return 1;
  }
  if (hydrofit::cli::OutputIsTheInput("record", out, case_path, "case file")) {
    return 1;
  }
  if (o.noise > 0.0 && (o.noise_std_all || !o.noise_std.empty())) {
    std::fprintf(stderr, "hydrofit record: --noise and --noise-std both "
                 "given; expected one of them (relative or absolute noise)\n");
    return 1;
  }
  const long rows = hydrofit::RunRecordJob(case_path, out, o);
  std::printf("hydrofit record: %ld rows in %s\n", rows, out.c_str());
  return 0;
}

int Simulate(const std::vector<std::string>& args) {
  std::string case_path, out_dir;
  bool quiet = false, report = false;
  int threads = 0;
  std::vector<std::string> channel_patterns;
  bool openfast = false, netcdf = false;
  double stats_from = 0.0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kSimulateHelp, stdout);
      return 0;
    } else if (a == "--channels" || a.rfind("--channels=", 0) == 0) {
      if (a == "--channels" && i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrofit simulate: --channels needs a list of "
                     "channel names or globs, e.g. heave,pitch\n");
        return 1;
      }
      const std::string list = a == "--channels" ? args[++i] : a.substr(11);
      size_t start = 0;
      while (true) {
        const size_t comma = list.find(',', start);
        const std::string item = list.substr(
            start, comma == std::string::npos ? std::string::npos
                                              : comma - start);
        if (item.empty()) {
          std::fprintf(stderr, "hydrofit simulate: --channels: got '%s', "
                       "expected channel names or globs separated by single "
                       "commas (no empty item)\n", list.c_str());
          return 1;
        }
        channel_patterns.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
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
    } else if (a == "--openfast") {
      openfast = true;
    } else if (a == "--netcdf") {
      netcdf = true;
    } else if (a == "--stats-from" || a.rfind("--stats-from=", 0) == 0) {
      if (a == "--stats-from" && i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrofit simulate: --stats-from needs a time "
                     "[s] or 'ramp'\n");
        return 1;
      }
      const std::string v = a == "--stats-from" ? args[++i] : a.substr(13);
      if (v == "ramp") {
        stats_from = -1.0;
      } else {
        double x = 0.0;
        if (!ParseNumberArg("--stats-from", v, &x, "simulate")) return 1;
        if (x < 0.0) {
          std::fprintf(stderr, "hydrofit simulate: --stats-from: got %s, "
                       "expected a time >= 0 [s] or 'ramp'\n", v.c_str());
          return 1;
        }
        stats_from = x;
      }
    } else if (a == "--report") {
      report = true;
    } else if (a == "--threads" || a.rfind("--threads=", 0) == 0) {
      const std::string v = a == "--threads"
                                ? (i + 1 < args.size() ? args[++i] : "")
                                : a.substr(10);
      if (!hydrofit::cli::ParseThreads("simulate", v, &threads)) return 1;
    } else if (!hydrofit::cli::TakePositional("simulate", a, "case file", &case_path)) {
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
  options.threads = threads;
  options.channel_patterns = channel_patterns;
  options.openfast = openfast;
  options.netcdf = netcdf;
  options.stats_from = stats_from;
  options.stop = &g_signal;
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  const hydrofit::SimulateResult r =
      hydrofit::RunSimulate(case_path, out_dir, options);
  std::printf("hydrofit simulate: %ld samples in %.2f s wall time\n", r.samples,
              r.wall_time);
  std::printf("  time series: %s\n", r.timeseries_path.c_str());
  if (!r.openfast_path.empty()) {
    std::printf("  OpenFAST:    %s\n", r.openfast_path.c_str());
  }
  if (!r.netcdf_path.empty()) {
    std::printf("  NetCDF:      %s\n", r.netcdf_path.c_str());
  }
  std::printf("  summary:     %s\n  resolved:    %s\n",
              r.summary_path.c_str(), r.resolved_path.c_str());
  if (report) hydrofit::cli::ReportAfter("simulate", out_dir);
  return 0;
}

// The main help: the built-in commands, then the registered ones, then the
// options.
void PrintMainHelp(FILE* to) {
  std::fputs(kMainHelp, to);
  std::vector<hydrofit::cli::Command> commands =
      hydrofit::cli::RegisteredCommands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) {
              return std::strcmp(a.name, b.name) < 0;
            });
  for (const auto& c : commands) {
    std::fprintf(to, "  %s\n", c.usage);
    std::string summary = c.summary;
    size_t start = 0;
    while (start < summary.size()) {
      size_t end = summary.find('\n', start);
      if (end == std::string::npos) end = summary.size();
      std::fprintf(to, "                                 %s\n",
                   summary.substr(start, end - start).c_str());
      start = end + 1;
    }
  }
  std::fputs(kMainHelpTail, to);
}

std::string CommandNames() {
  std::vector<std::string> names = {"simulate", "irf", "fit", "record"};
  for (const auto& c : hydrofit::cli::RegisteredCommands()) {
    names.push_back(c.name);
  }
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) {
    s += (i == 0 ? "" : ", ") + names[i];
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" ||
      args[0] == "help") {
    PrintMainHelp(args.empty() ? stderr : stdout);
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
    if (command == "irf") return Irf(args);
    if (command == "fit") return Fit(args);
    if (command == "record") return Record(args);
    for (const auto& c : hydrofit::cli::RegisteredCommands()) {
      if (command == c.name) return c.run(args);
    }
    std::fprintf(stderr,
                 "hydrofit: unknown command '%s'; expected one of: %s. "
                 "See 'hydrofit --help'\n",
                 command.c_str(), CommandNames().c_str());
    return 1;
  } catch (const hydrofit::InputError& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const hydrofit::DivergenceError& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const hydrofit::InterruptedError& e) {
    std::fprintf(stderr, "hydrofit %s: %s\n", command.c_str(), e.what());
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 3;
  }
}
