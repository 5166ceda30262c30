// `hydrofit simulate CASE.yaml --out DIR`: a forward run of a case
// (include/hydrofit/simulate.h, docs/cli.md#hydrofit-simulate).

#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/simulate.h"

namespace {

int Simulate(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "simulate",
      "Runs the forward simulation of CASE.yaml (docs/case_reference.md has "
      "every key): nonlinear 6-DOF rigid body, loads over the instantaneous "
      "wetted length of the members (Froude-Krylov + hydrostatic, relative-"
      "velocity drag, and with method morison the members' added mass; with "
      "method potential radiation (A_inf + memory) and diffraction from a BEM "
      "database instead), tendons, extra restoring and damping, fixed-step "
      "RK4.");
  std::string case_path, out_dir, stats;
  hydrofit::SimulateOptions o;
  bool quiet = false, report = false;
  cl.Positional("CASE.yaml", "case file",
                "the case file; paths inside it are relative to it",
                &case_path);
  cl.Out(&out_dir, "DIR",
         "output directory (created if missing; files in it are replaced "
         "only when the run succeeds)");
  cl.Set(&o.overrides, "the case");
  cl.List("--channels", "A,B,...",
          "the columns of timeseries.csv: channel names or shell globs (* ? "
          "[...]), e.g. heave,pitch,tendon_*_tension; time always comes "
          "first; default every channel (summary.json has every channel's "
          "statistics either way)",
          &o.channel_patterns);
  cl.Flag("--openfast",
          "also write DIR/timeseries.out: the same columns in OpenFAST's text "
          "output format (Time, tab-separated, units in parentheses)",
          &o.openfast);
  cl.Flag("--netcdf",
          "also write DIR/timeseries.nc: the same columns as a NetCDF file "
          "(time coordinate, units) for xarray",
          &o.netcdf);
  cl.Option("--stats-from", "T|ramp",
            "summary.json's channel statistics over t >= T [s] only ('ramp': "
            "the case's ramp_time); default the whole run",
            [&o](const std::string& v) {
              if (v == "ramp") {
                o.stats_from = -1.0;
                return std::string();
              }
              double x = 0.0;
              if (!hydrofit::cli::ParseNumber(v, &x) || x < 0.0) {
                return "got '" + v + "', expected a time >= 0 [s] or 'ramp'";
              }
              o.stats_from = x;
              return std::string();
            });
  cl.Threads(&o.threads,
             "threads (default: all cores) for filling a precomputed sea and, "
             "when no DOF is free (all prescribed or held), for the output "
             "steps, shared out in time; the results are the same to the "
             "last bit for any N");
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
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
      "  DIR/case.resolved.yaml the case with every default filled in (and\n"
      "                         every --set applied)\n"
      "\n"
      "If the simulation diverges, the message names the time, degree of\n"
      "freedom and value, and the partial time series is left as\n"
      "DIR/timeseries.csv.partial (exit status 2). Ctrl-C or SIGTERM stops\n"
      "the run at its next output step and writes nothing (exit status 130\n"
      "or 143).\n");
  if (const auto status = cl.Parse(args)) return *status;

  o.progress = !quiet;
  o.stop = hydrofit::cli::InstallStopSignals();
  const hydrofit::SimulateResult r =
      hydrofit::RunSimulate(case_path, out_dir, o);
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

const hydrofit::cli::Registrar kSimulate{
    {"simulate",
     "forward simulation of a case (method morison or potential);\n"
     "DIR/timeseries.csv, DIR/summary.json, DIR/case.resolved.yaml",
     Simulate}};

}  // namespace
