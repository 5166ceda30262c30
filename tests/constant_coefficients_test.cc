// The potential method with constant coefficients (potential.constant):
// the heave of a restrained floating cylinder against the closed form, with
// the total and with the scattering excitation and both radiation
// formulations; the NTNU section with constant coefficients read from its
// database at one frequency against the same section with the database; the
// shipped example's numbers against that database; derivatives through the
// constant A; the reader's and the builder's messages; the resolved case's
// round trip; the fit's refusal of tau_max.

#include <cmath>
#include <complex>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "app/fit_setup.h"
#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit.h"
#include "hydrofit/hydro_database.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/radiation.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;
using Complex = std::complex<double>;

// Least-squares fit of x(t) ~ c0 + c cos(w t) + s sin(w t) (+ a free
// oscillation at wn > 0, fitted away): the complex amplitude in WAMIT's
// convention, x = Re{Z e^{i w t}}, Z = c - i s.
Complex Harmonic(const std::vector<double>& t, const std::vector<double>& x,
                 double w, double wn = 0.0) {
  const int n = static_cast<int>(t.size());
  const int cols = wn > 0.0 ? 5 : 3;
  Eigen::MatrixXd a(n, cols);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = std::cos(w * t[i]);
    a(i, 2) = std::sin(w * t[i]);
    if (wn > 0.0) {
      a(i, 3) = std::cos(wn * t[i]);
      a(i, 4) = std::sin(wn * t[i]);
    }
    b(i) = x[i];
  }
  const Eigen::VectorXd s = a.colPivHouseholderQr().solve(b);
  return Complex(s(1), -s(2));
}

double PhaseDeg(Complex z) { return std::arg(z) * 180.0 / kPi; }

// ---------------------------------------------------------------------------
// 1. Closed form: heave of the floating cylinder.

constexpr double kOmega = 0.9;      // rad/s (T = 6.98 s)
constexpr double kA33 = 2.0e5;      // kg
constexpr double kB33 = 1.0e5;      // kg/s
const Complex kX3(5.5e5, 1.2e5);    // N/m, total, WAMIT convention
constexpr double kAmplitude = 0.05;  // m (H = 0.1 m, steepness 1/760)

// The members' linear Froude-Krylov heave force per unit amplitude on the
// cylinder (bottom face at z = -5 m, area pi 5^2; the lateral surface takes
// no vertical load): rho g A cosh(k (h - 5)) / cosh(k h), in phase with the
// elevation at the axis.
double FroudeKrylovHeave(const CaseConfig& c) {
  const double h = c.environment.water_depth;
  const double k = WaveNumber(kOmega, h, c.environment.gravity);
  return c.environment.water_density * c.environment.gravity * kPi * 25.0 *
         std::cosh(k * (h - 5.0)) / std::cosh(k * h);
}

CaseConfig HeaveCylinder(RadiationFormulation formulation,
                         ConstantExcitationKind kind) {
  CaseConfig c = testing::FloatingCylinderCase();
  c.method = Method::kPotential;
  c.platform.restrained = {true, true, false, true, true, true};
  c.waves.type = WaveType::kRegular;
  c.waves.height = 2.0 * kAmplitude;
  c.waves.period = 2.0 * kPi / kOmega;
  c.waves.stretching = Stretching::kNone;
  c.simulation.duration = 150.0;
  c.simulation.time_step = 0.02;
  c.simulation.output_step = 0.1;
  c.simulation.ramp_time = 30.0;
  ConstantCoefficientsConfig cc;
  cc.frequency = kOmega;
  cc.added_mass(2, 2) = kA33;
  cc.damping(2, 2) = kB33;
  const Complex x = kind == ConstantExcitationKind::kTotal
                        ? kX3
                        : kX3 - FroudeKrylovHeave(c);
  cc.excitation_magnitude(2) = std::abs(x);
  cc.excitation_phase_rad(2) = std::arg(x);
  cc.excitation_given = true;
  cc.excitation_kind = kind;
  c.potential.constant = cc;
  c.potential.radiation = formulation;
  return c;
}

