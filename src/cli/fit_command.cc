// `hydrofit fit FIT.yaml --out DIR` and `hydrofit record CASE.yaml
// --channels A,B --out FILE.csv` (include/hydrofit/fit_job.h,
// docs/cli.md#hydrofit-fit, docs/cli.md#hydrofit-record).

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/mpi_ranks.h"
#include "cli/report_after.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_job.h"

namespace {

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

int Fit(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "fit",
      "Fits the parameters of FIT.yaml (docs/fit_reference.md: records, each "
      "with the case that reproduces it and the channels compared; "
      "parameters with start, bounds and priors; solver options) by Ceres "
      "least squares with the forward simulator as the residual model, "
      "derivatives by automatic differentiation through the whole "
      "simulation.\n"
      "\n"
      "Ctrl-C or SIGTERM stops after the current iteration and still writes "
      "the best estimate so far (fit.json says interrupted: true); a second "
      "one aborts at once and writes nothing.");
  std::string fit_path, out_dir;
  hydrofit::FitJobOptions o;
  bool quiet = false, report = false;
  cl.Positional("FIT.yaml", "fit file", "the fit file", &fit_path);
  cl.Out(&out_dir, "DIR", "output directory (created if missing)");
  cl.Set(&o.overrides, "the fit file");
  cl.List("--profile", "NAME,...|all",
          "after the fit, the profile-likelihood 95 % interval of each named "
          "parameter (or all): the values where the cost, the others solved "
          "for, rises by 3.84 s^2 / 2; it respects the bounds (fit.json "
          "parameters[].profile)",
          &o.profile);
  cl.Threads(&o.threads,
             "simulate the records, and run the starts of a multi-start fit, "
             "on N threads (default: all cores; the results are a serial "
             "fit's)");
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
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
      "                                for every fitted channel\n"
      "\n"
      "Under mpirun (a build with MPI) the ranks share the records, record r on\n"
      "rank r mod the ranks; rank 0 solves and writes DIR. The fit is a serial\n"
      "fit's to the last bit (docs/fit_reference.md).\n");
  if (const auto status = cl.Parse(args)) return *status;

  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  o.progress = !quiet;
  o.stop = &g_stop;
  // under mpirun the ranks share the records; rank 0 fits and reports, the
  // others end as it does, quietly
  hydrofit::cli::MpiJob mpi;
  o.ranks = mpi.fit_ranks();
  if (!mpi.root()) {
    try {
      hydrofit::RunFitJob(fit_path, out_dir, o);
      return 0;
    } catch (const hydrofit::InputError&) {
      return 1;
    } catch (const hydrofit::DivergenceError&) {
      return 2;
    } catch (const std::exception&) {
      return 3;
    }
  }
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
  hydrofit::cli::CommandLine cl(
      "record",
      "Simulates CASE.yaml and writes the channels as a record file (header "
      "'name [unit]', time first, angles in deg) with Gaussian noise, from a "
      "seeded generator per channel (same seed and channel name, same noise, "
      "whatever the other channels and their order). Channels: surge, sway, "
      "heave, roll, pitch, yaw, surge_vel, sway_vel, heave_vel, surge_acc, "
      "sway_acc, heave_acc, tendon_<name>_tension and the case's load "
      "columns KIND_fx ... KIND_mz (an unknown name lists the case's). Use "
      "it to make reference records and to check what a "
      "planned test can identify.");
  std::string case_path, out;
  hydrofit::RecordJobOptions o;
  bool quiet = false;
  cl.Positional("CASE.yaml", "case file", "the case file", &case_path);
  cl.List("--channels", "A,B,...",
          "the channels of the record, in order: names or shell globs (* ? "
          "[...]) of them, e.g. surge,pitch,tendon_*_tension (a glob adds "
          "the channels it matches in the case's order)",
          &o.channels, true);
  cl.Out(&out, "FILE.csv",
         "the record file (its folder is created if missing)");
  cl.Set(&o.overrides, "the case");
  cl.Number("--noise", "F",
            "noise std F times each channel's std over the noise window "
            "(default 0)",
            &o.noise, hydrofit::cli::NonNegative());
  cl.Option("--noise-std", "V|A=V,...",
            "noise std V for every channel, or A=V,... per channel (others "
            "0), in the file's units (deg for angles); instead of --noise",
            [&o](const std::string& list) {
              for (const std::string& item : hydrofit::cli::SplitCommas(list)) {
                const size_t eq = item.find('=');
                const std::string text =
                    eq == std::string::npos ? item : item.substr(eq + 1);
                double v = 0.0;
                if (!hydrofit::cli::ParseNumber(text, &v)) {
                  return "got '" + text + "', expected a number";
                }
                if (v < 0.0) return "got '" + item + "', expected a std >= 0";
                if (eq == std::string::npos) {
                  if (list.find_first_of(",=") != std::string::npos) {
                    return "got '" + item + "' in '" + list +
                           "', expected NAME=V for every channel of a list";
                  }
                  o.noise_std_all = v;
                } else {
                  o.noise_std[item.substr(0, eq)] = v;
                }
              }
              return std::string();
            });
  cl.Option("--noise-window", "T0,T1",
            "the window [s] of --noise's std (the fit window, without the "
            "ramp); default the whole record",
            [&o](const std::string& w) {
              const size_t comma = w.find(',');
              double t0 = 0.0, t1 = 0.0;
              if (comma == std::string::npos ||
                  !hydrofit::cli::ParseNumber(w.substr(0, comma), &t0) ||
                  !hydrofit::cli::ParseNumber(w.substr(comma + 1), &t1)) {
                return "got '" + w + "', expected T0,T1 [s]";
              }
              o.noise_window = std::make_pair(t0, t1);
              return std::string();
            });
  cl.Number("--noise-correlation", "RHO",
            "AR(1) noise: neighbouring samples correlated by RHO in [0, 1) "
            "(default 0, white)",
            &o.noise_correlation, [](double x) {
              return x >= 0.0 && x < 1.0 ? std::string()
                                         : "a correlation in [0, 1)";
            });
  cl.Option("--seed", "N", "the generator's seed (default 1)",
            [&o](const std::string& v) {
              double seed = 0.0;
              if (!hydrofit::cli::ParseNumber(v, &seed) || seed < 0 ||
                  seed != std::floor(seed) || seed > 9.007199254740992e15) {
                return "got '" + v +
                       "', expected a whole number from 0 to 2^53";
              }
              o.seed = static_cast<std::uint64_t>(seed);
              return std::string();
            });
  cl.Quiet(&quiet);
  if (const auto status = cl.Parse(args)) return *status;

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

const hydrofit::cli::Registrar kFit{
    {"fit",
     "fit coefficients to records; DIR/fit.json,\n"
     "DIR/fitted_case_<record>.yaml, DIR/comparison_<record>.csv",
     Fit}};
const hydrofit::cli::Registrar kRecord{
    {"record", "a synthetic record (simulation + noise)", Record}};

}  // namespace
