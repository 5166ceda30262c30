// The fit's acceleration quantities (fit.h, QuantitySpec): the CG's
// acceleration and a body-fixed accelerometer, checked against second
// differences of the simulated positions and angles (an independent route
// through the kinematics).

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_io.h"
#include "hydrofit/compare_job.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/fit.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;

// The floating cylinder in an oblique regular wave (heading 30 deg, H 2 m,
// T 8 s, dt 0.02 s, a 5 s ramp), started heeled (roll 4 deg, pitch -3 deg)
// so that it rolls, pitches and heaves at once.
CaseConfig HeeledCylinderInAnObliqueWave(double duration, double output_step) {
  CaseConfig c = testing::FloatingCylinderCase();
  c.waves.type = WaveType::kRegular;
  c.waves.height = 2.0;
  c.waves.period = 8.0;
  c.waves.heading_rad = 30.0 * kPi / 180.0;
  c.simulation.duration = duration;
  c.simulation.time_step = 0.02;
  c.simulation.output_step = output_step;
  c.simulation.ramp_time = 5.0;
  c.simulation.initial_displacement(3) = 4.0 * kPi / 180.0;
  c.simulation.initial_displacement(4) = -3.0 * kPi / 180.0;
  return c;
}

TEST(FitQuantities, AccelerationsMatchSecondDifferencesOfTheMotion) {
  // HeeledCylinderInAnObliqueWave, every step output (dt 0.02 s). Second
  // central differences of a signal of frequency w err by (w dt)^2 / 12 of
  // its acceleration: 1.6e-4 at the wave's w = 0.79 rad/s, and for the
  // cylinder's own roll and pitch (periods near 10 s, slower) less. So the
  // model's accelerations must match them within 1e-3 of each signal's
  // range. The accelerometer sits 2, 1 and 1 m off the CG on a skew axis;
  // the second difference of its position in g is rotated into b with the
  // angles of the centre step. With gravity (the default), the reading adds
  // axis . (R^T - I) (0, 0, g): checked to 1e-9 against the angles.
  const CaseConfig c = HeeledCylinderInAnObliqueWave(30.0, 0.02);
  const Model model = BuildModel(c);
  const Parameters<double> p = Parameters<double>::FromModel(model);

  const Eigen::Vector3d r_b(2.0, 1.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  std::vector<RecordChannel> channels;
  auto add = [&](const std::string& name, bool gravity) {
    RecordChannel ch;
    ch.quantity.name = name;
    ch.quantity.point_b = r_b;
    ch.quantity.axis_b = axis;
    ch.quantity.gravity = gravity;
    for (int i = 0; i <= model.n_steps; ++i) ch.time.push_back(i * model.time_step);
    ch.value.assign(ch.time.size(), 0.0);
    channels.push_back(ch);
  };
  for (const char* name : {"surge", "sway", "heave", "roll", "pitch", "yaw",
                           "surge_acc", "sway_acc", "heave_acc"}) {
    add(name, true);
  }
  add("accelerometer", false);
  add("accelerometer", true);
  std::vector<std::vector<double>> s;
  SimulateChannels(model, p, channels, &s);
  const int n = static_cast<int>(s[0].size());
  ASSERT_EQ(n, model.n_steps + 1);
  const double dt = model.time_step;

  auto point_g = [&](int i) -> Eigen::Vector3d {
    const Eigen::Vector3d angles(s[3][i], s[4][i], s[5][i]);
    return Eigen::Vector3d(s[0][i], s[1][i], s[2][i]) + model.cog_g +
           RotationMatrix<double>(angles) * r_b;
  };
  double worst[4] = {0, 0, 0, 0}, range[4] = {0, 0, 0, 0};
  double worst_gravity = 0.0;
  const double g = model.sea.gravity;
  for (int i = 1; i + 1 < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double fd = (s[k][i + 1] - 2.0 * s[k][i] + s[k][i - 1]) / (dt * dt);
      worst[k] = std::max(worst[k], std::abs(s[6 + k][i] - fd));
      range[k] = std::max(range[k], std::abs(s[6 + k][i]));
    }
    const Eigen::Vector3d a_g =
        (point_g(i + 1) - 2.0 * point_g(i) + point_g(i - 1)) / (dt * dt);
    const Eigen::Matrix3d rot =
        RotationMatrix<double>(Eigen::Vector3d(s[3][i], s[4][i], s[5][i]));
    const double fd = axis.dot(rot.transpose() * a_g);
    worst[3] = std::max(worst[3], std::abs(s[9][i] - fd));
    range[3] = std::max(range[3], std::abs(s[9][i]));
    const Eigen::Vector3d up(0.0, 0.0, g);
    const double tilt = axis.dot(rot.transpose() * up - up);
    worst_gravity = std::max(worst_gravity, std::abs(s[10][i] - s[9][i] - tilt));
  }
  std::printf("worst errors / range: surge_acc %.3g, sway_acc %.3g, heave_acc "
              "%.3g, accelerometer %.3g (range %.3g m/s^2); gravity %.3g\n",
              worst[0] / range[0], worst[1] / range[1], worst[2] / range[2],
              worst[3] / range[3], range[3], worst_gravity);
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(range[k], 1e-3) << k;  // it moves in every checked direction
    EXPECT_LT(worst[k], 1e-3 * range[k]) << k;
  }
  EXPECT_LT(worst_gravity, 1e-9);
}

