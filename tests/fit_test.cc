// The identification layer: recovery of known damping from a synthetic free
// decay, the automatic-differentiation Jacobian against central differences,
// and the warning for parameters the data cannot separate.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/fit.h"
#include "hydrofit/model.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;
constexpr double kRho = 1025.0;

// The floating cylinder of dynamics_test (D = 10 m, draft 5 m, in
// equilibrium), heave natural period 5.8 s with the keel's added mass.
CaseConfig FloatingCylinder() {
  CaseConfig c = testing::VerticalCylinderCase(10.0, -5.0, 5.0, 100.0, 20);
  c.platform.mass = kRho * 0.25 * kPi * 100.0 * 5.0;
  c.platform.cog = Eigen::Vector3d(0.0, 0.0, -3.0);
  c.platform.radii_of_gyration = Eigen::Vector3d(3.0, 3.0, 3.5);
  c.members[0].end_ca = 0.8;
  c.simulation.duration = 40.0;
  c.simulation.time_step = 0.05;
  c.simulation.output_step = 0.1;
  return c;
}

// A record of `quantity` from a run with the case's own values, plus
// Gaussian noise of `noise` times the record's standard deviation.
RecordChannel Synthesise(const Model& model, const QuantitySpec& q,
                         double noise, unsigned seed) {
  RecordChannel ch;
  ch.quantity = q;
  for (int i = 0; i <= model.n_steps; i += model.output_every) {
    ch.time.push_back(i * model.time_step);
  }
  std::vector<std::vector<double>> sim;
  SimulateChannels(model, Parameters<double>::FromModel(model), {ch}, &sim);
  ch.value = sim[0];
  double mean = 0.0, var = 0.0;
  for (double v : ch.value) mean += v / ch.value.size();
  for (double v : ch.value) var += (v - mean) * (v - mean) / ch.value.size();
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, noise * std::sqrt(var));
  for (double& v : ch.value) v += normal(gen);
  return ch;
}

TEST(Fit, DecayTestRecoversLinearAndQuadraticDamping) {
  // Heave free decay from 1 m with known extra damping B_lin = 3e4 N s/m and
  // B_quad = 4e5 N s^2/m^2; 5 % noise (of the record's std); both started
  // 50 % off. Recovered within 3 standard errors and within 5 %: the decay
  // spans velocities from 1 m/s (quadratic dominant) to 0.05 m/s (linear
  // dominant), so the two are separable.
  CaseConfig truth = FloatingCylinder();
  truth.restoring.linear_damping(2, 2) = 3e4;
  truth.restoring.quadratic_damping(2, 2) = 4e5;
  truth.simulation.initial_displacement(2) = 1.0;
  const Model true_model = BuildModel(truth);
  const RecordChannel record =
      Synthesise(true_model, {"heave"}, 0.05, 7);

  CaseConfig start = truth;
  start.restoring.linear_damping.setZero();
  start.restoring.quadratic_damping.setZero();
  const Model model = BuildModel(start);
  std::vector<FitRecord> records = {{"decay", &model, {record}}};
  std::vector<FitParameter> params(2);
  params[0].name = "linear_damping.heave";
  params[0].kind = FitParameterKind::kLinearDamping;
  params[0].row = params[0].col = 2;
  params[0].start = 1.5e4;
  params[0].lower = 0.0;
  params[1].name = "quadratic_damping.heave";
  params[1].kind = FitParameterKind::kQuadraticDamping;
  params[1].row = params[1].col = 2;
  params[1].start = 6e5;
  params[1].lower = 0.0;
  FitOptions options;
  const FitResult r = Fit(records, params, options);
  const double expected[2] = {3e4, 4e5};
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(r.value[i] - expected[i]), 3.0 * r.std_error[i])
        << r.names[i] << " = " << r.value[i] << " +- " << r.std_error[i];
    EXPECT_LT(std::abs(r.value[i] - expected[i]), 0.05 * expected[i])
        << r.names[i] << " = " << r.value[i];
    EXPECT_GT(r.std_error[i], 0.0);
  }
  EXPECT_LT(r.final_cost, r.initial_cost);
  EXPECT_EQ(r.rank, 2);
  std::printf("decay fit: B_lin %.4g +- %.2g (true 3e4), B_quad %.4g +- %.2g "
              "(true 4e5), correlation %.3f, %d iterations\n",
              r.value[0], r.std_error[0], r.value[1], r.std_error[1],
              r.correlation(0, 1), r.iterations);
}

