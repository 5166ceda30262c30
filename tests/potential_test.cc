// The potential-theory method in the time domain: forced motion through the
// convolution against A(w), B(w); the excitation's phase in long waves; the
// linearised time-domain response against the frequency-domain RAO; and
// derivatives with respect to tau_max and the A_inf scale.

#include <chrono>
#include <cmath>
#include <cstdlib>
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
#include "hydrofit/hydro_database.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/radiation.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;
using Complex = std::complex<double>;

CaseConfig TlpPotential() {
  CaseConfig c = ReadCase(
      testing::SourcePath("data/issc_tlp/regular_current_potential.yaml"));
  return c;
}

// Steady-state radiation force of a prescribed motion xi0 sin(w t) in mode
// j, through Dynamics (A_inf on the acceleration, the memory integral over
// the history of step-point velocities), projected on sin and cos over the
// last whole periods: F_R = Re{F e^{-i w t}} ~ (w^2 A sin - w B cos) xi0.
Vector6cd ForcedRadiation(const Model& model, int j, double omega,
                          double xi0) {
  Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  const double dt = model.time_step;
  const double period = 2.0 * kPi / omega;
  const int n_period = static_cast<int>(std::lround(period / dt));
  const double w = 2.0 * kPi / (n_period * dt);  // a whole number of steps
  EXPECT_NEAR(w, omega, 1e-2 * omega);
  const double tau_max = model.potential.tau_max;
  const int n_settle = static_cast<int>(std::ceil(tau_max / dt)) + 10;
  const int n_total = n_settle + 4 * n_period;
  RadiationHistory<double> history(
      static_cast<int>(model.potential.kernel.size()) / 2 + 2);
  Eigen::Matrix<double, 6, 2> proj = Eigen::Matrix<double, 6, 2>::Zero();
  int samples = 0;
  for (int n = 0; n <= n_total; ++n) {
    const double t = n * dt;
    Vector6d v = Vector6d::Zero();
    v(j) = xi0 * w * std::cos(w * t);
    history.Push(v);
    if (n < n_total - 4 * n_period) continue;
    if (n == n_total) break;
    State<double> y = dyn.InitialState();
    y.segment<3>(kVel) = v.head<3>();
    y.segment<3>(kOmega) = v.tail<3>();
    dyn.SetRadiationStage(&history, 0.0);
    Details<double> d;
    Matrix6<double> a_g;
    dyn.ComputeLoads(0.0, y, &d, &a_g);
    Vector6d acc = Vector6d::Zero();
    acc(j) = -xi0 * w * w * std::sin(w * t);
    // only the radiation part: the memory force and -A_inf a
    const Vector6d f = d.loads[kRadiation] -
                       model.potential.added_mass_infinite * acc;
    proj.col(0) += f * std::sin(w * t);
    proj.col(1) += f * std::cos(w * t);
    ++samples;
  }
  proj *= 2.0 / samples;
  // F_R = s sin + c cos = Re{(c + i s) e^{-i w t}}
  Vector6cd out;
  for (int i = 0; i < 6; ++i) out(i) = Complex(proj(i, 1), proj(i, 0));
  return out;
}

// The kernel of a model's database, as the model built it (about the CG,
// half-step grid), for the frequency-domain coefficients it implies.
RadiationKernel KernelOf(const CaseConfig& c, const Model& model) {
  HydroDatabase db = ReadWamit(c.potential.database);
  db = TransferToPoint(db, model.cog_g - c.potential.reference_point);
  KernelOptions ko;
  ko.dt = 0.5 * c.simulation.time_step;
  ko.tau_extent = c.potential.kernel_extent;
  return ComputeRadiationKernel(db, ko);
}

TEST(ForcedMotion, ConvolutionReproducesFrequencyDomainCoefficients) {
  // With x = xi0 sin(w t), the frequency-domain radiation force is
  // (w^2 A(w) sin(w t) - w B(w) cos(w t)) xi0, i.e. the complex amplitude
  // xi0 (-w B + i w^2 A) in the e^{-iwt} convention. Through the time-domain
  // convolution (A_inf, the kernel tapered to zero at tau_max = 60 s, the
  // trapezoidal rule at dt = 0.05 s: error (w dt)^2 / 12 < 2e-4 for
  // w <= 1.4 rad/s) it must agree within 1 % of its magnitude with
  //  - the database itself where the database resolves A and B (0.025 rad/s
  //    steps up to 0.5 rad/s; the kernel reproduces it within 0.5 % there,
  //    while towards the 0.7 rad/s peak its reconstruction drifts to 1-2 %),
  //  - the coefficients the kernel implies, (A_inf, L) transformed back,
  //    above it, where the database's 0.1 rad/s steps do not resolve
  //    the columns' interaction peaks and no kernel can reproduce the
  //    straight lines between its points (`hydrofit irf` reports up to 6 %).
  CaseConfig c = TlpPotential();
  c.potential.tau_max = 60.0;  // surge and pitch kernels decay slowly
  c.potential.kernel_extent = 60.0;
  const Model model = BuildModel(c);
  HydroDatabase db = ReadWamit(c.potential.database);
  db = TransferToPoint(db, model.cog_g - c.potential.reference_point);
  const RadiationKernel kernel = KernelOf(c, model);
  for (int j : {0, 2, 4}) {
    for (double omega : {0.25, 0.4, 0.5, 0.8, 1.4}) {
      const Vector6cd fr = ForcedRadiation(model, j, omega, 1.0);
      // the frequency actually forced: a whole number of steps per period
      const double w = 2.0 * kPi /
                       (std::lround(2.0 * kPi / omega / model.time_step) *
                        model.time_step);
      double a, b;
      if (omega <= 0.6) {
        const size_t f = std::lower_bound(db.omega.begin(), db.omega.end(),
                                          omega - 1e-6) - db.omega.begin();
        ASSERT_NEAR(db.omega[f], omega, 1e-6);
        // the forced w differs from omega by < 0.1 %: first-order correction
        const double dw = w - omega;
        a = db.added_mass[f](j, j) +
            dw * (db.added_mass[f + 1](j, j) - db.added_mass[f](j, j)) /
                (db.omega[f + 1] - db.omega[f]);
        b = db.damping[f](j, j) +
            dw * (db.damping[f + 1](j, j) - db.damping[f](j, j)) /
                (db.omega[f + 1] - db.omega[f]);
      } else {
        const FrequencyCoefficients rc = Reconstruct(kernel, {w});
        a = rc.added_mass[0](j, j);
        b = rc.damping[0](j, j);
      }
      const Complex expected(-w * b, w * w * a);
      EXPECT_LT(std::abs(fr(j) - expected), 0.01 * std::abs(expected))
          << "mode " << j + 1 << ", omega " << omega << ": got " << fr(j)
          << ", expected " << expected;
    }
  }
}

