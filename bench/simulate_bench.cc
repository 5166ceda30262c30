// Forward-simulation speed: the seed's TLP in the paper's Bretschneider sea
// with current, 600 s simulated: the Morison method
// (data/issc_tlp/bretschneider_current.yaml) with the double and a Jet of 3
// slots (the group C_d and the current, as a fit of 3 would), the sea summed
// directly or precomputed (the lattice filled in the run, or already);
// the potential method (bretschneider_current_potential.yaml) with double,
// its memory by convolution or by state space. Reports simulated seconds per wall second (counter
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

Model TlpModel(double duration, const char* file = "bretschneider_current",
               KinematicsMethod kinematics = KinematicsMethod::kAuto,
               RadiationMemory memory = RadiationMemory::kConvolution) {
  CaseConfig c = ReadCase(std::string(HYDROFIT_SOURCE_DIR) +
                          "/data/issc_tlp/" + file + ".yaml");
  c.simulation.duration = duration;
  c.simulation.kinematics = kinematics;
  c.potential.memory = memory;
  return BuildModel(c);
}

// range(0): simulated seconds; range(1): the sea, 0 summed directly
// (simulation.kinematics direct), 1 precomputed with the lattice filled
// inside the timed run (a first run), 2 precomputed with the lattice
// already filled (every later run of a fit)
template <typename T>
void BM_TlpBretschneider(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const int sea = static_cast<int>(state.range(1));
  auto build = [&] {
    return TlpModel(duration, "bretschneider_current",
                    sea == 0 ? KinematicsMethod::kDirect
                             : KinematicsMethod::kPrecomputed);
  };
  Model model = build();
  auto params_of = [&](const Model& m) {
    Parameters<T> params = Parameters<T>::FromModel(m);
    if constexpr (kIsJet<T>) {
      // seed one derivative per group coefficient, as a fit would
      for (size_t i = 0; i < params.cd.size(); ++i) {
        const int slot = m.members[i].group_index;
        params.cd[i][0].v[slot] = 1.0;
        params.cd[i][1].v[slot] = 1.0;
      }
      params.current_speed.v[2] = 1.0;
    }
    return params;
  };
  double last_surge = 0.0;
  auto run = [&] {
    const Parameters<T> params = params_of(model);
    Simulator<T> sim(model, params);
    sim.Run([&](const StepRecord<T>& r) { last_surge = Value(r.state(0)); });
  };
  if (sea == 2) run();  // fills the lattice
  double memory_mb = 0.0;
  for (auto _ : state) {
    if (sea == 1) {
      state.PauseTiming();
      model = build();
      state.ResumeTiming();
    }
    run();
    benchmark::DoNotOptimize(last_surge);
  }
  if (const auto* f =
          dynamic_cast<const PrecomputedWaveField*>(model.waves.get())) {
    memory_mb = f->stats().memory_mb;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      duration * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["steps"] = model.n_steps;
  state.counters["lattice_mb"] = memory_mb;
}

// range(1): the memory, 0 convolution, 1 state space (potential.memory)
void BM_TlpBretschneiderPotential(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const Model model = TlpModel(
      duration, "bretschneider_current_potential", KinematicsMethod::kAuto,
      state.range(1) == 0 ? RadiationMemory::kConvolution
                          : RadiationMemory::kStateSpace);
  {  // the lattice filled, as in a fit
    const Parameters<double> params = Parameters<double>::FromModel(model);
    Simulator<double> sim(model, params);
    sim.Run({});
  }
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
    ->ArgsProduct({{600}, {0, 1, 2}})
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_TEMPLATE(BM_TlpBretschneider, JetN<3>)
    ->ArgsProduct({{600}, {0, 2}})
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_TlpBretschneiderPotential)
    ->ArgsProduct({{600}, {0, 1}})
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_PotentialConvolutionShare)
    ->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hydrofit

BENCHMARK_MAIN();
