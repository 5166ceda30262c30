// Morison loads on a fixed vertical surface-piercing cylinder in a regular
// Airy wave, against the closed forms of shared/data/analytical/FORMULAS.txt
// (item 2), inertia and drag parts separately, with and without current.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;

constexpr double kDepth = 20.0;     // m
constexpr double kDiameter = 1.0;   // m
constexpr double kAmplitude = 0.5;  // m (H = 1 m)
constexpr double kPeriod = 6.0;     // s
constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

// The cylinder stands on the sea bed and pierces the surface. Linear
// (no stretching) kinematics integrated up to z = 0, as the closed forms.
CaseConfig FixedCylinder(int elements, double ca, double cd, double current) {
  CaseConfig c = testing::VerticalCylinderCase(kDiameter, -kDepth, 3.0, kDepth,
                                               elements);
  c.members[0].ca = {ca, ca};
  c.members[0].cd = {cd, cd};
  c.waves.type = WaveType::kRegular;
  c.waves.height = 2.0 * kAmplitude;
  c.waves.period = kPeriod;
  c.waves.stretching = Stretching::kNone;
  c.current.speed = current;
  return c;
}

struct Loads {
  double fk_x, inertia_x, drag_x;
};

// Horizontal loads on the cylinder held at rest at time t.
std::vector<Loads> LoadsOverPeriod(const CaseConfig& c, int samples) {
  const Model model = BuildModel(c);
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  const State<double> y = dyn.InitialState();
  std::vector<Loads> out;
  for (int i = 0; i < samples; ++i) {
    const double t = kPeriod * i / samples;
    Details<double> d;
    Matrix6<double> a;
    dyn.ComputeLoads(t, y, &d, &a);
    out.push_back({d.loads[kFroudeKrylov](0), d.loads[kInertia](0),
                   d.loads[kDrag](0)});
  }
  return out;
}

double WaveNumberOfCase() {
  return WaveNumber(2.0 * kPi / kPeriod, kDepth, kG);
}

// F_I(t) = rho Cm (pi D^2/4) g zeta tanh(kh) sin(-w t), per unit Cm.
double InertiaClosedForm(double t, double cm) {
  const double k = WaveNumberOfCase();
  const double w = 2.0 * kPi / kPeriod;
  return kRho * cm * 0.25 * kPi * kDiameter * kDiameter * kG * kAmplitude *
         std::tanh(k * kDepth) * std::sin(-w * t);
}

// F_D(t) = 0.5 rho Cd D zeta^2 w^2 (2kh + sinh 2kh) / (4 k sinh^2 kh)
//          cos(wt) |cos(wt)|
double DragClosedForm(double t, double cd) {
  const double k = WaveNumberOfCase();
  const double w = 2.0 * kPi / kPeriod;
  const double kh = k * kDepth;
  const double s = std::sinh(kh);
  return 0.5 * kRho * cd * kDiameter * kAmplitude * kAmplitude * w * w *
         (2.0 * kh + std::sinh(2.0 * kh)) / (4.0 * k * s * s) *
         std::cos(w * t) * std::abs(std::cos(w * t));
}

// With current the per-unit-length force 0.5 rho Cd D (u + U)|u + U| has no
// closed-form integral: integrate the closed-form u(z, t) by a fine midpoint
// rule (20000 strips: relative quadrature error ~ (2k dz)^2 / 24 ~ 1e-10).
double DragWithCurrent(double t, double cd, double current) {
  const double k = WaveNumberOfCase();
  const double w = 2.0 * kPi / kPeriod;
  const int n = 20000;
  const double dz = kDepth / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = -kDepth + (i + 0.5) * dz;
    const double u = w * kAmplitude * std::cosh(k * (z + kDepth)) /
                         std::sinh(k * kDepth) * std::cos(-w * t) +
                     current;
    sum += 0.5 * kRho * cd * kDiameter * u * std::abs(u) * dz;
  }
  return sum;
}

// Largest error over the period, relative to the closed form's amplitude.
template <typename Get, typename Ref>
double MaxRelativeError(const std::vector<Loads>& loads, Get get, Ref ref) {
  double err = 0.0, peak = 0.0;
  for (size_t i = 0; i < loads.size(); ++i) {
    const double t = kPeriod * i / loads.size();
    err = std::max(err, std::abs(get(loads[i]) - ref(t)));
    peak = std::max(peak, std::abs(ref(t)));
  }
  return err / peak;
}

// Loads on the body of case c held at its initial state at time t, and the
// generalised added mass (g).
struct HeldLoads {
  Details<double> d;
  Matrix6<double> a;
};
HeldLoads LoadsAtInitialState(const CaseConfig& c, double t) {
  const Model model = BuildModel(c);
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  HeldLoads out;
  dyn.ComputeLoads(t, dyn.InitialState(), &out.d, &out.a);
  return out;
}