TEST(Excitation, LongWavePhases) {
  // In long waves the heave excitation is in phase with the elevation at the
  // body and the surge excitation leads it by 90 deg (THEORY.md sect. 5): with
  // H = conj(X_WAMIT) and F = Re{H e^{-i w t}} at the origin, against
  // eta = Re{e^{-i w t}}, a lead of 90 deg is arg H = -90 deg (F = -sin(w t)
  // = cos(w t + 90 deg)); heave arg H = 0. At 0.05 rad/s (wave length 24 km
  // at 450 m depth) the body is a point: within 2 deg.
  const HydroDatabase db =
      ReadWamit(testing::SourcePath("data/issc_tlp/issc_tlp_h450"));
  ASSERT_NEAR(db.headings.front(), 0.0, 1e-12);
  const Vector6cd h = db.excitation[0][0].conjugate();
  EXPECT_NEAR(std::arg(h(2)) * 180.0 / kPi, 0.0, 2.0);
  EXPECT_NEAR(std::arg(h(0)) * 180.0 / kPi, -90.0, 2.0);
}

struct Amplitude {
  Complex value;  // Re{value e^{-i w t}} fitted to the record
};

// Least-squares fit of x(t) ~ a + Re{X e^{-i w t}} + Re{Y e^{-i wn t}} over
// the samples: the free oscillation at wn (surge) is fitted away.
Complex FitHarmonic(const std::vector<double>& t, const std::vector<double>& x,
                    double w, double wn) {
  const int n = static_cast<int>(t.size());
  Eigen::MatrixXd a(n, 5);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = std::cos(w * t[i]);
    a(i, 2) = std::sin(w * t[i]);
    a(i, 3) = std::cos(wn * t[i]);
    a(i, 4) = std::sin(wn * t[i]);
    b(i) = x[i];
  }
  const Eigen::VectorXd s = a.colPivHouseholderQr().solve(b);
  // c cos + s sin = Re{(c + i s) e^{-i w t}}
  return Complex(s(1), s(2));
}

// The linearised check of one period: time-domain steady response of the
// TLP against (-w^2 (M + A) - i w B + K) xi = H. `a`, `b`: the frequency-
// domain coefficients at w to use (at the CG).
void CheckRao(double period, bool from_database,
              HydrostaticsSource hydrostatics = HydrostaticsSource::kMembers,
              double amplitude_tolerance = 0.02, double phase_tolerance_deg = 2.0) {
  CaseConfig c = TlpPotential();
  c.potential.hydrostatics = hydrostatics;
  for (MemberConfig& m : c.members) m.cd = {0.0, 0.0};
  c.current.speed = 0.0;
  c.waves.stretching = Stretching::kNone;
  c.potential.tau_max = 60.0;
  c.potential.kernel_extent = 60.0;
  c.simulation.ramp_time = 300.0;  // slow start: little free surge excited
  c.simulation.duration = 900.0;
  c.simulation.time_step = 0.05;
  c.simulation.output_step = 0.5;
  const double w = 2.0 * kPi / period;
  const double k = WaveNumber(w, c.environment.water_depth, 9.80665);
  c.waves.type = WaveType::kRegular;
  c.waves.period = period;
  c.waves.height = 2.0 * kPi / k / 1000.0;  // steepness 1/1000
  const Model model = BuildModel(c);
  HydroDatabase db = ReadWamit(c.potential.database);
  db = TransferToPoint(db, model.cog_g - c.potential.reference_point);

  // frequency domain at w: database interpolated linearly, or the kernel's
  const size_t i = std::upper_bound(db.omega.begin(), db.omega.end(), w) -
                   db.omega.begin() - 1;
  const double f = (w - db.omega[i]) / (db.omega[i + 1] - db.omega[i]);
  Matrix6d a, b;
  if (from_database) {
    a = (1 - f) * db.added_mass[i] + f * db.added_mass[i + 1];
    b = (1 - f) * db.damping[i] + f * db.damping[i + 1];
  } else {
    const FrequencyCoefficients rc = Reconstruct(KernelOf(c, model), {w});
    a = rc.added_mass[0];
    b = rc.damping[0];
  }
  const Vector6cd x_wamit =
      (1 - f) * db.excitation[0][i] + f * db.excitation[0][i + 1];
  Matrix6d mass = Matrix6d::Zero();
  mass.block<3, 3>(0, 0) = model.mass * Eigen::Matrix3d::Identity();
  mass.block<3, 3>(3, 3) = model.inertia_b;
  const Eigen::Matrix<Complex, 6, 6> z =
      (-w * w * (mass + a)).cast<Complex>() -
      Complex(0.0, w) * b.cast<Complex>() +
      model.natural_periods.stiffness.cast<Complex>();
  const double amplitude = 0.5 * c.waves.height;
  Vector6cd excitation = amplitude * x_wamit.conjugate();
  if (!from_database) {
    // the model's own excitation: the members' FK on the body held at rest
    // plus the precomputed diffraction force, projected on e^{-iwt} over one
    // period after the ramp (where the database is too coarse, the model's
    // exact FK plus the interpolated remainder is not the interpolated
    // total)
    Parameters<double> p0 = Parameters<double>::FromModel(model);
    Dynamics<double> dyn(model, p0);
    const Model calm = CalmWaterCopy(model);
    Parameters<double> pc = Parameters<double>::FromModel(calm);
    Dynamics<double> dyn_calm(calm, pc);
    Details<double> d0;
    Matrix6<double> a0;
    dyn_calm.ComputeLoads(0.0, dyn_calm.InitialState(), &d0, &a0);
    const int n = 400;
    excitation.setZero();
    for (int s = 0; s < n; ++s) {
      const double t = 400.0 + period * s / n;
      Details<double> d;
      Matrix6<double> am;
      dyn.ComputeLoads(t, dyn.InitialState(), &d, &am);
      const Vector6d f = d.loads[kFroudeKrylov] - d0.loads[kFroudeKrylov] +
                         d.loads[kDiffraction];
      // F = Re{E e^{-iwt}}: E = (2/n) sum F e^{iwt}
      excitation += (2.0 / n) * f.cast<Complex>() *
                    std::exp(Complex(0.0, w * t));
    }
  }
  const Vector6cd rao = z.partialPivLu().solve(excitation);

  // time domain
  std::vector<double> t;
  std::vector<double> series[3];
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  sim.Run([&](const StepRecord<double>& r) {
    if (r.time < c.simulation.ramp_time + 100.0) return;
    t.push_back(r.time);
    series[0].push_back(r.state(kPos) - model.cog_g(0));
    series[1].push_back(r.state(kPos + 2) - model.cog_g(2));
    series[2].push_back(r.state(kAngle + 1));
  });
  const double wn = 2.0 * kPi / model.natural_periods.uncoupled(0);
  const int dofs[3] = {0, 2, 4};
  for (int s = 0; s < 3; ++s) {
    const Complex td = FitHarmonic(t, series[s], w, wn);
    const Complex fd = rao(dofs[s]);
    const double dphase = std::arg(td / fd) * 180.0 / kPi;
    EXPECT_LT(std::abs(std::abs(td) - std::abs(fd)),
              amplitude_tolerance * std::abs(fd))
        << "T = " << period << " s, dof " << dofs[s] + 1;
    EXPECT_LT(std::abs(dphase), phase_tolerance_deg)
        << "T = " << period << " s, dof " << dofs[s] + 1;
    std::printf("T = %5.1f s dof %d: |td| %.4e |fd| %.4e (%+.2f %%), phase "
                "difference %+.2f deg (%s)\n",
                period, dofs[s] + 1, std::abs(td), std::abs(fd),
                100.0 * (std::abs(td) / std::abs(fd) - 1.0), dphase,
                !from_database ? "kernel's A, B"
                : hydrostatics == HydrostaticsSource::kDatabase
                    ? "database, its .hst"
                    : "database");
  }
}

