// MacCamy-Fuchs inertia of a large vertical cylinder (members[].
// mac_camy_fuchs, issue 12 item 5) against the closed form of the linear
// diffraction problem, for ka 0.05 to 1.5; and the key's refusals.

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_config.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/waves.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;
using Complex = std::complex<double>;

constexpr double kG = 9.80665;
constexpr double kRho = 1025.0;
constexpr double kRadius = 10.0;
constexpr double kDepth = 40.0;

// A bottom-mounted cylinder of radius 10 m through 40 m of water, held
// fixed, C_a 1 (C_m 2), no drag, linear kinematics, in a regular wave of
// number k = ka / a and steepness 1e-3, no ramp.
CaseConfig Cylinder(double ka, bool mac_camy_fuchs, KinematicsMethod method) {
  CaseConfig c = testing::VerticalCylinderCase(2.0 * kRadius, -kDepth, 5.0,
                                               kDepth, 200);
  c.members[0].ca = {1.0, 1.0};
  c.members[0].end_loads = {false, false};
  c.members[0].mac_camy_fuchs = mac_camy_fuchs;
  c.platform.restrained = {true, true, true, true, true, true};
  const double k = ka / kRadius;
  const double omega = std::sqrt(kG * k * std::tanh(k * kDepth));
  c.waves.type = WaveType::kRegular;
  c.waves.period = 2.0 * kPi / omega;
  c.waves.height = 2.0 * kPi / k * 1e-3;
  c.waves.stretching = Stretching::kNone;
  c.simulation.ramp_time = 0.0;
  c.simulation.time_step = c.waves.period / 200.0;
  c.simulation.duration = 2.0 * c.waves.period;
  c.simulation.kinematics = method;
  return c;
}

// The horizontal wave force on the fixed body, fk + inertia (the only
// kinds with waves and no drag), projected on e^{-i w t} over one period:
// F_x(t) = Re{F e^{-i w t}}.
Complex HorizontalForce(const Model& model) {
  Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  const double period = model.config.waves.period;
  const double w = 2.0 * kPi / period;
  const int n = 200;
  Complex f = 0.0;
  for (int s = 0; s < n; ++s) {
    const double t = period * (0.5 + static_cast<double>(s) / n);
    Details<double> d;
    Matrix6<double> a;
    dyn.ComputeLoads(t, dyn.InitialState(), &d, &a);
    const double fx = d.loads[kFroudeKrylov](0) + d.loads[kInertia](0);
    f += (2.0 / n) * fx * std::exp(Complex(0.0, w * t));
  }
  return f;
}

TEST(MacCamyFuchs, FixedCylinderMatchesTheClosedForm) {
  // The linear diffraction solution for a vertical cylinder from the bed
  // through the surface (MacCamy & Fuchs 1954): for the wave
  // eta = Re{A e^{i(k x - w t)}}, the horizontal force is
  //   F = 4 rho g A tanh(k h) / (k^2 H1'(ka)),  H1' = J1' + i Y1',
  // summed here from Bessel functions, not through MacCamyFuchsFactor.
  // The members' strips (200 over 40 m) integrate cosh k(z + h) by the
  // midpoint rule, (k dz)^2 / 24 < 4e-5 relative at ka 1.5; the lattice of
  // the precomputed sea adds about 1e-4 (waves_test); so 1e-3 in amplitude
  // and 0.1 deg in phase. Without the key, Morison with C_m = 2 overshoots
  // by 1 / abs(R) - 1: 10 % at ka 0.69, 46 % at 1.0.
  for (const KinematicsMethod method :
       {KinematicsMethod::kDirect, KinematicsMethod::kPrecomputed}) {
    for (double ka : {0.05, 0.3, 0.69, 1.0, 1.5}) {
      const CaseConfig c = Cylinder(ka, true, method);
      const Model model = BuildModel(c);
      ASSERT_EQ(model.mac_camy_fuchs_seas.size(), 1u);
      ASSERT_EQ(model.linear_waves->components().size(), 1u);
      const WaveComponent& wc = model.linear_waves->components()[0];
      const double k = wc.k, x = k * kRadius;
      const double j1p = std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(1.0, x) / x;
      const double y1p = std::cyl_neumann(0.0, x) - std::cyl_neumann(1.0, x) / x;
      const Complex amplitude = std::polar(wc.amplitude, wc.phase);
      const Complex closed = 4.0 * kRho * kG * amplitude *
                             std::tanh(k * kDepth) /
                             (k * k * Complex(j1p, y1p));
      const Complex got = HorizontalForce(model);
      const double phase = std::arg(got / closed) * 180.0 / kPi;
      EXPECT_NEAR(std::abs(got), std::abs(closed), 1e-3 * std::abs(closed))
          << "ka " << ka;
      EXPECT_NEAR(phase, 0.0, 0.1) << "ka " << ka;
      const Complex morison =
          HorizontalForce(BuildModel(Cylinder(ka, false, method)));
      std::printf("[ measured ] %s ka %.2f: MacCamy-Fuchs %+.2e %% %+.3f deg "
                  "from the closed form; Morison C_m 2 %+.1f %%, %+.1f deg\n",
                  method == KinematicsMethod::kDirect ? "direct" : "precomputed",
                  ka, 100.0 * (std::abs(got) / std::abs(closed) - 1.0), phase,
                  100.0 * (std::abs(morison) / std::abs(closed) - 1.0),
                  std::arg(morison / closed) * 180.0 / kPi);
      if (ka == 0.69) {
        EXPECT_NEAR(std::abs(morison) / std::abs(closed), 1.10, 0.01);
      }
      if (ka == 1.0) {
        EXPECT_NEAR(std::abs(morison) / std::abs(closed), 1.458, 0.01);
      }
    }
  }
}

TEST(MacCamyFuchs, OnlyVerticalCircularMembersInTheMorisonMethod) {
  auto message = [](const CaseConfig& c) {
    try {
      BuildModel(c);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CaseConfig tilted = Cylinder(0.5, true, KinematicsMethod::kDirect);
  tilted.members[0].end_b = Eigen::Vector3d(2.0, 0.0, 5.0);
  EXPECT_NE(message(tilted).find("members[0] ('cylinder').mac_camy_fuchs: "
                                 "true for a member 2.54"),
            std::string::npos)
      << message(tilted);
  CaseConfig box = Cylinder(0.5, true, KinematicsMethod::kDirect);
  box.members[0].section = SectionType::kRectangular;
  box.members[0].width = box.members[0].height = 20.0;
  EXPECT_NE(message(box).find("true for a rectangular section"),
            std::string::npos)
      << message(box);
  // a tilt within 1 deg is taken (and gets the vertical cylinder's factor)
  CaseConfig slight = Cylinder(0.5, true, KinematicsMethod::kDirect);
  slight.members[0].end_b = Eigen::Vector3d(0.5, 0.0, 5.0);
  EXPECT_EQ(BuildModel(slight).mac_camy_fuchs_seas.size(), 1u);
}

}  // namespace
}  // namespace hydrofit
