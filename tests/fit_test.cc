// The identification layer: recovery of known damping from a synthetic free
// decay, the automatic-differentiation Jacobian against central differences,
// and the warning for parameters the data cannot separate.

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "hydrofit/fit.h"
#include "hydrofit/signal.h"
#include "hydrofit/model.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;
constexpr double kRho = 1025.0;

// The floating cylinder of dynamics_test (D = 10 m, draft 5 m, in
// equilibrium), heave natural period 5.8 s with the keel's added mass.
CaseConfig FloatingCylinder() {
  CaseConfig c = testing::FloatingCylinderCase();
  c.members[0].end_ca = 0.8;
  c.simulation.duration = 40.0;
  c.simulation.time_step = 0.05;
  c.simulation.output_step = 0.1;
  return c;
}

// A record of `quantity` from a run with the case's own values, plus
// Gaussian noise of `noise` times the record's standard deviation, white or
// (rho > 0) a stationary AR(1) sequence with neighbouring samples
// correlated by rho.
RecordChannel Synthesise(const Model& model, const QuantitySpec& q,
                         double noise, unsigned seed, double rho = 0.0) {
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
  double e = 0.0;
  for (size_t i = 0; i < ch.value.size(); ++i) {
    e = i == 0 ? normal(gen) : rho * e + std::sqrt(1.0 - rho * rho) * normal(gen);
    ch.value[i] += e;
  }
  return ch;
}

// The cylinder's heave free decay from 1 m with known extra damping
// B_lin = 3e4 N s/m, B_quad = 4e5 N s^2/m^2 (the truth of the decay fits).
CaseConfig HeaveDecayTruth() {
  CaseConfig c = FloatingCylinder();
  c.restoring.linear_damping(2, 2) = 3e4;
  c.restoring.quadratic_damping(2, 2) = 4e5;
  c.simulation.initial_displacement(2) = 1.0;
  return c;
}

// The same case without the extra damping (what a fit starts from).
CaseConfig WithoutExtraDamping(CaseConfig c) {
  c.restoring.linear_damping.setZero();
  c.restoring.quadratic_damping.setZero();
  return c;
}

// B_lin and B_quad in heave, started 50 % off (1.5e4 and 6e5).
std::vector<FitParameter> HeaveDampingParameters() {
  std::vector<FitParameter> params(2);
  params[0] = {"linear_damping.heave", FitParameterKind::kLinearDamping};
  params[0].row = params[0].col = 2;
  params[0].start = 1.5e4;
  params[1] = {"quadratic_damping.heave", FitParameterKind::kQuadraticDamping};
  params[1].row = params[1].col = 2;
  params[1].start = 6e5;
  return params;
}

// HacCovariance against a known answer by Monte Carlo: the straight line
// y = a + b x_t (x_t = sin(2 pi t / 50), a smooth regressor like a
// response) with AR(1) noise (rho 0.8), 400 samples, 300 seeds. The
// classical s^2 (J^T J)^-1 interval misses far too often (measured
// coverage 47-57 % over generator seeds 1-8); the prewhitened HAC interval
// covers the truth in 90.3-95.7 % of the draws over the same generator
// seeds, 93.3 % on average (plain Newey-West, before prewhitening, gave
// 88-91 %). It is accepted in 88-99 %: the binomial spread over 300 draws
// at 93 % is 1.5 %, and 88 % lies two of them below the lowest measured.
// With white noise it equals the classical one within 15 % (phi and the
// bandwidth then near 0).
TEST(Fit, HacCovarianceCoversWithCorrelatedResiduals) {
  const int n = 400, seeds = 300;
  Eigen::MatrixXd j(n, 2);
  for (int t = 0; t < n; ++t) {
    j(t, 0) = 1.0;
    j(t, 1) = std::sin(2.0 * M_PI * t / 50.0);
  }
  const Eigen::MatrixXd jtj_inv = (j.transpose() * j).inverse();
  std::mt19937_64 gen(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  int covered_hac = 0, covered_classical = 0, lag_sum = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    Eigen::VectorXd noise(n);
    double prev = normal(gen);
    for (int t = 0; t < n; ++t) {
      prev = 0.8 * prev + 0.6 * normal(gen);
      noise(t) = prev;
    }
    // truth a = 1, b = 2; the least-squares estimate and its residuals
    const Eigen::VectorXd y = 1.0 + 2.0 * j.col(1).array() + noise.array();
    const Eigen::Vector2d beta = jtj_inv * (j.transpose() * y);
    const Eigen::VectorXd e = y - j * beta;
    const double s2 = e.squaredNorm() / (n - 2);
    int lags = 0;
    const Eigen::MatrixXd hac = HacCovariance(j, e, {{0, n}}, &lags);
    lag_sum += lags;
    covered_hac += std::abs(beta(1) - 2.0) <= 1.96 * std::sqrt(hac(1, 1));
    covered_classical +=
        std::abs(beta(1) - 2.0) <= 1.96 * std::sqrt(s2 * jtj_inv(1, 1));
  }
  const double hac_rate = static_cast<double>(covered_hac) / seeds;
  const double classical_rate = static_cast<double>(covered_classical) / seeds;
  std::printf("coverage of the slope's 95 %% interval: HAC %.3f, classical "
              "%.3f; mean bandwidth after prewhitening %.2f lags\n", hac_rate,
              classical_rate, static_cast<double>(lag_sum) / seeds);
  EXPECT_GE(hac_rate, 0.88);
  EXPECT_LE(hac_rate, 0.99);
  EXPECT_LT(classical_rate, 0.7);

  // white noise: close to the classical covariance
  Eigen::VectorXd white(n);
  for (int t = 0; t < n; ++t) white(t) = normal(gen);
  const Eigen::MatrixXd hac_white = HacCovariance(j, white, {{0, n}});
  const double s2 = white.squaredNorm() / n;
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(std::sqrt(hac_white(i, i)), std::sqrt(s2 * jtj_inv(i, i)),
                0.15 * std::sqrt(s2 * jtj_inv(i, i)));
  }
}