TEST(Fit, AutodiffJacobianMatchesCentralDifferences) {
  // d(heave(t_i))/d(B_lin, B_quad, end C_a via the initial displacement ...)
  // by Jets through the whole simulation against Ceres' central differences
  // (relative step 1e-6: truncation ~1e-12, round-off ~1e-10): 1e-6 of the
  // largest entry of each column.
  CaseConfig c = FloatingCylinder();
  c.restoring.linear_damping(2, 2) = 3e4;
  c.restoring.quadratic_damping(2, 2) = 4e5;
  c.simulation.initial_displacement(2) = 1.0;
  c.simulation.duration = 15.0;
  const Model model = BuildModel(c);
  RecordChannel ch = Synthesise(model, {"heave"}, 0.0, 1);
  std::vector<FitRecord> records = {{"decay", &model, {ch}}};
  std::vector<FitParameter> params(3);
  params[0] = {"linear_damping.heave", FitParameterKind::kLinearDamping};
  params[0].row = params[0].col = 2;
  params[0].start = 3e4;
  params[1] = {"quadratic_damping.heave", FitParameterKind::kQuadraticDamping};
  params[1].row = params[1].col = 2;
  params[1].start = 4e5;
  params[2] = {"initial.heave", FitParameterKind::kInitialDisplacement};
  params[2].row = 2;
  params[2].start = 1.0;
  const std::vector<double> values = {3e4, 4e5, 1.0};
  const Eigen::MatrixXd ad = FitJacobian(records, params, values, false);
  const Eigen::MatrixXd nd = FitJacobian(records, params, values, true);
  ASSERT_EQ(ad.rows(), nd.rows());
  for (int j = 0; j < 3; ++j) {
    const double scale = nd.col(j).cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((ad.col(j) - nd.col(j)).cwiseAbs().maxCoeff(), 1e-6 * scale)
        << params[j].name;
  }
}

TEST(Fit, ParametersSeenOnlyAsASumAreReported) {
  // Two coincident vertical members of groups a and b (b without end loads
  // or added mass, so it adds only drag): in a surge decay their drag
  // coefficients act only through cd_a + cd_b. The fit must say so.
  CaseConfig c = FloatingCylinder();
  c.members[0].group = "a";
  c.members[0].cd = {0.5, 0.5};
  MemberConfig shadow = c.members[0];
  shadow.name = "shadow";
  shadow.group = "b";
  shadow.end_loads = {false, false};
  shadow.ca = {0.0, 0.0};
  shadow.end_ca = 0.0;
  shadow.cd = {0.5, 0.5};
  c.members.push_back(shadow);
  c.restoring.stiffness(0, 0) = 3e5;  // a surge spring: period ~10 s
  c.simulation.initial_displacement(0) = 2.0;
  c.simulation.duration = 30.0;
  const Model model = BuildModel(c);
  const RecordChannel ch = Synthesise(model, {"surge"}, 0.01, 3);
  std::vector<FitRecord> records = {{"surge decay", &model, {ch}}};
  std::vector<FitParameter> params(2);
  params[0] = {"cd.a", FitParameterKind::kDrag, "a"};
  params[0].start = 0.8;
  params[1] = {"cd.b", FitParameterKind::kDrag, "b"};
  params[1].start = 0.3;
  const FitResult r = Fit(records, params, FitOptions());
  EXPECT_EQ(r.rank, 1);
  bool found = false;
  for (const std::string& w : r.warnings) {
    if (w.find("cannot determine the combination") != std::string::npos &&
        w.find("cd.a") != std::string::npos &&
        w.find("cd.b") != std::string::npos) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << "warnings: " << ::testing::PrintToString(r.warnings);
  // the sum is what the record determines
  EXPECT_NEAR(r.value[0] + r.value[1], 1.0, 0.05);
}



TEST(Fit, ConfidenceIntervalsCoverTheTruth) {
  // Coverage of the 95 % intervals over 20 noise seeds of a small problem
  // (the cylinder's heave decay, B_lin and B_quad free, 5 % noise, 20 s).
  // With n = 20 independent trials and p = 0.95, the number of intervals that
  // contain the truth is Binomial(20, 0.95): P(X <= 15) = 0.016, so
  // requiring >= 16 of 20 for each parameter fails a correct method about
  // 1.6 % of the time for a given seed set; the seeds are fixed, so the test
  // is deterministic. A method whose intervals were half as wide (true
  // coverage ~ 67 %) would pass with probability below 1 %.
  CaseConfig truth = FloatingCylinder();
  truth.restoring.linear_damping(2, 2) = 3e4;
  truth.restoring.quadratic_damping(2, 2) = 4e5;
  truth.simulation.initial_displacement(2) = 1.0;
  truth.simulation.duration = 20.0;
  truth.simulation.output_step = 0.1;
  const Model true_model = BuildModel(truth);
  CaseConfig start = truth;
  start.restoring.linear_damping.setZero();
  start.restoring.quadratic_damping.setZero();
  const Model model = BuildModel(start);
  std::vector<FitParameter> params(2);
  params[0] = {"linear_damping.heave", FitParameterKind::kLinearDamping};
  params[0].row = params[0].col = 2;
  params[0].start = 1.5e4;
  params[1] = {"quadratic_damping.heave", FitParameterKind::kQuadraticDamping};
  params[1].row = params[1].col = 2;
  params[1].start = 6e5;
  const double expected[2] = {3e4, 4e5};
  int covered[2] = {0, 0};
  const int n = 20;
  for (int seed = 0; seed < n; ++seed) {
    const RecordChannel record =
        Synthesise(true_model, {"heave"}, 0.05, 100 + seed);
    std::vector<FitRecord> records = {{"decay", &model, {record}}};
    const FitResult r = Fit(records, params, FitOptions());
    for (int i = 0; i < 2; ++i) {
      if (std::abs(r.value[i] - expected[i]) <= 1.96 * r.std_error[i]) {
        ++covered[i];
      }
    }
  }
  std::printf("coverage of the 95 %% intervals over %d seeds: B_lin %d, "
              "B_quad %d\n", n, covered[0], covered[1]);
  EXPECT_GE(covered[0], 16);
  EXPECT_GE(covered[1], 16);
}

}  // namespace
}  // namespace hydrofit
