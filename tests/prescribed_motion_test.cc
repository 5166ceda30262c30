// Prescribed (forced) motion (the case's motion section): the degrees of
// freedom follow a record, the loads by kind are the hydrodynamic loads of
// that motion. Checked against the closed forms of a submerged cylinder
// forced in still water, the spline's derivatives, and the key errors.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::kPi;
constexpr double kRho = 1025.0;

TEST(PrescribedSpline, ReproducesACubicAndASineSDerivatives) {
  // not-a-knot: a cubic is reproduced exactly (value, rate, acceleration);
  // a sine sampled 100 times a period has its acceleration within
  // (w h)^2 / 12 ~ 3e-4 relative.
  std::vector<double> t, cubic, sine;
  for (int i = 0; i <= 50; ++i) {
    const double ti = 0.1 * i + 0.003 * (i % 3);  // uneven steps
    t.push_back(ti);
    cubic.push_back(1.0 - 2.0 * ti + 0.5 * ti * ti + 0.25 * ti * ti * ti);
  }
  PrescribedSpline s;
  s.Fit(t, cubic);
  for (double ti : {0.0, 0.77, 2.5, 4.99}) {
    double v, r, a;
    s.Evaluate(ti, &v, &r, &a);
    EXPECT_NEAR(v, 1.0 - 2.0 * ti + 0.5 * ti * ti + 0.25 * ti * ti * ti, 1e-10);
    EXPECT_NEAR(r, -2.0 + ti + 0.75 * ti * ti, 1e-9);
    EXPECT_NEAR(a, 1.0 + 1.5 * ti, 1e-8);
  }
  const double w = 2.0 * kPi;
  t.clear();
  for (int i = 0; i <= 300; ++i) {
    t.push_back(0.01 * i);
    sine.push_back(std::sin(w * t.back()));
  }
  s.Fit(t, sine);
  double worst = 0.0;
  for (double ti = 0.0; ti <= 3.0; ti += 0.0037) {
    double v, r, a;
    s.Evaluate(ti, &v, &r, &a);
    worst = std::max(worst, std::abs(a + w * w * std::sin(w * ti)) / (w * w));
  }
  EXPECT_LT(worst, 5e-4);
}

TEST(PrescribedSpline, HermiteInterpolantsReproduceTheirPolynomials) {
  // With rates given, the cubic Hermite reproduces a cubic; with rates and
  // accelerations, the quintic Hermite reproduces a quintic (value, rate,
  // acceleration), on uneven steps: both are exact for polynomials of their
  // degree, so only round-off remains (1e-9 of values of order 10-100). At
  // the knots the rate and acceleration are the given ones.
  auto quintic = [](double t, int d) {
    const double c[6] = {0.3, -1.0, 0.5, 0.2, -0.05, 0.004};
    double out = 0.0;
    for (int k = d; k < 6; ++k) {
      double f = 1.0;
      for (int j = 0; j < d; ++j) f *= (k - j);
      out += c[k] * f * std::pow(t, k - d);
    }
    return out;
  };
  auto cubic = [](double t, int d) {
    return d == 0 ? 1.0 - 2.0 * t + 0.5 * t * t + 0.25 * t * t * t
                  : (d == 1 ? -2.0 + t + 0.75 * t * t : 1.0 + 1.5 * t);
  };
  std::vector<double> t, x5, v5, a5, x3, v3;
  for (int i = 0; i <= 25; ++i) {
    const double ti = 0.2 * i + 0.03 * (i % 3);
    t.push_back(ti);
    x5.push_back(quintic(ti, 0));
    v5.push_back(quintic(ti, 1));
    a5.push_back(quintic(ti, 2));
    x3.push_back(cubic(ti, 0));
    v3.push_back(cubic(ti, 1));
  }
  PrescribedSpline q, c;
  q.FitHermite(t, x5, v5, a5);
  c.FitHermite(t, x3, v3, {});
  for (double ti : {0.0, 0.2, 0.77, 2.5, 3.333, 4.99, t.back()}) {
    double v, r, a;
    q.Evaluate(ti, &v, &r, &a);
    EXPECT_NEAR(v, quintic(ti, 0), 1e-9) << ti;
    EXPECT_NEAR(r, quintic(ti, 1), 1e-9) << ti;
    EXPECT_NEAR(a, quintic(ti, 2), 1e-9) << ti;
    c.Evaluate(ti, &v, &r, &a);
    EXPECT_NEAR(v, cubic(ti, 0), 1e-10) << ti;
    EXPECT_NEAR(r, cubic(ti, 1), 1e-10) << ti;
    EXPECT_NEAR(a, cubic(ti, 2), 1e-9) << ti;
  }
  // the spline's rates at the knots (the accelerations-only case) are its
  // own rates
  PrescribedSpline s;
  s.Fit(t, x3);
  const std::vector<double> rates = s.RatesAtKnots();
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(rates[i], v3[i], 1e-9);
  EXPECT_THROW(q.FitHermite(t, x5, {1.0, 2.0}, {}), std::invalid_argument);
}

