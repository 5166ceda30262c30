// The potential-theory method in the time domain: forced motion through the
// convolution against A(w), B(w); the excitation's phase in long waves; the
// linearised time-domain response against the frequency-domain RAO; and
// derivatives with respect to tau_max and the A_inf scale.

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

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
void CheckRao(double period, bool from_database) {
  CaseConfig c = TlpPotential();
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
    EXPECT_LT(std::abs(std::abs(td) - std::abs(fd)), 0.02 * std::abs(fd))
        << "T = " << period << " s, dof " << dofs[s] + 1;
    EXPECT_LT(std::abs(dphase), 2.0)
        << "T = " << period << " s, dof " << dofs[s] + 1;
    std::printf("T = %5.1f s dof %d: |td| %.4e |fd| %.4e (%+.2f %%), phase "
                "difference %+.2f deg (%s)\n",
                period, dofs[s] + 1, std::abs(td), std::abs(fd),
                100.0 * (std::abs(td) / std::abs(fd) - 1.0), dphase,
                from_database ? "database" : "kernel's A, B");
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

}  // namespace
}  // namespace hydrofit