TEST(ConstantCoefficients, RestrainedCylinderHeaveMatchesTheClosedForm) {
  // The cylinder (D = 10 m, draft 5 m, M = rho V) free in heave only, no
  // drag, in a regular wave of 0.05 m amplitude at the coefficients'
  // frequency: (M + A33) x'' + B33 x' + K x = Re{a X3 e^{iwt}}, K = rho g
  // pi R^2 (the members' waterplane), so x = a X3 / (K - w^2 (M + A33) +
  // i w B33). With the total excitation X3 as given, and with its
  // scattering part X3 - X_FK (X_FK the members' linear Froude-Krylov heave
  // force in closed form), both radiation formulations (the rotations are
  // held, so they must agree exactly). Fitted over the last 60 s (whole
  // periods) after 90 s: the start transient is below exp(-zeta w_n 90 s) =
  // 6e-4 of the response (zeta = 0.073, w_n = 1.145 rad/s) and further cut
  // by the 30 s ramp; RK4 at 350 steps per period and the linear
  // interpolation of the diffraction force (exact at the stage times) add
  // < 1e-8; the second-order terms of the wave (the Froude-Krylov pressure
  // on the moving bottom, k x = 0.8 %) fall at 0 and 2 w, not at w. So
  // 1e-3 in amplitude and 0.06 deg (1e-3 rad) in phase.
  const CaseConfig base =
      HeaveCylinder(RadiationFormulation::kSmallRotations,
                    ConstantExcitationKind::kTotal);
  const double rho = base.environment.water_density;
  const double g = base.environment.gravity;
  const double k_heave = rho * g * kPi * 25.0;
  const double mass = base.platform.mass;
  const Complex expected =
      kAmplitude * kX3 /
      Complex(k_heave - kOmega * kOmega * (mass + kA33), kOmega * kB33);
  for (RadiationFormulation f : {RadiationFormulation::kSmallRotations,
                                 RadiationFormulation::kBodyFrame}) {
    for (ConstantExcitationKind kind : {ConstantExcitationKind::kTotal,
                                        ConstantExcitationKind::kScattering}) {
      const CaseConfig c = HeaveCylinder(f, kind);
      const Model model = BuildModel(c);
      ASSERT_TRUE(model.potential.constant_coefficients);
      EXPECT_TRUE(model.warnings.empty())
          << "a regular wave at the coefficients' frequency: "
          << model.warnings.front();
      // the model's own linearised heave period: the members' exact
      // waterplane stiffness (a wall-sided body) and M + A33
      EXPECT_NEAR(model.natural_periods.uncoupled(2),
                  2.0 * kPi * std::sqrt((mass + kA33) / k_heave),
                  1e-4 * model.natural_periods.uncoupled(2));
      std::vector<double> t, x;
      const Parameters<double> p = Parameters<double>::FromModel(model);
      Simulator<double> sim(model, p);
      sim.Run([&](const StepRecord<double>& r) {
        if (r.time < 90.0 - 1e-9) return;
        t.push_back(r.time);
        x.push_back(r.state(kPos + 2) - model.cog_g(2));
      });
      const Complex td = Harmonic(t, x, kOmega);
      const double amp_err = std::abs(td) / std::abs(expected) - 1.0;
      const double phase_err = PhaseDeg(td / expected);
      std::printf("%s, %s: heave %.6f m (closed form %.6f m, %+.2e), phase "
                  "%.4f deg (closed form %.4f deg, %+.2e deg)\n",
                  f == RadiationFormulation::kBodyFrame ? "body_frame"
                                                        : "small_rotations",
                  kind == ConstantExcitationKind::kTotal ? "total"
                                                         : "scattering",
                  std::abs(td), std::abs(expected), amp_err, PhaseDeg(td),
                  PhaseDeg(expected), phase_err);
      EXPECT_LT(std::abs(amp_err), 1e-3);
      EXPECT_LT(std::abs(phase_err), 0.06);
    }
  }
}

TEST(ConstantCoefficients, DerivativeWithRespectToTheAddedMassScale) {
  // added_mass_scale acts on the constant A as on A_inf: the Jet
  // derivative of the heave at t = 40 s with respect to the heave scale
  // against central differences (relative step 1e-4: truncation ~1e-8 of
  // the derivative), within 1e-6 of its magnitude.
  CaseConfig c = HeaveCylinder(RadiationFormulation::kSmallRotations,
                               ConstantExcitationKind::kTotal);
  c.simulation.duration = 40.0;
  c.simulation.ramp_time = 10.0;
  const Model model = BuildModel(c);
  Parameters<Jet> pj = Parameters<Jet>::FromModel(model);
  pj.added_mass_scale(2) = Jet(1.0, 0);
  double jet_value = 0.0, jet_derivative = 0.0;
  {
    Simulator<Jet> sim(model, pj);
    sim.Run([&](const StepRecord<Jet>& r) {
      if (std::abs(r.time - 40.0) < 1e-9) {
        const Jet x = r.state(kPos + 2) - model.cog_g(2);
        jet_value = x.a;
        jet_derivative = x.v[0];
      }
    });
  }
  auto run = [&](double s) {
    Parameters<double> p = Parameters<double>::FromModel(model);
    p.added_mass_scale(2) = s;
    Simulator<double> sim(model, p);
    double out = 0.0;
    sim.Run([&](const StepRecord<double>& r) {
      if (std::abs(r.time - 40.0) < 1e-9) {
        out = r.state(kPos + 2) - model.cog_g(2);
      }
    });
    return out;
  };
  const double h = 1e-4;
  const double fd = (run(1.0 + h) - run(1.0 - h)) / (2.0 * h);
  EXPECT_NEAR(jet_value, run(1.0), 1e-12);
  ASSERT_GT(std::abs(fd), 1e-4);  // the added mass matters
  EXPECT_NEAR(jet_derivative, fd, 1e-6 * std::abs(fd));
}

