// The waterplane: a member cut by the surface plane exactly, not across its
// axis (waterplane_cut.h and its use in Dynamics::ComputeLoads). Checked
// against brute-force integration of the prism below a plane, the Jet
// derivatives against central differences, and the hydrostatics of heeled
// bodies against their closed forms: the floating cylinder's restoring
// rho g (I_wp + V z_B) - m g z_G at a small angle, its exact displacement
// and centre of buoyancy at large angles, a heeled wall-sided box, and a
// horizontal cylinder lying in the surface.

#include <cmath>
#include <functional>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/waterplane_cut.h"
#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using internal::CutPrism;
using internal::PrismCut;
using testing::kPi;
constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

// Brute force: the section on a fine midpoint grid (polar on a circle), each
// line's wet part in s exactly. Its error is that of the midpoint rule on
// a piecewise-smooth integrand, about 1e-6 relative at 1500 x 1500.
PrismCut<double> BruteForce(double d0, double d1, double c1, double c2,
                            bool circular, double a1, double a2) {
  const int n = 1500;
  PrismCut<double> out;
  double area = 0.0;
  auto add = [&](double r1, double r2, double w) {
    double len, q;
    internal::WetLine(d0, d1, c1 * r1 + c2 * r2, &len, &q);
    out.volume += w * len;
    out.axial += w * q;
    out.lateral1 += w * len * r1;
    out.lateral2 += w * len * r2;
    area += w;
  };
  if (circular) {
    for (int i = 0; i < n; ++i) {
      const double r = a1 * (i + 0.5) / n;
      for (int j = 0; j < n; ++j) {
        const double phi = 2.0 * kPi * (j + 0.5) / n;
        add(r * std::cos(phi), r * std::sin(phi),
            r * (a1 / n) * (2.0 * kPi / n));
      }
    }
  } else {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        add(a1 * (2.0 * (i + 0.5) / n - 1.0), a2 * (2.0 * (j + 0.5) / n - 1.0),
            (2.0 * a1 / n) * (2.0 * a2 / n));
      }
    }
  }
  out.volume /= area;
  out.axial /= area;
  out.lateral1 /= area;
  out.lateral2 /= area;
  return out;
}

struct CutCase {
  const char* what;
  double d0, d1, c1, c2;
};

// Every regime of the cut, on a unit circle and a 2 x 0.6 rectangle
// (half-widths 1 and 0.3): lateral only (both orientations), the plane
// through the end at s = 0 or s = 1 or both, a member lying along the
// surface (d0 = d1), the plane along one section axis, nearly flat.
const CutCase kCases[] = {
    {"lateral only", 2.0, -1.5, 0.3, -0.2},
    {"lateral only, wet at s = 1", -1.5, 2.0, -0.1, 0.4},
    {"through end 0", 0.2, -3.0, 0.5, 0.3},
    {"through end 1", -3.0, 0.2, 0.5, -0.3},
    {"through both ends", 0.3, -0.4, 0.8, 0.6},
    {"along the surface", 0.25, 0.25, 0.2, 0.9},
    {"along a section axis", 0.1, -0.6, 0.0, 0.7},
    {"nearly flat", 1.0, -1.0, 1e-7, 0.0},
};

TEST(WaterplaneCut, MatchesBruteForceIntegration) {
  for (bool circular : {true, false}) {
    const double a1 = 1.0, a2 = circular ? 1.0 : 0.3;
    for (const CutCase& c : kCases) {
      SCOPED_TRACE(std::string(c.what) + (circular ? ", circle" : ", rectangle"));
      const PrismCut<double> got =
          CutPrism(c.d0, c.d1, c.c1, c.c2, circular, a1, a2);
      const PrismCut<double> ref =
          BruteForce(c.d0, c.d1, c.c1, c.c2, circular, a1, a2);
      // 2e-5: the brute force's midpoint error (about 1e-6 of the section's
      // scale) with a margin; the moments are per unit area, in metres
      EXPECT_NEAR(got.volume, ref.volume, 2e-5);
      EXPECT_NEAR(got.axial, ref.axial, 2e-5);
      EXPECT_NEAR(got.lateral1, ref.lateral1, 2e-5);
      EXPECT_NEAR(got.lateral2, ref.lateral2, 2e-5);
    }
  }
}

