// `hydrofit batch BATCH.yaml --out DIR`: one case over a set of variations,
// the runs in parallel (include/hydrofit/batch.h, docs/batch.md).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/mpi_ranks.h"
#include "cli/report_after.h"
#include "hydrofit/errors.h"
#include "hydrofit/batch.h"

namespace {

int Batch(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "batch",
      "Runs one case (or one fit file: a fit per run) over a set of "
      "variations: lists or ranges of values for "
      "any key paths (waves.seed, waves.height, current.speed, ...), "
      "combined as a product or a zip, or a table of runs (a CSV file, a "
      "column per key path). Each run writes its own folder "
      "DIR/runs/NNNN (its summary, resolved case and the statistics' "
      "channels); the batch writes DIR/batch.csv (a row per run: the varied "
      "values, the statistics, wall time, status) and DIR/batch.json (the "
      "same, and per statistic its mean, spread and standard error over the "
      "runs). A run that fails is recorded with its error and the others go "
      "on.");
  std::string batch_path, out_dir;
  bool quiet = false, report = false;
  hydrofit::BatchOptions o;
  cl.Positional("BATCH.yaml", "batch file", "the batch (docs/batch.md)",
                &batch_path);
  cl.Out(&out_dir, "DIR", "output directory (created if missing)");
  cl.Set(&o.overrides, "the case (a batch of fits: the fit file), for every run");
  cl.Threads(&o.threads,
             "run N runs at a time (default: all cores; under mpirun, per "
             "rank, the machine's cores shared among its ranks; the results "
             "are a serial batch's)");
  cl.Flag("--resume",
          "keep the runs already complete in DIR (same overrides) and run "
          "the others",
          &o.resume);
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
      "outputs (docs/batch.md):\n"
      "  DIR/batch.csv        run, status, the varied keys, the statistics,\n"
      "                       wall_time, error\n"
      "  DIR/batch.json       the plan, every run, and per statistic the runs,\n"
      "                       mean, std, min, max, std_error_of_mean\n"
      "  DIR/runs/NNNN/       each run's summary.json, case.resolved.yaml,\n"
      "                       timeseries.csv (the statistics' channels)\n"
      "  DIR/report.html      with --report: the statistics against the varied\n"
      "                       values, and a seed study's extremes on Gumbel paper\n"
      "\n"
      "Ctrl-C or SIGTERM starts no new run, stops the running ones and writes\n"
      "what finished (complete: false; exit 130 or 143); --resume runs the\n"
      "rest. Exit 4 when every run finished but some failed.\n"
      "\n"
      "Under mpirun (a build with MPI: Debian's libopenmpi-dev) the ranks\n"
      "share the runs, each taking the next when it is free; rank 0 writes\n"
      "the tables, every rank its runs' folders (DIR on a path all see).\n"
      "--threads is then per rank (default: the machine's cores shared among\n"
      "its ranks). The table is a serial batch's but for the wall times.\n");
  if (const auto status = cl.Parse(args)) return *status;
  hydrofit::cli::MpiJob mpi;
  o.ranks = mpi.ranks();
  o.progress = !quiet;
  o.stop = hydrofit::cli::InstallStopSignals();
  if (!mpi.root()) {
    // rank 0 reports; the others end as it does, quietly
    try {
      const hydrofit::BatchResult r = hydrofit::RunBatch(batch_path, out_dir, o);
      return r.failed > 0 ? 4 : 0;
    } catch (const hydrofit::InputError&) {
      return 1;
    } catch (const hydrofit::InterruptedError& e) {
      return 128 + e.signal();
    } catch (const std::exception&) {
      return 3;
    }
  }
  const hydrofit::BatchResult r = hydrofit::RunBatch(batch_path, out_dir, o);
  std::printf("hydrofit batch: %zu runs, %d failed, %.1f s", r.runs.size(),
              r.failed, r.wall_time);
  if (r.ranks > 1) {
    std::printf(" on %d ranks of %d thread%s", r.ranks, r.threads,
                r.threads == 1 ? "" : "s");
  }
  std::printf("\n");
  bool seeds_only = true;
  for (const std::string& key : hydrofit::BatchKeys(r.config)) {
    seeds_only = seeds_only && key == "waves.seed";
  }
  // the means over the seeds (a matrix's statistics by group are in
  // batch.json)
  for (size_t s = 0; seeds_only && s < r.config.statistics.size(); ++s) {
    double sum = 0.0;
    int n = 0;
    for (const hydrofit::BatchRunResult& run : r.runs) {
      if (std::isfinite(run.statistics[s])) {
        sum += run.statistics[s];
        ++n;
      }
    }
    std::printf("  %-32s mean %.6g %s over %d runs\n",
                r.config.statistics[s].c_str(), n ? sum / n : NAN,
                r.statistic_units[s].c_str(), n);
  }
  std::printf("  results: %s\n           %s\n", r.csv.c_str(), r.json.c_str());
  if (report) hydrofit::cli::ReportAfter("batch", out_dir);
  return r.failed > 0 ? 4 : 0;
}

const hydrofit::cli::Registrar kBatch{
    {"batch",
     "one case over lists or ranges of any keys (seeds,\nsea states, "
     "currents), runs in parallel;\nDIR/batch.csv, DIR/batch.json, "
     "DIR/runs/NNNN/",
     Batch}};

}  // namespace
