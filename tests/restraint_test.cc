// Restrained degrees of freedom (platform.restrained): a body held in some
// DOFs by a rig, or fixed in all of them. Checked against closed forms (the
// uncoupled surge period of a body held in the other five), invariants (held
// DOFs do not move, their Euler-angle rates stay zero with a held angle off
// zero; a fixed body's restraint balances the loads it feels), the Jet
// derivatives through the constrained solve, and the case keys' errors.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit.h"
#include "hydrofit/model.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;
constexpr double kRho = 1025.0;

// The floating cylinder of dynamics_test (D = 10 m, draft 5 m, in
// equilibrium, CG 0.5 m below the centre of buoyancy), with added mass on
// its wall (C_a = 1) and a surge spring: surge and pitch are coupled through
// the added mass and the spring acting off the CG.
CaseConfig SpringCylinder() {
  CaseConfig c = testing::FloatingCylinderCase();
  c.members[0].ca = {1.0, 1.0};
  c.restoring.stiffness(0, 0) = 2e5;
  c.simulation.duration = 100.0;
  c.simulation.time_step = 0.05;
  c.simulation.output_step = 0.05;
  return c;
}

struct Series {
  std::vector<double> t;
  std::vector<State<double>> y;
  std::vector<Details<double>> d;
};

Series RunModel(const Model& model) {
  Series s;
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  sim.Run([&](const StepRecord<double>& r) {
    s.t.push_back(r.time);
    s.y.push_back(r.state);
    s.d.push_back(r.details);
  });
  return s;
}

std::vector<double> Column(const Series& s, int index) {
  std::vector<double> v;
  for (const auto& y : s.y) v.push_back(y(index));
  return v;
}

TEST(Restraint, SurgeAloneHasTheUncoupledPeriod) {
  // Held in all but surge, the cylinder on its spring is a 1-DOF oscillator:
  // T = 2 pi sqrt((m + A11) / k) with A11 = rho C_a (pi D^2 / 4) draft (the
  // wall's added mass; the keel adds none across its axis). The crossings
  // of 100 s (8 cycles, 250 steps a period) give the period to about 1e-5;
  // the tolerance 1e-4 allows for RK4's period error, (w dt)^4 / 120 ~ 1e-8.
  CaseConfig c = SpringCylinder();
  c.platform.restrained = {false, true, true, true, true, true};
  c.simulation.initial_displacement(0) = 1.0;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  const double volume = 0.25 * kPi * 100.0 * 5.0;
  const double expected =
      2.0 * kPi * std::sqrt((c.platform.mass + kRho * volume) / 2e5);
  const double period =
      testing::MeanPeriod(s.t, Column(s, kPos), model.cog_g(0));
  std::printf("surge period %.6f s, closed form %.6f s\n", period, expected);
  EXPECT_NEAR(period / expected, 1.0, 1e-4);
  EXPECT_NEAR(model.natural_periods.uncoupled(0) / expected, 1.0, 1e-4);
  ASSERT_EQ(model.natural_periods.coupled.size(), 1u);
  EXPECT_NEAR(model.natural_periods.coupled[0] / expected, 1.0, 1e-4);
  // the held DOFs do not move at all; the restraint holds pitch against the
  // coupling, and pushes nothing in surge
  double max_my = 0.0, max_fx = 0.0;
  for (size_t k = 0; k < s.y.size(); ++k) {
    for (int i = 1; i < 3; ++i) {
      ASSERT_EQ(s.y[k](kPos + i), model.cog_g(i)) << s.t[k];
      ASSERT_EQ(s.y[k](kVel + i), 0.0) << s.t[k];
    }
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(s.y[k](kAngle + i), 0.0) << s.t[k];
      ASSERT_EQ(s.y[k](kOmega + i), 0.0) << s.t[k];
    }
    max_my = std::max(max_my, std::abs(s.d[k].loads[kRestraint](4)));
    max_fx = std::max(max_fx, std::abs(s.d[k].loads[kRestraint](0)));
  }
  EXPECT_GT(max_my, 1e4);         // N m: the pitch coupling is real ...
  EXPECT_LT(max_fx, 1e-6 * 2e5);  // N: ... and surge is free

  // free, the same cylinder pitches: the restraint is what removed it
  CaseConfig free = SpringCylinder();
  free.simulation.initial_displacement(0) = 1.0;
  const Series f = RunModel(BuildModel(free));
  double max_pitch = 0.0;
  for (const auto& y : f.y) max_pitch = std::max(max_pitch, std::abs(y(kAngle + 1)));
  EXPECT_GT(max_pitch, 1e-4);  // rad
}

