// Identification speed: the cost of one Jacobian (automatic
// differentiation through the whole simulation, one Jet pass of the
// narrowest width with a slot per parameter) in double forward runs of the
// same case, for 1, 3 and 8 parameters, in the shipped regular-wave example
// (truth.yaml, 120 s) and in the Bretschneider sea (600 s, the precomputed
// sea); whole fits of the shipped examples (fit_cd.yaml, fit_joint.yaml);
// and a fit of two records on 1 and 2 threads.
// Counter jacobian_in_double_runs: the Jacobian's wall time over a double
// run's, both measured inside the benchmark. Run: ./build/bench/fit_bench
// (docs/benchmarks.md). Compare ratios from one run.

#include <chrono>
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

Setup MakeSetup(const std::string& case_path = kExample + "truth.yaml",
                int n_parameters = 8) {
  Setup s{BuildModel(ReadCase(case_path)), {}, {}, {}};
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
  s.params.assign(p.begin(), p.begin() + n_parameters);
  s.values = {1.0, 1.0, 1.0, 1.0, 0.91, 0.1, 1e5, 1e6};
  s.values.resize(n_parameters);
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

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       start)
      .count();
}

// range(0): parameters (the first n of the list); range(1): 0 the regular
// example, 1 the Bretschneider sea
void BM_JacobianCost(benchmark::State& state) {
  const std::string path =
      state.range(1) == 0
          ? kExample + "truth.yaml"
          : std::string(HYDROFIT_SOURCE_DIR) +
                "/data/issc_tlp/bretschneider_current.yaml";
  const Setup s = MakeSetup(path, static_cast<int>(state.range(0)));
  // the sea's lattice filled once, as in a fit, before anything is timed
  {
    std::vector<std::vector<double>> sim;
    SimulateChannels(s.model, Parameters<double>::FromModel(s.model),
                     s.records[0].channels, &sim);
  }
  double forward = 0.0, jacobian = 0.0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    std::vector<std::vector<double>> sim;
    SimulateChannels(s.model, Parameters<double>::FromModel(s.model),
                     s.records[0].channels, &sim);
    forward += Seconds(start);
    start = std::chrono::steady_clock::now();
    const Eigen::MatrixXd j = FitJacobian(s.records, s.params, s.values, false);
    jacobian += Seconds(start);
    benchmark::DoNotOptimize(j.data());
  }
  state.counters["parameters"] = s.params.size();
  state.counters["double_run_s"] = forward / state.iterations();
  state.counters["jacobian_in_double_runs"] = jacobian / forward;
}

// The records of a fit on 1 and 2 threads (issue 16): the NTNU section's
// joint fit of two records (five parameters), held to three iterations so
// that the share of the record simulations is what is timed. The two give
// the same fit to the last bit (fit_test); the ratio of their wall times is
// what the threads buy. Counter evaluations: the solver's iterations.
void BM_FitRecordsOnThreads(benchmark::State& state) {
  const std::string file = std::string(HYDROFIT_SOURCE_DIR) +
                           "/data/ntnu_2d_section/fit_joint.yaml";
  for (auto _ : state) {
    FitJobOptions o;
    o.progress = false;
    o.threads = static_cast<int>(state.range(0));
    o.overrides.resize(1);
    std::string error;
    ParseKeyOverride("solver.max_iterations=3", &o.overrides[0], &error);
    const FitJobResult r =
        RunFitJob(file, "/tmp/hydrofit_fit_bench_threads", o);
    state.counters["iterations"] = r.fit.iterations;
    state.counters["records"] = 2;
  }
}

void BM_FitShippedExample(benchmark::State& state) {
  const char* file = state.range(0) == 0 ? "fit_cd.yaml" : "fit_joint.yaml";
  for (auto _ : state) {
    FitJobOptions o;
    o.progress = false;
    const FitJobResult r =
        RunFitJob(kExample + file, "/tmp/hydrofit_fit_bench", o);
    state.counters["iterations"] = r.fit.iterations;
    state.counters["parameters"] = r.fit.names.size();
  }
}

BENCHMARK(BM_ForwardDouble)->Iterations(3)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_Jacobian8Parameters)
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_JacobianCost)
    ->ArgsProduct({{1, 3, 8}, {0, 1}})
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_FitRecordsOnThreads)
    ->Arg(1)->Arg(2)
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_FitShippedExample)
    ->Arg(0)->Arg(1)
    ->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hydrofit

BENCHMARK_MAIN();