TEST(MorisonFixedCylinder, FroudeKrylovAndAddedMassMatchClosedForm) {
  // The midpoint rule on elements of length dl integrates cosh k(z+h) with
  // relative error ~ (k dl)^2 / 24: 4e-4 at 20 elements over 23 m, 2.5e-5 at
  // 80 elements. Require the error to fall by about 4x per halving and to be
  // below 1e-4 at the finest mesh.
  std::vector<double> fk_errors, inertia_errors;
  for (int n : {10, 20, 40, 80}) {
    const std::vector<Loads> loads =
        LoadsOverPeriod(FixedCylinder(n, 1.0, 0.0, 0.0), 24);
    // Froude-Krylov is the Cm = 1 part; added mass with Ca = 1 the rest.
    fk_errors.push_back(MaxRelativeError(
        loads, [](const Loads& l) { return l.fk_x; },
        [](double t) { return InertiaClosedForm(t, 1.0); }));
    inertia_errors.push_back(MaxRelativeError(
        loads, [](const Loads& l) { return l.inertia_x; },
        [](double t) { return InertiaClosedForm(t, 1.0); }));
    const double total_error = MaxRelativeError(
        loads, [](const Loads& l) { return l.fk_x + l.inertia_x; },
        [](double t) { return InertiaClosedForm(t, 2.0); });
    // within 1.5x the midpoint-rule estimate (k dl)^2 / 24
    const double dl = 23.0 / n;
    const double k = WaveNumberOfCase();
    EXPECT_LT(total_error, 1.5 * (k * dl) * (k * dl) / 24.0)
        << n << " elements";
  }
  for (size_t i = 1; i < fk_errors.size(); ++i) {
    EXPECT_LT(fk_errors[i], 0.35 * fk_errors[i - 1]);
    EXPECT_LT(inertia_errors[i], 0.35 * inertia_errors[i - 1]);
  }
  EXPECT_LT(fk_errors.back(), 1e-4);
  EXPECT_LT(inertia_errors.back(), 1e-4);
}

TEST(MorisonFixedCylinder, DragMatchesClosedForm) {
  // cosh^2 doubles the wave number of the integrand: error ~ (2 k dl)^2 / 24,
  // 1e-4 at 80 elements; the drag smoothing (1e-6 m/s) is far below that.
  std::vector<double> errors;
  for (int n : {10, 20, 40, 80}) {
    const std::vector<Loads> loads =
        LoadsOverPeriod(FixedCylinder(n, 0.0, 1.0, 0.0), 24);
    errors.push_back(MaxRelativeError(
        loads, [](const Loads& l) { return l.drag_x; },
        [](double t) { return DragClosedForm(t, 1.0); }));
    // no inertia term with Ca = 0
    for (const Loads& l : loads) EXPECT_EQ(l.inertia_x, 0.0);
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LT(errors[i], 0.35 * errors[i - 1]);
  }
  EXPECT_LT(errors.back(), 2e-4);
}

TEST(MorisonFixedCylinder, DragWithCurrentMatchesIntegratedClosedForm) {
  // Same discretisation error as without current; where u + U changes sign
  // along the depth the integrand has a kink, which costs one more order of
  // dl locally: allow 1e-3 at 80 elements and require the error to shrink.
  const double current = 0.3;  // m/s, comparable to the wave velocity
  std::vector<double> errors;
  for (int n : {10, 20, 40, 80}) {
    const std::vector<Loads> loads =
        LoadsOverPeriod(FixedCylinder(n, 0.0, 1.0, current), 24);
    errors.push_back(MaxRelativeError(
        loads, [](const Loads& l) { return l.drag_x; },
        [&](double t) { return DragWithCurrent(t, 1.0, current); }));
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LT(errors[i], 0.6 * errors[i - 1]);
  }
  EXPECT_LT(errors.back(), 1e-3);
}

TEST(MorisonFixedCylinder, CurrentAloneGivesSteadyDrag) {
  // Calm water, uniform current: 0.5 rho Cd D U^2 h exactly (the integrand
  // is constant, so the midpoint rule is exact).
  CaseConfig c = FixedCylinder(10, 1.0, 1.2, 0.8);
  c.waves.type = WaveType::kNone;
  c.current.direction_rad = 0.5 * kPi;  // flows towards +y
  const HeldLoads held = LoadsAtInitialState(c, 0.0);
  const Details<double>& d = held.d;
  const Matrix6<double>& a = held.a;
  const double expected = 0.5 * kRho * 1.2 * kDiameter * 0.8 * 0.8 * kDepth;
  EXPECT_NEAR(d.loads[kDrag](1), expected, 1e-9 * expected);
  EXPECT_NEAR(d.loads[kDrag](0), 0.0, 1e-9 * expected);
}