TEST(WaterplaneCut, JetDerivativesMatchCentralDifferences) {
  using J = JetN<4>;
  for (bool circular : {true, false}) {
    const double a1 = 1.0, a2 = circular ? 1.0 : 0.3;
    for (const CutCase& c : kCases) {
      SCOPED_TRACE(std::string(c.what) + (circular ? ", circle" : ", rectangle"));
      const PrismCut<J> jet = CutPrism(J(c.d0, 0), J(c.d1, 1), J(c.c1, 2),
                                       J(c.c2, 3), circular, a1, a2);
      const double x[4] = {c.d0, c.d1, c.c1, c.c2};
      for (int k = 0; k < 4; ++k) {
        const double h = 1e-6;
        double xp[4], xm[4];
        for (int i = 0; i < 4; ++i) xp[i] = xm[i] = x[i];
        xp[k] += h;
        xm[k] -= h;
        const PrismCut<double> p =
            CutPrism(xp[0], xp[1], xp[2], xp[3], circular, a1, a2);
        const PrismCut<double> m =
            CutPrism(xm[0], xm[1], xm[2], xm[3], circular, a1, a2);
        // central differences err by O(h^2) ~ 1e-12 and round-off ~ 1e-10
        const double tol = 1e-7;
        EXPECT_NEAR(jet.volume.v[k], (p.volume - m.volume) / (2 * h), tol) << k;
        EXPECT_NEAR(jet.axial.v[k], (p.axial - m.axial) / (2 * h), tol) << k;
        EXPECT_NEAR(jet.lateral1.v[k], (p.lateral1 - m.lateral1) / (2 * h), tol)
            << k;
        EXPECT_NEAR(jet.lateral2.v[k], (p.lateral2 - m.lateral2) / (2 * h), tol)
            << k;
      }
    }
  }
}

// Still-water pressure loads (fk, which holds the hydrostatics) on a model
// held at CG position x and Euler angles.
Vector6d PressureLoads(const Model& model, const Eigen::Vector3d& x,
                       const Eigen::Vector3d& angles) {
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Dynamics<double> dyn(model, p);
  State<double> y = dyn.InitialState();
  y.segment<3>(kPos) = x;
  y.segment<3>(kAngle) = angles;
  y.segment<3>(kVel).setZero();
  y.segment<3>(kOmega).setZero();
  Details<double> d;
  Matrix6<double> a;
  dyn.ComputeLoads(0.0, y, &d, &a);
  return d.loads[kFroudeKrylov];
}

// The loads of buoyancy rho g V at centre of buoyancy c, about the CG x.
Vector6d Buoyancy(double volume, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& x) {
  Vector6d f;
  f.head<3>() = Eigen::Vector3d(0.0, 0.0, kRho * kG * volume);
  f.tail<3>() = (c - x).cross(Eigen::Vector3d(f.head<3>()));
  return f;
}

Model FloatingCylinder(int elements) {
  CaseConfig c =
      ReadCase(testing::SourcePath("docs/examples/floating_cylinder.yaml"));
  c.members[0].elements = elements;
  return BuildModel(c);
}

