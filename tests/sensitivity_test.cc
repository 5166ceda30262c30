// Sensitivity studies (src/sensitivity, src/app/sensitivity_job.cc,
// `hydrofit sensitivity`): the elasticities of a closed form (the mean
// offset of a spring-held cylinder in current is F_drag / K with F_drag ~
// C_d U^2), the automatic derivatives of every statistic against central
// differences of the double runs, the templated statistics against the
// signal module, the sweeps at the nominal point and against the tangent,
// the reader's and the job's messages, and the command end to end on the
// shipped example.

#include "hydrofit/sensitivity.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/fit.h"
#include "hydrofit/model.h"
#include "hydrofit/sensitivity_config.h"
#include "hydrofit/sensitivity_job.h"
#include "hydrofit/signal.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::kPi;
constexpr double kRho = 1025.0;

// The floating cylinder of dynamics_test (D = 10 m, draft 5 m, in
// equilibrium; C_d = C_a = 1) with a surge spring K = 3e5 N/m.
CaseConfig SpringCylinder() {
  CaseConfig c = testing::FloatingCylinderCase();
  c.members[0].cd = {1.0, 1.0};
  c.members[0].ca = {1.0, 1.0};
  c.members[0].end_ca = 0.8;
  c.restoring.stiffness(0, 0) = 3e5;
  c.simulation.time_step = 0.05;
  c.simulation.output_step = 0.1;
  return c;
}

// Held in all but surge, in a current of 0.5 m/s (ramped over 5 s), no
// waves, with an over-critical surge damper B = 1e6 N s/m (the slow root of
// (M + A) s^2 + B s + K is -0.5 /s): after 40 s the transient is e^-20 of
// the offset, and the body sits at x = F / K with the drag of the current
// on the 5 m wetted length, F = 0.5 rho C_d D L U^2.
CaseConfig CurrentOffsetCase() {
  CaseConfig c = SpringCylinder();
  c.platform.restrained = {false, true, true, true, true, true};
  c.restoring.linear_damping(0, 0) = 1e6;
  c.current.speed = 0.5;
  c.simulation.duration = 60.0;
  c.simulation.ramp_time = 5.0;
  return c;
}

FitParameter Param(const std::string& name, FitParameterKind kind,
                   double start) {
  FitParameter p;
  p.name = name;
  p.kind = kind;
  p.start = start;
  if (kind == FitParameterKind::kDrag || kind == FitParameterKind::kAddedMass) {
    p.group = "cylinder";
  }
  return p;
}

ResponseStatistic Stat(const std::string& channel, StatisticKind kind,
                       double t0, double t1) {
  ResponseStatistic s;
  s.quantity.name = channel;
  s.kind = kind;
  s.name = channel + "." + StatisticKindName(kind);
  s.window_start = t0;
  s.window_end = t1;
  return s;
}

// The sweep points run on several threads give a serial run's results, bit
// for bit (each point is one independent double simulation written to its
// own place).
TEST(Sensitivity, ThreadedSweepsEqualSerialOnes) {
  const Model model = BuildModel(CurrentOffsetCase());
  const std::vector<FitParameter> params = {
      Param("current_speed", FitParameterKind::kCurrentSpeed, 0.5),
      Param("cd.cylinder", FitParameterKind::kDrag, 1.0)};
  const std::vector<double> nominal = {0.5, 1.0};
  const std::vector<ResponseStatistic> stats = {
      Stat("surge", StatisticKind::kMean, 40.0, 60.0),
      Stat("surge", StatisticKind::kStd, 40.0, 60.0)};
  const std::vector<std::vector<double>> sweeps = {
      SweepValues(0.25, 0.75, 5, 0.5), SweepValues(0.5, 1.5, 5, 1.0)};
  SensitivityOptions serial, threaded;
  serial.threads = 1;
  threaded.threads = 3;
  const SensitivityResult a =
      RunSensitivity(model, params, nominal, stats, sweeps, serial);
  const SensitivityResult b =
      RunSensitivity(model, params, nominal, stats, sweeps, threaded);
  ASSERT_EQ(a.sweeps.size(), b.sweeps.size());
  for (size_t p = 0; p < a.sweeps.size(); ++p) {
    EXPECT_EQ(a.sweeps[p].statistic, b.sweeps[p].statistic) << p;
  }
  EXPECT_EQ(a.double_runs, b.double_runs);
}