class ForcedCylinder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchDir("forced") /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
    std::ofstream out(dir_ / "motion.csv");
    out << "time [s],x [mm],phi [deg]\n";
    out.precision(15);
    for (int i = 0; i <= 1600; ++i) {
      const double t = 0.01 * i;
      out << t << "," << 1e3 * kX * std::sin(kW * t) << ","
          << kPhi * std::sin(kW * t) * 180.0 / kPi << "\n";
    }
    // every 0.25 s only, sign-flipped and 20 mm off: displacement,
    // velocity and acceleration of the same motion
    std::ofstream coarse(dir_ / "coarse.csv");
    coarse << "time [s],xf [m],vf [m/s],af [m/s^2]\n";
    coarse.precision(15);
    for (int i = 0; i <= 64; ++i) {
      const double t = 0.25 * i;
      coarse << t << "," << -(kX * std::sin(kW * t)) + 0.02 << ","
             << -(kX * kW * std::cos(kW * t)) << ","
             << kX * kW * kW * std::sin(kW * t) << "\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A horizontal cylinder, axis along y (D = 1 m, L = 10 m), centre 5 m
  // below the SWL in 50 m of water, neutrally buoyant; C_a = 1, C_d = 1.2.
  CaseConfig Cylinder() const {
    CaseConfig c;
    c.source_file = (dir_ / "case.yaml").string();
    c.environment.water_depth = 50.0;
    MemberConfig m;
    m.name = "cylinder";
    m.end_a = Eigen::Vector3d(0.0, -5.0, -5.0);
    m.end_b = Eigen::Vector3d(0.0, 5.0, -5.0);
    m.diameter = 1.0;
    m.cd = {1.2, 1.2};
    m.ca = {1.0, 1.0};
    m.elements = 20;
    c.members.push_back(m);
    c.platform.mass = kRho * 0.25 * kPi * 10.0;
    c.platform.cog = Eigen::Vector3d(0.0, 0.0, -5.0);
    c.platform.radii_of_gyration = Eigen::Vector3d(2.0, 0.3, 2.0);
    c.motion.record = (dir_ / "motion.csv").string();
    c.simulation.duration = 12.0;
    c.simulation.time_step = 0.01;
    c.simulation.output_step = 0.05;
    return c;
  }

  static constexpr double kX = 0.5;    // m
  static constexpr double kPhi = 0.1;  // rad
  static constexpr double kW = 2.0 * kPi / 4.0;
  fs::path dir_;
};