TEST(Fit, DecayTestRecoversLinearAndQuadraticDamping) {
  // Heave free decay from 1 m with known extra damping B_lin = 3e4 N s/m and
  // B_quad = 4e5 N s^2/m^2; 5 % noise (of the record's std); both started
  // 50 % off. Recovered within 3 standard errors and within 5 %: the decay
  // spans velocities from 1 m/s (quadratic dominant) to 0.05 m/s (linear
  // dominant), so the two are separable.
  const CaseConfig truth = HeaveDecayTruth();
  const Model true_model = BuildModel(truth);
  const RecordChannel record =
      Synthesise(true_model, {"heave"}, 0.05, 7);

  const Model model = BuildModel(WithoutExtraDamping(truth));
  std::vector<FitRecord> records = {{"decay", &model, {record}}};
  std::vector<FitParameter> params = HeaveDampingParameters();
  for (FitParameter& p : params) p.lower = 0.0;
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

TEST(Fit, AParameterPressedOnItsBoundIsHeldThereAndTheOthersSolvedFor) {
  // The noise-free heave decay fitted with B_quad capped at 2e5 N s^2/m^2,
  // half its true 4e5: the cost presses B_quad against the cap and B_lin
  // makes up part of the missing damping. The bound-constrained minimum is
  // the fit of B_lin alone with B_quad fixed at 2e5; the bounded fit must
  // reach it: B_quad exactly on its bound (at_bound +1, and a warning), B_lin
  // equal within 1e-4 (both solves stop at a relative cost change of 1e-8;
  // near a minimum a parameter's error goes as the square root of the
  // cost's relative error times its relative spread, about 1e-4 of it here)
  // and the cost within 1e-7. (Ceres' projected steps alone stop after one
  // iteration with both on their bounds, B_lin = 0 and the cost 20 times the
  // minimum's: the unbounded step points out of the box in both, and
  // projects to zero.)
  const CaseConfig truth = HeaveDecayTruth();
  const Model true_model = BuildModel(truth);
  const RecordChannel record = Synthesise(true_model, {"heave"}, 0.0, 7);
  const Model model = BuildModel(WithoutExtraDamping(truth));
  std::vector<FitRecord> records = {{"decay", &model, {record}}};
  std::vector<FitParameter> params = HeaveDampingParameters();
  params[0].lower = 0.0;
  params[1].lower = 0.0;
  params[1].upper = 2e5;
  params[1].start = 1e5;
  FitOptions options;
  const FitResult bounded = Fit(records, params, options);
  EXPECT_EQ(bounded.termination.rfind("CONVERGENCE", 0), 0u)
      << bounded.termination;
  EXPECT_EQ(bounded.value[1], 2e5);
  EXPECT_EQ(bounded.at_bound[1], 1);
  EXPECT_EQ(bounded.at_bound[0], 0);
  bool warned = false;
  for (const std::string& w : bounded.warnings) {
    if (w.find("quadratic_damping.heave = 2e+05 rests on its upper bound") !=
        std::string::npos) {
      warned = true;
    }
  }
  EXPECT_TRUE(warned);

  CaseConfig fixed_case = WithoutExtraDamping(truth);
  fixed_case.restoring.quadratic_damping(2, 2) = 2e5;
  const Model fixed_model = BuildModel(fixed_case);
  std::vector<FitRecord> fixed_records = {{"decay", &fixed_model, {record}}};
  std::vector<FitParameter> one = {params[0]};
  const FitResult reference = Fit(fixed_records, one, options);
  EXPECT_NEAR(bounded.value[0], reference.value[0], 1e-4 * reference.value[0]);
  EXPECT_NEAR(bounded.final_cost, reference.final_cost,
              1e-7 * reference.final_cost);
  EXPECT_GT(bounded.value[0], 3e4);  // B_lin made up part of the cap
  std::printf("bounded fit: B_lin %.6g (alone: %.6g), B_quad %.6g, cost %.8g "
              "(alone: %.8g), %d iterations (alone: %d)\n",
              bounded.value[0], reference.value[0], bounded.value[1],
              bounded.final_cost, reference.final_cost, bounded.iterations,
              reference.iterations);
}

TEST(Fit, AutodiffJacobianMatchesCentralDifferences) {
  // d(heave(t_i))/d(B_lin, B_quad, end C_a via the initial displacement ...)
  // by Jets through the whole simulation against Ceres' central differences
  // (relative step 1e-6: truncation ~1e-12, round-off ~1e-10): 1e-6 of the
  // largest entry of each column.
  CaseConfig c = HeaveDecayTruth();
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
  // neither has a standard error of its own, nor a correlation with the
  // other (the pseudo-inverse's +1 would be the sign of the determined sum,
  // where the trade-off is -1): NaN, and no "correlated" warning
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(std::isnan(r.std_error[i])) << r.std_error[i];
    EXPECT_TRUE(std::isnan(r.std_error_robust[i]));
    EXPECT_NEAR(r.correlation(i, i), 1.0, 1e-12);
  }
  EXPECT_TRUE(std::isnan(r.correlation(0, 1)));
  for (const std::string& w : r.warnings) {
    EXPECT_EQ(w.find("are correlated"), std::string::npos) << w;
  }
  // the sum is what the record determines
  EXPECT_NEAR(r.value[0] + r.value[1], 1.0, 0.05);
  // and the fit reports it: cd.a + cd.b (coefficients 1 and 1 in SI,
  // whatever the parameters' scales), its value and a standard error
  // small against it (1 % noise on a 30 s decay)
  ASSERT_EQ(r.determined.size(), 1u);
  const FitResult::Combination& sum = r.determined[0];
  EXPECT_NEAR(sum.coefficients[0], 1.0, 1e-6);
  EXPECT_NEAR(sum.coefficients[1], 1.0, 1e-6);
  EXPECT_NEAR(sum.value, r.value[0] + r.value[1], 1e-9);
  EXPECT_GT(sum.std_error, 0.0);
  EXPECT_LT(sum.std_error, 0.05);
  bool said = false;
  for (const std::string& w : r.warnings) {
    said |= w.find("the records determine +1 cd.a +1 cd.b = ") !=
            std::string::npos;
  }
  EXPECT_TRUE(said) << ::testing::PrintToString(r.warnings);
  // its standard error is that of the sum fitted as one parameter: both
  // members in one group with one C_d, whose sum 2 C_d has SE 2 SE(C_d)
  // (the same Jacobian direction; s^2 over m - 1 instead of m - 2 degrees
  // of freedom, and the solution's last digits: within 1 %)
  CaseConfig one = c;
  one.members[1].group = "a";
  const Model one_model = BuildModel(one);
  std::vector<FitRecord> one_records = {{"surge decay", &one_model, {ch}}};
  std::vector<FitParameter> one_param(1);
  one_param[0] = {"cd.a", FitParameterKind::kDrag, "a"};
  one_param[0].start = 0.5;
  const FitResult r1 = Fit(one_records, one_param, FitOptions());
  EXPECT_EQ(r1.rank, 1);
  EXPECT_NEAR(sum.value, 2.0 * r1.value[0], 1e-4);
  EXPECT_NEAR(sum.std_error, 2.0 * r1.std_error[0], 0.01 * sum.std_error);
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
  CaseConfig truth = HeaveDecayTruth();
  truth.simulation.duration = 20.0;
  truth.simulation.output_step = 0.1;
  const Model true_model = BuildModel(truth);
  const Model model = BuildModel(WithoutExtraDamping(truth));
  const std::vector<FitParameter> params = HeaveDampingParameters();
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


// Noise per channel (issue 13): the heave decay recorded as heave with
// noise of 1 % of its std and as heave velocity with 30 % of its. Weighted
// by the signal (1 / std of each channel) and with s^2 pooled over both,
// the noisy velocity sets both channels' error bars; weighted by noise
// estimated from the residuals, each channel's estimate comes back within
// 15 % of the noise put in (401 samples: the estimate's own spread is
// 1 / sqrt(2 n) = 3.5 %, so 15 % is 4 of it, over 80 estimates; the
// largest miss when written was 10.2 %), the standard errors are
// several times smaller, and the 95 % intervals still cover the truth: at
// least 36 of 40 seeds for each parameter (Binomial(40, 0.95): P(X <= 35)
// = 0.014; intervals too narrow by a factor of 2 would pass with
// probability below 1e-6).
TEST(Fit, NoiseWeightsEstimatedPerChannel) {
  CaseConfig truth = HeaveDecayTruth();
  truth.simulation.duration = 20.0;
  truth.simulation.output_step = 0.05;
  const Model true_model = BuildModel(truth);
  const Model model = BuildModel(WithoutExtraDamping(truth));
  const std::vector<FitParameter> params = HeaveDampingParameters();
  const double expected[2] = {3e4, 4e5};
  const int seeds = 40;
  int covered[2] = {0, 0};
  double se_noise[2] = {0, 0}, se_signal[2] = {0, 0};
  for (int seed = 0; seed < seeds; ++seed) {
    RecordChannel heave = Synthesise(true_model, {"heave"}, 0.01, 300 + seed);
    RecordChannel vel = Synthesise(true_model, {"heave_vel"}, 0.3, 700 + seed);
    // the true noise std of each: the fraction of the noise-free std
    double truth_std[2];
    {
      const RecordChannel clean[2] = {
          Synthesise(true_model, {"heave"}, 0.0, 1),
          Synthesise(true_model, {"heave_vel"}, 0.0, 1)};
      for (int c = 0; c < 2; ++c) {
        double mean = 0.0, var = 0.0;
        for (double v : clean[c].value) mean += v / clean[c].value.size();
        for (double v : clean[c].value) {
          var += (v - mean) * (v - mean) / clean[c].value.size();
        }
        truth_std[c] = (c == 0 ? 0.01 : 0.3) * std::sqrt(var);
      }
    }
    for (RecordChannel* ch : {&heave, &vel}) {
      double mean = 0.0, var = 0.0;
      for (double v : ch->value) mean += v / ch->value.size();
      for (double v : ch->value) var += (v - mean) * (v - mean) / ch->value.size();
      ch->weight = 1.0 / std::sqrt(var);
    }
    std::vector<FitRecord> records = {{"decay", &model, {heave, vel}}};
    const FitResult by_signal = Fit(records, params, FitOptions());
    for (RecordChannel& ch : records[0].channels) ch.estimate_noise = true;
    const FitResult by_noise = Fit(records, params, FitOptions());
    EXPECT_TRUE(by_noise.noise_converged);
    EXPECT_GE(by_noise.noise_passes, 2);
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(by_noise.noise_std[0][c], truth_std[c], 0.15 * truth_std[c])
          << "channel " << c << ", seed " << seed;
      EXPECT_NEAR(by_noise.weights[0][c], 1.0 / by_noise.noise_std[0][c],
                  0.03 / by_noise.noise_std[0][c]);
    }
    EXPECT_NEAR(by_noise.residual_variance, 1.0, 0.05);
    for (int i = 0; i < 2; ++i) {
      covered[i] += std::abs(by_noise.value[i] - expected[i]) <=
                    1.96 * by_noise.std_error[i];
      se_noise[i] += by_noise.std_error[i] / seeds;
      se_signal[i] += by_signal.std_error[i] / seeds;
    }
  }
  std::printf("noise weights: coverage %d, %d of %d; mean SE %.3g, %.3g "
              "(signal weights %.3g, %.3g)\n", covered[0], covered[1], seeds,
              se_noise[0], se_noise[1], se_signal[0], se_signal[1]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(covered[i], 36);
    EXPECT_LT(2.0 * se_noise[i], se_signal[i]);
  }
}