// Derivatives of a case with prescribed motion (issue 17: the peer case C4,
// prescribed surge, heave and pitch, gave null derivatives of std(drag_fx)
// with respect to C_d, with no warning). The cylinder's surge is prescribed,
// x = sin(2 pi t / 10) m, every other DOF held, in calm water: the relative
// velocity does not depend on C_d, so the drag force is C_d times a fixed
// history and std(drag_fx) is proportional to C_d. Its elasticity is then
// exactly 1 (to round-off: 1e-9), and the derivative is finite, with no
// warning.
TEST(Sensitivity, PrescribedMotionDerivativesAreFinite) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_sens_prescribed_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "motion.csv");
    f << "time,x\n";
    for (int i = 0; i <= 1000; ++i) {
      const double t = 0.05 * i;
      f << t << "," << std::sin(2.0 * kPi * t / 10.0) << "\n";
    }
  }
  CaseConfig c = SpringCylinder();
  c.platform.restrained = {false, true, true, true, true, true};
  c.motion.record = (dir / "motion.csv").string();
  c.motion.dofs[0] = "x";
  c.simulation.duration = 40.0;
  const Model model = BuildModel(c);
  const std::vector<FitParameter> params = {
      Param("cd.cylinder", FitParameterKind::kDrag, 1.0)};
  std::vector<ResponseStatistic> stats = {
      Stat("drag_fx", StatisticKind::kStd, 10.0, 40.0)};
  stats[0].quantity.name = "load";
  stats[0].quantity.load_kind = kDrag;
  stats[0].quantity.component = 0;
  SensitivityOptions options;
  const SensitivityResult r =
      RunSensitivity(model, params, {1.0}, stats, {{}}, options);
  ASSERT_TRUE(std::isfinite(r.derivative(0, 0)));
  EXPECT_GT(r.nominal[0], 0.0);
  EXPECT_NEAR(r.elasticity(0, 0), 1.0, 1e-9);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
  fs::remove_all(dir);
}

