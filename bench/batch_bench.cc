// Batch speed (issue 16): the seed study of docs/batch.md (the ISSC TLP in
// the Bretschneider sea, 20 seeds, 200 s each) on 1 and 2 threads, each run
// a simulation on one thread. Counters: runs per wall second and simulated
// seconds per wall second over the whole batch (reading, writing and the
// summary included). The tables of both are the same but for the wall
// times (batch_test); their ratio is what the threads buy. Run:
// ./build/bench/batch_bench (docs/benchmarks.md). Compare ratios from one
// run.

#include <chrono>
#include <string>

#include <benchmark/benchmark.h>

#include "hydrofit/batch.h"

namespace hydrofit {
namespace {

void BM_SeedStudy(benchmark::State& state) {
  const std::string batch = std::string(HYDROFIT_SOURCE_DIR) +
                            "/data/issc_tlp/batch_seeds.yaml";
  constexpr double kDuration = 200.0;
  double runs = 0.0, wall = 0.0;
  for (auto _ : state) {
    BatchOptions o;
    o.progress = false;
    o.threads = static_cast<int>(state.range(0));
    o.overrides.resize(1);
    std::string error;
    ParseKeyOverride("simulation.duration=200", &o.overrides[0], &error);
    const auto start = std::chrono::steady_clock::now();
    const BatchResult r =
        RunBatch(batch, "/tmp/hydrofit_batch_bench", o);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                          start)
                .count();
    runs += static_cast<double>(r.runs.size());
  }
  state.counters["runs_per_wall_s"] = runs / wall;
  state.counters["simulated_s_per_wall_s"] = runs * kDuration / wall;
}

BENCHMARK(BM_SeedStudy)
    ->Arg(1)->Arg(2)
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hydrofit

BENCHMARK_MAIN();