TEST_F(ForcedCylinder, SurgeGivesTheClosedFormAddedMassAndDragForces) {
  // x = X sin(w t) (X = 0.5 m, T = 4 s, KC = 2 pi X / D = 3.1) in still
  // water, the other DOFs held: the inertia load is -rho C_a (pi D^2 / 4) L
  // x'', the drag -0.5 rho C_d D L |x'| x' (the members see -x' as their
  // relative velocity). Within 1e-3 of the amplitudes: the spline's
  // acceleration error ((w h)^2 / 12 with h = 0.01 s, 2e-5) and the drag
  // smoothing (1e-6 m/s) are far below. The actuator's load is m x'' minus
  // the hydrodynamic loads; surge follows the record to RK4's accuracy.
  CaseConfig c = Cylinder();
  c.motion.dofs[0] = "x";
  c.platform.restrained = {false, true, true, true, true, true};
  const Model model = BuildModel(c);
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  const double area = 0.25 * kPi, length = 10.0;
  const double inertia_amp = kRho * area * length * kX * kW * kW;
  const double drag_amp = 0.5 * kRho * 1.2 * length * kX * kX * kW * kW;
  double worst_inertia = 0.0, worst_drag = 0.0, worst_x = 0.0, worst_rig = 0.0;
  int n = 0;
  sim.Run([&](const StepRecord<double>& r) {
    const double t = r.time;
    const double v = kX * kW * std::cos(kW * t);
    const double a = -kX * kW * kW * std::sin(kW * t);
    const double inertia = -kRho * area * length * a;
    const double drag = -0.5 * kRho * 1.2 * length * std::abs(v) * v;
    worst_inertia = std::max(
        worst_inertia, std::abs(r.details.loads[kInertia](0) - inertia));
    worst_drag =
        std::max(worst_drag, std::abs(r.details.loads[kDrag](0) - drag));
    worst_x = std::max(worst_x, std::abs(r.state(kPos) - kX * std::sin(kW * t)));
    const double rig = model.mass * a - r.details.loads[kInertia](0) -
                       r.details.loads[kDrag](0);
    worst_rig = std::max(worst_rig, std::abs(r.details.loads[kRestraint](0) - rig));
    ++n;
  });
  std::printf("inertia error %.3g of %.4g N, drag error %.3g of %.4g N, "
              "surge error %.3g m, rig error %.3g N\n", worst_inertia,
              inertia_amp, worst_drag, drag_amp, worst_x, worst_rig);
  EXPECT_EQ(n, 241);
  EXPECT_LT(worst_inertia, 1e-3 * inertia_amp);
  EXPECT_LT(worst_drag, 1e-3 * drag_amp);
  EXPECT_LT(worst_x, 1e-6);
  EXPECT_LT(worst_rig, 1e-3 * inertia_amp);
}

TEST_F(ForcedCylinder, GivenVelocityAndAccelerationColumnsAreUsed) {
  // The same surge motion sampled every 0.25 s (16 samples a period),
  // sign-flipped and 20 mm off, mapped back by scale -1 and offset 0.02 m.
  // From the displacements alone the spline's acceleration is off by
  // (w h)^2 / 12 = 1.3 % inside and more at the not-a-knot ends (measured
  // 3.7 %); with the velocity and acceleration columns the quintic
  // Hermite's interpolation error is of order (w h)^6 / 1e4 ~ 1e-7 between
  // samples, so what remains is RK4's (measured 1e-5): the inertia load
  // matches the closed form within 2e-4 of its amplitude, and the drag
  // (from the velocity) within 2e-4 of its own. The spline-only run is
  // checked to be worse than 5e-3, so the test tells the two apart.
  auto run = [&](bool given) {
    CaseConfig c = Cylinder();
    c.motion.record = (dir_ / "coarse.csv").string();
    c.motion.dofs[0] = "xf";
    c.motion.maps[0].scale = -1.0;
    c.motion.maps[0].offset = 0.02;
    if (given) {
      c.motion.velocities[0] = "vf";
      c.motion.accelerations[0] = "af";
    }
    c.platform.restrained = {false, true, true, true, true, true};
    const Model model = BuildModel(c);
    const Parameters<double> p = Parameters<double>::FromModel(model);
    Simulator<double> sim(model, p);
    const double area = 0.25 * kPi, length = 10.0;
    double worst_inertia = 0.0, worst_drag = 0.0;
    sim.Run([&](const StepRecord<double>& r) {
      const double t = r.time;
      const double v = kX * kW * std::cos(kW * t);
      const double a = -kX * kW * kW * std::sin(kW * t);
      worst_inertia =
          std::max(worst_inertia, std::abs(r.details.loads[kInertia](0) +
                                           kRho * area * length * a));
      worst_drag = std::max(
          worst_drag, std::abs(r.details.loads[kDrag](0) +
                               0.5 * kRho * 1.2 * length * std::abs(v) * v));
    });
    return std::make_pair(worst_inertia / (kRho * area * length * kX * kW * kW),
                          worst_drag / (0.5 * kRho * 1.2 * length * kX * kX *
                                        kW * kW));
  };
  const auto given = run(true);
  const auto spline = run(false);
  std::printf("relative errors: given columns inertia %.3g drag %.3g; "
              "spline inertia %.3g drag %.3g\n",
              given.first, given.second, spline.first, spline.second);
  EXPECT_LT(given.first, 2e-4);
  EXPECT_LT(given.second, 2e-4);
  EXPECT_GT(spline.first, 5e-3);
}