TEST(Restraint, AFixedBodyIsHeldByMinusTheLoadsItFeels) {
  // All six restrained: the body stays at rest, and the restraint (the load
  // a force gauge reads, with its sign reversed) balances every other load:
  // sum of all kinds = 0 to round-off. Those loads are the fixed-body loads
  // that morison_test checks against the closed forms; here they must also
  // equal ComputeLoads at the rest state (1e-9 relative).
  CaseConfig c = SpringCylinder();
  c.restoring.stiffness.setZero();
  c.members[0].cd = {1.0, 1.0};
  c.platform.restrained.fill(true);
  c.waves.type = WaveType::kRegular;
  c.waves.height = 6.0;
  c.waves.period = 9.0;
  c.current.speed = 0.5;
  c.simulation.duration = 30.0;
  c.simulation.ramp_time = 5.0;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  const State<double> rest = dyn.InitialState();
  double peak = 0.0, worst_sum = 0.0, worst_direct = 0.0;
  for (size_t k = 0; k < s.y.size(); ++k) {
    ASSERT_EQ(s.y[k], rest) << s.t[k];
    Vector6d sum = Vector6d::Zero();
    for (int kind = 0; kind < kNumLoadKinds; ++kind) sum += s.d[k].loads[kind];
    Details<double> d;
    Matrix6d a;
    dyn.ComputeLoads(s.t[k], rest, &d, &a);
    Vector6d felt = Vector6d::Zero();
    for (const auto& l : d.loads) felt += l;
    const Vector6d& held = s.d[k].loads[kRestraint];
    peak = std::max(peak, held.head<3>().norm());
    worst_sum = std::max(worst_sum, sum.head<3>().norm());
    worst_direct = std::max(worst_direct, (held + felt).head<3>().norm());
  }
  std::printf("peak restraint force %.4g N, worst imbalance %.3g N, worst "
              "difference from -loads %.3g N\n", peak, worst_sum, worst_direct);
  EXPECT_GT(peak, 1e6);
  EXPECT_LT(worst_sum, 1e-9 * peak);
  EXPECT_LT(worst_direct, 1e-9 * peak);
}

TEST(Restraint, RollAloneSwingsWithTheLinearisedPeriod) {
  // Free in sway, heave and roll (a flume rig), held upright in pitch: a
  // small roll (1 deg) swings with the linearised coupled period of the free
  // DOFs (roll with the sway its added mass drags along). 0.2 %: the
  // crossings of 60 s give the period to ~1e-4, the wall-sided cylinder's
  // GZ stiffens by BM tan^2(phi) / (2 GM) ~ 1e-4 at 1 deg.
  CaseConfig c = SpringCylinder();
  c.restoring.stiffness.setZero();
  c.platform.restrained = {true, false, false, false, true, true};
  c.simulation.initial_displacement(3) = 1.0 * kPi / 180.0;
  c.simulation.duration = 60.0;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  const double period = testing::MeanPeriod(s.t, Column(s, kAngle), 0.0);
  std::string periods;
  bool found = false;
  for (double p : model.natural_periods.coupled) {
    periods += " " + std::to_string(p);
    if (std::abs(period / p - 1.0) < 2e-3) found = true;
  }
  std::printf("roll period %.5f s; linearised, coupled:%s s\n", period,
              periods.c_str());
  EXPECT_TRUE(found) << "roll period " << period << ", coupled" << periods;
}