TEST(Waterplane, FloatingCylinderPitchRestoringHasTheWaterplaneInertia) {
  // D 10 m, draft 5 m, CG at -3 m: C55 = rho g (I_wp + V z_B) - m g z_G =
  // rho g (pi R^4 / 4 + V (z_B - z_G)) = 6.908e6 N m/rad (without the
  // waterplane term 1.97e6, as before this cut). At 0.01 rad the moment
  // differs from -C55 theta by O(theta^2) relative (1e-4); 1e-3 leaves room.
  const double r = 5.0, v = kPi * r * r * 5.0;
  const double c55 = kRho * kG * (kPi * r * r * r * r / 4.0 + v * 0.5);
  for (int elements : {4, 10, 33}) {
    SCOPED_TRACE(elements);
    const Model model = FloatingCylinder(elements);
    const double theta = 0.01;
    const Vector6d f =
        PressureLoads(model, model.cog_g, Eigen::Vector3d(0.0, theta, 0.0));
    EXPECT_NEAR(f(4), -c55 * theta, 1e-3 * c55 * theta);
    EXPECT_NEAR(f(2), kRho * kG * v, 1e-3 * kRho * kG * v);
  }
}

TEST(Waterplane, HeeledCylinderDisplacementAndCentreOfBuoyancyAreExact) {
  // Heeled by theta, the waterplane (z = 0) crossing the side only (the keel
  // wet, the top dry): with h the axis's wet length, V = pi R^2 h and the
  // centre of buoyancy lies h / 2 + R^2 tan^2(theta) / (8 h) up the axis from
  // the keel and R^2 tan(theta) / (4 h) off it, towards the side that went
  // down. Hydrostatic pressure is linear, so the strip loads with the exact
  // cut reproduce it to round-off whatever the elements (1e-9).
  const double r = 5.0;
  for (int elements : {3, 10}) {
    const Model model = FloatingCylinder(elements);
    for (double deg : {5.0, 20.0, 35.0}) {
      for (double heave : {0.0, -0.4, 0.6}) {
        SCOPED_TRACE(std::to_string(elements) + " elements, " +
                     std::to_string(deg) + " deg, heave " +
                     std::to_string(heave));
        const double theta = deg * kPi / 180.0;
        const Eigen::Vector3d x = model.cog_g + Eigen::Vector3d(0, 0, heave);
        const Eigen::Vector3d axis(std::sin(theta), 0.0, std::cos(theta));
        const Eigen::Vector3d keel = x + (-2.0) * axis;  // keel 2 m below CG
        const double h = -keel.z() / axis.z();
        const double t = std::tan(theta);
        ASSERT_GT(h, r * t);          // the keel stays wet
        ASSERT_GT(10.0 - h, r * t);   // the top stays dry
        const Eigen::Vector3d down =
            -(Eigen::Vector3d::UnitZ() - axis.z() * axis).normalized();
        const Eigen::Vector3d centre =
            keel + (h / 2.0 + r * r * t * t / (8.0 * h)) * axis +
            (r * r * t / (4.0 * h)) * down;
        const Vector6d want = Buoyancy(kPi * r * r * h, centre, x);
        const Vector6d got =
            PressureLoads(model, x, Eigen::Vector3d(0.0, theta, 0.0));
        const double scale = want(2);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got(k), want(k), 1e-9 * scale);
        for (int k = 3; k < 6; ++k) {
          EXPECT_NEAR(got(k), want(k), 1e-9 * scale * r) << "moment " << k;
        }
      }
    }
  }
}