TEST(Rao, LinearisedTimeDomainMatchesDatabaseRao) {
  // A small regular wave (steepness 1/1000), drag off, no current, linear
  // kinematics (stretching none): the steady time-domain response (surge,
  // heave, pitch) must equal the frequency-domain RAO computed from the same
  // database, the rigid-body mass and the model's own linearised stiffness K
  // (members' hydrostatics + tendons), within 2 % and 2 deg, at five periods
  // across the range the database resolves (steps of 0.025 rad/s up to
  // 0.6 rad/s: T >= 10.5 s). What separates them: the kernel's
  // reconstruction error (< 0.5 % there), its truncation at 60 s, RK4
  // (< 0.1 % at 200+ steps per period) and second-order effects of the
  // finite wave (steepness 1e-3). The free surge oscillation left by the
  // 300 s ramp is fitted away at the surge natural frequency.
  for (double period : {10.5, 12.0, 15.0, 19.0, 25.0}) CheckRao(period, true);
}

TEST(Rao, DatabaseHydrostaticsMatchTheDatabaseRao) {
  // potential.hydrostatics database: the members' pressure is off, the
  // restoring is the .hst's C (with the tendons and the weight's lever arm
  // in the model's linearised K) and the excitation the database's total.
  // The model is then linear in the wave but for the tendons' geometry and
  // the drag-free members' wetted length: what is left is the kernel's
  // reconstruction (< 0.5 %), its truncation and RK4, so 1 % and 1 deg
  // (measured: 0.25 % and 0.1 deg at most).
  for (double period : {12.0, 19.0}) {
    CheckRao(period, true, HydrostaticsSource::kDatabase, 0.01, 1.0);
  }
}

TEST(Rao, ShortWavesMatchTheKernelsFrequencyDomainEquivalent) {
  // Below 10.5 s the database's 0.1 rad/s steps do not resolve the TLP's
  // surge added mass and damping (column interaction peaks): straight lines
  // between its points are not a causal pair, and the kernel's own A, B
  // differ from them by up to 6 %. The time-domain machinery (excitation
  // interpolation, the members' FK and its subtraction, memory, RK4) is
  // checked there against the RAO with the kernel's A, B: within 2 %, 2 deg.
  for (double period : {6.0, 7.0, 9.0}) CheckRao(period, false);
}

TEST(PotentialJet, DerivativesWithRespectToTauMaxAndAddedMassScale) {
  // tau_max enters through the smooth taper, the A_inf scale through the
  // left-hand side: Jets through 40 s of the TLP in a regular wave against
  // central differences (relative step 1e-4), within 1e-5 of the largest.
  CaseConfig c = TlpPotential();
  c.simulation.duration = 40.0;
  c.simulation.ramp_time = 10.0;
  c.potential.tau_max = 20.0;  // the taper window (16-20 s) is reached
  const Model model = BuildModel(c);
  auto set = [&](auto& p, int which, auto value) {
    if (which == 0) p.tau_max = value;
    if (which == 1) p.added_mass_scale(0) = value;
    if (which == 2) p.added_mass_scale(4) = value;
  };
  const double base[3] = {20.0, 1.0, 1.0};
  Parameters<Jet> pj = Parameters<Jet>::FromModel(model);
  for (int k = 0; k < 3; ++k) set(pj, k, Jet(base[k], k));
  std::vector<Jet> jet_out;
  {
    Simulator<Jet> sim(model, pj);
    sim.Run([&](const StepRecord<Jet>& r) {
      if (std::abs(r.time - 40.0) < 1e-9) {
        jet_out = {r.state(kPos) - model.cog_g(0), r.state(kAngle + 1)};
      }
    });
  }
  ASSERT_EQ(jet_out.size(), 2u);
  auto run = [&](int k, double value) {
    Parameters<double> p = Parameters<double>::FromModel(model);
    set(p, k, value);
    Simulator<double> sim(model, p);
    std::vector<double> out;
    sim.Run([&](const StepRecord<double>& r) {
      if (std::abs(r.time - 40.0) < 1e-9) {
        out = {r.state(kPos) - model.cog_g(0), r.state(kAngle + 1)};
      }
    });
    return out;
  };
  for (int r = 0; r < 2; ++r) {
    double fd[3], scale = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-4 * base[k];
      fd[k] = (run(k, base[k] + h)[r] - run(k, base[k] - h)[r]) / (2 * h);
      scale = std::max(scale, std::abs(fd[k] * base[k]));
    }
    ASSERT_GT(scale, 0.0);
    EXPECT_GT(std::abs(fd[0]), 0.0);  // tau_max matters
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(jet_out[r].v[k] * base[k], fd[k] * base[k], 1e-5 * scale)
          << "response " << r << ", parameter " << k;
    }
  }
}

TEST(RadiationFormulation, BodyFrameAgreesWithSmallRotationsForSmallMotions) {
  // The paper's methods (1) and (2) differ only by terms of the order of the
  // rotations (here below 0.02 deg) times the radiation force: the TLP's
  // responses in the regular wave with current agree within 0.5 % of their
  // range (the paper: "both methods gave very similar results").
  CaseConfig c = TlpPotential();
  c.simulation.duration = 120.0;
  std::vector<double> series[2][2];
  for (int method = 0; method < 2; ++method) {
    c.potential.radiation = method == 0 ? RadiationFormulation::kSmallRotations
                                        : RadiationFormulation::kBodyFrame;
    const Model model = BuildModel(c);
    const Parameters<double> p = Parameters<double>::FromModel(model);
    Simulator<double> sim(model, p);
    sim.Run([&](const StepRecord<double>& r) {
      series[method][0].push_back(r.state(kPos) - model.cog_g(0));
      series[method][1].push_back(r.state(kAngle + 1));
    });
  }
  for (int k = 0; k < 2; ++k) {
    const auto [lo, hi] =
        std::minmax_element(series[0][k].begin(), series[0][k].end());
    const double range = *hi - *lo;
    ASSERT_GT(range, 0.0);
    double worst = 0.0;
    for (size_t i = 0; i < series[0][k].size(); ++i) {
      worst = std::max(worst, std::abs(series[0][k][i] - series[1][k][i]));
    }
    EXPECT_LT(worst, 0.005 * range) << (k == 0 ? "surge" : "pitch");
  }
}