// Intervals that survive correlated noise (issue 13): the heave decay with
// AR(1) noise (neighbouring samples correlated by 0.8, 5 % of the std),
// 40 seeds. The classical intervals, which assume independent residuals,
// are too narrow (22 and 25 of 40 when written); the robust (prewhitened
// HAC) ones must cover the truth in at least 36 of 40 draws (90 %, the
// issue's lower limit) for each parameter (40 and 38 when written).
// Measured over 300 seeds the robust coverage is 96.0 % and 94.3 %
// (classical 55 %): a method at 94.3 % falls below 36 of 40 with
// probability 7.6 % (Binomial(40, 0.943)); the seeds here are fixed, so
// the test is deterministic, and a change to the estimator that moves it
// that far is worth a look. The upper limit (99 %) cannot be tested on 40
// draws (40 of 40 is expected 10-20 % of the time at 94-96 %); the 300-draw
// rates are within 90-99 %.
TEST(Fit, RobustIntervalsCoverWithCorrelatedNoise) {
  CaseConfig truth = HeaveDecayTruth();
  truth.simulation.duration = 40.0;
  truth.simulation.output_step = 0.1;
  const Model true_model = BuildModel(truth);
  const Model model = BuildModel(WithoutExtraDamping(truth));
  const std::vector<FitParameter> params = HeaveDampingParameters();
  const double expected[2] = {3e4, 4e5};
  const int seeds = 40;
  int robust[2] = {0, 0}, classical[2] = {0, 0};
  for (int seed = 0; seed < seeds; ++seed) {
    const RecordChannel record =
        Synthesise(true_model, {"heave"}, 0.05, 500 + seed, 0.8);
    std::vector<FitRecord> records = {{"decay", &model, {record}}};
    const FitResult r = Fit(records, params, FitOptions());
    for (int i = 0; i < 2; ++i) {
      const double miss = std::abs(r.value[i] - expected[i]);
      robust[i] += miss <= 1.96 * r.std_error_robust[i];
      classical[i] += miss <= 1.96 * r.std_error[i];
    }
  }
  std::printf("AR(1) noise: robust coverage %d, %d; classical %d, %d of %d\n",
              robust[0], robust[1], classical[0], classical[1], seeds);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(robust[i], 36);
    EXPECT_LE(classical[i], 30);
  }
}