TEST_F(ForcedCylinder, RollFollowsTheRecordInDegrees) {
  // phi = 0.1 sin(w t) from a [deg] column, the rest held: the roll angle
  // and its rate follow the record (RK4 and the spline, 1e-6 rad and 1e-4
  // rad/s).
  CaseConfig c = Cylinder();
  c.motion.dofs[3] = "phi";
  c.platform.restrained = {true, true, true, false, true, true};
  const Model model = BuildModel(c);
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  double worst_angle = 0.0, worst_rate = 0.0;
  sim.Run([&](const StepRecord<double>& r) {
    const double t = r.time;
    worst_angle = std::max(worst_angle,
                           std::abs(r.state(kAngle) - kPhi * std::sin(kW * t)));
    const Eigen::Vector3d rates = EulerRates<double>(
        r.state.segment<3>(kAngle), r.state.segment<3>(kOmega));
    worst_rate = std::max(worst_rate,
                          std::abs(rates(0) - kPhi * kW * std::cos(kW * t)));
  });
  EXPECT_LT(worst_angle, 1e-6);
  EXPECT_LT(worst_rate, 1e-4);
}

// A run with no free DOF shares its output steps out in time over threads
// (Simulator::SetThreads): every record must equal one thread's to the last
// bit, in the same order, whatever the number of threads (3 on 2 cores
// too), for Morison loads in a wave summed directly and through the
// precomputed sea, and for the potential method's two radiation memories
// (each chunk rebuilds the history the record implies).
std::vector<StepRecord<double>> RunOn(const Model& model, int threads) {
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  if (threads > 0) sim.SetThreads(threads);
  std::vector<StepRecord<double>> out;
  sim.Run([&](const StepRecord<double>& r) { out.push_back(r); });
  return out;
}

void ExpectSameRecords(const std::vector<StepRecord<double>>& a,
                       const std::vector<StepRecord<double>>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("record " + std::to_string(i));
    ASSERT_EQ(a[i].time, b[i].time);
    ASSERT_EQ(a[i].state, b[i].state);
    for (int k = 0; k < kNumLoadKinds; ++k) {
      ASSERT_EQ(a[i].details.loads[k], b[i].details.loads[k]) << "kind " << k;
    }
    ASSERT_EQ(a[i].details.added_mass, b[i].details.added_mass);
    ASSERT_EQ(a[i].details.acceleration, b[i].details.acceleration);
    ASSERT_EQ(a[i].details.tendon_tension, b[i].details.tendon_tension);
    ASSERT_EQ(a[i].wave_elevation, b[i].wave_elevation);
    ASSERT_EQ(a[i].probe_elevation, b[i].probe_elevation);
  }
}

TEST_F(ForcedCylinder, OutputStepsOnSeveralThreadsEqualOneThreads) {
  for (KinematicsMethod k :
       {KinematicsMethod::kDirect, KinematicsMethod::kPrecomputed}) {
    SCOPED_TRACE(k == KinematicsMethod::kDirect ? "direct" : "precomputed");
    CaseConfig c = Cylinder();
    c.waves.type = WaveType::kRegular;
    c.waves.height = 2.0;
    c.waves.period = 6.0;
    c.motion.dofs[0] = "x";
    c.motion.dofs[3] = "phi";
    c.platform.restrained = {false, true, true, false, true, true};
    c.simulation.kinematics = k;
    c.simulation.duration = 16.0;
    c.simulation.probes.push_back(Eigen::Vector2d(3.0, 1.0));
    const Model model = BuildModel(c);
    const std::vector<StepRecord<double>> one = RunOn(model, 1);
    ASSERT_EQ(one.size(), 321u);
    EXPECT_NE(one[100].details.loads[kDrag](0), 0.0);  // a wave is felt
    ExpectSameRecords(RunOn(model, 2), one);
    ExpectSameRecords(RunOn(model, 3), one);
    ExpectSameRecords(RunOn(model, 0), one);   // all cores
    ExpectSameRecords(RunOn(model, -1), one);  // SetThreads not called
  }
}