TEST(PotentialErrors, HeadingOutsideTheDatabase) {
  // the TLP database has headings 0 and 45 deg only: 90 deg is refused with
  // the heading, the database's range and the file
  CaseConfig c = TlpPotential();
  c.waves.heading_rad = 0.5 * kPi;
  try {
    BuildModel(c);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("waves.heading_deg"), std::string::npos) << msg;
    EXPECT_NE(msg.find("90 deg is outside the database's headings [0, 45]"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("issc_tlp_h450.3"), std::string::npos) << msg;
  }
}

TEST(PotentialErrors, MissingDatabaseNamesTheCase) {
  CaseConfig c = TlpPotential();
  c.source_file = "cases/tlp_potential.yaml";
  c.potential.database = "/nonexistent/tlp";
  try {
    BuildModel(c);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent/tlp.1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cases/tlp_potential.yaml, potential.database"),
              std::string::npos)
        << msg;
  }
}

TEST(Diffraction, HeadingInterpolationBetweenDatabaseHeadings) {
  // At 22.5 deg, halfway between the database's 0 and 45 deg, the
  // diffraction force is the mean of the forces at the two headings (linear
  // interpolation of the transfer functions; the sea and its phases are the
  // same). Exact up to round-off.
  CaseConfig c = TlpPotential();
  c.current.speed = 0.0;
  c.simulation.duration = 40.0;
  std::vector<Vector6d> f[3];
  const double headings[3] = {0.0, 0.25 * kPi, 0.125 * kPi};
  for (int h = 0; h < 3; ++h) {
    c.waves.heading_rad = headings[h];
    const Model model = BuildModel(c);
    f[h] = model.potential.diffraction;
  }
  ASSERT_EQ(f[0].size(), f[2].size());
  // H_sc = conj(X) - FK_members is formed at the database headings and
  // interpolated: at the midpoint the transfer function, hence the force, is
  // the mean of the two
  double worst = 0.0, scale = 0.0;
  for (size_t i = f[0].size() / 2; i < f[0].size(); ++i) {
    const Vector6d mean = 0.5 * (f[0][i] + f[1][i]);
    worst = std::max(worst, (f[2][i] - mean).norm());
    scale = std::max(scale, mean.norm());
  }
  EXPECT_LT(worst, 1e-9 * scale);
}

// The diffraction force follows the body's horizontal position: a body held
// at offset x0 in a regular wave gets the rest position's force with each
// component's phase moved by k x0 cos(beta), which for one component is
// the rest force a time k x0 cos(beta) / omega earlier (the wave reaches
// it later); with diffraction_position: mean it keeps the rest force. At
// rest the sum equals the mean-position series on its grid. Identities of
// the same sums: round-off (1e-10 of the force). A Jet carries the force's
// derivative with respect to the position: against central differences
// of 1 cm, within 1e-6 of the largest (their truncation, (k h)^2 / 6 ~ 1e-6
// of it at k = 0.08 rad/m).
TEST(Diffraction, FollowsTheBodysHorizontalPosition) {
  CaseConfig c = TlpPotential();
  c.simulation.duration = 60.0;
  c.simulation.ramp_time = 0.0;
  c.waves.heading_rad = 0.3;
  const Model model = BuildModel(c);  // instantaneous: the default
  ASSERT_EQ(model.linear_waves->components().size(), 1u);
  ASSERT_TRUE(model.potential.diffraction_follows_body);
  const WaveComponent& wc = model.linear_waves->components()[0];
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  auto force_at = [&](Dynamics<double>& d, double t, double x0, double y0) {
    State<double> y = d.InitialState();
    y.segment<3>(kPos) = model.cog_g + Eigen::Vector3d(x0, y0, 0.0);
    y.segment<3>(kVel).setZero();
    Details<double> details;
    Matrix6<double> a_g;
    d.ComputeLoads(t, y, &details, &a_g);
    return Vector6d(details.loads[kDiffraction]);
  };
  const double x0 = 5.8, y0 = -2.0;
  const double shift =
      wc.k * (x0 * std::cos(wc.heading) + y0 * std::sin(wc.heading));
  double scale = 0.0;
  for (const Vector6d& f : model.potential.diffraction) {
    scale = std::max(scale, f.cwiseAbs().maxCoeff());
  }
  ASSERT_GT(scale, 0.0);
  for (double t : {11.3, 20.0, 37.45}) {
    // at rest: the mean-position series (t on its grid for 20.0)
    if (t == 20.0) {
      const int s = static_cast<int>(std::lround(t / model.potential.kernel_dt));
      EXPECT_LT((force_at(dyn, t, 0.0, 0.0) - model.potential.diffraction[s])
                    .cwiseAbs()
                    .maxCoeff(),
                1e-10 * scale);
    }
    const Vector6d moved = force_at(dyn, t, x0, y0);
    const Vector6d earlier = force_at(dyn, t - shift / wc.omega, 0.0, 0.0);
    EXPECT_LT((moved - earlier).cwiseAbs().maxCoeff(), 1e-10 * scale) << t;
    // the phase moved is not nothing: k . d = 0.38 rad here (at these
    // times 9 % of the largest force)
    EXPECT_GT((moved - force_at(dyn, t, 0.0, 0.0)).cwiseAbs().maxCoeff(),
              0.03 * scale);
  }
  // mean position: the body's offset does not matter
  CaseConfig cm = c;
  cm.potential.diffraction_position = DiffractionPosition::kMean;
  const Model mean_model = BuildModel(cm);
  EXPECT_FALSE(mean_model.potential.diffraction_follows_body);
  const Parameters<double> mean_p = Parameters<double>::FromModel(mean_model);
  Dynamics<double> mean_dyn(mean_model, mean_p);
  EXPECT_EQ(force_at(mean_dyn, 20.0, x0, y0), force_at(mean_dyn, 20.0, 0.0, 0.0));
  EXPECT_LT((force_at(mean_dyn, 20.0, 0.0, 0.0) - force_at(dyn, 20.0, 0.0, 0.0))
                .cwiseAbs()
                .maxCoeff(),
            1e-10 * scale);

  // the derivative with respect to surge and sway through a Jet
  const Parameters<Jet> pj = Parameters<Jet>::FromModel(model);
  Dynamics<Jet> jet_dyn(model, pj);
  State<Jet> yj = jet_dyn.InitialState();
  yj(kPos) = Jet(model.cog_g(0) + x0, 0);
  yj(kPos + 1) = Jet(model.cog_g(1) + y0, 1);
  for (int i = 0; i < 3; ++i) yj(kVel + i) = Jet(0.0);
  Details<Jet> dj;
  Matrix6<Jet> aj;
  const double t = 23.7, h = 0.01;
  jet_dyn.ComputeLoads(t, yj, &dj, &aj);
  const Vector6d fx = (force_at(dyn, t, x0 + h, y0) - force_at(dyn, t, x0 - h, y0)) / (2 * h);
  const Vector6d fy = (force_at(dyn, t, x0, y0 + h) - force_at(dyn, t, x0, y0 - h)) / (2 * h);
  const double grad_scale = std::max(fx.cwiseAbs().maxCoeff(), fy.cwiseAbs().maxCoeff());
  ASSERT_GT(grad_scale, 0.0);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(dj.loads[kDiffraction](i).a, force_at(dyn, t, x0, y0)(i), 1e-10 * scale);
    EXPECT_NEAR(dj.loads[kDiffraction](i).v[0], fx(i), 1e-6 * grad_scale) << i;
    EXPECT_NEAR(dj.loads[kDiffraction](i).v[1], fy(i), 1e-6 * grad_scale) << i;
  }
}

