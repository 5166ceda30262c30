// Rigid-body dynamics against known answers: still-water equilibrium, the
// heave period of a floating cylinder, energy conservation, the TLP's surge
// period, divergence detection, and the model builder's error paths.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/simulate.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;
constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

// A freely floating vertical cylinder, D = 10 m, draft 5 m, in equilibrium:
// mass = rho V, CG 3 m below the SWL (below the centre of buoyancy at
// -2.5 m, so upright is stable).
CaseConfig FloatingCylinder() {
  CaseConfig c = testing::FloatingCylinderCase();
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

CaseConfig TlpCase() {
  CaseConfig c =
      ReadCase(testing::SourcePath("data/issc_tlp/issc_tlp_platform.yaml"));
  c.simulation.duration = 600.0;
  c.simulation.time_step = 0.1;
  return c;
}

void ExpectInputError(const CaseConfig& c,
                      const std::vector<std::string>& fragments) {
  try {
    BuildModel(c);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& f : fragments) {
      EXPECT_NE(msg.find(f), std::string::npos)
          << "message lacks '" << f << "': " << msg;
    }
  }
}

TEST(StillWater, FloatingCylinderStaysAtEquilibrium) {
  // Buoyancy of a vertical wall is exact (pressure linear in z, the crossing
  // found exactly), so the only drift is round-off: require < 1 mm and
  // < 1e-6 rad over 600 s.
  CaseConfig c = FloatingCylinder();
  c.simulation.duration = 600.0;
  c.simulation.time_step = 0.05;
  c.simulation.output_step = 1.0;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  ASSERT_NEAR(s.t.back(), 600.0, 1e-9);
  for (const State<double>& y : s.y) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(y(kPos + i) - model.cog_g(i)), 1e-3);
      EXPECT_LT(std::abs(y(kAngle + i)), 1e-6);
    }
  }
}

TEST(StillWater, TlpUnderPretensionStaysAtEquilibrium) {
  // Pretension "auto" balances buoyancy and weight at rest; the platform is
  // symmetric, so the rest position is an equilibrium: drift < 1 mm.
  const Model model = BuildModel(TlpCase());
  const Vector6d imbalance = StaticImbalance(model);
  EXPECT_LT(imbalance.head<3>().norm(), 1e-6 * model.mass * kG);
  const Series s = RunModel(model);
  for (const State<double>& y : s.y) {
    EXPECT_LT((y.segment<3>(kPos) - model.cog_g).norm(), 1e-3);
    EXPECT_LT(y.segment<3>(kAngle).norm(), 1e-6);
  }
  // the pretension shares buoyancy minus weight
  double total = 0.0;
  for (const TendonModel& t : model.tendons) total += t.pretension;
  const double buoyancy = kRho * kG * Value(s.d.front().wetted_volume);
  EXPECT_NEAR(total, buoyancy - model.mass * kG, 1e-6 * buoyancy);
}

TEST(FreeDecay, FloatingCylinderHeavePeriod) {
  // Heave of a vertical cylinder is linear (constant waterplane, keel always
  // submerged): T = 2 pi sqrt((m + A33) / (rho g A_wp)), A33 the keel's
  // axial added mass rho end_ca (2/3) pi r^3. RK4 at T/300 has a period
  // error far below 1e-4; require 1 %.
  CaseConfig c = FloatingCylinder();
  c.members[0].end_ca = 0.8;
  c.simulation.initial_displacement(2) = 0.2;
  c.simulation.duration = 60.0;
  c.simulation.time_step = 0.02;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  std::vector<double> heave;
  for (const State<double>& y : s.y) heave.push_back(y(kPos + 2) - model.cog_g(2));
  const double period = testing::MeanPeriod(s.t, heave, 0.0);
  const double a33 = kRho * 0.8 * 2.0 / 3.0 * kPi * 125.0;
  const double c33 = kRho * kG * 0.25 * kPi * 100.0;
  const double expected = 2.0 * kPi * std::sqrt((model.mass + a33) / c33);
  EXPECT_NEAR(period, expected, 0.01 * expected);
  // the instantaneous added mass reported is the keel's
  EXPECT_NEAR(s.d.front().added_mass(2, 2), a33, 1e-9 * a33);
  // and the linearised model agrees
  const NaturalPeriods np = ComputeNaturalPeriods(model);
  EXPECT_NEAR(np.uncoupled(2), expected, 1e-3 * expected);
}

