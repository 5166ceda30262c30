// The case key `conventions` (issue 12 item 6): HydroDyn's still-water
// hydrostatics and undisplaced member axes against closed forms, and both
// conventions agreeing where they must (at rest, upright).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_config.h"
#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/waves.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

// The loads of a model at state y (time t).
Details<double> LoadsAt(const Model& model, double t, const State<double>& y,
                        Matrix6<double>* added_mass = nullptr) {
  Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  Details<double> d;
  Matrix6<double> a;
  dyn.ComputeLoads(t, y, &d, &a);
  if (added_mass != nullptr) *added_mass = a;
  return d;
}

TEST(Conventions, UndisplacedAxesOnATiltedSubmergedCylinder) {
  // A submerged vertical cylinder (z -20 to -10 m, D 2 m, C_d 1, C_a 1)
  // pitched by 0.2 rad in a uniform 1 m/s current, calm water. Displaced
  // axes: the drag acts on the velocity normal to the tilted axis t,
  // U cos(theta) (cos, 0, -sin), so Fx = q cos^3, Fz = -q cos^2 sin with
  // q = 0.5 rho C_d D L U^2, and the added mass's translational block is
  // rho C_a A L (I - t t^T). Undisplaced (HydroDyn): the axis at rest,
  // Fx = q, Fz = 0, and rho C_a A L diag(1, 1, 0). Exact but for the drag's
  // smoothing (1e-6 m/s against 1 m/s): 1e-9.
  CaseConfig c = testing::VerticalCylinderCase(2.0, -20.0, -10.0, 100.0, 10);
  c.members[0].cd = {1.0, 1.0};
  c.members[0].ca = {1.0, 1.0};
  c.members[0].end_loads = {true, true};  // closed: buoyancy rho g V
  c.platform.cog = Eigen::Vector3d(0.0, 0.0, -15.0);
  c.current.speed = 1.0;
  c.simulation.ramp_time = 0.0;
  const double theta = 0.2, length = 10.0, area = kPi;
  const double q = 0.5 * kRho * 1.0 * 2.0 * length * 1.0;
  const double ca_mass = kRho * 1.0 * area * length;
  for (bool undisplaced : {false, true}) {
    c.conventions.undisplaced_axes = undisplaced;
    const Model model = BuildModel(c);
    State<double> y = State<double>::Zero();
    y.segment<3>(kPos) = model.cog_g;
    y(kAngle + 1) = theta;
    Matrix6<double> a;
    const Details<double> d = LoadsAt(model, 0.0, y, &a);
    const Eigen::Vector3d t = RotationMatrix<double>(
                                  Eigen::Vector3d(0.0, theta, 0.0)) *
                              Eigen::Vector3d::UnitZ();
    const double ct = std::cos(theta), st = std::sin(theta);
    const Vector6d& drag = d.loads[kDrag];
    SCOPED_TRACE(undisplaced ? "undisplaced" : "displaced");
    if (undisplaced) {
      EXPECT_NEAR(drag(0), q, 1e-9 * q);
      EXPECT_NEAR(drag(2), 0.0, 1e-9 * q);
    } else {
      EXPECT_NEAR(drag(0), q * ct * ct * ct, 1e-9 * q);
      EXPECT_NEAR(drag(2), -q * ct * ct * st, 1e-9 * q);
    }
    const Eigen::Matrix3d expected =
        undisplaced ? Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal().toDenseMatrix()
                    : Eigen::Matrix3d(Eigen::Matrix3d::Identity() -
                                      t * t.transpose());
    EXPECT_LE((a.topLeftCorner<3, 3>() - ca_mass * expected).cwiseAbs().maxCoeff(),
              1e-9 * ca_mass);
    // the hydrostatics stays the displaced body's: buoyancy rho g V, vertical
    EXPECT_NEAR(d.loads[kFroudeKrylov](0), 0.0, 1e-9 * kRho * kG * area * length);
    EXPECT_NEAR(d.loads[kFroudeKrylov](2), kRho * kG * area * length,
                1e-9 * kRho * kG * area * length);
  }
}