TEST(Sensitivity, MeanCurrentOffsetHasTheElasticitiesOfDrag) {
  const Model model = BuildModel(CurrentOffsetCase());
  std::vector<FitParameter> params = {
      Param("current_speed", FitParameterKind::kCurrentSpeed, 0.5),
      Param("cd.cylinder", FitParameterKind::kDrag, 1.0),
      Param("linear_damping.surge.surge", FitParameterKind::kLinearDamping,
            1e6)};
  params[2].row = params[2].col = 0;
  const std::vector<double> nominal = {0.5, 1.0, 1e6};
  // sway is held: its mean is exactly 0, so its elasticities are undefined
  const std::vector<ResponseStatistic> stats = {
      Stat("surge", StatisticKind::kMean, 40.0, 60.0),
      Stat("sway", StatisticKind::kMean, 40.0, 60.0)};
  const std::vector<std::vector<double>> sweeps = {
      SweepValues(0.25, 0.75, 9, 0.5), SweepValues(0.5, 1.5, 9, 1.0), {}};
  SensitivityOptions options;
  const SensitivityResult r =
      RunSensitivity(model, params, nominal, stats, sweeps, options);

  // the offset itself: F / K (the sum over the 0.5 m strips of the wetted
  // 5 m is exact for a uniform current); 1e-6 covers the e^-20 transient
  const double force = 0.5 * kRho * 1.0 * 10.0 * 5.0 * 0.25;
  EXPECT_NEAR(r.nominal[0], force / 3e5, 1e-6 * force / 3e5);
  // elasticities: 2 for U (U^2), 1 for C_d, 0 for the damper (it only sets
  // how fast the offset is reached)
  EXPECT_NEAR(r.elasticity(0, 0), 2.0, 1e-6);
  EXPECT_NEAR(r.elasticity(0, 1), 1.0, 1e-6);
  EXPECT_NEAR(r.elasticity(0, 2), 0.0, 1e-6);
  EXPECT_NEAR(r.derivative(0, 0), 2.0 * force / 3e5 / 0.5, 1e-6 * force / 3e5);
  EXPECT_EQ(r.ranking[0][0], 0);
  EXPECT_EQ(r.ranking[0][1], 1);
  EXPECT_EQ(r.ranking[0][2], 2);
  EXPECT_EQ(r.rank(0, 2), 3);
  EXPECT_LT(r.jet_double_mismatch, 1e-12);
  EXPECT_EQ(r.jet_passes, 1);
  EXPECT_EQ(r.double_runs, 1 + 9 + 9);

  // the sweeps: the nominal point is the nominal run, bit for bit (the same
  // double simulation with the same parameter values)
  for (int p = 0; p < 2; ++p) {
    const ParameterSweep& sw = r.sweeps[p];
    ASSERT_EQ(sw.values.size(), 9u);
    ASSERT_EQ(sw.nominal_index, 4);
    EXPECT_EQ(sw.factors[4], 1.0);
    EXPECT_EQ(sw.statistic[0][4], r.nominal[0]);
  }
  // U: S = c U^2, so the central difference of the neighbours (factors
  // 0.875 and 1.125) is exactly the tangent's slope 2 c U; the farthest
  // point from the tangent is (0.5 U)^2 c off, out of a sweep moving S by
  // 1.25 S0: nonlinearity 0.25 / 1.25 = 0.2, mildly nonlinear
  EXPECT_NEAR(r.local_slope(0, 0), r.derivative(0, 0),
              1e-6 * std::abs(r.derivative(0, 0)));
  EXPECT_NEAR(r.nonlinearity(0, 0), 0.2, 1e-5);
  EXPECT_EQ(r.assessment[0][0].rfind("mildly nonlinear", 0), 0u)
      << r.assessment[0][0];
  // C_d: S = c C_d, on its tangent
  EXPECT_NEAR(r.local_slope(0, 1), r.derivative(0, 1),
              1e-6 * std::abs(r.derivative(0, 1)));
  EXPECT_LT(r.nonlinearity(0, 1), 1e-5);
  EXPECT_EQ(r.assessment[0][1], "linear over the range");
  EXPECT_NEAR(r.sweep_min(0, 0), 0.25 * r.nominal[0], 1e-6 * r.nominal[0]);
  EXPECT_NEAR(r.sweep_max(0, 0), 2.25 * r.nominal[0], 1e-6 * r.nominal[0]);
  EXPECT_EQ(r.assessment[0][2], "not swept");
  EXPECT_EQ(r.nominal[1], 0.0);
  for (int p = 0; p < 3; ++p) EXPECT_TRUE(std::isnan(r.elasticity(1, p)));
  bool warned = false;
  for (const std::string& w : r.warnings) {
    warned = warned || w.rfind(
                           "sway.mean = 0 is zero at the channel's "
                           "scale",
                           0) == 0;
  }
  EXPECT_TRUE(warned) << ::testing::PrintToString(r.warnings);
  std::printf(
      "mean offset %.8g m (F/K %.8g), elasticities U %.9f, C_d "
      "%.9f, B %.2e; nonlinearity U %.6f\n",
      r.nominal[0], force / 3e5, r.elasticity(0, 0), r.elasticity(0, 1),
      r.elasticity(0, 2), r.nonlinearity(0, 0));
}

// Free in all six DOFs, in a regular wave (1 m, 6 s) and a 0.3 m/s current.
CaseConfig WaveCase() {
  CaseConfig c = SpringCylinder();
  c.restoring.linear_damping(0, 0) = 5e4;
  c.waves.type = WaveType::kRegular;
  c.waves.height = 1.0;
  c.waves.period = 6.0;
  c.current.speed = 0.3;
  c.simulation.duration = 50.0;
  c.simulation.ramp_time = 6.0;
  return c;
}