// The simulator keeps its own copy of the parameters: a temporary passed to
// it (the way a library user writes it) gives the same run as a named one.
// It used to hand the temporary to its Dynamics, which keeps a reference:
// a read of a destroyed object (a segfault in examples/consumer, a
// stack-use-after-scope under ASan).
TEST(FreeDecay, SimulatorOwnsItsParameters) {
  CaseConfig c = FloatingCylinder();
  c.simulation.initial_displacement(2) = 0.2;
  c.simulation.duration = 10.0;
  const Model model = BuildModel(c);
  const Series named = RunModel(model);
  Simulator<double> sim(model, Parameters<double>::FromModel(model));
  // overwrite the stack where the temporary was
  volatile double scratch[512];
  for (int i = 0; i < 512; ++i) scratch[i] = 1e300;
  (void)scratch[0];
  std::vector<State<double>> states;
  sim.Run([&](const StepRecord<double>& r) { states.push_back(r.state); });
  ASSERT_EQ(states.size(), named.y.size());
  for (size_t i = 0; i < states.size(); ++i) {
    ASSERT_EQ(states[i], named.y[i]) << "sample " << i;  // bit for bit
  }
}

TEST(FreeDecay, UndampedHeaveConservesEnergy) {
  // E = (m + A33) w^2 / 2 + C33 z^2 / 2 is exact for this linear system; RK4
  // at about 58 steps per period loses ~ (w dt)^6 / 144 per step, ~1e-4 over
  // 100 periods: require drift < 0.1 %.
  CaseConfig c = FloatingCylinder();
  c.members[0].end_ca = 0.8;
  c.simulation.initial_displacement(2) = 0.3;
  const double a33 = kRho * 0.8 * 2.0 / 3.0 * kPi * 125.0;
  const double c33 = kRho * kG * 0.25 * kPi * 100.0;
  const double period =
      2.0 * kPi * std::sqrt((c.platform.mass + a33) / c33);
  c.simulation.duration = 100.0 * period;
  c.simulation.time_step = period / 58.0;
  c.simulation.output_step = 0.0;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  auto energy = [&](const State<double>& y) {
    const double z = y(kPos + 2) - model.cog_g(2);
    const double w = y(kVel + 2);
    return 0.5 * (model.mass + a33) * w * w + 0.5 * c33 * z * z;
  };
  const double e0 = energy(s.y.front());
  double worst = 0.0;
  for (const State<double>& y : s.y) {
    worst = std::max(worst, std::abs(energy(y) - e0) / e0);
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(RigidBody, TorqueFreeRotationConservesEnergyAndAngularMomentum) {
  // A neutrally buoyant, fully submerged cylinder with its CG at the centre
  // of buoyancy, no added mass or drag, in calm water: no external moment.
  // A full (non-diagonal) inertia tensor and a spin about a non-principal
  // axis exercise the gyroscopic term and the Euler-angle kinematics. RK4 at
  // 1/100 of the fastest rotation period keeps energy and the angular
  // momentum in g to ~1e-9; require 1e-7.
  CaseConfig c = testing::VerticalCylinderCase(2.0, -25.0, -15.0, 100.0, 10);
  c.members[0].end_a = Eigen::Vector3d(-5.0, 0.0, -20.0);
  c.members[0].end_b = Eigen::Vector3d(5.0, 0.0, -20.0);
  c.members[0].end_loads = {true, true};
  c.platform.cog = Eigen::Vector3d(0.0, 0.0, -20.0);
  c.platform.mass = kRho * kPi * 10.0;
  Eigen::Matrix3d inertia;
  inertia << 4.0e5, 2.0e4, -1.0e4, 2.0e4, 3.0e5, 5.0e3, -1.0e4, 5.0e3, 2.0e5;
  c.platform.radii_of_gyration.reset();
  c.platform.inertia = inertia;
  c.simulation.initial_velocity.tail<3>() << 0.02, -0.03, 0.3;  // rad/s
  c.simulation.duration = 40.0;
  c.simulation.time_step = 0.02;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  auto energy = [&](const State<double>& y) {
    const Eigen::Vector3d w = y.segment<3>(kOmega);
    return 0.5 * w.dot(inertia * w);
  };
  auto momentum = [&](const State<double>& y) {
    const Eigen::Vector3d w = y.segment<3>(kOmega);
    return Eigen::Vector3d(
        RotationMatrix<double>(y.segment<3>(kAngle)) * (inertia * w));
  };
  const double e0 = energy(s.y.front());
  const Eigen::Vector3d h0 = momentum(s.y.front());
  for (const State<double>& y : s.y) {
    EXPECT_NEAR(energy(y), e0, 1e-7 * e0);
    EXPECT_LT((momentum(y) - h0).norm(), 1e-7 * h0.norm());
    EXPECT_LT((y.segment<3>(kPos) - model.cog_g).norm(), 1e-9);
  }
  // it did rotate (yaw grows by about 0.3 rad/s * 40 s = 12 rad), and the
  // body angular velocity wobbled, so the gyroscopic term was at work
  EXPECT_GT(std::abs(s.y.back()(kAngle + 2)), 6.0);
  double wobble = 0.0;
  for (const State<double>& y : s.y) {
    wobble = std::max(wobble, (y.segment<3>(kOmega) -
                               s.y.front().segment<3>(kOmega)).norm());
  }
  EXPECT_GT(wobble, 1e-3);
}

TEST(FreeDecay, TlpSurgePeriodFromParticulars) {
  // Surge of a TLP is a pendulum on its tendons: T = 2 pi sqrt((m + A11) /
  // (sum T0 / L)), with A11 from the particulars (columns and the two
  // broadside pontoons, C_a = 1). The simulation includes drag, set-down and
  // coupling with pitch, so require 10 % (the tolerance).
  CaseConfig c = TlpCase();
  c.simulation.initial_displacement(0) = 2.0;
  c.simulation.duration = 420.0;
  const Model model = BuildModel(c);
  const Series s = RunModel(model);
  std::vector<double> surge;
  for (const State<double>& y : s.y) surge.push_back(y(kPos) - model.cog_g(0));
  const double measured = testing::MeanPeriod(s.t, surge, 0.0);

  const double column_area = 0.25 * kPi * 16.88 * 16.88;
  const double pontoon_length = 86.25 - 16.88;
  const double a11 = kRho * (4 * column_area * 35.0 +
                             2 * 7.5 * 10.5 * pontoon_length);
  double pretension = 0.0;
  for (const TendonModel& t : model.tendons) pretension += t.pretension;
  const double expected =
      2.0 * kPi * std::sqrt((model.mass + a11) / (pretension / 415.0));
  EXPECT_NEAR(measured, expected, 0.10 * expected);
  // the reported (linearised) surge period agrees with the measured one
  const NaturalPeriods np = ComputeNaturalPeriods(model);
  EXPECT_NEAR(np.uncoupled(0), measured, 0.03 * measured);
  std::printf("TLP surge period: measured %.2f s, particulars %.2f s, "
              "linearised %.2f s (paper: about 105 s)\n",
              measured, expected, np.uncoupled(0));
}

TEST(Divergence, StiffQuadraticDampingIsReported) {
  // A huge quadratic surge damping makes the surge equation stiff only once
  // the platform moves (its rate 2 B |v| / (m + A11) is zero at rest, so the
  // build-time check cannot see it): explicit RK4 then blows up. The message
  // names the time, the degree of freedom, its value and the time step.
  CaseConfig c = TlpCase();
  c.restoring.quadratic_damping(0, 0) = 1e12;
  c.simulation.initial_velocity(0) = 1.0;
  c.simulation.duration = 50.0;
  const Model model = BuildModel(c);
  try {
    RunModel(model);
    FAIL() << "no divergence detected";
  } catch (const DivergenceError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverged at t = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("surge"), std::string::npos) << msg;
    EXPECT_NE(msg.find("time_step = 0.1 s"), std::string::npos) << msg;
    EXPECT_NE(msg.find("try 0.05 s or smaller"), std::string::npos) << msg;
    EXPECT_LT(e.time(), 1.0);
  }
}

TEST(ModelErrors, TimeStepTooLargeForNaturalPeriods) {
  // The TLP's heave and pitch periods are about 2.3-2.4 s: 1.5 s is beyond
  // RK4's stability limit and is rejected before running.
  CaseConfig c = TlpCase();
  c.source_file = "tlp.yaml";
  c.simulation.time_step = 1.5;
  ExpectInputError(c, {"tlp.yaml", "simulation.time_step", "got 1.5 s",
                       "natural period", "expected at most T / 4"});
}

TEST(Divergence, NegativeDampingIsReported) {
  CaseConfig c = FloatingCylinder();
  c.restoring.linear_damping(2, 2) = -5e6;  // strongly negative heave damping
  c.simulation.initial_displacement(2) = 0.1;
  c.simulation.duration = 600.0;
  c.simulation.time_step = 0.02;
  c.simulation.max_translation = 50.0;
  const Model model = BuildModel(c);
  try {
    RunModel(model);
    FAIL() << "no divergence detected";
  } catch (const DivergenceError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("heave"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unstable coefficients"), std::string::npos) << msg;
  }
}

TEST(ModelErrors, TimeStepTooLargeForWaves) {
  CaseConfig c = FloatingCylinder();
  c.source_file = "cases/cyl.yaml";
  c.waves.type = WaveType::kRegular;
  c.waves.height = 1.0;
  c.waves.period = 5.0;
  c.simulation.time_step = 1.0;
  ExpectInputError(c, {"cases/cyl.yaml", "simulation.time_step", "got 1 s",
                       "T_min / 10 = 0.5 s"});
}

TEST(ModelErrors, EmptyIrregularFrequencyBand) {
  // omega_min above the automatic upper limit 4 omega_p (0.42 rad/s for
  // Tp = 15 s): an input error, not a crash
  CaseConfig c = FloatingCylinder();
  c.source_file = "cases/cyl.yaml";
  c.waves.type = WaveType::kIrregular;
  c.waves.hs = 2.0;
  c.waves.tp = 15.0;
  c.waves.omega_min = 2.0;
  ExpectInputError(c, {"cases/cyl.yaml", "waves.omega_min",
                       "empty frequency band", "omega_max = 1.67552 rad/s",
                       "give both limits"});
}

TEST(Model, DryMembersAreTakenAndWetInACrest) {
  // A horizontal brace 0.5 m above the SWL beside the floating cylinder,
  // held fixed in a 3 m regular wave: it is taken with a warning, carries
  // nothing while the surface stays below it and loads the body under a
  // crest (HydroDyn takes such members; before, they were refused)
  CaseConfig c = FloatingCylinder();
  c.source_file = "cases/cyl.yaml";
  c.platform.restrained = {true, true, true, true, true, true};
  c.waves.type = WaveType::kRegular;
  c.waves.height = 3.0;
  c.waves.period = 8.0;
  c.waves.stretching = Stretching::kWheeler;
  c.simulation.ramp_time = 0.0;
  const Model without = BuildModel(c);
  MemberConfig brace = c.members[0];
  brace.name = "deck_brace";
  brace.end_a = Eigen::Vector3d(6.0, -4.0, 0.5);
  brace.end_b = Eigen::Vector3d(6.0, 4.0, 0.5);
  brace.diameter = 1.0;
  brace.cd = {1.0, 1.0};
  brace.line = 17;
  c.members.push_back(brace);
  const Model with = BuildModel(c);
  bool warned = false;
  for (const std::string& w : with.warnings) {
    warned = warned ||
             (w.find("cases/cyl.yaml:17: members[1] ('deck_brace') is dry at "
                     "rest (end_a z = 0.5 m, end_b z = 0.5 m") !=
              std::string::npos);
  }
  EXPECT_TRUE(warned);
  Parameters<double> p0 = Parameters<double>::FromModel(without);
  Parameters<double> p1 = Parameters<double>::FromModel(with);
  Dynamics<double> d0(without, p0), d1(with, p1);
  int wet = 0, dry = 0;
  for (int s = 0; s < 80; ++s) {
    const double t = 0.1 * s;
    Details<double> a, b;
    Matrix6<double> ma, mb;
    d0.ComputeLoads(t, d0.InitialState(), &a, &ma);
    d1.ComputeLoads(t, d1.InitialState(), &b, &mb);
    std::vector<SurfaceSample> eta;
    with.waves->Elevation(t, {Eigen::Vector2d(6.0, 0.0)}, false, &eta);
    double diff = 0.0;
    for (int k = 0; k < kNumLoadKinds; ++k) {
      diff = std::max(diff, (b.loads[k] - a.loads[k]).cwiseAbs().maxCoeff());
    }
    if (eta[0].height < 0.5 - 0.5) {  // the surface below the brace's bottom
      EXPECT_EQ(diff, 0.0) << "t " << t;
      ++dry;
    } else if (eta[0].height > 0.5 + 0.5) {  // above its top
      EXPECT_GT(diff, 1e3) << "t " << t;
      ++wet;
    }
  }
  EXPECT_GT(wet, 5);
  EXPECT_GT(dry, 5);
}

TEST(ModelErrors, AutoPretensionNeedsBuoyancyAboveWeight) {
  CaseConfig c = TlpCase();
  c.source_file = "tlp.yaml";
  c.platform.mass = 80e6;  // heavier than the displacement (54.5e6 kg)
  ExpectInputError(c, {"tlp.yaml", "tendons[*].pretension", "auto",
                       "net vertical force of -"});
}

TEST(Jet, DerivativeOfResponseMatchesCentralDifferences) {
  // d(surge, pitch, tendon tension at t = 20 s)/d(C_d columns, C_d pontoons,
  // C_a columns, current speed, quadratic surge damping) by Jets through
  // the whole simulation, against central differences of double runs with
  // relative steps 1e-4 (truncation ~1e-8, round-off ~1e-10 / 1e-4): agree
  // to 1e-5 relative to the largest derivative of each response.
  CaseConfig c =
      ReadCase(testing::SourcePath("data/issc_tlp/regular_current.yaml"));
  c.simulation.duration = 20.0;
  c.simulation.time_step = 0.05;
  c.simulation.ramp_time = 5.0;
  c.restoring.quadratic_damping(0, 0) = 2e6;
  const Model model = BuildModel(c);

  auto set = [&](auto& p, int which, auto value) {
    for (size_t i = 0; i < model.members.size(); ++i) {
      const bool column = model.members[i].group == "columns";
      if (which == 0 && column) p.cd[i] = {value, value};
      if (which == 1 && !column) p.cd[i] = {value, value};
      if (which == 2 && column) p.ca[i] = {value, value};
    }
    if (which == 3) p.current_speed = value;
    if (which == 4) p.quadratic_damping(0, 0) = value;
  };
  const double base[5] = {1.0, 1.0, 1.0, 0.91, 2e6};

  auto responses = [&](const State<double>& y, const Details<double>& d) {
    return std::vector<double>{y(kPos) - model.cog_g(0), y(kAngle + 1),
                               d.tendon_tension[0]};
  };

  // Jets
  Parameters<Jet> pj = Parameters<Jet>::FromModel(model);
  for (int k = 0; k < 5; ++k) set(pj, k, Jet(base[k], k));
  std::vector<Jet> jet_out;
  {
    Simulator<Jet> sim(model, pj);
    sim.Run([&](const StepRecord<Jet>& r) {
      if (std::abs(r.time - 20.0) < 1e-9) {
        jet_out = {r.state(kPos) - model.cog_g(0), r.state(kAngle + 1),
                   r.details.tendon_tension[0]};
      }
    });
  }
  ASSERT_EQ(jet_out.size(), 3u);

  auto run_double = [&](int k, double value) {
    Parameters<double> p = Parameters<double>::FromModel(model);
    set(p, k, value);
    Simulator<double> sim(model, p);
    std::vector<double> out;
    sim.Run([&](const StepRecord<double>& r) {
      if (std::abs(r.time - 20.0) < 1e-9) out = responses(r.state, r.details);
    });
    return out;
  };
  const std::vector<double> nominal = run_double(0, base[0]);
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(jet_out[r].a, nominal[r], 1e-9 * std::abs(nominal[r]) + 1e-12);
  }
  double fd[5][3];
  for (int k = 0; k < 5; ++k) {
    const double h = 1e-4 * base[k];
    const std::vector<double> plus = run_double(k, base[k] + h);
    const std::vector<double> minus = run_double(k, base[k] - h);
    for (int r = 0; r < 3; ++r) fd[k][r] = (plus[r] - minus[r]) / (2 * h);
  }
  for (int r = 0; r < 3; ++r) {
    double scale = 0.0;
    for (int k = 0; k < 5; ++k) {
      scale = std::max(scale, std::abs(fd[k][r] * base[k]));
    }
    ASSERT_GT(scale, 0.0);
    for (int k = 0; k < 5; ++k) {
      EXPECT_NEAR(jet_out[r].v[k] * base[k], fd[k][r] * base[k], 1e-5 * scale)
          << "response " << r << ", parameter " << k;
    }
  }
}

}  // namespace
}  // namespace hydrofit