TEST(Restraint, AHeldAngleOffZeroKeepsItsRateZero) {
  // Roll free (5 deg), pitch held at 3 deg, yaw at 0, surge held: with the
  // pitch off zero, roll couples into the Euler-angle rates of pitch and yaw
  // (their rows of d(angles)/dt = E omega are the constraints, with
  // c = -(dE/dt) omega); those rates, computed from the state's body angular
  // velocity, stay zero to round-off while roll swings.
  CaseConfig c = SpringCylinder();
  c.platform.restrained = {true, false, false, false, true, true};
  c.simulation.initial_displacement(3) = 5.0 * kPi / 180.0;
  c.simulation.initial_displacement(4) = 3.0 * kPi / 180.0;
  c.simulation.duration = 60.0;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  double worst_rate = 0.0, max_roll_rate = 0.0;
  for (const auto& y : s.y) {
    const Eigen::Vector3d rates =
        EulerRates<double>(y.segment<3>(kAngle), y.segment<3>(kOmega));
    worst_rate = std::max({worst_rate, std::abs(rates(1)), std::abs(rates(2))});
    max_roll_rate = std::max(max_roll_rate, std::abs(rates(0)));
    ASSERT_EQ(y(kAngle + 1), 3.0 * kPi / 180.0);
    ASSERT_EQ(y(kAngle + 2), 0.0);
  }
  std::printf("max roll rate %.4g rad/s, worst held-angle rate %.3g rad/s\n",
              max_roll_rate, worst_rate);
  EXPECT_GT(max_roll_rate, 0.01);
  EXPECT_LT(worst_rate, 1e-10 * max_roll_rate);
}

TEST(Restraint, JetDerivativesThroughTheConstrainedSolve) {
  // The cylinder free in surge, heave and roll (a flume rig), in a regular
  // wave: autodiff derivatives of surge and heave with respect to C_a and
  // C_d against central differences (1e-6 relative: smooth, and as in
  // fit_test's Jacobian check).
  CaseConfig c = SpringCylinder();
  c.members[0].cd = {1.0, 1.0};
  c.platform.restrained = {false, true, false, false, true, true};
  c.waves.type = WaveType::kRegular;
  c.waves.height = 4.0;
  c.waves.period = 8.0;
  c.simulation.duration = 20.0;
  c.simulation.ramp_time = 5.0;
  c.simulation.output_step = 0.5;
  const Model model = BuildModel(c);
  std::vector<FitParameter> params(2);
  params[0] = {"ca", FitParameterKind::kAddedMass, "cylinder"};
  params[1] = {"cd", FitParameterKind::kDrag, "cylinder"};
  params[0].start = 1.0;
  params[1].start = 1.0;
  FitRecord record{"wave", &model, {}};
  for (const char* q : {"surge", "heave"}) {
    RecordChannel ch;
    ch.quantity.name = q;
    for (int i = 0; i <= model.n_steps; i += model.output_every) {
      ch.time.push_back(i * model.time_step);
    }
    ch.value.assign(ch.time.size(), 0.0);
    record.channels.push_back(ch);
  }
  const std::vector<double> values = {1.0, 1.0};
  const Eigen::MatrixXd jet = FitJacobian({record}, params, values, false);
  const Eigen::MatrixXd numeric = FitJacobian({record}, params, values, true);
  const double scale = numeric.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 0.0);
  EXPECT_LT((jet - numeric).cwiseAbs().maxCoeff(), 1e-6 * scale)
      << (jet - numeric).cwiseAbs().maxCoeff() / scale;
}