std::vector<ResponseStatistic> AllStatistics() {
  std::vector<ResponseStatistic> stats;
  for (StatisticKind k :
       {StatisticKind::kMean, StatisticKind::kStd, StatisticKind::kMax,
        StatisticKind::kMin, StatisticKind::kRange, StatisticKind::kSda,
        StatisticKind::kPeakPeriod, StatisticKind::kPeakValue}) {
    stats.push_back(Stat("surge", k, 20.0, 50.0));
    stats.push_back(Stat("heave", k, 20.0, 50.0));
  }
  return stats;
}

std::vector<FitParameter> WaveParameters() {
  std::vector<FitParameter> params = {
      Param("cd.cylinder", FitParameterKind::kDrag, 1.0),
      Param("ca.cylinder", FitParameterKind::kAddedMass, 1.0),
      Param("current_speed", FitParameterKind::kCurrentSpeed, 0.3),
      Param("linear_damping.surge.surge", FitParameterKind::kLinearDamping,
            5e4),
      Param("initial.heave", FitParameterKind::kInitialDisplacement, 0.2)};
  params[3].row = params[3].col = 0;
  params[4].row = 2;
  return params;
}

TEST(Sensitivity, AutomaticDerivativesMatchCentralDifferences) {
  // Every statistic of surge and heave against every parameter. Central
  // differences of the double runs with a relative step h = 1e-4 (no
  // sample changes its role, extreme, crossing or peak bin, for so small a
  // step). Compared as elasticities (p / S) dS/dp, within 1e-4 + 1e-3 of
  // their size. Truncation (~h^2) and round-off (~1e-16 / h) are far below
  // that; what sets the tolerance is that a whole run is only piecewise
  // smooth in its states (the wetted length of an element changes form
  // where the free surface crosses a node), so central differences scatter
  // around the Jet derivative as the step changes: measured for the surge
  // minimum against the initial heave, 0.90844, 0.90910, 0.90878, 0.90845
  // for steps of 2e-4, 2e-5, 2e-6, 2e-7 m against the Jet's 0.90846 (7e-4
  // relative at worst); the largest difference over the 80 pairs here is
  // 6.7e-4 in an elasticity of 28.6. A missing or wrong derivative term
  // is O(1) of the elasticity.
  CaseConfig c = WaveCase();
  c.simulation.initial_displacement(2) = 0.2;
  const Model model = BuildModel(c);
  const std::vector<FitParameter> params = WaveParameters();
  const std::vector<double> nominal = {1.0, 1.0, 0.3, 5e4, 0.2};
  const std::vector<ResponseStatistic> stats = AllStatistics();
  std::vector<double> from_jets;
  const Eigen::MatrixXd ad =
      StatisticDerivatives(model, params, nominal, stats, &from_jets);
  const std::vector<double> s0 =
      EvaluateStatistics(model, params, nominal, stats);
  for (size_t p = 0; p < params.size(); ++p) {
    const double h = 1e-4 * std::abs(nominal[p]);
    std::vector<double> up = nominal, down = nominal;
    up[p] += h;
    down[p] -= h;
    const std::vector<double> su = EvaluateStatistics(model, params, up, stats);
    const std::vector<double> sd =
        EvaluateStatistics(model, params, down, stats);
    for (size_t s = 0; s < stats.size(); ++s) {
      ASSERT_TRUE(std::isfinite(s0[s])) << stats[s].name;
      EXPECT_NEAR(from_jets[s], s0[s], 1e-12 * std::abs(s0[s]) + 1e-300)
          << stats[s].name;
      const double numeric = (su[s] - sd[s]) / (2.0 * h);
      const double e_ad = nominal[p] / s0[s] * ad(s, p);
      const double e_nd = nominal[p] / s0[s] * numeric;
      EXPECT_NEAR(e_ad, e_nd, 1e-4 + 1e-3 * std::abs(e_nd))
          << stats[s].name << " w.r.t. " << params[p].name << ": AD "
          << ad(s, p) << ", central " << numeric;
    }
  }
}

