// Forward-simulation speed: the seed's TLP in the paper's Bretschneider sea
// with current, 600 s simulated: the Morison method
// (data/issc_tlp/bretschneider_current.yaml) with the double and the Jet
// scalar, the potential method (bretschneider_current_potential.yaml) with
// double. Reports simulated seconds per wall second (counter
// sim_s_per_wall_s), and for the potential method the share of the
// right-hand side's time spent in the radiation convolution
// (BM_PotentialConvolutionShare, counter convolution_share). Run: ./build/bench/simulate_bench
// (docs/benchmarks.md). No thresholds: these machines are shared and noisy,
// compare ratios measured in one run.

#include <time.h>

#include <chrono>
#include <string>

#include <benchmark/benchmark.h>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"

namespace hydrofit {
namespace {

Model TlpModel(double duration, const char* file = "bretschneider_current") {
  CaseConfig c = ReadCase(std::string(HYDROFIT_SOURCE_DIR) +
                          "/data/issc_tlp/" + file + ".yaml");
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

void BM_TlpBretschneiderPotential(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const Model model = TlpModel(duration, "bretschneider_current_potential");
  const Parameters<double> params = Parameters<double>::FromModel(model);
  double last_surge = 0.0;
  for (auto _ : state) {
    Simulator<double> sim(model, params);
    sim.Run([&](const StepRecord<double>& r) { last_surge = r.state(0); });
    benchmark::DoNotOptimize(last_surge);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      duration * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["kernel_lags"] = model.potential.kernel.size();
}

// One right-hand-side evaluation of the potential method at a state in the
// irregular sea, with the memory integral (a full history) and without it;
// convolution_share = 1 - t_without / t_with, timed in the same run on the
// thread's CPU clock (less sensitive to other jobs than the wall clock).
void BM_PotentialConvolutionShare(benchmark::State& state) {
  const Model model = TlpModel(600.0, "bretschneider_current_potential");
  const Parameters<double> params = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, params);
  RadiationHistory<double> history(
      static_cast<int>(model.potential.kernel.size()) / 2 + 2);
  State<double> y = dyn.InitialState();
  y(3) = 0.3;   // surge velocity [m/s]
  y(10) = 0.01;  // pitch rate [rad/s]
  for (int i = 0; i < static_cast<int>(model.potential.kernel.size()); ++i) {
    history.Push(dyn.RadiationVelocity(y));
  }
  State<double> ydot;
  const int n = 2000;
  double with = 0.0, without = 0.0;
  auto cpu = []() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  for (auto _ : state) {
    const double t0 = cpu();
    dyn.SetRadiationStage(&history, 0.5);
    for (int i = 0; i < n; ++i) dyn.Evaluate(300.0 + 0.05 * i, y, &ydot, nullptr);
    const double t1 = cpu();
    dyn.SetRadiationStage(nullptr, 0.0);
    for (int i = 0; i < n; ++i) dyn.Evaluate(300.0 + 0.05 * i, y, &ydot, nullptr);
    const double t2 = cpu();
    with += t1 - t0;
    without += t2 - t1;
    benchmark::DoNotOptimize(ydot);
  }
  state.counters["convolution_share"] = 1.0 - without / with;
  state.counters["us_per_rhs_with_memory"] =
      1e6 * with / (n * state.iterations());
  state.counters["us_per_rhs_without_memory"] =
      1e6 * without / (n * state.iterations());
}

BENCHMARK_TEMPLATE(BM_TlpBretschneider, double)
    ->Arg(600)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_TEMPLATE(BM_TlpBretschneider, Jet)
    ->Arg(600)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_TlpBretschneiderPotential)
    ->Arg(600)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_PotentialConvolutionShare)
    ->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hydrofit

BENCHMARK_MAIN();