TEST(Restraint, AFixedModelTestFitsCaAndCdFromTheRestraintLoad) {
  // The classic fixed-model test: a vertical cylinder held by a force gauge
  // in a regular wave (KC ~ 2.5 at the surface: inertia and drag both
  // matter), the gauge's surge force and pitch moment recorded with 5 %
  // noise; C_a and C_d fitted from starts 50 % off come back within 1 % and
  // 3 standard errors (the records determine both well: the inertia force
  // leads the drag force by 90 deg).
  CaseConfig c = SpringCylinder();
  c.restoring.stiffness.setZero();
  c.members[0].diameter = 4.0;
  c.platform.mass = kRho * 0.25 * kPi * 16.0 * 5.0;
  c.platform.restrained.fill(true);
  c.waves.type = WaveType::kRegular;
  c.waves.height = 4.0;
  c.waves.period = 8.0;
  c.simulation.duration = 40.0;
  c.simulation.ramp_time = 8.0;
  c.simulation.output_step = 0.1;
  const double truth[2] = {0.9, 1.2};  // C_a, C_d
  c.members[0].ca = {truth[0], truth[0]};
  c.members[0].cd = {truth[1], truth[1]};
  const Model model = BuildModel(c);
  std::vector<RecordChannel> chans;
  for (int component : {0, 4}) {
    RecordChannel ch;
    ch.quantity.name = "load";
    ch.quantity.load_kind = kRestraint;
    ch.quantity.component = component;
    for (int i = 0; i <= model.n_steps; i += model.output_every) {
      ch.time.push_back(i * model.time_step);
    }
    chans.push_back(ch);
  }
  std::vector<std::vector<double>> sim;
  SimulateChannels(model, Parameters<double>::FromModel(model), chans, &sim);
  std::mt19937 gen(5);
  for (size_t k = 0; k < chans.size(); ++k) {
    double mean = 0.0, var = 0.0;
    for (double v : sim[k]) mean += v / sim[k].size();
    for (double v : sim[k]) var += (v - mean) * (v - mean) / sim[k].size();
    std::normal_distribution<double> noise(0.0, 0.05 * std::sqrt(var));
    chans[k].value = sim[k];
    for (double& v : chans[k].value) v += noise(gen);
    chans[k].weight = 1.0 / std::sqrt(var);
  }
  std::vector<FitParameter> params(2);
  params[0] = {"ca", FitParameterKind::kAddedMass, "cylinder"};
  params[1] = {"cd", FitParameterKind::kDrag, "cylinder"};
  params[0].start = 0.5 * truth[0];
  params[1].start = 1.5 * truth[1];
  params[0].lower = params[1].lower = 0.0;
  const FitResult r = Fit({{"gauge", &model, chans}}, params, FitOptions());
  for (int i = 0; i < 2; ++i) {
    std::printf("%s true %g fitted %.5g +- %.3g\n", r.names[i].c_str(),
                truth[i], r.value[i], r.std_error[i]);
    EXPECT_LT(std::abs(r.value[i] / truth[i] - 1.0), 0.01) << r.names[i];
    EXPECT_LT(std::abs(r.value[i] - truth[i]), 3.0 * r.std_error[i])
        << r.names[i];
  }
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseCase(yaml, "restrained.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char kCase[] = R"(environment: {water_depth: 100}
platform:
  mass: 402.1
  cog: [0, 0, -0.3]
  radii_of_gyration: [0.3, 0.3, 0.35]
  restrained: RESTRAINED
members:
  - {name: c, end_a: [0, 0, -0.5], end_b: [0, 0, 0.5], diameter: 1.0}
simulation:
  duration: 1
  time_step: 0.01
  initial_velocity: {INITIAL}
)";

std::string CaseWith(const std::string& restrained,
                     const std::string& initial = "") {
  std::string s = kCase;
  s.replace(s.find("RESTRAINED"), 10, restrained);
  s.replace(s.find("INITIAL"), 7, initial);
  return s;
}

TEST(Restraint, CaseKeysAndTheirErrors) {
  EXPECT_EQ(ParseCase(CaseWith("[sway, roll]"), "r.yaml").platform.restrained,
            (std::array<bool, 6>{false, true, false, true, false, false}));
  EXPECT_EQ(ParseCase(CaseWith("all"), "r.yaml").platform.restrained,
            (std::array<bool, 6>{true, true, true, true, true, true}));
  EXPECT_EQ(ParseCase(CaseWith("none"), "r.yaml").platform.restrained,
            (std::array<bool, 6>{}));
  std::string e = ErrorOf(CaseWith("[sway, rol]"));
  EXPECT_NE(e.find("restrained.yaml:6: platform.restrained[1]: unknown degree "
                   "of freedom; got 'rol'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'roll'"), std::string::npos) << e;
  e = ErrorOf(CaseWith("[heave, heave]"));
  EXPECT_NE(e.find("platform.restrained[1]: listed twice"), std::string::npos)
      << e;
  e = ErrorOf(CaseWith("everything"));
  EXPECT_NE(e.find("platform.restrained: wrong type; got 'everything', "
                   "expected all, none, or a list"), std::string::npos) << e;
  e = ErrorOf(CaseWith("[heave]", "heave: 0.1"));
  EXPECT_NE(e.find("simulation.initial_velocity.heave: platform.restrained "
                   "holds heave fixed; got 0.1, expected 0"),
            std::string::npos) << e;
  // written and read back
  const CaseConfig c = ParseCase(CaseWith("[surge, yaw]"), "r.yaml");
  const CaseConfig back = ParseCase(WriteCaseYaml(c), "back.yaml");
  EXPECT_EQ(back.platform.restrained, c.platform.restrained);
}

}  // namespace
}  // namespace hydrofit