TEST(Sensitivity, StatisticsAgreeWithTheSignalModule) {
  // The double instantiation of each statistic against signal:: on the same
  // samples (a simulated surge record): mean, std, extremes and sda are
  // the same sums (1e-12 relative: summation order); the peak period is the
  // refined peak of signal::WelchPsd with one Hann segment (1e-9: a direct
  // DFT against an FFT).
  const Model model = BuildModel(WaveCase());
  RecordChannel ch;
  ch.quantity.name = "surge";
  ch.time = OutputTimes(model);
  std::vector<std::vector<double>> sim;
  SimulateChannels(model, Parameters<double>::FromModel(model), {ch}, &sim);
  std::vector<double> t, x;
  for (size_t i = 0; i < ch.time.size(); ++i) {
    if (ch.time[i] >= 20.0 - 1e-9) {
      t.push_back(ch.time[i]);
      x.push_back(sim[0][i]);
    }
  }
  const double dt = 0.1;
  const signal::SignalStatistics st = signal::ComputeStatistics(t, x);
  auto near = [](double a, double b, double rel) {
    EXPECT_NEAR(a, b, rel * std::max(std::abs(b), 1e-300));
  };
  near(ComputeStatistic(StatisticKind::kMean, x, dt), st.mean, 1e-12);
  near(ComputeStatistic(StatisticKind::kStd, x, dt), st.std, 1e-10);
  EXPECT_EQ(ComputeStatistic(StatisticKind::kMax, x, dt), st.max);
  EXPECT_EQ(ComputeStatistic(StatisticKind::kMin, x, dt), st.min);
  EXPECT_EQ(ComputeStatistic(StatisticKind::kRange, x, dt), st.max - st.min);
  ASSERT_GE(st.waves, 3);
  near(ComputeStatistic(StatisticKind::kSda, x, dt),
       st.significant_double_amplitude, 1e-12);
  signal::WelchOptions w;
  w.segment_samples = static_cast<int>(x.size());
  const signal::SpectralMoments m =
      signal::ComputeSpectralMoments(signal::WelchPsd(x, dt, w));
  near(ComputeStatistic(StatisticKind::kPeakPeriod, x, dt), m.tp, 1e-9);
  // the peak is the wave's frequency, within the resolution 2 pi / 30 s of
  // the window: pitch (period 5.1 s with the waterplane's stiffness) is
  // near the 6 s wave and drives surge there more than the lightly damped
  // surge transient at sqrt(K / (M + A)) = 0.61 rad/s (A = C_a rho V = M)
  // moves it
  const double omega_n = std::sqrt(3e5 / (2.0 * kRho * 0.25 * kPi * 500.0));
  const double omega_peak =
      2.0 * kPi / ComputeStatistic(StatisticKind::kPeakPeriod, x, dt);
  EXPECT_NEAR(omega_peak, 2.0 * kPi / 6.0, 2.0 * kPi / 30.0);
  EXPECT_GT(std::abs(omega_peak - omega_n), 2.0 * kPi / 30.0);
  // the refined peak value lies at or above the largest bin
  const signal::PowerSpectrum psd = signal::WelchPsd(x, dt, w);
  double top = 0.0;
  for (size_t k = 1; k < psd.density.size(); ++k) {
    top = std::max(top, psd.density[k]);
  }
  EXPECT_GE(ComputeStatistic(StatisticKind::kPeakValue, x, dt),
            top * (1.0 - 1e-9));

  // a sampled maximum: its derivative is that of the sample at the
  // arg-max
  std::vector<Jet> xj;
  for (size_t i = 0; i < x.size(); ++i) xj.push_back(Jet(x[i], 0) * (i + 1.0));
  size_t best = 0;
  for (size_t i = 1; i < x.size(); ++i) {
    if ((i + 1.0) * x[i] > (best + 1.0) * x[best]) best = i;
  }
  EXPECT_EQ(ComputeStatistic(StatisticKind::kMax, xj, dt).v[0], best + 1.0);
}