// KernelDecayAtTauMax on kernels of known shape: L11 = e^{-tau/5} (largest
// over the window [24, 30] s at its start: e^{-24/5} = 0.82 %), L33 =
// e^{-tau/20} cos(tau) (largest at the cosine's peak 8 pi = 25.1 s,
// about e^{-8 pi / 20} = 28 %: the decay moves the peak slightly earlier
// and the samples lie within (0.1 rad)^2 / 2 of it),
// L22 = 0 (no damping: NaN); past the
// kernel's extent all NaN. The notes name only the DOF above 2 %. Exact
// arithmetic on the samples: 1e-12, and 1e-2 relative for the cosine's peak.
TEST(KernelDecay, LargestOverTheTaperWindowOverTheFirstLag) {
  const double dt = 0.1;
  std::vector<Matrix6d> kernel(601, Matrix6d::Zero());  // 60 s
  for (size_t s = 0; s < kernel.size(); ++s) {
    const double tau = s * dt;
    kernel[s](0, 0) = std::exp(-tau / 5.0);
    kernel[s](2, 2) = std::exp(-tau / 20.0) * std::cos(tau);
  }
  const Vector6d d = KernelDecayAtTauMax(kernel, dt, 30.0, 0.2);
  EXPECT_NEAR(d(0), std::exp(-24.0 / 5.0), 1e-12);
  EXPECT_TRUE(std::isnan(d(1)));
  // |cos| peaks at 8 pi = 25.1 s, the first in the window
  const double peak = std::exp(-8.0 * kPi / 20.0);
  EXPECT_NEAR(d(2), peak, 1e-2 * peak);
  const std::vector<std::string> notes = KernelDecayNotes(d, 30.0, 0.2);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("heave L33"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("[24, 30] s"), std::string::npos) << notes[0];
  const Vector6d past = KernelDecayAtTauMax(kernel, dt, 61.0, 0.2);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isnan(past(i)));
}

// ------------------------------------------ state-space radiation memory

// The memory integral as MemoryForce computed it before the contiguous
// history (kept here as the reference): the trapezoidal rule with the taper.
template <typename T>
Vector6<T> ReferenceConvolution(const PotentialModel& pm, double dt,
                                const T& tau_max,
                                const RadiationHistory<T>& history, double c,
                                const Vector6<T>& v_now) {
  using std::cos;
  Vector6<T> out = Vector6<T>::Zero();
  const T tau_taper = (1.0 - pm.taper_fraction) * tau_max;
  auto weight = [&](double tau) -> T {
    if (tau <= Value(tau_taper)) return T(1.0);
    if (tau >= Value(tau_max)) return T(0.0);
    return 0.5 * (1.0 + cos(kPi * (tau - tau_taper) / (tau_max - tau_taper)));
  };
  const int c2 = static_cast<int>(std::lround(2.0 * c));
  const double h0 = c2 == 0 ? dt : 0.5 * c2 * dt;
  out += (0.5 * h0) * (pm.kernel[0] * v_now);
  const int first = c2 == 0 ? 1 : 0;
  for (int j = first; j < history.size(); ++j) {
    const int m = 2 * j + c2;
    if (m >= static_cast<int>(pm.kernel.size())) break;
    const double tau = m * pm.kernel_dt;
    if (tau >= Value(tau_max)) break;
    const double width = (j == first) ? 0.5 * (h0 + dt) : dt;
    out += (weight(tau) * width) * (pm.kernel[m] * history[j]);
  }
  return out;
}

// A potential model whose kernel is exactly realisable: L33 two damped
// cosines (order 4), L15 = L51 a damped exponential (1), sampled at dt / 2,
// 401 samples (20 s at dt = 0.1 s), L(0) = c b (any value would do: node
// tau = 0 uses it as it is); the realization built by hand from the same
// (A, b, c), so the filter reproduces the kernel to round-off.
PotentialModel ExactRealisablePotential(double dt, double tau_max) {
  PotentialModel pm;
  pm.enabled = true;
  pm.memory = RadiationMemory::kStateSpace;
  pm.kernel_dt = 0.5 * dt;
  pm.tau_max = tau_max;
  pm.taper_fraction = 0.2;
  const int n = 401;
  pm.kernel.assign(n, Matrix6d::Zero());
  auto rotation = [&](double decay, double omega) {
    const double r = std::exp(-decay * pm.kernel_dt);
    Eigen::Matrix2d a;
    a << r * std::cos(omega * pm.kernel_dt), -r * std::sin(omega * pm.kernel_dt),
        r * std::sin(omega * pm.kernel_dt), r * std::cos(omega * pm.kernel_dt);
    return a;
  };
  RealizedEntry e33;
  e33.row = e33.col = 2;
  e33.order = 4;
  e33.a = Eigen::MatrixXd::Zero(4, 4);
  e33.a.topLeftCorner(2, 2) = rotation(0.3, 1.1);
  e33.a.bottomRightCorner(2, 2) = rotation(0.9, 2.6);
  e33.b = Eigen::Vector4d(1.0, 0.2, 0.5, -0.3);
  e33.c = Eigen::RowVector4d(1.0e4, 0.3e4, 0.4e4, 0.1e4);
  RealizedEntry e15;
  e15.row = 0;
  e15.col = 4;
  e15.order = 1;
  e15.a = Eigen::MatrixXd::Constant(1, 1, std::exp(-0.5 * pm.kernel_dt));
  e15.b = Eigen::VectorXd::Constant(1, 1.0);
  e15.c = Eigen::RowVectorXd::Constant(1, -2.0e3);
  RealizedEntry e51 = e15;
  e51.row = 4;
  e51.col = 0;
  for (RealizedEntry* e : {&e33, &e15, &e51}) {
    e->a2 = e->a * e->a;
    Eigen::RowVectorXd ca = e->c * e->a;
    for (int k = 0; k < 3; ++k) {
      e->c_stage[k] = ca;
      ca = ca * e->a;
    }
    Eigen::VectorXd w = e->b;
    pm.kernel[0](e->row, e->col) = e->c.dot(w);
    for (int m = 1; m < n; ++m) {
      pm.kernel[m](e->row, e->col) = e->c.dot(w);
      w = e->a * w;
    }
    pm.realization.entries.push_back(*e);
  }
  for (int s = 0; s < 3; ++s) {
    pm.tapered_kernel_head[s] =
        KernelTaper(s * pm.kernel_dt, tau_max, pm.taper_fraction) *
        pm.kernel[s];
  }
  return pm;
}