TEST(Conventions, StillWaterHydrostaticsOfAFixedColumn) {
  // A fixed surface-piercing column (D 2 m, bottom 10 m down, end face
  // loaded). (a) Upright, in a regular wave (1 m, 12 s, Wheeler): the
  // vertical pressure force is the bottom face's, (rho g 10 + p_d(-10)) A,
  // exactly, in both conventions (the lateral surface of a vertical column
  // has no vertical normal). (b) Pitched by 0.3 rad in a very long wave
  // (200 s in 100 m: k R = 1e-3, the surface a raised plane, p_d = rho g eta
  // over the column to 5e-5): relative to calm water at the same pose, the
  // free-surface hydrostatics sees the water raised by eta over the tilted
  // waterplane, rho g eta A / cos(theta); still-water hydrostatics keeps the
  // buoyancy of z < 0 and adds the dynamic pressure on the strips and the
  // bottom face along its axis, rho g eta A cos(theta), or along the
  // undisplaced vertical axis, rho g eta A. Within 2e-3 of rho g A eta (the
  // wave's acceleration on the strips, omega^2 eta, and its slope).
  const double area = kPi;
  {
    CaseConfig c = testing::VerticalCylinderCase(2.0, -10.0, 5.0, 100.0, 30);
    c.platform.restrained = {true, true, true, true, true, true};
    c.waves.type = WaveType::kRegular;
    c.waves.height = 2.0;
    c.waves.period = 12.0;
    c.waves.stretching = Stretching::kWheeler;
    c.simulation.ramp_time = 0.0;
    for (bool still : {false, true}) {
      c.conventions.still_water_hydrostatics = still;
      const Model model = BuildModel(c);
      EXPECT_EQ(model.still_water != nullptr, still);
      State<double> y = State<double>::Zero();
      y.segment<3>(kPos) = model.cog_g;
      for (double t : {0.0, 2.0, 4.5, 7.0, 9.5}) {
        const double fz = LoadsAt(model, t, y).loads[kFroudeKrylov](2);
        std::vector<WaveKinematics> k;
        model.waves->Kinematics(t, {Eigen::Vector3d(0.0, 0.0, -10.0)}, false,
                                &k);
        EXPECT_NEAR(fz, (kRho * kG * 10.0 + k[0].dynamic_pressure) * area,
                    1e-9 * kRho * kG * area * 10.0)
            << "t " << t << (still ? " still_water" : " free_surface");
      }
    }
  }
  const double theta = 0.3, period = 200.0;
  CaseConfig c = testing::VerticalCylinderCase(2.0, -10.0, 5.0, 100.0, 30);
  c.platform.restrained = {true, true, true, true, true, true};
  c.waves.type = WaveType::kRegular;
  c.waves.height = 2.0;
  c.waves.period = period;
  c.waves.stretching = Stretching::kWheeler;
  c.simulation.ramp_time = 0.0;
  c.simulation.duration = period;
  CaseConfig calm = c;
  calm.waves = WavesConfig();
  calm.waves.stretching = Stretching::kWheeler;
  const Model calm_model = BuildModel(calm);
  State<double> y = State<double>::Zero();
  y.segment<3>(kPos) = calm_model.cog_g;
  y(kAngle + 1) = theta;
  const double fz_calm = LoadsAt(calm_model, 0.0, y).loads[kFroudeKrylov](2);
  struct Variant {
    bool still, undisplaced;
    double factor;
  };
  for (const Variant& v : {Variant{false, false, 1.0 / std::cos(theta)},
                           Variant{true, false, std::cos(theta)},
                           Variant{true, true, 1.0}}) {
    c.conventions.still_water_hydrostatics = v.still;
    c.conventions.undisplaced_axes = v.undisplaced;
    const Model model = BuildModel(c);
    for (double t : {0.0, 0.5 * period}) {  // crest, trough
      std::vector<SurfaceSample> eta;
      model.waves->Elevation(t, {Eigen::Vector2d(0.0, 0.0)}, false, &eta);
      const double fz = LoadsAt(model, t, y).loads[kFroudeKrylov](2);
      EXPECT_NEAR(fz - fz_calm, kRho * kG * area * eta[0].height * v.factor,
                  2e-3 * kRho * kG * area)
          << "still " << v.still << " undisplaced " << v.undisplaced
          << " t " << t;
    }
  }
}

TEST(Conventions, BothAgreeAtRestInCalmWater) {
  // The floating cylinder at rest in calm water: the four combinations give
  // the same loads and the same linearised stiffness (the hydrostatics of
  // the displaced body either way; the axes coincide at rest, and the
  // stiffness's rotated states differ only in the projections of loads
  // that are zero in calm water at rest)
  CaseConfig c = testing::FloatingCylinderCase();
  const Model reference = BuildModel(c);
  for (int v = 1; v < 4; ++v) {
    c.conventions.still_water_hydrostatics = (v & 1) != 0;
    c.conventions.undisplaced_axes = (v & 2) != 0;
    const Model model = BuildModel(c);
    const Matrix6d& k = model.natural_periods.stiffness;
    const Matrix6d& k0 = reference.natural_periods.stiffness;
    EXPECT_LE((k - k0).cwiseAbs().maxCoeff(), 1e-6 * k0.cwiseAbs().maxCoeff())
        << "variant " << v << "\n" << k << "\n" << k0;
    EXPECT_LE((model.natural_periods.mass - reference.natural_periods.mass)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9 * reference.natural_periods.mass.cwiseAbs().maxCoeff())
        << "variant " << v;
  }
}

TEST(Conventions, StillWaterRefusedWithTheDatabasesHydrostatics) {
  CaseConfig c = ReadCase(
      testing::SourcePath("data/issc_tlp/regular_current_potential.yaml"));
  c.potential.hydrostatics = HydrostaticsSource::kDatabase;
  c.conventions.still_water_hydrostatics = true;
  try {
    BuildModel(c);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "conventions.hydrostatics: still_water with "
                  "potential.hydrostatics: database"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hydrofit