TEST(Sensitivity, SweepValuesHoldTheNominalPoint) {
  // +-50 % in 9 points: factor 1 is the 5th point exactly
  const std::vector<double> v = SweepValues(0.15, 0.45, 9, 0.3);
  ASSERT_EQ(v.size(), 9u);
  EXPECT_EQ(v[4], 0.3);
  EXPECT_EQ(v.front(), 0.15);
  EXPECT_EQ(v.back(), 0.45);
  // an even number of points: the nominal value is inserted
  const std::vector<double> e = SweepValues(0.5, 1.5, 4, 1.0);
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[2], 1.0);
  // outside the range: not inserted
  EXPECT_EQ(SweepValues(2.0, 3.0, 3, 1.0).size(), 3u);
}

// --- the reader and the job ----------------------------------------------

class SensitivityFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hydrofit_sensitivity_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // The message of the InputError that reading `text` throws.
  std::string ReadError(const std::string& text) {
    const std::string path = Write("params.yaml", text);
    try {
      ReadSensitivityConfig(path);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }

  fs::path dir_;
};

TEST_F(SensitivityFiles, ReadsParametersStatisticsAndSweeps) {
  const std::string path = Write("params.yaml", R"(name: study
sweep:
  range: [0.8, 1.2]
  points: 5
parameters:
  - kind: drag
    group: columns
  - kind: current_direction_deg
    start: 10.0
    values: [0.0, 20.0]
    points: 3
  - kind: linear_damping
    dofs: [surge, surge]
    range: [0.0, 2.0]
statistics:
  - channel: surge
    statistic: mean
    window: [100, 400]
  - channel: tendon_t1_tension
    statistic: range
    name: tension range
)");
  const SensitivityConfig c = ReadSensitivityConfig(path);
  EXPECT_EQ(c.name, "study");
  ASSERT_EQ(c.parameters.size(), 3u);
  EXPECT_EQ(c.parameters[0].parameter.name, "cd.columns");
  EXPECT_FALSE(c.parameters[0].start_given);
  EXPECT_EQ(c.parameters[0].sweep.low_factor, 0.8);
  EXPECT_EQ(c.parameters[0].sweep.points, 5);
  EXPECT_TRUE(c.parameters[1].start_given);
  EXPECT_NEAR(c.parameters[1].parameter.start, 10.0 * kPi / 180.0, 1e-15);
  ASSERT_TRUE(c.parameters[1].sweep.values.has_value());
  EXPECT_NEAR(c.parameters[1].sweep.values->second, 20.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(c.parameters[1].sweep.points, 3);
  EXPECT_EQ(c.parameters[2].parameter.name, "linear_damping.surge.surge");
  EXPECT_EQ(c.parameters[2].sweep.high_factor, 2.0);
  ASSERT_EQ(c.statistics.size(), 2u);
  EXPECT_EQ(c.statistics[0].name, "surge.mean@100-400");
  EXPECT_EQ(c.statistics[0].window->first, 100.0);
  EXPECT_EQ(c.statistics[1].name, "tension range");
  EXPECT_TRUE(c.sweep_enabled);
}

TEST_F(SensitivityFiles, ReaderMessagesNameTheLineKeyValueAndExpectation) {
  const std::string head =
      "parameters:\n  - kind: drag\n    group: columns\nstatistics:\n";
  std::string m = ReadError(head + "  - channel: surge\n    statistic: peak\n");
  EXPECT_NE(m.find("params.yaml:6: statistics[0].statistic: unknown "
                   "statistic; got 'peak', expected one of mean, std, max, "
                   "min, range, sda, peak_period, peak_value; did you mean "
                   "'peak_period'?"),
            std::string::npos)
      << m;
  m = ReadError(head + "  - channel: surgee\n    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:5: statistics[0].channel: unknown channel; "
                   "got 'surgee', expected a model quantity: surge"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("did you mean 'surge'?"), std::string::npos) << m;
  m = ReadError(
      head + "  - channel: surge\n    statistic: std\n    window: [50, 10]\n");
  EXPECT_NE(m.find("params.yaml:7: statistics[0].window[1]: the end must "
                   "exceed the start; got [50, 10]"),
            std::string::npos)
      << m;
  m = ReadError(
      head + "  - channel: surge\n    statistic: std\n    window: [-5, 10]\n");
  EXPECT_NE(m.find("statistics[0].window[0]: must not be negative; got -5"),
            std::string::npos)
      << m;
  m = ReadError(
      "parameters:\n  - kind: drag\n    group: columns\n    records: [a]\n"
      "statistics:\n  - channel: surge\n    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:4: parameters[0].records: does not apply to "
                   "a sensitivity parameter (a sensitivity study runs one "
                   "case, to which every parameter applies); got ['a']"),
            std::string::npos)
      << m;
  m = ReadError(
      "parameters:\n  - kind: drag\n    group: columns\n    upper: 2\n"
      "statistics:\n  - channel: surge\n    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:4: parameters[0].upper: does not apply to a "
                   "sensitivity parameter (bounds are for the solver of a "
                   "fit)"),
            std::string::npos)
      << m;
  m = ReadError(
      "parameters:\n  - kind: time_shift\n"
      "statistics:\n  - channel: surge\n    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:2: parameters[0].kind: does not apply to a "
                   "sensitivity study"),
            std::string::npos)
      << m;
  m = ReadError(head +
                "  - channel: surge\n    statistic: std\n"
                "sweep:\n  range: [1.5, 0.5]\n");
  EXPECT_NE(m.find("sweep.range[1]: the end must exceed the start"),
            std::string::npos)
      << m;
  m = ReadError(
      "parameters:\n  - kind: drag\n    group: columns\n    range: [0.5, 2]\n"
      "    values: [0.5, 2]\nstatistics:\n  - channel: surge\n"
      "    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:5: parameters[0].values: given with range"),
            std::string::npos)
      << m;
  m = ReadError(
      "parameters:\n  - kind: drag\n    group: columns\n    start: -1\n"
      "statistics:\n  - channel: surge\n    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:4: parameters[0].start: must not be "
                   "negative; got -1"),
            std::string::npos)
      << m;
  m = ReadError("parameters:\n  - kind: drag\n    group: columns\n");
  EXPECT_NE(m.find("missing required top-level key 'statistics'"),
            std::string::npos)
      << m;
  m = ReadError(head +
                "  - channel: surge\n    statistic: std\n"
                "  - channel: surge\n    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:7: statistics[1]: duplicate statistic name; "
                   "got 'surge.std'"),
            std::string::npos)
      << m;
  m = ReadError(head + "  - channel: surge\n    statistic: std\nsweeps: {}\n");
  EXPECT_NE(m.find("unknown top-level key 'sweeps'; allowed keys: name, "
                   "parameters, statistics, sweep; did you mean 'sweep'?"),
            std::string::npos)
      << m;
}

