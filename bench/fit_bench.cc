// Identification speed (issue 4): one Jacobian evaluation with 8 free
// parameters (automatic differentiation through the whole simulation, one
// Jet pass) against one double forward run of the same case, and a whole fit
// of the shipped example (data/issc_tlp/fit_example/fit_cd.yaml). Run:
// ./build/bench/fit_bench (docs/benchmarks.md). Compare ratios from one run.

#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "hydrofit/case_io.h"
#include "hydrofit/fit.h"
#include "hydrofit/fit_job.h"

namespace hydrofit {
namespace {

const std::string kExample =
    std::string(HYDROFIT_SOURCE_DIR) + "/data/issc_tlp/fit_example/";

struct Setup {
  Model model;
  std::vector<FitRecord> records;
  std::vector<FitParameter> params;
  std::vector<double> values;
};

Setup MakeSetup() {
  Setup s{BuildModel(ReadCase(kExample + "truth.yaml")), {}, {}, {}};
  RecordChannel ch;
  ch.quantity.name = "surge";
  for (int i = 0; i <= s.model.n_steps; i += s.model.output_every) {
    ch.time.push_back(i * s.model.time_step);
  }
  ch.value.assign(ch.time.size(), 0.0);
  // 8 parameters: drag and added mass of both groups, current speed and
  // direction, linear and quadratic surge damping
  const std::vector<FitParameter> p = {
      {"cd.columns", FitParameterKind::kDrag, "columns"},
      {"cd.pontoons", FitParameterKind::kDrag, "pontoons"},
      {"ca.columns", FitParameterKind::kAddedMass, "columns"},
      {"ca.pontoons", FitParameterKind::kAddedMass, "pontoons"},
      {"current_speed", FitParameterKind::kCurrentSpeed},
      {"current_direction", FitParameterKind::kCurrentDirection},
      {"linear_damping.surge", FitParameterKind::kLinearDamping},
      {"quadratic_damping.surge", FitParameterKind::kQuadraticDamping}};
  s.params = p;
  s.values = {1.0, 1.0, 1.0, 1.0, 0.91, 0.1, 1e5, 1e6};
  for (size_t i = 0; i < s.params.size(); ++i) s.params[i].start = s.values[i];
  s.records = {{"surge", &s.model, {ch}}};
  return s;
}

void BM_ForwardDouble(benchmark::State& state) {
  const Setup s = MakeSetup();
  for (auto _ : state) {
    std::vector<std::vector<double>> sim;
    SimulateChannels(s.model, Parameters<double>::FromModel(s.model),
                     s.records[0].channels, &sim);
    benchmark::DoNotOptimize(sim);
  }
  state.counters["simulated_s"] = s.model.n_steps * s.model.time_step;
}

void BM_Jacobian8Parameters(benchmark::State& state) {
  const Setup s = MakeSetup();
  for (auto _ : state) {
    const Eigen::MatrixXd j = FitJacobian(s.records, s.params, s.values, false);
    benchmark::DoNotOptimize(j.data());
  }
  state.counters["parameters"] = s.params.size();
}

void BM_FitShippedExample(benchmark::State& state) {
  for (auto _ : state) {
    FitJobOptions o;
    o.progress = false;
    const FitJobResult r =
        RunFitJob(kExample + "fit_cd.yaml", "/tmp/hydrofit_fit_bench", o);
    state.counters["iterations"] = r.fit.iterations;
  }
}

BENCHMARK(BM_ForwardDouble)->Iterations(3)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_Jacobian8Parameters)
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_FitShippedExample)
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hydrofit

BENCHMARK_MAIN();