// The frame of the recovery test: two surface-piercing columns (group
// "columns", D = 2 m, draft 8 m, 16 m apart along x) and a submerged brace
// along y (group "braces", D = 2 m, 16 m long, at z = -6 m), neutrally
// buoyant, held by springs in surge, heave and pitch. With the stiff surge
// spring (natural period about 3 s) the frame stands in for a model on force
// gauges: its surge is nearly the wave force over k, in which the columns'
// inertia (1 + C_a) and the drag (at KC ~ 6 in the 4 m, 9 s wave) appear
// in quadrature; the heave sees the brace's drag (vertical flow across it)
// but not the columns'.
CaseConfig RecoveryFrame() {
  CaseConfig c = testing::VerticalCylinderCase(2.0, -8.0, 4.0, 100.0, 24);
  c.members[0].name = "leg_a";
  c.members[0].group = "columns";
  c.members[0].end_a.x() = c.members[0].end_b.x() = -8.0;
  c.members[0].end_loads = {true, false};
  MemberConfig leg_b = c.members[0];
  leg_b.name = "leg_b";
  leg_b.end_a.x() = leg_b.end_b.x() = 8.0;
  c.members.push_back(leg_b);
  MemberConfig brace;
  brace.name = "brace";
  brace.group = "braces";
  brace.end_a = Eigen::Vector3d(0.0, -8.0, -6.0);
  brace.end_b = Eigen::Vector3d(0.0, 8.0, -6.0);
  brace.diameter = 2.0;
  brace.elements = 16;
  c.members.push_back(brace);
  for (MemberConfig& m : c.members) {
    m.cd = {1.0, 1.0};
    m.ca = {1.0, 1.0};
  }
  c.platform.mass = kRho * 0.25 * kPi * 4.0 * (2.0 * 8.0 + 16.0);
  c.platform.cog = Eigen::Vector3d(0.0, 0.0, -5.0);
  c.platform.radii_of_gyration = Eigen::Vector3d(6.0, 6.0, 6.0);
  c.restoring.stiffness(0, 0) = 9e5;  // surge
  c.restoring.stiffness(2, 2) = 8e5;  // heave (on top of the waterplane's)
  c.restoring.stiffness(4, 4) = 1e8;  // pitch
  c.waves.type = WaveType::kRegular;
  c.waves.height = 4.0;
  c.waves.period = 9.0;
  c.simulation.duration = 40.0;
  c.simulation.ramp_time = 10.0;
  c.simulation.time_step = 0.05;
  c.simulation.output_step = 0.2;
  return c;
}

