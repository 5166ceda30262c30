// `hydrofit batch BATCH.yaml --out DIR`: one case over a set of variations,
// the runs in parallel (include/hydrofit/batch.h, docs/batch.md).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
  // a seed study's statistics as batch.json's summary has them (a
  // matrix's, by group, are there too): the mean with its interval, and a
  // max's or min's Gumbel most probable value with its
  if (seeds_only) {
    const nlohmann::json summary =
        nlohmann::json::parse(std::ifstream(r.json)).at("summary");
    const nlohmann::json& stats = summary.at(0).at("statistics");
    auto number = [](const nlohmann::json& v) {
      return v.is_number() ? v.get<double>() : NAN;
    };
    for (const std::string& name : r.config.statistics) {
      const nlohmann::json& st = stats.at(name);
      const std::string unit = st.value("unit", "");
      std::printf("  %-28s mean %.6g %s over %d runs", name.c_str(),
                  number(st.at("mean")), unit.c_str(), st.value("runs", 0));
      if (st.at("ci95_of_mean").is_array()) {
        std::printf(" (95 %%: %.6g to %.6g)",
                    number(st.at("ci95_of_mean").at(0)),
                    number(st.at("ci95_of_mean").at(1)));
      }
      std::printf("\n");
      if (st.contains("gumbel")) {
        const nlohmann::json& g = st.at("gumbel");
        std::printf("  %-28s Gumbel most probable %.6g %s (95 %%: %.6g to "
                    "%.6g)\n",
                    "", number(g.at("most_probable")), unit.c_str(),
                    number(g.at("most_probable_ci95").at(0)),
                    number(g.at("most_probable_ci95").at(1)));
      }
    }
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
