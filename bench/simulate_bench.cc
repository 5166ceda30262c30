// Forward-simulation speed: the seed's TLP in the paper's Bretschneider sea
// with current (data/issc_tlp/bretschneider_current.yaml), 600 s simulated,
// with the double and the Jet scalar. Reports simulated seconds per wall
// second (counter sim_s_per_wall_s). Run: ./build/bench/simulate_bench
// (docs/benchmarks.md). No thresholds: these machines are shared and noisy,
// compare ratios measured in one run.

#include <string>

#include <benchmark/benchmark.h>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"

namespace hydrofit {
namespace {

Model TlpModel(double duration) {
  CaseConfig c = ReadCase(std::string(HYDROFIT_SOURCE_DIR) +
                          "/data/issc_tlp/bretschneider_current.yaml");
  c.simulation.duration = duration;
  return BuildModel(c);
}

template <typename T>
void BM_TlpBretschneider(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const Model model = TlpModel(duration);
  Parameters<T> params = Parameters<T>::FromModel(model);
  if constexpr (kIsJet<T>) {
    // seed one derivative per group coefficient, as a fit would
    for (size_t i = 0; i < params.cd.size(); ++i) {
      const int slot = model.members[i].group_index;
      params.cd[i][0].v[slot] = 1.0;
      params.cd[i][1].v[slot] = 1.0;
    }
    params.current_speed.v[2] = 1.0;
  }
  double last_surge = 0.0;
  for (auto _ : state) {
    Simulator<T> sim(model, params);
    sim.Run([&](const StepRecord<T>& r) { last_surge = Value(r.state(0)); });
    benchmark::DoNotOptimize(last_surge);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      duration * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["steps"] = model.n_steps;
}

BENCHMARK_TEMPLATE(BM_TlpBretschneider, double)
    ->Arg(600)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_TEMPLATE(BM_TlpBretschneider, Jet)
    ->Arg(600)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hydrofit

BENCHMARK_MAIN();