// Residual diagnostics against a wrong model (issue 13): the frame's surge
// recorded with Wheeler stretching (the truth, C_d 1.0) plus white noise of
// 5 % of its std, fitted for the columns' C_d by a model without stretching
// (members wetted to z = 0 only). The fit absorbs part of the missing
// splash-zone load into C_d (1.02 when written) and leaves structure at the
// wave frequency and its harmonics: the Ljung-Box p of the residuals falls
// below the 1 % the fit job warns at (4e-5 when written). The correct model
// (Wheeler) fitted to 20 noise seeds trips it at most twice: each seed
// trips it with probability 0.01 (Binomial(20, 0.01): P(X >= 3) = 1e-3),
// and the rate measured is printed.
TEST(Fit, ResidualDiagnosticsFlagAStretchingMismatch) {
  CaseConfig truth = RecoveryFrame();
  truth.waves.stretching = Stretching::kWheeler;
  CaseConfig wrong = truth;
  wrong.waves.stretching = Stretching::kNone;
  const Model true_model = BuildModel(truth);
  const Model wrong_model = BuildModel(wrong);
  std::vector<FitParameter> params(1);
  params[0] = {"cd.columns", FitParameterKind::kDrag, "columns"};
  auto whiteness = [&](const Model& model, const RecordChannel& record,
                       double start) {
    params[0].start = start;
    std::vector<FitRecord> records = {{"frame", &model, {record}}};
    const FitResult r = Fit(records, params, FitOptions());
    Parameters<double> p = Parameters<double>::FromModel(model);
    ApplyFitParameters(model, params, r.value, 0, &p);
    std::vector<std::vector<double>> sim;
    SimulateChannels(model, p, {record}, &sim);
    std::vector<double> e(record.value.size());
    for (size_t i = 0; i < e.size(); ++i) e[i] = sim[0][i] - record.value[i];
    return std::make_pair(r.value[0], signal::WhitenessOf(e));
  };
  const RecordChannel first = Synthesise(true_model, {"surge"}, 0.05, 900);
  const auto [cd_wrong, w_wrong] = whiteness(wrong_model, first, 0.7);
  std::printf("without stretching: C_d %.3f, lag-1 %.2f, Ljung-Box p %.2g\n",
              cd_wrong, w_wrong.lag1_autocorrelation, w_wrong.p_value);
  EXPECT_LT(w_wrong.p_value, 0.01);
  // (started at the truth: where it starts moves no minimum, and it saves
  // iterations)
  int alarms = 0;
  const int seeds = 20;
  for (int seed = 0; seed < seeds; ++seed) {
    const RecordChannel record =
        Synthesise(true_model, {"surge"}, 0.05, 900 + seed);
    const auto [cd, w] = whiteness(true_model, record, 1.0);
    EXPECT_NEAR(cd, 1.0, 0.05);
    alarms += w.p_value < 0.01;
  }
  std::printf("Wheeler (the truth): %d false alarms in %d seeds\n", alarms,
              seeds);
  EXPECT_LE(alarms, 2);
}

// Profile-likelihood intervals (issue 13) against known answers. (1) The
// heave decay's B_lin and B_quad: the cost is close to quadratic in them
// over their intervals, so the profile interval must equal value +- 1.96
// SE within 10 % of its half-width on each side (the refinement stops
// within |D - 3.84| < 0.05, 0.7 % in t; the rest is the cost's curvature).
// (2) The same decay made without linear damping (truth B_lin = 0) and
// fitted with B_lin >= 0: the lower end is the bound itself, flagged, and
// the upper end finite and above the estimate.
TEST(Fit, ProfileIntervalsMatchWaldWhereQuadraticAndRespectBounds) {
  CaseConfig truth = HeaveDecayTruth();
  truth.simulation.duration = 20.0;
  const Model true_model = BuildModel(truth);
  const Model model = BuildModel(WithoutExtraDamping(truth));
  const RecordChannel record = Synthesise(true_model, {"heave"}, 0.05, 41);
  std::vector<FitRecord> records = {{"decay", &model, {record}}};
  const std::vector<FitParameter> params = HeaveDampingParameters();
  const FitResult fit = Fit(records, params, FitOptions());
  for (int i = 0; i < 2; ++i) {
    const ProfileInterval p =
        ProfileParameter(records, params, fit, i, FitOptions());
    const double half = 1.96 * fit.std_error[i];
    std::printf("%s: %.6g, Wald [%.6g, %.6g], profile [%.6g, %.6g] (%zu "
                "points)\n", params[i].name.c_str(), fit.value[i],
                fit.value[i] - half, fit.value[i] + half, p.lower, p.upper,
                p.points.size());
    EXPECT_NEAR(p.lower, fit.value[i] - half, 0.1 * half);
    EXPECT_NEAR(p.upper, fit.value[i] + half, 0.1 * half);
    EXPECT_FALSE(p.lower_at_bound || p.upper_at_bound);
    EXPECT_GT(p.least, -1e-3);  // the fit was at its minimum
  }

  CaseConfig no_linear = truth;
  no_linear.restoring.linear_damping.setZero();
  const Model no_linear_model = BuildModel(no_linear);
  std::vector<FitRecord> records0 = {
      {"decay", &model, {Synthesise(no_linear_model, {"heave"}, 0.05, 42)}}};
  std::vector<FitParameter> bounded = params;
  bounded[0].lower = 0.0;
  const FitResult fit0 = Fit(records0, bounded, FitOptions());
  const ProfileInterval p0 =
      ProfileParameter(records0, bounded, fit0, 0, FitOptions());
  std::printf("B_lin with truth 0: %.4g, profile [%.4g, %.4g]%s\n",
              fit0.value[0], p0.lower, p0.upper,
              p0.lower_at_bound ? " (lower at its bound)" : "");
  EXPECT_TRUE(p0.lower_at_bound);
  EXPECT_EQ(p0.lower, 0.0);
  EXPECT_FALSE(p0.upper_at_bound);
  EXPECT_TRUE(std::isfinite(p0.upper));
  EXPECT_GT(p0.upper, fit0.value[0]);
}