TEST(StateSpaceMemory, EqualsTheConvolutionForAnExactRealization) {
  // Random velocities pushed step by step into the history and the filter;
  // at every step the three RK4 stages (c = 0, 0.5, 1) with a random stage
  // velocity. tau_max = 1000 s keeps the taper at 1 over the kernel, and 150
  // steps stay inside the kernel (401 samples) and the history, so the two
  // sums have exactly the same terms: equal to round-off (1e-12 of the
  // force's scale), for double and for Jet (values and derivatives).
  const double dt = 0.1;
  PotentialModel pm = ExactRealisablePotential(dt, 1000.0);
  std::srand(7);
  auto rnd = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
  RadiationHistory<double> history(pm.kernel.size() / 2 + 2);
  StateSpaceState<double> ss(pm.realization);
  RadiationHistory<Jet> history_jet(pm.kernel.size() / 2 + 2);
  StateSpaceState<Jet> ss_jet(pm.realization);
  double worst = 0.0, worst_jet = 0.0, scale = 0.0;
  for (int n = 0; n < 150; ++n) {
    Vector6d v;
    for (int i = 0; i < 6; ++i) v(i) = rnd();
    Vector6<Jet> vj;
    for (int i = 0; i < 6; ++i) {
      vj(i) = Jet(v(i));
      vj(i).v(i) = 1.0;
      vj(i).v(7) = 0.5 * v(i);
    }
    history.Push(v);
    ss.Push(v);
    history_jet.Push(vj);
    ss_jet.Push(vj);
    for (double c : {0.0, 0.5, 1.0}) {
      Vector6d stage;
      for (int i = 0; i < 6; ++i) stage(i) = c == 0.0 ? v(i) : rnd();
      const Vector6d f_conv =
          ConvolutionMemory(pm, dt, 1000.0, history, c, stage);
      const Vector6d f_ss = StateSpaceMemory(pm, dt, ss, c, stage);
      scale = std::max(scale, f_conv.cwiseAbs().maxCoeff());
      worst = std::max(worst, (f_conv - f_ss).cwiseAbs().maxCoeff());
      // the convolution against the reference (the former code)
      const Vector6d f_ref =
          ReferenceConvolution(pm, dt, 1000.0, history, c, stage);
      EXPECT_LT((f_conv - f_ref).cwiseAbs().maxCoeff(),
                1e-13 * f_ref.cwiseAbs().maxCoeff() + 1e-300);
      Vector6<Jet> sj;
      for (int i = 0; i < 6; ++i) sj(i) = c == 0.0 ? vj(i) : Jet(stage(i));
      const Vector6<Jet> fj_conv =
          ConvolutionMemory(pm, dt, Jet(1000.0), history_jet, c, sj);
      const Vector6<Jet> fj_ss = StateSpaceMemory(pm, dt, ss_jet, c, sj);
      for (int i = 0; i < 6; ++i) {
        worst_jet = std::max(worst_jet, std::abs(fj_conv(i).a - fj_ss(i).a));
        worst_jet = std::max(
            worst_jet, (fj_conv(i).v - fj_ss(i).v).cwiseAbs().maxCoeff());
      }
    }
  }
  std::printf(
      "[ measured ] exact realization: max |F_ss - F_conv| %.2e (double), "
      "%.2e (Jet) of max |F| %.3e\n",
      worst, worst_jet, scale);
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-12 * scale);
  EXPECT_LT(worst_jet, 1e-12 * scale);
}

TEST(StateSpaceMemory, ContiguousHistoryAndTaperedConvolution) {
  // The contiguous ring buffer: history[j] = the j-th newest, over several
  // wraps; and the convolution with the taper active (tau_max = 8 s, the
  // taper from 6.4 s, a Jet tau_max) equal to the former code to round-off.
  RadiationHistory<double> h(5);
  for (int n = 0; n < 13; ++n) {
    h.Push(Vector6d::Constant(n));
    ASSERT_EQ(h.size(), std::min(n + 1, 5));
    for (int j = 0; j < h.size(); ++j) {
      EXPECT_EQ(h[j](0), n - j);
      EXPECT_EQ(h.data()[j](3), n - j);
    }
  }
  const double dt = 0.1;
  const PotentialModel pm = ExactRealisablePotential(dt, 8.0);
  RadiationHistory<Jet> history(pm.kernel.size() / 2 + 2);
  Jet tau_max(8.0);
  tau_max.v(0) = 1.0;
  for (int n = 0; n < 250; ++n) {
    Vector6<Jet> v;
    for (int i = 0; i < 6; ++i) {
      v(i) = Jet(std::sin(0.3 * n + i));
      v(i).v(1 + i) = std::cos(0.1 * n);
    }
    history.Push(v);
    for (double c : {0.0, 0.5, 1.0}) {
      const Vector6<Jet> a = ConvolutionMemory(pm, dt, tau_max, history, c, v);
      const Vector6<Jet> b =
          ReferenceConvolution(pm, dt, tau_max, history, c, v);
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(a(i).a, b(i).a, 1e-12 * (1.0 + std::abs(b(i).a)));
        for (int k = 0; k < kJetSize; ++k) {
          EXPECT_NEAR(a(i).v(k), b(i).v(k), 1e-12 * (1.0 + std::abs(b(i).v(k))));
        }
      }
    }
  }
}

// A heave decay in calm water (initial heave displacement, no waves, no
// current) run with both memory options: the heave radiation load and the
// heave motion.
struct DecayComparison {
  double force_rms_difference = 0.0;   // RMS(F_ss - F_conv) / RMS(F_conv)
  double motion_rms_difference = 0.0;  // the same for heave
  int total_order = 0;
  double max_error = 0.0;
  int heave_order = 0;
  double seconds_convolution = 0.0, seconds_state_space = 0.0;
};