TEST_F(SensitivityFiles, JobChecksChannelsWindowsAndNominalValues) {
  const std::string case_path =
      testing::SourcePath("data/issc_tlp/sensitivity_example/case.yaml");
  auto job_error = [&](const std::string& text) {
    const std::string params = Write("params.yaml", text);
    try {
      SensitivityJobOptions o;
      o.progress = false;
      RunSensitivityJob(case_path, params, (dir_ / "out").string(), o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return std::string();
  };
  const std::string head =
      "parameters:\n  - kind: drag\n    group: columns\nstatistics:\n";
  std::string m = job_error(head +
                            "  - channel: tendon_t9_tension\n"
                            "    statistic: range\n");
  EXPECT_NE(m.find("params.yaml:5: statistics[0] ('tendon_t9_tension.range')"
                   ".channel: unknown channel 'tendon_t9_tension' for the "
                   "case"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("tendon_t1_tension"), std::string::npos) << m;
  m = job_error(head +
                "  - channel: surge\n    statistic: std\n"
                "    window: [10, 5000]\n");
  EXPECT_NE(m.find(".window: the window [10, 5000] s is not inside the "
                   "simulation (0 to 60 s"),
            std::string::npos)
      << m;
  m = job_error(
      "parameters:\n  - kind: drag\n    group: colums\nstatistics:\n"
      "  - channel: surge\n    statistic: std\n");
  EXPECT_NE(m.find("params.yaml:2: parameters[0] ('cd.colums').group: no "
                   "member of group 'colums' in the case; expected one of "
                   "columns, pontoons"),
            std::string::npos)
      << m;
  m = job_error(
      "parameters:\n  - kind: tau_max\nstatistics:\n"
      "  - channel: surge\n    statistic: std\n");
  EXPECT_NE(m.find("tau_max needs the potential method; the case uses "
                   "morison"),
            std::string::npos)
      << m;
}

// --- the command ------------------------------------------------------------

using testing::CliResult;
using testing::RunCli;


std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

TEST_F(SensitivityFiles, CommandRunsTheShippedExample) {
  const fs::path out = dir_ / "out";
  const std::string example =
      testing::SourcePath("data/issc_tlp/sensitivity_example/");
  const CliResult r = RunCli("sensitivity " + example + "case.yaml --params " +
                             example + "params.yaml --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("sensitivity: sweep"), std::string::npos)
      << "progress on stderr: " << r.output;
  const std::vector<std::string> csv = Lines(testing::ReadFile(out / "sensitivity.csv"));
  ASSERT_GE(csv.size(), 2u);
  EXPECT_EQ(csv[0],
            "statistic,channel,kind,window_start [s],window_end [s],unit,"
            "nominal_statistic,parameter,parameter_unit,nominal_parameter,"
            "derivative,derivative_unit,elasticity [-],rank,sweep_low,"
            "sweep_high,sweep_min,sweep_max,local_slope,nonlinearity [-],"
            "assessment");
  const std::string json = testing::ReadFile(out / "sensitivity.json");
  for (const char* key :
       {"\"parameters\"", "\"statistics\"", "\"nominal\"", "\"derivative\"",
        "\"elasticity\"", "\"ranking\"", "\"nonlinearity\"", "\"warnings\"",
        "\"cd.columns\"", "\"current_speed\"", "\"tendon_t1_tension\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  // the mean surge offset: the current speed's elasticity is positive (the
  // current pushes the platform downstream) and it is ranked
  bool found = false;
  for (const std::string& line : csv) {
    if (line.rfind("surge.mean", 0) == 0 &&
        line.find(",current_speed,") != std::string::npos) {
      found = true;
      std::vector<std::string> cells;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) cells.push_back(cell);
      ASSERT_GT(cells.size(), 13u) << line;
      EXPECT_GT(std::stod(cells[12]), 0.0) << line;  // elasticity
      EXPECT_GE(std::stoi(cells[13]), 1) << line;    // rank
    }
  }
  EXPECT_TRUE(found);
  const std::vector<std::string> sweeps = Lines(testing::ReadFile(out / "sweeps.csv"));
  ASSERT_GE(sweeps.size(), 2u);
  EXPECT_EQ(sweeps[0],
            "statistic,unit,parameter,parameter_unit,point,factor [-],"
            "parameter_value,statistic_value");

  // --no-sweep: no sweeps file, and the sweep columns are empty
  const fs::path quick = dir_ / "quick";
  const CliResult q =
      RunCli("sensitivity " + example + "case.yaml --params " + example +
             "params.yaml --out " + quick.string() + " --no-sweep --quiet");
  ASSERT_EQ(q.status, 0) << q.output;
  EXPECT_FALSE(fs::exists(quick / "sweeps.csv"));
  EXPECT_TRUE(fs::exists(quick / "sensitivity.json"));
  // the same derivatives as with sweeps (the same Jet run)
  EXPECT_EQ(Lines(testing::ReadFile(quick / "sensitivity.csv"))[1].substr(0, 80),
            csv[1].substr(0, 80));

  // bad input: exit status 1 and the message
  const std::string bad = Write("bad.yaml",
                                "parameters:\n  - kind: drag\n    group: x\n"
                                "statistics:\n  - channel: surge\n"
                                "    statistic: sdev\n");
  const CliResult b = RunCli("sensitivity " + example + "case.yaml --params " +
                             bad + " --out " + (dir_ / "bad").string());
  EXPECT_EQ(b.status, 1) << b.output;
  EXPECT_NE(b.output.find("statistics[0].statistic: unknown statistic; got "
                          "'sdev'"),
            std::string::npos)
      << b.output;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "sensitivity.json"));
}

}  // namespace
}  // namespace hydrofit