TEST_F(ForcedCylinder, PotentialMemoriesOnSeveralThreadsEqualOneThreads) {
  // the TLP by the potential method forced in surge, heave and pitch (the
  // others held), with each radiation memory
  {
    std::ofstream out(dir_ / "tlp_motion.csv");
    out << "time [s],x [m],z [m],theta [deg]\n";
    out.precision(15);
    for (int i = 0; i <= 400; ++i) {
      const double t = 0.1 * i;
      out << t << "," << 2.0 * std::sin(0.5 * t) << ","
          << 0.3 * std::sin(0.9 * t + 1.0) << "," << 0.5 * std::sin(0.7 * t)
          << "\n";
    }
  }
  for (RadiationMemory memory :
       {RadiationMemory::kConvolution, RadiationMemory::kStateSpace}) {
    SCOPED_TRACE(memory == RadiationMemory::kConvolution ? "convolution"
                                                         : "state space");
    CaseConfig c = ReadCase(
        testing::SourcePath("data/issc_tlp/regular_current_potential.yaml"));
    c.potential.memory = memory;
    c.motion = MotionConfig();
    c.motion.record = (dir_ / "tlp_motion.csv").string();
    c.motion.dofs[0] = "x";
    c.motion.dofs[2] = "z";
    c.motion.dofs[4] = "theta";
    c.platform.restrained = {false, true, false, true, false, true};
    c.simulation.duration = 40.0;  // past tau_max = 30 s
    const Model model = BuildModel(c);
    const std::vector<StepRecord<double>> one = RunOn(model, 1);
    ASSERT_GT(one.size(), 100u);
    EXPECT_NE(one.back().details.loads[kRadiation](0), 0.0);
    ExpectSameRecords(RunOn(model, 2), one);
    ExpectSameRecords(RunOn(model, 5), one);
  }
}

TEST_F(ForcedCylinder, DivergenceOnAThreadComesAfterTheRecordsBeforeIt) {
  // surge ramps at 0.1 m/s past a 1 m limit at t = 10 s, in a late chunk:
  // on any number of threads the observer gets the records up to it, then
  // the same DivergenceError as on one thread
  {
    std::ofstream out(dir_ / "ramp.csv");
    out << "time [s],x [m]\n";
    for (int i = 0; i <= 160; ++i) out << 0.1 * i << "," << 0.01 * i << "\n";
  }
  CaseConfig c = Cylinder();
  c.motion.record = (dir_ / "ramp.csv").string();
  c.motion.dofs[0] = "x";
  c.platform.restrained = {false, true, true, true, true, true};
  c.simulation.duration = 16.0;
  c.simulation.max_translation = 1.0;
  const Model model = BuildModel(c);
  auto run = [&](int threads, std::string* message) {
    const Parameters<double> p = Parameters<double>::FromModel(model);
    Simulator<double> sim(model, p);
    sim.SetThreads(threads);
    std::vector<double> times;
    try {
      sim.Run([&](const StepRecord<double>& r) { times.push_back(r.time); });
    } catch (const DivergenceError& e) {
      *message = e.what();
    }
    return times;
  };
  std::string m1, m3;
  const std::vector<double> t1 = run(1, &m1), t3 = run(3, &m3);
  EXPECT_NE(m1.find("surge = 1.0"), std::string::npos) << m1;
  EXPECT_EQ(m3, m1);
  EXPECT_EQ(t3, t1);
  ASSERT_FALSE(t1.empty());
  EXPECT_NEAR(t1.back(), 10.0, 0.051);
}

TEST_F(ForcedCylinder, RestIsRestWhateverTheRecordSaysAtTimeZero) {
  // The record starts at x = 0 moving at X w = 0.79 m/s (and the coarse
  // one 20 mm off): the static imbalance and the natural periods are those
  // of the body at rest, the same as without the motion section (the
  // record's velocity at t = 0 once gave the imbalance a drag force).
  CaseConfig still = Cylinder();
  still.motion = MotionConfig();
  still.platform.restrained = {false, true, true, true, true, true};
  const Model reference = BuildModel(still);
  for (const char* file : {"motion.csv", "coarse.csv"}) {
    SCOPED_TRACE(file);
    CaseConfig c = Cylinder();
    c.motion.record = (dir_ / file).string();
    c.motion.dofs[0] = std::string(file) == "motion.csv" ? "x" : "xf";
    c.platform.restrained = {false, true, true, true, true, true};
    const Model model = BuildModel(c);
    EXPECT_EQ(StaticImbalance(model), StaticImbalance(reference));
    EXPECT_EQ(model.natural_periods.stiffness,
              reference.natural_periods.stiffness);
    EXPECT_EQ(model.natural_periods.mass, reference.natural_periods.mass);
  }
}