// Multi-start against a problem with known local minima: the record's
// time shift in a regular wave. The cylinder's heave in an 8 s wave is
// periodic once the ramp has passed, so a shift of one period fits the
// record nearly as well as the true shift 0, and a solver started near
// +-8 s stays there. Six starts over [-10, 10] s (the first at 7 s, near
// the wrong minimum): the distinct minima include the true one, at 0 within
// 0.02 s (5 % noise on 200 samples: its standard error is about 3 ms), and
// one a period away, within 0.3 s of +-8 s (the heave's phase is not quite
// periodic at the window's start); the true one has the lowest cost, is the
// result, and the warnings say that the start values led elsewhere and how
// many minima there are.
TEST(Fit, MultiStartFindsTheLowestOfSeveralMinima) {
  CaseConfig c = FloatingCylinder();
  c.waves.type = WaveType::kRegular;
  c.waves.height = 2.0;
  c.waves.period = 8.0;
  c.simulation.ramp_time = 8.0;
  c.simulation.duration = 50.0;
  const Model model = BuildModel(c);
  RecordChannel ch = Synthesise(model, {"heave"}, 0.05, 11);
  // the window 15-35 s, so that shifts of +-10 s stay inside the run
  RecordChannel windowed = ch;
  windowed.time.clear();
  windowed.value.clear();
  for (size_t i = 0; i < ch.time.size(); ++i) {
    if (ch.time[i] >= 15.0 && ch.time[i] < 35.0) {
      windowed.time.push_back(ch.time[i]);
      windowed.value.push_back(ch.value[i]);
    }
  }
  std::vector<FitRecord> records = {{"waves", &model, {windowed}}};
  std::vector<FitParameter> params(1);
  params[0] = {"time_shift", FitParameterKind::kTimeShift};
  params[0].start = 7.0;
  params[0].lower = -10.0;
  params[0].upper = 10.0;
  params[0].scale = 1.0;
  // one start: stuck a period away
  const FitResult single = Fit(records, params, FitOptions());
  EXPECT_NEAR(std::abs(single.value[0]), 8.0, 0.3);
  EXPECT_TRUE(single.start_runs.empty());
  FitOptions o;
  o.starts = 6;
  const FitResult r = Fit(records, params, o);
  for (const FitResult::Minimum& mm : r.minima) {
    std::printf("minimum: shift %.4f s, cost %.4g, %d starts\n", mm.value[0],
                mm.cost, mm.runs);
  }
  std::printf("single start: %.4f s; multi-start: %.4f +- %.2g s\n",
              single.value[0], r.value[0], r.std_error[0]);
  ASSERT_EQ(r.start_runs.size(), 6u);
  ASSERT_GE(r.minima.size(), 2u);
  EXPECT_NEAR(r.value[0], 0.0, 0.02);
  EXPECT_NEAR(r.minima[0].value[0], 0.0, 0.02);
  EXPECT_LT(r.minima[0].cost, r.minima[1].cost);
  bool period_away = false;
  for (const FitResult::Minimum& mm : r.minima) {
    period_away |= std::abs(std::abs(mm.value[0]) - 8.0) < 0.3;
  }
  EXPECT_TRUE(period_away);
  int counted = 0;
  for (const FitResult::Minimum& mm : r.minima) counted += mm.runs;
  EXPECT_EQ(counted, 6);
  EXPECT_EQ(r.start_runs[0].start[0], 7.0);
  EXPECT_EQ(r.start[0], 7.0);
  // the Latin hypercube: one start in each fifth of [-10, 10]
  std::vector<int> fifth(5, 0);
  for (size_t k = 1; k < r.start_runs.size(); ++k) {
    ++fifth[static_cast<int>((r.start_runs[k].start[0] + 10.0) / 4.0)];
  }
  EXPECT_EQ(fifth, std::vector<int>(5, 1));
  bool said_start = false, said_minima = false;
  for (const std::string& w : r.warnings) {
    said_start |= w.find("start values led to a higher minimum") != std::string::npos;
    said_minima |= w.find("distinct minima") != std::string::npos;
  }
  EXPECT_TRUE(said_start) << ::testing::PrintToString(r.warnings);
  EXPECT_TRUE(said_minima) << ::testing::PrintToString(r.warnings);
}