// ---------------------------------------------------------------------------
// 2. The same body with its database and with that database's coefficients
// at one frequency.

const char kNtnuCase[] = "data/ntnu_2d_section/section.yaml";
constexpr double kNtnuPeriod = 0.8975979;  // s, a row of ntnu_section.1

// The NTNU section's database as the case reads it (fresh water, ULEN 1),
// and the index of kNtnuPeriod in it.
HydroDatabase NtnuDatabase(const CaseConfig& c, size_t* index) {
  WamitOptions o;
  o.rho = c.environment.water_density;
  o.g = c.environment.gravity;
  o.require_hydrostatics = false;
  const HydroDatabase db = ReadWamit(c.potential.database, o);
  const double w = 2.0 * kPi / kNtnuPeriod;
  *index = 0;
  for (size_t f = 0; f < db.omega.size(); ++f) {
    if (std::abs(db.omega[f] - w) < 1e-9 * w) *index = f;
  }
  EXPECT_NEAR(db.omega[*index], w, 1e-9 * w);
  return db;
}

TEST(ConstantCoefficients, AgreeWithTheDatabaseAtItsFrequency) {
  // The NTNU section free in sway, heave and roll (its shipped case: members
  // for hydrostatics and Froude-Krylov, springs and rig damping), drag off,
  // in a regular wave of 2 mm amplitude (steepness 1/160) at the database
  // period 0.8976 s (7.0 rad/s), by the potential method twice: with the
  // database (A_inf, the memory of a 10 s kernel, the scattering force
  // interpolated at a database frequency, i.e. its own row) and with
  // potential.constant holding that row's A, B and total excitation (about
  // the same reference point; the sway-roll pairs as the file has them).
  // Both subtract the same members' Froude-Krylov force at the same
  // frequency, so their diffraction forces are the same (checked, 1e-12);
  // what separates their steady responses is the radiation force: the
  // convolution reproduces A(w), B(w) only as (A_inf, L) do, i.e. within the
  // kernel's reconstruction error at 7 rad/s (measured and printed: A33
  // -2.4 %, the database's 0.3-0.7 rad/s steps near there). So:
  //  - the two agree within 3 % in amplitude and 1 deg in phase (the
  //    reconstruction error bounds it: heave -2.3 % measured);
  //  - the ratio of the two equals the ratio of the frequency-domain RAOs
  //    with the database's A, B and with the kernel's (the same mass,
  //    the model's linearised stiffness, the rig damping) within 0.5 % and
  //    0.3 deg: what is left is the trapezoidal memory integral's own error,
  //    (w dt)^2 / 12 = 1.6e-3 of the memory force at dt = 0.02 s, and the
  //    second-order wave terms (steepness 1/160, at 0 and 2 w);
  //  - the constant path's response is the frequency-domain RAO with the
  //    database's A, B within 0.5 % (complex): RK4 at 45 steps per period
  //    (< 1e-5) and the same second-order terms.
  // The free sway on the springs (8 s) is fitted away; the responses are
  // fitted over 40-70 s, after the 20 s ramp.
  CaseConfig c = ReadCase(testing::SourcePath(kNtnuCase));
  c.waves.type = WaveType::kRegular;
  c.waves.heading_rad = 0.5 * kPi;
  c.waves.height = 0.004;
  c.waves.period = kNtnuPeriod;
  c.waves.stretching = Stretching::kNone;
  c.simulation.duration = 70.0;
  c.simulation.ramp_time = 20.0;
  size_t f = 0;
  const HydroDatabase db = NtnuDatabase(c, &f);
  CaseConfig cc_case = c;
  ConstantCoefficientsConfig cc;
  cc.period = kNtnuPeriod;
  cc.added_mass = db.added_mass[f];
  cc.damping = db.damping[f];
  ASSERT_EQ(db.headings.size(), 1u);
  for (int j = 0; j < 6; ++j) {
    cc.excitation_magnitude(j) = std::abs(db.excitation[0][f](j));
    cc.excitation_phase_rad(j) = std::arg(db.excitation[0][f](j));
  }
  cc.excitation_given = true;
  cc_case.potential.database.clear();
  cc_case.potential.constant = cc;

  const Model with_db = BuildModel(c);
  const Model with_cc = BuildModel(cc_case);
  const double w = 2.0 * kPi / kNtnuPeriod;
  // the reconstruction error of the database's kernel at w, about the CG,
  // and the frequency-domain responses it implies: with the database's A, B
  // (what the constant path uses) and with the kernel's (what the
  // database path's convolution reproduces)
  const HydroDatabase at_cg =
      TransferToPoint(db, with_db.cog_g - c.potential.reference_point);
  Vector6cd xi_database, xi_kernel;
  {
    KernelOptions ko;
    ko.dt = 0.5 * c.simulation.time_step;
    ko.tau_extent = 2.0 * c.potential.tau_max;
    const FrequencyCoefficients rc =
        Reconstruct(ComputeRadiationKernel(at_cg, ko), {w});
    const Model& m = with_db;
    Matrix6d mass = Matrix6d::Zero();
    mass.block<3, 3>(0, 0) = m.mass * Eigen::Matrix3d::Identity();
    mass.block<3, 3>(3, 3) = m.inertia_b;
    const Matrix6d rig = c.restoring.linear_damping;
    const Vector6cd force = 0.5 * c.waves.height * at_cg.excitation[0][f];
    auto solve = [&](const Matrix6d& a, const Matrix6d& b) {
      // (K - w^2 (M + A) + i w (B + B_rig)) xi = a X over sway, heave, roll
      Eigen::Matrix3cd z;
      Eigen::Vector3cd rhs;
      for (int r = 0; r < 3; ++r) {
        for (int q = 0; q < 3; ++q) {
          const int i = r + 1, j = q + 1;
          z(r, q) = Complex(m.natural_periods.stiffness(i, j) -
                                w * w * (mass(i, j) + a(i, j)),
                            w * (b(i, j) + rig(i, j)));
        }
        rhs(r) = force(r + 1);
      }
      const Eigen::Vector3cd x = z.partialPivLu().solve(rhs);
      Vector6cd out = Vector6cd::Zero();
      for (int r = 0; r < 3; ++r) out(r + 1) = x(r);
      return out;
    };
    xi_database = solve(at_cg.added_mass[f], at_cg.damping[f]);
    xi_kernel = solve(rc.added_mass[0], rc.damping[0]);
    for (int j : {1, 2, 3}) {
      std::printf("mode %d at %.4f rad/s: A %.5g (kernel's %.5g, %+.2f %%), "
                  "B %.5g (kernel's %.5g, %+.2f %%)\n",
                  j + 1, w, at_cg.added_mass[f](j, j),
                  rc.added_mass[0](j, j),
                  100.0 * (rc.added_mass[0](j, j) / at_cg.added_mass[f](j, j) -
                           1.0),
                  at_cg.damping[f](j, j), rc.damping[0](j, j),
                  100.0 * (rc.damping[0](j, j) / at_cg.damping[f](j, j) - 1.0));
    }
  }
  // identical excitation: the two models' diffraction forces
  ASSERT_EQ(with_db.potential.diffraction.size(),
            with_cc.potential.diffraction.size());
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < with_db.potential.diffraction.size(); ++i) {
    worst = std::max(worst, (with_db.potential.diffraction[i] -
                             with_cc.potential.diffraction[i]).norm());
    scale = std::max(scale, with_db.potential.diffraction[i].norm());
  }
  // the constant path moves X to the CG itself: the same T^T X, 1e-12
  EXPECT_LT(worst, 1e-12 * scale);

  const int dofs[3] = {1, 2, 3};
  std::vector<double> t[2], series[2][3];
  for (int run = 0; run < 2; ++run) {
    const Model& model = run == 0 ? with_db : with_cc;
    const Parameters<double> p = Parameters<double>::FromModel(model);
    Simulator<double> sim(model, p);
    sim.Run([&](const StepRecord<double>& r) {
      if (r.time < 40.0 - 1e-9) return;
      t[run].push_back(r.time);
      series[run][0].push_back(r.state(kPos + 1) - model.cog_g(1));
      series[run][1].push_back(r.state(kPos + 2) - model.cog_g(2));
      series[run][2].push_back(r.state(kAngle));
    });
  }
  const double wn = 2.0 * kPi / with_db.natural_periods.uncoupled(1);
  for (int s = 0; s < 3; ++s) {
    const Complex zd = Harmonic(t[0], series[0][s], w, wn);
    const Complex zc = Harmonic(t[1], series[1][s], w, wn);
    const double amp = std::abs(zc) / std::abs(zd) - 1.0;
    const double phase = PhaseDeg(zc / zd);
    // what the kernel's reconstruction error predicts for that ratio
    const Complex predicted = xi_database(dofs[s]) / xi_kernel(dofs[s]);
    const Complex left = (zc / zd) / predicted;
    std::printf("dof %d: database %.5e, constant %.5e (%+.3f %%), phase "
                "difference %+.3f deg; predicted by the kernel's "
                "reconstruction %+.3f %%, %+.3f deg; left %+.3f %%, %+.3f "
                "deg; frequency domain %.5e\n",
                dofs[s] + 1, std::abs(zd), std::abs(zc), 100.0 * amp, phase,
                100.0 * (std::abs(predicted) - 1.0), PhaseDeg(predicted),
                100.0 * (std::abs(left) - 1.0), PhaseDeg(left),
                std::abs(xi_database(dofs[s])));
    EXPECT_LT(std::abs(amp), 0.03) << "dof " << dofs[s] + 1;
    EXPECT_LT(std::abs(phase), 1.0) << "dof " << dofs[s] + 1;
    EXPECT_LT(std::abs(std::abs(left) - 1.0), 0.005) << "dof " << dofs[s] + 1;
    EXPECT_LT(std::abs(PhaseDeg(left)), 0.3) << "dof " << dofs[s] + 1;
    // and the constant path is the frequency-domain RAO with the database's
    // own A, B
    EXPECT_LT(std::abs(zc / xi_database(dofs[s]) - 1.0), 0.005)
        << "dof " << dofs[s] + 1;
  }
}