// Volume and centre of a heeled body's part below z = 0 by brute force:
// the section on a polar grid, each line along the axis wet where it is
// below the plane, clipped to the member's ends.
void BruteForceBuoyancy(const Eigen::Vector3d& end_a,
                        const Eigen::Vector3d& axis, double length, double r,
                        double* volume, Eigen::Vector3d* centre) {
  Eigen::Vector3d e1 = axis.cross(Eigen::Vector3d::UnitX());
  if (e1.norm() < 1e-6) e1 = axis.cross(Eigen::Vector3d::UnitY());
  e1.normalize();
  const Eigen::Vector3d e2 = axis.cross(e1);
  const int n = 1500;
  *volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double rr = r * (i + 0.5) / n;
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / n;
      const Eigen::Vector3d base =
          end_a + rr * (std::cos(phi) * e1 + std::sin(phi) * e2);
      // z(s) = base.z + s axis.z, wet where < 0, s in [0, length]
      double lo = 0.0, hi = length;
      if (axis.z() > 0) hi = std::min(hi, -base.z() / axis.z());
      if (axis.z() < 0) lo = std::max(lo, -base.z() / axis.z());
      if (axis.z() == 0 && base.z() > 0) hi = lo;
      if (hi <= lo) continue;
      const double w = rr * (r / n) * (2.0 * kPi / n);
      *volume += w * (hi - lo);
      moment += w * ((hi - lo) * base + 0.5 * (hi * hi - lo * lo) * axis);
    }
  }
  *centre = moment / *volume;
}

TEST(Waterplane, HeeledCylinderWithItsKeelOutOfTheWater) {
  // Heeled 60 deg and lifted so that the waterplane crosses the keel face:
  // against the brute-force displacement and centre (1e-5 of V, 1e-5 R:
  // the brute force's midpoint error with a margin).
  const Model model = FloatingCylinder(10);
  const double theta = 60.0 * kPi / 180.0, r = 5.0;
  const Eigen::Vector3d x = model.cog_g + Eigen::Vector3d(0, 0, 2.0);
  const Eigen::Vector3d axis(std::sin(theta), 0.0, std::cos(theta));
  const Eigen::Vector3d keel = x - 2.0 * axis;
  ASSERT_LT(keel.z() - r * std::sin(theta), 0.0);  // the low rim wet
  ASSERT_GT(keel.z() + r * std::sin(theta), 0.0);  // the high rim dry
  double volume;
  Eigen::Vector3d centre;
  BruteForceBuoyancy(keel, axis, 10.0, r, &volume, &centre);
  const Vector6d want = Buoyancy(volume, centre, x);
  const Vector6d got =
      PressureLoads(model, x, Eigen::Vector3d(0.0, theta, 0.0));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got(k), want(k), 1e-5 * want(2));
  for (int k = 3; k < 6; ++k) {
    EXPECT_NEAR(got(k), want(k), 1e-5 * want(2) * r) << "moment " << k;
  }
}

// A box barge: one rectangular member along x, B = 12 m wide (section y),
// H = 6 m high, L = 40 m, its axis at z = -1 (draft T = 4 m), CG on the axis.
Model BoxBarge() {
  CaseConfig c;
  c.environment.water_depth = 50.0;
  MemberConfig m;
  m.name = "barge";
  m.section = SectionType::kRectangular;
  m.width = 12.0;
  m.height = 6.0;
  m.end_a = Eigen::Vector3d(-20.0, 0.0, -1.0);
  m.end_b = Eigen::Vector3d(20.0, 0.0, -1.0);
  m.up = Eigen::Vector3d::UnitZ();
  m.elements = 4;
  c.members.push_back(m);
  c.platform.mass = kRho * 12.0 * 4.0 * 40.0;
  c.platform.cog = Eigen::Vector3d(0.0, 0.0, -1.0);
  c.platform.radii_of_gyration = Eigen::Vector3d(4.0, 12.0, 12.0);
  c.simulation.duration = 1.0;
  c.simulation.time_step = 0.05;
  return BuildModel(c);
}