TEST(FitQuantities, AnAccelerometerChannelOfAFitFileIsPlacedFromItsPosition) {
  // Through the fit file: an accelerometer record made from the model's own
  // reading at a point 2, 1, 1 m off the CG (given in case coordinates at
  // rest, so CG + offset), sign-flipped (scale -1) and 0.5 m/s^2 off
  // (offset), is compared by hydrofit compare with R^2 = 1 to the output's
  // round-off (12 significant digits written: 1 - R^2 < 1e-9); the same
  // channel placed at the CG instead is not (R^2 < 0.99), so the position
  // is used.
  const std::filesystem::path dir = testing::ScratchDir("fit_quantities");
  const CaseConfig c = HeeledCylinderInAnObliqueWave(20.0, 0.1);
  {
    std::ofstream out(dir / "case.yaml");
    out << WriteCaseYaml(c);
  }
  const Model model = BuildModel(c);
  RecordChannel ch;
  ch.quantity.name = "accelerometer";
  ch.quantity.point_b = Eigen::Vector3d(2.0, 1.0, 1.0);
  ch.quantity.axis_b = Eigen::Vector3d(0.0, 1.0, 1.0).normalized();
  for (int i = 0; i <= model.n_steps; i += model.output_every) {
    ch.time.push_back(i * model.time_step);
  }
  std::vector<std::vector<double>> s;
  SimulateChannels(model, Parameters<double>::FromModel(model), {ch}, &s);
  {
    std::ofstream out(dir / "acc.csv");
    out << "time [s],acc [m/s^2]\n";
    out.precision(12);
    for (size_t i = 0; i < ch.time.size(); ++i) {
      out << ch.time[i] << "," << -(s[0][i]) + 0.5 << "\n";
    }
  }
  const Eigen::Vector3d at = model.cog_g + ch.quantity.point_b;
  auto r2 = [&](const Eigen::Vector3d& position, const std::string& name) {
    std::ofstream out(dir / (name + ".yaml"));
    out << "records:\n  - name: r\n    case: case.yaml\n    file: acc.csv\n"
        << "    channels:\n      - column: acc\n        quantity: accelerometer\n"
        << "        position: [" << position.x() << ", " << position.y() << ", "
        << position.z() << "]\n        axis: [0, 2, 2]\n"
        << "        scale: -1\n        offset: 0.5\n";
    out.close();
    CompareJobOptions o;
    o.progress = false;
    const CompareJobResult r =
        RunCompareJob((dir / (name + ".yaml")).string(), (dir / name).string(), o);
    return r.records.at(0).channels.at(0).r2;
  };
  const double placed = r2(at, "placed");
  const double at_cg = r2(model.cog_g, "at_cg");
  std::printf("R^2 at its position %.12f, at the CG %.4f\n", placed, at_cg);
  EXPECT_GT(placed, 1.0 - 1e-9);
  EXPECT_LT(at_cg, 0.99);
}

}  // namespace
}  // namespace hydrofit