DecayComparison CompareHeaveDecay(CaseConfig c, double heave0) {
  c.waves = WavesConfig();
  c.waves.type = WaveType::kNone;
  c.current.speed = 0.0;
  c.simulation.ramp_time = 0.0;
  c.simulation.initial_displacement = Vector6d::Zero();
  c.simulation.initial_displacement(2) = heave0;
  std::vector<double> force[2], heave[2];
  DecayComparison out;
  for (int k = 0; k < 2; ++k) {
    c.potential.memory =
        k == 0 ? RadiationMemory::kConvolution : RadiationMemory::kStateSpace;
    const Model model = BuildModel(c);
    if (k == 1) {
      out.total_order = model.potential.realization.total_order;
      out.max_error = model.potential.realization.max_error;
      out.heave_order = model.potential.realization.orders(2, 2);
    }
    const Parameters<double> p = Parameters<double>::FromModel(model);
    Simulator<double> sim(model, p);
    const auto t0 = std::chrono::steady_clock::now();
    sim.Run([&](const StepRecord<double>& r) {
      force[k].push_back(r.details.loads[kRadiation](2));
      heave[k].push_back(r.state(kPos + 2) - model.cog_g(2));
    });
    const double s = std::chrono::duration<double>(
                         std::chrono::steady_clock::now() - t0)
                         .count();
    (k == 0 ? out.seconds_convolution : out.seconds_state_space) = s;
  }
  auto rms_ratio = [](const std::vector<double>& a,
                      const std::vector<double>& b) {
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
      num += (a[i] - b[i]) * (a[i] - b[i]);
      den += a[i] * a[i];
    }
    return std::sqrt(num / den);
  };
  EXPECT_EQ(force[0].size(), force[1].size());
  out.force_rms_difference = rms_ratio(force[0], force[1]);
  out.motion_rms_difference = rms_ratio(heave[0], heave[1]);
  return out;
}

// The floating hemisphere of radius 1 m (the WAMIT run) as a vertical
// cylinder of the same volume for the members' hydrostatics: the fit_test
// case, with tau_max 10 s (the kernel has decayed to 1e-3 of L(0) by then).
CaseConfig HemisphereDecayCase() {
  CaseConfig d;
  d.source_file = "hemisphere";
  d.method = Method::kPotential;
  d.environment.water_depth = 50.0;
  d.platform.mass = 1025.0 * 2.0 / 3.0 * kPi;
  d.platform.cog = Eigen::Vector3d(0.0, 0.0, -0.2);
  d.platform.radii_of_gyration = Eigen::Vector3d(0.5, 0.5, 0.5);
  MemberConfig hull;
  hull.name = "hull";
  hull.group = "hull";
  hull.end_a = Eigen::Vector3d(0.0, 0.0, -2.0 / 3.0);
  hull.end_b = Eigen::Vector3d(0.0, 0.0, 1.0);
  hull.diameter = 2.0;
  hull.cd = {0.0, 0.0};
  hull.elements = 10;
  hull.end_loads = {true, false};
  d.members.push_back(hull);
  d.potential.database = testing::SourcePath("data/hemisphere_r1_wamit/sphere");
  d.potential.tau_max = 10.0;
  d.simulation.duration = 15.0;
  d.simulation.time_step = 0.02;
  d.simulation.output_step = 0.02;
  return d;
}

TEST(Hydrostatics, DatabaseRestoringIsTheHstAboutTheCg) {
  // The hemisphere's WAMIT .hst (R = 1 m, reference point at the waterplane
  // centre, 0.2 m above the CG) against the members' vertical cylinder of
  // the same volume (D 2 m, draft 2/3 m). The members' stiffness about the
  // reference point is the cylinder's closed form, rho g pi R^2 in heave and
  // rho g (pi R^4 / 4 + V z_B) in roll and pitch (z_B = -1/3 m); with
  // hydrostatics: database the model's linearised stiffness about the CG
  // is the .hst's, rho g C33bar in heave and rho g C44bar + W a in roll and
  // pitch (W the buoyancy at rest, a = 0.2 m the reference point above the
  // CG: the closed form rho g (I + V z_B) - m g z_G with m g = W). Both are
  // central differences of loads linear or smooth in the displacement: 1e-6.
  CaseConfig c = HemisphereDecayCase();
  const double rho = 1025.0, g = 9.80665, r = 1.0, draft = 2.0 / 3.0;
  const double volume = kPi * r * r * draft, z_b = -0.5 * draft, a = 0.2;
  const double w = rho * g * volume;
  const Model members = BuildModel(c);
  const PotentialModel& pm = members.potential;
  ASSERT_TRUE(pm.has_database_hydrostatics);
  EXPECT_FALSE(pm.linear_hydrostatics);
  EXPECT_NEAR(pm.hydrostatic_rest_load(2), w, 1e-9 * w);
  const Matrix6d& km = pm.members_hydrostatic_stiffness;
  EXPECT_NEAR(km(2, 2), rho * g * kPi * r * r, 1e-6 * km(2, 2));
  const double c44 = rho * g * (kPi * std::pow(r, 4) / 4.0 + volume * z_b);
  EXPECT_NEAR(km(3, 3), c44, 1e-6 * c44);
  EXPECT_NEAR(km(4, 4), c44, 1e-6 * c44);
  // the .hst as read, dimensional
  EXPECT_NEAR(pm.database_hydrostatic_stiffness(2, 2), rho * g * 3.128583,
              1e-6 * rho * g * 3.128583);

  c.potential.hydrostatics = HydrostaticsSource::kDatabase;
  const Model linear = BuildModel(c);
  ASSERT_TRUE(linear.potential.linear_hydrostatics);
  const Matrix6d& k = linear.natural_periods.stiffness;
  EXPECT_NEAR(k(2, 2), rho * g * 3.128583, 1e-6 * k(2, 2));
  for (int i : {3, 4}) {
    const double closed =
        rho * g * (i == 3 ? 1.357913e-3 : 1.398385e-3) + w * a;
    EXPECT_NEAR(k(i, i), closed, 1e-6 * closed) << "DOF " << i + 1;
  }
  // no surge restoring, and the rest load balances the weight as before
  EXPECT_NEAR(k(0, 0), 0.0, 1e-6 * k(2, 2));
  EXPECT_NEAR(linear.potential.hydrostatic_rest_load(2), w, 1e-9 * w);
  // the members' C44 (0.0873 m^4) against the sphere's (0.0014): the run
  // warns that its restoring and its buoyancy describe different hulls
  bool warned = false;
  for (const std::string& s : linear.warnings) {
    warned = warned || s.find("differs by more than 5 %") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(Hydrostatics, DatabaseWithoutHstIsRefused) {
  // the sphere's .1 and .3 without its .hst, in a folder of their own
  const std::string dir = testing::ScratchDir("potential_no_hst").string();
  for (const char* ext : {".1", ".3"}) {
    const std::string text = testing::ReadFile(
        testing::SourcePath(std::string("data/hemisphere_r1_wamit/sphere") + ext));
    std::ofstream(dir + "/sphere" + ext) << text;
  }
  CaseConfig c = HemisphereDecayCase();
  c.potential.database = dir + "/sphere";
  c.potential.hydrostatics = HydrostaticsSource::kDatabase;
  try {
    BuildModel(c);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "potential.hydrostatics: 'database' but " + dir +
                  "/sphere.hst does not exist"),
              std::string::npos)
        << e.what();
  }
  // hydrostatics members needs no .hst
  c.potential.hydrostatics = HydrostaticsSource::kMembers;
  EXPECT_FALSE(BuildModel(c).potential.has_database_hydrostatics);
}