TEST(MorisonFixedCylinder, HydrostaticBuoyancyOfClosedMember) {
  // A fully submerged inclined circular member with both end faces loaded:
  // lateral + end pressures integrate to exactly rho g V upwards
  // (Archimedes), whatever the inclination (pressure linear in z).
  CaseConfig c = testing::VerticalCylinderCase(2.0, -10.0, -2.0, 30.0, 7);
  c.members[0].end_a = Eigen::Vector3d(-3.0, 1.0, -10.0);
  c.members[0].end_b = Eigen::Vector3d(4.0, -2.0, -3.0);
  c.members[0].end_loads = {true, true};
  const HeldLoads held = LoadsAtInitialState(c, 0.0);
  const Details<double>& d = held.d;
  const Eigen::Vector3d axis = c.members[0].end_b - c.members[0].end_a;
  const double volume = kPi * axis.norm();  // D = 2 m
  const double buoyancy = kRho * kG * volume;
  EXPECT_NEAR(d.loads[kFroudeKrylov](2), buoyancy, 1e-10 * buoyancy);
  EXPECT_NEAR(d.loads[kFroudeKrylov](0), 0.0, 1e-10 * buoyancy);
  EXPECT_NEAR(d.loads[kFroudeKrylov](1), 0.0, 1e-10 * buoyancy);
  EXPECT_NEAR(Value(d.wetted_volume), volume, 1e-10 * volume);
}

TEST(MorisonFixedCylinder, PowerLawCurrentDrag) {
  // U(z) = U0 ((z + h)/h)^a: the drag integrates to
  // 0.5 rho Cd D U0^2 h / (2 a + 1). The integrand is smooth except at the
  // bed, where (z + h)^(2a) has an unbounded slope: the midpoint rule on 400
  // elements is then within ~1e-4 relative.
  CaseConfig c = FixedCylinder(460, 0.0, 1.0, 1.2);  // 0.05 m elements
  c.waves.type = WaveType::kNone;
  c.current.profile = CurrentProfile::kPowerLaw;
  c.current.exponent = 1.0 / 7.0;
  const HeldLoads held = LoadsAtInitialState(c, 0.0);
  const Details<double>& d = held.d;
  const Matrix6<double>& a = held.a;
  const double expected =
      0.5 * kRho * kDiameter * 1.2 * 1.2 * kDepth / (2.0 / 7.0 + 1.0);
  EXPECT_NEAR(d.loads[kDrag](0), expected, 1e-4 * expected);
}

// A submerged horizontal rectangular member along y (the TLP's pontoon
// orientation), 7.5 m wide (horizontal) and 10.5 m high.
CaseConfig Pontoon() {
  CaseConfig c = testing::VerticalCylinderCase(1.0, -30.0, -20.0, 100.0, 10);
  MemberConfig& m = c.members[0];
  m.section = SectionType::kRectangular;
  m.diameter = 0.0;
  m.width = 7.5;
  m.height = 10.5;
  m.end_a = Eigen::Vector3d(0.0, -20.0, -30.0);
  m.end_b = Eigen::Vector3d(0.0, 20.0, -30.0);
  m.cd = {1.3, 0.7};   // [y (horizontal), z (vertical)]
  m.ca = {0.9, 0.6};
  c.platform.cog = Eigen::Vector3d(0.0, 0.0, -30.0);
  return c;
}

TEST(MorisonRectangular, PerDirectionAddedMassAndDrag) {
  // Added mass rho Ca_i A L on each section axis, none along the axis;
  // drag 0.5 rho Cd_y height L U^2 for a horizontal cross flow (the 10.5 m
  // face meets it) and 0.5 rho Cd_z width L U^2 for a vertical one. Exact:
  // the integrands are constant along the member.
  const double area = 7.5 * 10.5, length = 40.0;
  {
    const HeldLoads held = LoadsAtInitialState(Pontoon(), 0.0);
    const Details<double>& d = held.d;
    const Matrix6<double>& a = held.a;
    EXPECT_NEAR(a(0, 0), kRho * 0.9 * area * length, 1e-9 * a(0, 0));
    EXPECT_NEAR(a(2, 2), kRho * 0.6 * area * length, 1e-9 * a(2, 2));
    EXPECT_NEAR(a(1, 1), 0.0, 1e-9 * a(0, 0));
  }
  {
    CaseConfig c = Pontoon();
    c.current.speed = 0.8;  // along x: normal to the pontoon, horizontal
    const HeldLoads held = LoadsAtInitialState(c, 0.0);
    const Details<double>& d = held.d;
    const Matrix6<double>& a = held.a;
    const double expected = 0.5 * kRho * 1.3 * 10.5 * length * 0.8 * 0.8;
    EXPECT_NEAR(d.loads[kDrag](0), expected, 1e-9 * expected);
    EXPECT_NEAR(d.loads[kDrag](2), 0.0, 1e-9 * expected);
  }
  {
    // the body heaving upwards at 0.5 m/s sees a downward relative flow
    CaseConfig c = Pontoon();
    c.simulation.initial_velocity(2) = 0.5;
    const HeldLoads held = LoadsAtInitialState(c, 0.0);
    const Details<double>& d = held.d;
    const Matrix6<double>& a = held.a;
    const double expected = -0.5 * kRho * 0.7 * 7.5 * length * 0.5 * 0.5;
    EXPECT_NEAR(d.loads[kDrag](2), expected, 1e-9 * std::abs(expected));
  }
}

}  // namespace
}  // namespace hydrofit