TEST(Waterplane, HeeledBoxHasTheWallSidedCentreOfBuoyancy) {
  // Heeled phi with the waterline on both sides (B/2 tan(phi) < T and <
  // H - T): V = B T L, and the centre of buoyancy moves by BM tan(phi)
  // across and BM tan^2(phi) / 2 up, BM = B^2 / (12 T), in the heeled
  // section's axes (the wall-sided formula, exact for a box).
  const Model model = BoxBarge();
  const double b = 12.0, l = 40.0;
  for (double deg : {2.0, 10.0, 17.0}) {
    SCOPED_TRACE(deg);
    const double phi = deg * kPi / 180.0;
    const Eigen::Vector3d x = model.cog_g;
    // section axes heeled about x: y' = (0, cos, sin), z' = (0, -sin, cos)
    const Eigen::Vector3d yp(0.0, std::cos(phi), std::sin(phi));
    const Eigen::Vector3d zp(0.0, -std::sin(phi), std::cos(phi));
    // upright, the centre of buoyancy is T/2 below the waterline, i.e. at
    // z = -2 (1 m below the axis); heeled, measured in the heeled section
    // from the keel line's centre (3 m below the axis along -z')
    const Eigen::Vector3d keel = x - 3.0 * zp;
    // the waterline crosses the centreline of the heeled section at
    // height T / cos(phi) above the keel: the wall-sided body of draft
    // T' = that height, centre at T'/2 + BM' tan^2 / 2 up, BM' tan across
    // (BM' = B^2 / (12 T'), the volume B T' L)
    const double tp = -keel.z() / std::cos(phi);
    ASSERT_LT(0.5 * b * std::tan(phi), std::min(tp, 6.0 - tp));
    const double bmp = b * b / (12.0 * tp);
    const Eigen::Vector3d centre = keel +
                                   (tp / 2.0 + bmp * std::tan(phi) *
                                                   std::tan(phi) / 2.0) *
                                       zp -
                                   bmp * std::tan(phi) * yp;
    const Vector6d want = Buoyancy(b * tp * l, centre, x);
    const Vector6d got =
        PressureLoads(model, x, Eigen::Vector3d(phi, 0.0, 0.0));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got(k), want(k), 1e-9 * want(2));
    for (int k = 3; k < 6; ++k) {
      EXPECT_NEAR(got(k), want(k), 1e-9 * want(2) * b) << "moment " << k;
    }
  }
}

TEST(Waterplane, HorizontalCylinderLyingInTheSurface) {
  // A closed horizontal cylinder (R 2 m, L 20 m) with its axis h = 0.6 m
  // below the surface, the top of its section above it: the submerged part
  // of the disk is below z' = h (z' up from the axis), of area
  // R^2 acos(-h/R) + h sqrt(R^2 - h^2) and centroid
  // z' = -(2/3) (R^2 - h^2)^(3/2) / area. Before this cut the whole section
  // counted (both nodes wet).
  CaseConfig c;
  c.environment.water_depth = 50.0;
  MemberConfig m;
  m.name = "pipe";
  m.diameter = 4.0;
  m.end_a = Eigen::Vector3d(-10.0, 0.0, -0.6);
  m.end_b = Eigen::Vector3d(10.0, 0.0, -0.6);
  m.elements = 5;
  c.members.push_back(m);
  c.platform.mass = 1e5;
  c.platform.cog = Eigen::Vector3d(1.0, 0.0, -1.0);
  c.platform.radii_of_gyration = Eigen::Vector3d(2.0, 6.0, 6.0);
  c.simulation.duration = 1.0;
  c.simulation.time_step = 0.05;
  const Model model = BuildModel(c);
  const double r = 2.0, h = 0.6, l = 20.0;
  const double area = r * r * std::acos(-h / r) + h * std::sqrt(r * r - h * h);
  const double zc =
      -0.6 - (2.0 / 3.0) * std::pow(r * r - h * h, 1.5) / area;
  const Eigen::Vector3d x = model.cog_g;
  const Vector6d want = Buoyancy(area * l, Eigen::Vector3d(0.0, 0.0, zc), x);
  const Vector6d got = PressureLoads(model, x, Eigen::Vector3d::Zero());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got(k), want(k), 1e-9 * want(2));
  for (int k = 3; k < 6; ++k) {
    EXPECT_NEAR(got(k), want(k), 1e-9 * want(2) * r) << "moment " << k;
  }
}

}  // namespace
}  // namespace hydrofit