// Threads change nothing (issue 16): a fit of four decay records on one
// thread and on three (more than this machine's two cores, so that the
// records' order of completion varies) gives the same numbers to the last
// bit: values, costs, the iteration history and standard errors; and a
// multi-start fit's starts run side by side give a serial multi-start's
// runs and result. Exact equality is the claim: the records are evaluated
// in parallel before the solver reads them, one thread summing in order.
TEST(Fit, ThreadsGiveASerialFitToTheLastBit) {
  CaseConfig truth = HeaveDecayTruth();
  std::vector<Model> models;
  std::vector<RecordChannel> channels;
  for (int k = 0; k < 4; ++k) {
    truth.simulation.initial_displacement(2) = 0.5 + 0.25 * k;
    truth.simulation.duration = 20.0;
    const Model m = BuildModel(truth);
    channels.push_back(Synthesise(m, {"heave"}, 0.05, 20 + k));
    CaseConfig start = WithoutExtraDamping(truth);
    models.push_back(BuildModel(start));
  }
  std::vector<FitRecord> records;
  for (int k = 0; k < 4; ++k) {
    records.push_back({"decay" + std::to_string(k), &models[k], {channels[k]}});
  }
  std::vector<FitParameter> params = HeaveDampingParameters();
  for (FitParameter& p : params) p.lower = 0.0;
  FitOptions serial;
  serial.threads = 1;
  FitOptions threaded = serial;
  threaded.threads = 3;
  const FitResult a = Fit(records, params, serial);
  const FitResult b = Fit(records, params, threaded);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.std_error, b.std_error);
  EXPECT_EQ(a.final_cost, b.final_cost);
  EXPECT_EQ(a.initial_cost, b.initial_cost);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].cost, b.history[i].cost) << i;
    EXPECT_EQ(a.history[i].gradient_max_norm, b.history[i].gradient_max_norm)
        << i;
  }
  EXPECT_LT(std::abs(a.value[0] - 3e4), 0.1 * 3e4) << a.value[0];
  EXPECT_GT(a.iterations, 1);

  // four starts on one record, one at a time and side by side
  std::vector<FitRecord> one = {records[3]};
  serial.starts = threaded.starts = 4;
  for (FitParameter& p : params) p.upper = 3.0 * p.start;
  const FitResult s = Fit(one, params, serial);
  const FitResult t = Fit(one, params, threaded);
  ASSERT_EQ(s.start_runs.size(), 4u);
  ASSERT_EQ(t.start_runs.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s.start_runs[k].start, t.start_runs[k].start) << k;
    EXPECT_EQ(s.start_runs[k].value, t.start_runs[k].value) << k;
    EXPECT_EQ(s.start_runs[k].cost, t.start_runs[k].cost) << k;
    EXPECT_EQ(s.start_runs[k].minimum, t.start_runs[k].minimum) << k;
  }
  EXPECT_EQ(s.value, t.value);
  EXPECT_EQ(s.final_cost, t.final_cost);
  EXPECT_EQ(s.minima.size(), t.minima.size());
}