TEST(ConstantCoefficients, ShippedExampleHoldsTheDatabaseRow) {
  // data/constant_coefficients/ntnu_section_regular.yaml says its numbers
  // are the NTNU database's row at 0.8975979 s, dimensionalised, with the
  // sway-roll pairs averaged: they must be, to the 7 digits written (5e-7
  // relative; phases to 1e-5 deg, the .3 file's digits).
  const CaseConfig c = ReadCase(testing::SourcePath(
      "data/constant_coefficients/ntnu_section_regular.yaml"));
  ASSERT_TRUE(c.potential.constant);
  ASSERT_TRUE(c.potential.database.empty());
  const ConstantCoefficientsConfig& cc = *c.potential.constant;
  EXPECT_EQ(cc.period, kNtnuPeriod);
  const CaseConfig base = ReadCase(testing::SourcePath(kNtnuCase));
  size_t f = 0;
  const HydroDatabase db = NtnuDatabase(base, &f);
  for (int i = 1; i < 4; ++i) {
    for (int j = 1; j < 4; ++j) {
      const double a = 0.5 * (db.added_mass[f](i, j) + db.added_mass[f](j, i));
      const double b = 0.5 * (db.damping[f](i, j) + db.damping[f](j, i));
      EXPECT_NEAR(cc.added_mass(i, j), a, 5e-7 * std::abs(a)) << i << j;
      EXPECT_NEAR(cc.damping(i, j), b, 5e-7 * std::abs(b)) << i << j;
    }
    const Complex x = db.excitation[0][f](i);
    EXPECT_NEAR(cc.excitation_magnitude(i), std::abs(x), 5e-7 * std::abs(x));
    EXPECT_NEAR(cc.excitation_phase_rad(i) * 180.0 / kPi, PhaseDeg(x), 1e-5);
  }
  for (int i : {0, 4, 5}) {
    EXPECT_EQ(cc.added_mass.row(i).norm(), 0.0);
    EXPECT_EQ(cc.excitation_magnitude(i), 0.0);
  }
  // and it builds without a warning (a regular wave at its frequency)
  const Model model = BuildModel(c);
  EXPECT_TRUE(model.warnings.empty());
}