TEST_F(ForcedCylinder, CaseKeysAndErrors) {
  const std::string yaml =
      "environment: {water_depth: 50}\n"
      "platform: {mass: 8050, cog: [0, 0, -5], radii_of_gyration: [2, 0.3, 2],"
      " restrained: [sway, heave, roll, pitch, yaw]}\n"
      "members:\n"
      "  - {name: c, end_a: [0, -5, -5], end_b: [0, 5, -5], diameter: 1.0}\n"
      "simulation: {duration: DURATION, time_step: 0.01}\n"
      "motion:\n"
      "  record: motion.csv\n"
      "  dofs: {surge: COLUMN}\n";
  auto with = [&](std::string d, std::string col) {
    std::string s = yaml;
    s.replace(s.find("DURATION"), 8, d);
    s.replace(s.find("COLUMN"), 6, col);
    return s;
  };
  const std::string file = (dir_ / "case.yaml").string();
  const CaseConfig ok = ParseCase(with("10", "x"), file);
  EXPECT_EQ(ok.motion.dofs[0], "x");
  EXPECT_EQ(ok.motion.record, (dir_ / "motion.csv").string());
  const CaseConfig back = ParseCase(WriteCaseYaml(ok), file);
  EXPECT_EQ(back.motion.dofs, ok.motion.dofs);
  EXPECT_NO_THROW(BuildModel(ok));
  auto error = [&](const std::string& text) {
    try {
      BuildModel(ParseCase(text, file));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // the map form: columns of the rate and acceleration, scale, offset
  const CaseConfig mapped = ParseCase(
      with("10", "{column: x, velocity: v, acceleration: a, scale: -1, "
                 "offset: {calm: [0, 0.5]}, lowpass_hz: 3}"),
      file);
  EXPECT_EQ(mapped.motion.dofs[0], "x");
  EXPECT_EQ(mapped.motion.velocities[0], "v");
  EXPECT_EQ(mapped.motion.accelerations[0], "a");
  EXPECT_EQ(mapped.motion.maps[0].scale, -1.0);
  ASSERT_TRUE(mapped.motion.maps[0].offset_calm.has_value());
  EXPECT_EQ(mapped.motion.maps[0].offset_calm->second, 0.5);
  EXPECT_EQ(*mapped.motion.maps[0].lowpass_hz, 3.0);
  const CaseConfig mapped_back = ParseCase(WriteCaseYaml(mapped), file);
  EXPECT_EQ(mapped_back.motion.velocities, mapped.motion.velocities);
  EXPECT_EQ(mapped_back.motion.accelerations, mapped.motion.accelerations);
  EXPECT_EQ(mapped_back.motion.maps[0].scale, -1.0);
  EXPECT_EQ(mapped_back.motion.maps[0].offset_calm, mapped.motion.maps[0].offset_calm);
  EXPECT_EQ(mapped_back.motion.maps[0].lowpass_hz, mapped.motion.maps[0].lowpass_hz);
  std::string e = error(with("10", "{column: x, velocity: vx}"));
  EXPECT_NE(e.find("motion.dofs.surge.velocity: no column 'vx' in "),
            std::string::npos) << e;
  e = error(with("10", "{column: x, speed: v}"));
  EXPECT_NE(e.find("motion.dofs.surge: unknown key 'speed'; allowed keys: "
                   "column, velocity, acceleration"), std::string::npos) << e;
  e = error(with("10", "{velocity: v}"));
  EXPECT_NE(e.find("motion.dofs.surge: missing required key 'column'"),
            std::string::npos) << e;
  e = error(with("10", "{column: x, scale: 0}"));
  EXPECT_NE(e.find("motion.dofs.surge.scale: zero would erase the column"),
            std::string::npos) << e;
  e = error(with("10", "{column: x, offset: {calm: [20, 30]}}"));
  EXPECT_NE(e.find("motion.dofs.surge ('x').offset.calm: no sample of the "
                   "record in [20, 30] s"), std::string::npos) << e;
  e = error(with("10", "y"));
  EXPECT_NE(e.find("motion.dofs.surge: no column 'y' in "), std::string::npos) << e;
  EXPECT_NE(e.find("expected one of time, x, phi"), std::string::npos) << e;
  e = error(with("20", "x"));
  EXPECT_NE(e.find("motion.record: the record " + (dir_ / "motion.csv").string() +
                   " covers t = 0 .. 16 s; expected it to cover the "
                   "simulation, 0 .. 20 s"), std::string::npos) << e;
  std::string both = with("10", "x");
  both.replace(both.find("[sway,"), 6, "[surge, sway,");
  e = error(both);
  EXPECT_NE(e.find("motion.dofs.surge: prescribed, and also listed in "
                   "platform.restrained"), std::string::npos) << e;
}

}  // namespace
}  // namespace hydrofit