TEST(Fit, RecoversEveryKindWithinFivePercentAndThreeStandardErrors) {
  // Recovery with every kind the issue names: C_d of two groups, C_a of
  // one, the current speed, a quadratic damping entry and tau_max. Four
  // synthetic records, as a test campaign would run them, 5 % noise (of each
  // channel's std), every parameter started 50 % off:
  //  A: the frame in the regular wave with current (surge, heave, pitch):
  //     the current speed through the mean offset and the drag on U + u;
  //  B: the same wave without current, which separates the drag
  //     coefficients from the current speed (in A they act together);
  //  C: a surge free decay of the frame from 3 m on a soft spring (period
  //     about 20 s), in still water: the quadratic surge damping, beside the
  //     members' drag that A and B fix;
  //  D (potential method): a heave free decay of a vertical cylinder with
  //     the WAMIT hemisphere's radiation (radius 1 m): tau_max of its kernel
  //     (1 s, where the kernel is still large, so the decay depends on it).
  // The design was checked before the fit by its predicted standard errors
  // (0.05 sqrt(diag((J^T J)^-1)) at the truth): 0.3-1 % for every
  // parameter. Measured: every estimate within 1 % of the truth and 2
  // standard errors of it. The 5 % bound is therefore met with a margin of
  // at least 5 predicted standard errors, and 3 SE tests that the errors
  // are honest.
  const double truth[6] = {1.0, 1.4, 0.8, 1.2, 5e4, 1.0};
  CaseConfig a = RecoveryFrame();
  a.current.speed = 0.8;  // the case's value; the truth is 1.2
  CaseConfig no_current = RecoveryFrame();
  CaseConfig decay = RecoveryFrame();
  decay.waves.type = WaveType::kNone;
  decay.restoring.stiffness(0, 0) = 2e4;
  decay.simulation.duration = 60.0;
  decay.simulation.ramp_time = 0.0;
  decay.simulation.initial_displacement(0) = 3.0;
  CaseConfig d;
  d.source_file = "hemisphere";
  d.method = Method::kPotential;
  d.environment.water_depth = 50.0;
  d.platform.mass = kRho * 2.0 / 3.0 * kPi;  // the hemisphere's mass
  d.platform.cog = Eigen::Vector3d(0.0, 0.0, -0.2);
  d.platform.radii_of_gyration = Eigen::Vector3d(0.5, 0.5, 0.5);
  MemberConfig hull;
  hull.name = "hull";
  hull.group = "hull";
  hull.end_a = Eigen::Vector3d(0.0, 0.0, -2.0 / 3.0);  // same volume
  hull.end_b = Eigen::Vector3d(0.0, 0.0, 1.0);
  hull.diameter = 2.0;
  hull.cd = {0.0, 0.0};
  hull.elements = 10;
  hull.end_loads = {true, false};
  d.members.push_back(hull);
  d.potential.database =
      testing::SourcePath("data/hemisphere_r1_wamit/sphere");
  d.potential.tau_max = 1.5;
  d.potential.kernel_extent = 5.0;
  d.simulation.duration = 12.0;
  d.simulation.time_step = 0.01;
  d.simulation.output_step = 0.05;
  d.simulation.initial_displacement(2) = 0.2;

  std::vector<FitParameter> params(6);
  params[0] = {"cd.columns", FitParameterKind::kDrag, "columns"};
  params[0].records = {0, 1, 2};
  params[1] = {"cd.braces", FitParameterKind::kDrag, "braces"};
  params[1].records = {0, 1, 2};
  params[2] = {"ca.columns", FitParameterKind::kAddedMass, "columns"};
  params[2].records = {0, 1, 2};
  params[3] = {"current_speed", FitParameterKind::kCurrentSpeed};
  params[3].records = {0};
  params[4] = {"quadratic_damping.surge", FitParameterKind::kQuadraticDamping};
  params[4].records = {0, 1, 2};
  params[5] = {"tau_max", FitParameterKind::kTauMax};
  params[5].records = {3};
  params[5].lower = 0.3;
  params[5].upper = 5.0;
  const double off[6] = {1.5, 0.5, 1.5, 0.5, 1.5, 1.5};
  for (int i = 0; i < 6; ++i) {
    params[i].start = truth[i] * off[i];
    if (i < 5) params[i].lower = 0.0;
  }

  const Model model_a = BuildModel(a);
  const Model model_b = BuildModel(no_current);
  const Model model_c = BuildModel(decay);
  const Model model_d = BuildModel(d);
  std::vector<FitRecord> records(4);
  records[0] = {"regular, current", &model_a, {}};
  records[1] = {"regular, no current", &model_b, {}};
  records[2] = {"surge decay", &model_c, {}};
  records[3] = {"heave decay", &model_d, {}};
  const std::vector<double> values(truth, truth + 6);
  const std::vector<std::vector<QuantitySpec>> quantities = {
      {{"surge"}, {"heave"}, {"pitch"}},
      {{"surge"}, {"heave"}, {"pitch"}},
      {{"surge"}},
      {{"heave"}}};
  for (int r = 0; r < 4; ++r) {
    const Model& m = *records[r].model;
    Parameters<double> p = Parameters<double>::FromModel(m);
    ApplyFitParameters(m, params, values, r, &p);
    std::vector<RecordChannel> chans;
    for (const QuantitySpec& q : quantities[r]) {
      RecordChannel ch;
      ch.quantity = q;
      for (int i = 0; i <= m.n_steps; i += m.output_every) {
        ch.time.push_back(i * m.time_step);
      }
      chans.push_back(ch);
    }
    std::vector<std::vector<double>> sim;
    SimulateChannels(m, p, chans, &sim);
    std::mt19937 gen(21 + r);
    for (size_t c = 0; c < chans.size(); ++c) {
      double mean = 0.0, var = 0.0;
      for (double v : sim[c]) mean += v / sim[c].size();
      for (double v : sim[c]) var += (v - mean) * (v - mean) / sim[c].size();
      std::normal_distribution<double> noise(0.0, 0.05 * std::sqrt(var));
      chans[c].value = sim[c];
      for (double& v : chans[c].value) v += noise(gen);
      chans[c].weight = 1.0 / std::sqrt(var);
    }
    records[r].channels = chans;
  }
  const FitResult r = Fit(records, params, FitOptions());
  for (int i = 0; i < 6; ++i) {
    std::printf("%-24s true %-8g start %-8g fitted %.5g +- %.3g (%+.2f %%)\n",
                r.names[i].c_str(), truth[i], params[i].start, r.value[i],
                r.std_error[i], 100.0 * (r.value[i] / truth[i] - 1.0));
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT(std::abs(r.value[i] - truth[i]), 0.05 * truth[i]) << r.names[i];
    EXPECT_LT(std::abs(r.value[i] - truth[i]), 3.0 * r.std_error[i])
        << r.names[i];
  }
}

TEST(Fit, HuberLossResistsSpikes) {
  // The heave decay record with 8 spikes of +1 m (a probe glitch): with
  // the Huber loss applied residual by residual (scale 2 in weighted units,
  // i.e. twice the channel's std) the damping estimates stay within 5 % of
  // the truth, while plain least squares is pulled away by more than that
  // in at least one of them. Same record, same start.
  const CaseConfig truth = HeaveDecayTruth();
  const Model true_model = BuildModel(truth);
  RecordChannel record = Synthesise(true_model, {"heave"}, 0.02, 5);
  for (int k = 0; k < 8; ++k) record.value[40 + 37 * k] += 1.0;
  double mean = 0.0, var = 0.0;
  for (double v : record.value) mean += v / record.value.size();
  for (double v : record.value) var += (v - mean) * (v - mean) / record.value.size();
  record.weight = 1.0 / std::sqrt(var);
  const Model model = BuildModel(WithoutExtraDamping(truth));
  std::vector<FitRecord> records = {{"decay", &model, {record}}};
  const std::vector<FitParameter> params = HeaveDampingParameters();
  const double expected[2] = {3e4, 4e5};
  FitOptions plain, huber;
  huber.loss = "huber";
  huber.loss_scale = 2.0;
  const FitResult rp = Fit(records, params, plain);
  const FitResult rh = Fit(records, params, huber);
  double worst_plain = 0.0, worst_huber = 0.0;
  for (int i = 0; i < 2; ++i) {
    worst_plain = std::max(worst_plain,
                           std::abs(rp.value[i] / expected[i] - 1.0));
    worst_huber = std::max(worst_huber,
                           std::abs(rh.value[i] / expected[i] - 1.0));
  }
  std::printf("spiky decay: worst relative error %.3f plain, %.3f huber\n",
              worst_plain, worst_huber);
  EXPECT_LT(worst_huber, 0.05);
  EXPECT_GT(worst_plain, 0.05);
  EXPECT_GT(worst_plain, worst_huber);
}

}  // namespace
}  // namespace hydrofit