// ---------------------------------------------------------------------------
// 3. Messages, round trip, fit.

// A minimal constant-coefficient case; `potential` is the section's body.
std::string CaseText(const std::string& potential,
                     const std::string& waves =
                         "waves: {type: regular, height: 0.1, period: 7.0}\n") {
  return R"(name: constant
method: potential
environment: {water_depth: 100}
platform:
  mass: 402517.7
  cog: [0, 0, -3]
  radii_of_gyration: [3, 3, 3.5]
  restrained: [surge, sway, roll, pitch, yaw]
members:
  - {name: c, end_a: [0, 0, -5], end_b: [0, 0, 5], diameter: 10, cd: 0, elements: 10, end_loads: [true, false]}
simulation: {duration: 10, time_step: 0.05}
)" + waves + "potential:\n" + potential;
}

const char kConstantBlock[] = R"(  constant:
    frequency: 0.9
    added_mass: {heave: 2.0e5}
    damping: {heave: 1.0e5}
    excitation: {heave: {magnitude: 5.6e5, phase_deg: 12.3}}
)";

std::string ErrorOf(const std::string& text, bool build = false) {
  try {
    const CaseConfig c = ParseCase(text, "cc.yaml");
    if (build) BuildModel(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConstantCoefficientsErrors, ReaderMessages) {
  const struct {
    std::string potential;
    std::string message;
  } cases[] = {
      {"  database: x\n" + std::string(kConstantBlock),
       "cc.yaml:15: potential.constant: give exactly one of database or "
       "constant; got both, expected a database path or a constant block"},
      {"  reference_point: [0, 0, 0]\n",
       "cc.yaml:13: potential: missing required key 'database' [path] or "
       "'constant' [map]"},
      {"  constant:\n    frequency: 0.9\n    added_mass: [[1, 2], [3]]\n"
       "    damping: {heave: 1}\n",
       "cc.yaml:16: potential.constant.added_mass: wrong type; got [[1, 2], "
       "[3]], expected a 6x6 matrix (a list of 6 rows, each a list of 6 "
       "numbers) or a map of named entries"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heave: 1, "
       "roll_sway: 2}\n    damping: {heave: 1}\n",
       "potential.constant.added_mass: the pair 'roll_sway' is named in the "
       "order surge, sway, heave, roll, pitch, yaw; expected 'sway_roll'"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heav: 1}\n"
       "    damping: {heave: 1}\n",
       "potential.constant.added_mass: unknown key 'heav'; expected a degree "
       "of freedom (surge, sway, heave, roll, pitch, yaw) or two joined by "
       "'_' in that order (sway_roll); did you mean 'heave'?"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n"
       "    damping: {heave: -5}\n",
       "cc.yaml:17: potential.constant.damping.heave: a diagonal entry must "
       "not be negative (it would feed energy in); got -5, expected a "
       "damping >= 0"},
      {"  constant:\n    frequncy: 0.9\n",
       "cc.yaml:15: potential.constant: unknown key 'frequncy'; allowed keys: "
       "frequency, period, heading_deg, added_mass, damping, excitation, "
       "excitation_kind; did you mean 'frequency'?"},
      {"  constant:\n    added_mass: {heave: 1}\n    damping: {heave: 1}\n",
       "potential.constant: missing required key 'frequency' [rad/s] or "
       "'period' [s]"},
      {"  constant:\n    frequency: 0.9\n    period: 7\n",
       "cc.yaml:16: potential.constant.period: give exactly one of frequency "
       "or period; got both"},
      {"  constant:\n    frequency: -0.9\n",
       "potential.constant.frequency: must be positive; got -0.9, expected a "
       "frequency > 0 [rad/s]"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n",
       "potential.constant: missing required key 'damping' [kg/s, kg m/s, "
       "kg m^2/s]"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n"
       "    damping: {heave: 1}\n"
       "    excitation: {heeve: {magnitude: 1, phase_deg: 0}}\n",
       "cc.yaml:18: potential.constant.excitation: unknown key 'heeve'; "
       "allowed keys: surge, sway, heave, roll, pitch, yaw; did you mean "
       "'heave'?"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n"
       "    damping: {heave: 1}\n    excitation: {heave: [1, 0]}\n",
       "potential.constant.excitation.heave: wrong type; got [1, 0], "
       "expected a map with keys magnitude, phase_deg"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n"
       "    damping: {heave: 1}\n    excitation: {heave: {magnitude: -1, "
       "phase_deg: 0}}\n",
       "potential.constant.excitation.heave.magnitude: must not be negative; "
       "got -1, expected a force per unit wave amplitude >= 0 [N/m]"},
      {"  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n"
       "    damping: {heave: 1}\n    excitation: {roll: {magnitude: 1}}\n",
       "potential.constant.excitation.roll: missing required key "
       "'phase_deg' [deg]"},
      {std::string(kConstantBlock) + "    excitation_kind: totl\n",
       "potential.constant.excitation_kind: unknown excitation kind 'totl'; "
       "expected one of total, scattering; did you mean 'total'?"},
      {std::string(kConstantBlock) + "  tau_max: 20\n",
       "cc.yaml:19: potential.tau_max: applies only to potential.database; "
       "got 20, expected no tau_max with potential.constant"},
  };
  for (const auto& tc : cases) {
    const std::string msg = ErrorOf(CaseText(tc.potential));
    EXPECT_NE(msg.find(tc.message), std::string::npos)
        << "got: " << msg << "\nexpected: " << tc.message;
  }
}

TEST(ConstantCoefficientsErrors, InheritedDatabaseAndBuilderMessages) {
  // a case that puts a constant block over a base with a database: the
  // message says how to drop the inherited key
  const std::string dir = testing::ScratchDir("constant").string();
  {
    std::ofstream(dir + "/base.yaml") << CaseText("  database: somewhere\n");
  }
  const std::string derived = "base: base.yaml\npotential:\n" +
                              std::string(kConstantBlock);
  {
    std::ofstream(dir + "/derived.yaml") << derived;
  }
  try {
    ReadCase(dir + "/derived.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("potential.database: give exactly one of database or "
                       "constant"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("an empty value 'database:'"), std::string::npos)
        << msg;
  }
  {
    std::ofstream(dir + "/fixed.yaml") << "base: base.yaml\npotential:\n"
                                          "  database:\n"
                                       << kConstantBlock;
  }
  EXPECT_TRUE(ReadCase(dir + "/fixed.yaml").potential.constant);

  // the builder: excitation missing for a sea with waves
  EXPECT_NE(ErrorOf(CaseText("  constant:\n    frequency: 0.9\n"
                             "    added_mass: {heave: 1}\n"
                             "    damping: {heave: 1}\n"),
                    true)
                .find("cc.yaml:13: potential.constant.excitation: missing, "
                      "and the sea has 1 wave component(s); expected the "
                      "excitation per unit wave amplitude"),
            std::string::npos);
  // ... but not in calm water
  EXPECT_EQ(ErrorOf(CaseText("  constant:\n    frequency: 0.9\n"
                             "    added_mass: {heave: 1}\n"
                             "    damping: {heave: 1}\n",
                             "waves: {type: none}\n"),
                    true),
            "no error");
  // a sea from another heading than the excitation's
  const std::string heading = ErrorOf(
      CaseText(std::string(kConstantBlock) + "    heading_deg: 0\n",
               "waves: {type: regular, height: 0.1, period: 7.0, "
               "heading_deg: 30}\n"),
      true);
  EXPECT_NE(heading.find("cc.yaml: waves.heading_deg: a wave heading of "
                         "30 deg differs from the heading the constant "
                         "excitation holds for, 0 deg "
                         "(potential.constant.heading_deg); expected every "
                         "wave component from that heading"),
            std::string::npos)
      << heading;
  // without heading_deg the sea's heading is taken: a component of its own
  // heading is refused, naming the default
  const std::string component = ErrorOf(
      CaseText(kConstantBlock,
               "waves:\n  type: components\n  heading_deg: 10\n  components:\n"
               "    - {height: 0.1, period: 7.0}\n"
               "    - {height: 0.1, period: 7.2, heading_deg: 20}\n"),
      true);
  EXPECT_NE(component.find("a wave heading of 20 deg differs from the heading "
                           "the constant excitation holds for, 10 deg (the "
                           "sea's waves.heading_deg, as "
                           "potential.constant.heading_deg is not given)"),
            std::string::npos)
      << component;
}

TEST(ConstantCoefficientsErrors, UnphysicalMatricesAreRefused) {
  // The body's mass plus A must be positive definite (the cylinder's mass is
  // 4.03e5 kg: A33 = -5e5 kg leaves -9.7e4 kg in heave); B's symmetric part
  // about the CG must not have a negative eigenvalue (given at the CG, B22 =
  // B44 = 1, B24 = 5: eigenvalue 1 - 5 = -4); a non-symmetric A gets a
  // warning only.
  const std::string negative_mass = ErrorOf(
      CaseText("  constant:\n    frequency: 0.9\n"
               "    added_mass: {heave: -5.0e5}\n    damping: {heave: 1}\n",
               "waves: {type: none}\n"),
      true);
  EXPECT_NE(negative_mass.find(
                "cc.yaml:13: potential.constant.added_mass: the body's mass "
                "and inertia plus A (times added_mass_scale) is not positive "
                "definite about the CG: its lowest eigenvalue is -97482.3 "
                "(mostly heave)"),
            std::string::npos)
      << negative_mass;
  const std::string active = ErrorOf(
      CaseText("  reference_point: [0, 0, -3]\n"  // the CG: no transfer
               "  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n"
               "    damping: {sway: 1, roll: 1, sway_roll: 5}\n",
               "waves: {type: none}\n"),
      true);
  EXPECT_NE(active.find("potential.constant.damping: B about the CG has a "
                        "negative eigenvalue, -4 (mostly"),
            std::string::npos)
      << active;
  CaseConfig c = ParseCase(
      CaseText("  constant:\n    frequency: 0.9\n    added_mass: {heave: 1}\n"
               "    damping: {heave: 1}\n",
               "waves: {type: none}\n"),
      "cc.yaml");
  c.potential.constant->added_mass(2, 3) = 10.0;  // A34 without A43
  const Model model = BuildModel(c);
  bool warned = false;
  for (const std::string& w : model.warnings) {
    warned = warned || w.find("potential.constant.added_mass is not symmetric") !=
                           std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(ConstantCoefficientsErrors, WarnsForASeaAwayFromTheFrequency) {
  // an irregular sea (Tp 7 s, 0.9 rad/s the peak) spreads its variance far
  // beyond +-10 % of the coefficients' 0.9 rad/s: a warning with the share;
  // the regular wave at 0.9 rad/s has none, one at 7 s (0.898 rad/s, 0.3 %
  // off) none either, and one at 9 s (0.70 rad/s) 100 %
  auto warnings = [](const std::string& waves) {
    const Model m = BuildModel(ParseCase(CaseText(kConstantBlock, waves),
                                         "cc.yaml"));
    return m.warnings;
  };
  std::vector<std::string> irregular;
  for (const std::string& w : warnings(
           "waves: {type: irregular, spectrum: jonswap, hs: 1.0, tp: 6.98, "
           "n_components: 100}\n")) {
    if (w.rfind("potential.constant: ", 0) == 0) irregular.push_back(w);
  }
  ASSERT_EQ(irregular.size(), 1u);
  EXPECT_NE(irregular[0].find(" % of the sea's variance lies more than 10 % "
                              "away from the coefficients' frequency 0.9 "
                              "rad/s (T = 6.98132 s)"),
            std::string::npos)
      << irregular[0];
  EXPECT_TRUE(warnings("waves: {type: regular, height: 0.1, period: 7.0}\n")
                  .empty());
  const auto far = warnings("waves: {type: regular, height: 0.1, period: 9}\n");
  ASSERT_EQ(far.size(), 1u);
  EXPECT_NE(far[0].find("potential.constant: 100 % of the sea's variance"),
            std::string::npos)
      << far[0];
}

TEST(ConstantCoefficientsIo, ResolvedCaseReadsBackIdentically) {
  // every key of the block, the map form (written back as rows), a period,
  // a heading, the scattering kind: WriteCaseYaml reads back to the same
  // numbers bit for bit, and writes the same text again
  const std::string text = CaseText(
      "  constant:\n"
      "    period: 6.98\n"
      "    heading_deg: 0.7\n"
      "    added_mass: {surge: 1.5e5, heave: 2.0e5, roll: 3.1e6, pitch: 3.2e6,"
      " surge_pitch: -1.23456789e5, sway_roll: 4.4e4}\n"
      "    damping:\n"
      "      - [1, 2, 3, 4, 5, 6]\n      - [7, 8, 9, 10, 11, 12]\n"
      "      - [13, 14, 15, 16, 17, 18]\n      - [19, 20, 21, 22, 23, 24]\n"
      "      - [25, 26, 27, 28, 29, 30]\n      - [31, 32, 33, 34, 35, 36]\n"
      "    excitation:\n"
      "      heave: {magnitude: 5.6e5, phase_deg: 12.345678901}\n"
      "      pitch: {magnitude: 1.1e6, phase_deg: -91.1}\n"
      "    excitation_kind: scattering\n"
      "  reference_point: [0.1, -0.2, 0.3]\n"
      "  radiation: body_frame\n"
      "  added_mass_scale: [1, 1, 1.2, 1, 1, 1]\n",
      "waves: {type: regular, height: 0.1, period: 6.98, heading_deg: 0.7}\n");
  const CaseConfig a = ParseCase(text, "cc.yaml");
  ASSERT_TRUE(a.potential.constant);
  const ConstantCoefficientsConfig& ca = *a.potential.constant;
  EXPECT_EQ(ca.added_mass(0, 4), -1.23456789e5);
  EXPECT_EQ(ca.added_mass(4, 0), -1.23456789e5);
  EXPECT_EQ(ca.added_mass(3, 1), 4.4e4);
  EXPECT_EQ(ca.damping(2, 5), 18.0);
  EXPECT_EQ(ca.frequency, 0.0);
  EXPECT_EQ(ca.period, 6.98);
  const std::string written = WriteCaseYaml(a);
  const CaseConfig b = ParseCase(written, "resolved.yaml");
  ASSERT_TRUE(b.potential.constant);
  const ConstantCoefficientsConfig& cb = *b.potential.constant;
  EXPECT_EQ(cb.frequency, ca.frequency);
  EXPECT_EQ(cb.period, ca.period);
  ASSERT_TRUE(cb.heading_rad);
  EXPECT_EQ(*cb.heading_rad, *ca.heading_rad);
  EXPECT_EQ(cb.added_mass, ca.added_mass);
  EXPECT_EQ(cb.damping, ca.damping);
  EXPECT_EQ(cb.excitation_magnitude, ca.excitation_magnitude);
  EXPECT_EQ(cb.excitation_phase_rad, ca.excitation_phase_rad);
  EXPECT_EQ(cb.excitation_given, ca.excitation_given);
  EXPECT_EQ(cb.excitation_kind, ConstantExcitationKind::kScattering);
  EXPECT_EQ(b.potential.reference_point, a.potential.reference_point);
  EXPECT_EQ(b.potential.radiation, RadiationFormulation::kBodyFrame);
  EXPECT_EQ(b.potential.added_mass_scale, a.potential.added_mass_scale);
  EXPECT_TRUE(b.potential.database.empty());
  // the text is a fixed point (the header line names the source)
  const std::string again = WriteCaseYaml(b);
  EXPECT_EQ(again.substr(again.find('\n')),
            written.substr(written.find('\n')));
  // a frequency (not a period) and no heading or excitation stay so
  const CaseConfig c = ParseCase(
      CaseText("  constant: {frequency: 0.9, added_mass: {heave: 1}, "
               "damping: {heave: 2}}\n",
               "waves: {type: none}\n"),
      "cc.yaml");
  const CaseConfig d = ParseCase(WriteCaseYaml(c), "resolved.yaml");
  EXPECT_EQ(d.potential.constant->frequency, 0.9);
  EXPECT_EQ(d.potential.constant->period, 0.0);
  EXPECT_FALSE(d.potential.constant->heading_rad);
  EXPECT_FALSE(d.potential.constant->excitation_given);
  EXPECT_EQ(d.potential.constant->excitation_kind,
            ConstantExcitationKind::kTotal);
}

TEST(ConstantCoefficientsFit, TauMaxIsRefused) {
  const Model model =
      BuildModel(ParseCase(CaseText(kConstantBlock), "cc.yaml"));
  FitParameter p;
  p.name = "tau_max";
  p.kind = FitParameterKind::kTauMax;
  p.start = 30.0;
  const auto problem =
      app_internal::CheckParameterOnModel(p, "tau_max", model, "");
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->key, ".kind");
  EXPECT_NE(problem->what.find("tau_max truncates the radiation kernel, but "
                               "the case uses potential.constant"),
            std::string::npos)
      << problem->what;
  // the A scale is allowed
  p.kind = FitParameterKind::kAddedMassScale;
  p.start = 1.0;
  EXPECT_FALSE(app_internal::CheckParameterOnModel(p, "added_mass_scale",
                                                   model, "")
                   .has_value());
}

}  // namespace
}  // namespace hydrofit