TEST(StateSpaceMemory, HeaveDecaysMatchTheConvolution) {
  // The acceptance test: the state-space radiation force within 1 %
  // (normalised RMS difference over the record) of the convolution's, and
  // the heave motion too, on the hemisphere (15 s, 0.2 m) and on the ISSC
  // TLP (60 s, 0.5 m). What the 1 % leaves room for: the realization's
  // kernel error (printed: per entry at most state_space_tolerance of its
  // scale, over all lags) acting on the decaying velocity; the filter also
  // keeps the lags past tau_max that the convolution drops, where the
  // realised kernel is not exactly zero.
  struct Case {
    const char* name;
    CaseConfig config;
    double heave0;
  };
  CaseConfig tlp = TlpPotential();
  tlp.simulation.duration = 60.0;
  for (const Case& c : {Case{"hemisphere", HemisphereDecayCase(), 0.2},
                        Case{"ISSC TLP", tlp, 0.5}}) {
    const DecayComparison d = CompareHeaveDecay(c.config, c.heave0);
    std::printf(
        "[ measured ] %s heave decay: radiation force RMS difference %.2e, "
        "heave %.2e; realization total order %d (heave %d), max error "
        "%.2e; run %.2f s convolution, %.2f s state space\n",
        c.name, d.force_rms_difference, d.motion_rms_difference,
        d.total_order, d.heave_order, d.max_error, d.seconds_convolution,
        d.seconds_state_space);
    EXPECT_LT(d.force_rms_difference, 1e-2) << c.name;
    EXPECT_LT(d.motion_rms_difference, 1e-2) << c.name;
  }
}

TEST(StateSpaceMemory, FittingTauMaxIsRefused) {
  // the filter is identified at the case's tau_max: a fit of tau_max needs
  // the convolution, and says so
  CaseConfig c = HemisphereDecayCase();
  c.potential.memory = RadiationMemory::kStateSpace;
  const Model model = BuildModel(c);
  FitParameter p{"tau_max", FitParameterKind::kTauMax};
  p.start = 10.0;
  p.lower = 5.0;
  p.upper = 15.0;
  const auto problem =
      app_internal::CheckParameterOnModel(p, "tau_max", model, "");
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->what.find("potential.memory: state_space"),
            std::string::npos)
      << problem->what;
  EXPECT_NE(problem->what.find("expected potential.memory: convolution"),
            std::string::npos)
      << problem->what;
}

}  // namespace
}  // namespace hydrofit

namespace hydrofit {
namespace {

TEST(NaturalPeriods, PotentialSurgeUsesTheAddedMassAtItsOwnFrequency) {
  // The ISSC TLP by the potential method: the surge added mass at the
  // ~100 s period is well above A_inf, so 2 pi sqrt((M + A_inf) / K) is
  // short of the period the model oscillates at. The fixed point with
  // A(2 pi / T) of the model's tapered kernel must match a free surge decay
  // (4 m, still water, no current; the mean period of its up-crossings over
  // four cycles) within 1 % (drag and the memory's damping lengthen the
  // damped period by (zeta^2 / 2), below 0.1 %, and the period drifts with
  // amplitude through the tendons' geometry), and the A_inf one must not.
  CaseConfig c = TlpPotential();
  c.waves.type = WaveType::kNone;
  c.current.speed = 0.0;
  c.simulation.initial_displacement(0) = 4.0;
  c.simulation.duration = 450.0;
  c.simulation.output_step = 0.5;
  const Model model = BuildModel(c);
  const NaturalPeriods& np = model.natural_periods;
  ASSERT_TRUE(np.frequency_dependent);
  const double t_inf = np.uncoupled(0), t_fd = np.uncoupled_frequency_dependent(0);
  Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  std::vector<double> t, x;
  sim.Run([&](const StepRecord<double>& r) {
    t.push_back(r.time);
    x.push_back(r.state(kPos) - model.cog_g(0));
  });
  // the level: the mean over the run's last half
  double level = 0.0;
  for (size_t i = x.size() / 2; i < x.size(); ++i) level += x[i];
  level /= (x.size() - x.size() / 2);
  const double measured = testing::MeanPeriod(t, x, level);
  std::printf("[ measured ] TLP surge: decay %.2f s, A_inf %.2f s, "
              "A(2 pi / T) %.2f s; coupled longest %.2f s / %.2f s\n",
              measured, t_inf, t_fd, np.coupled.front(),
              np.coupled_frequency_dependent.front());
  EXPECT_NEAR(t_fd, measured, 0.01 * measured);
  EXPECT_GT(std::abs(t_inf - measured), 0.025 * measured);
  // coupled: the longest mode is surge's (sway's equal, by symmetry)
  ASSERT_FALSE(np.coupled_frequency_dependent.empty());
  EXPECT_NEAR(np.coupled_frequency_dependent.front(), measured, 0.01 * measured);
  // the flume section (2-D, sway-heave-roll free): its heave added mass at
  // the heave period is well below A_inf, and heave (1.30 s with A_inf) and
  // roll (1.24 s) are close. The fixed point of heave is the BEM's
  // frequency-domain 1.171 s (data/ntnu_2d_section/upstream/bem/README.md;
  // the kernel reconstructs A(w) within about 1 %, so 1.5 %), and the
  // coupled modes, followed by their shapes, stay apart
  {
    const Model flume =
        BuildModel(ReadCase(testing::SourcePath("data/ntnu_2d_section/section.yaml")));
    const NaturalPeriods& f = flume.natural_periods;
    ASSERT_TRUE(f.frequency_dependent);
    std::printf("[ measured ] flume: heave %.4f s (A_inf %.4f s), coupled "
                "with A(2 pi / T) %.4f %.4f %.4f s\n",
                f.uncoupled_frequency_dependent(2), f.uncoupled(2),
                f.coupled_frequency_dependent.at(0),
                f.coupled_frequency_dependent.at(1),
                f.coupled_frequency_dependent.at(2));
    EXPECT_NEAR(f.uncoupled_frequency_dependent(2), 1.171, 0.015 * 1.171);
    ASSERT_EQ(f.coupled_frequency_dependent.size(), 3u);
    for (int a = 0; a < 3; ++a) {
      for (int b = a + 1; b < 3; ++b) {
        EXPECT_GT(std::abs(f.coupled_frequency_dependent[a] -
                           f.coupled_frequency_dependent[b]),
                  0.01 * f.coupled_frequency_dependent[a]);
      }
    }
  }
  // at high frequency A(w) tends to A_inf
  const Matrix6d a_hi = PotentialAddedMass(model.potential, 20.0);
  EXPECT_NEAR(a_hi(2, 2), model.potential.added_mass_infinite(2, 2),
              0.02 * model.potential.added_mass_infinite(2, 2));
}

}  // namespace
}  // namespace hydrofit
