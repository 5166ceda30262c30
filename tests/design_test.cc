// hydrofit design: the information of AR(1) noise against its closed form,
// and the predicted standard errors against those of fits to records made
// as planned.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <gtest/gtest.h>
#include <unistd.h>

#include "hydrofit/design_job.h"
#include "hydrofit/report.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::RunCli;

// J^T Sigma J with AR(1) Sigma against closed forms. About a regressor
// sin(w t) of many periods it is J^T J times the AR(1) spectrum's value at
// w over its variance, (1 - rho^2) / (1 - 2 rho cos w + rho^2): more at
// low frequencies, where neighbouring errors repeat, less near Nyquist.
// 4000 samples: the ends' share is below 5e-3 even at rho 0.8 and the
// lowest w. Segments do not correlate with each other.
TEST(Design, Ar1CorrelatedGramMatchesItsClosedForm) {
  const int n = 4000;
  for (double w : {0.05, 0.45, 1.5, 3.0}) {
    Eigen::MatrixXd j(n, 1);
    for (int t = 0; t < n; ++t) j(t, 0) = std::sin(w * t);
    const double white = design_internal::Gram(j)(0, 0);
    for (double rho : {0.5, 0.8}) {
      const double ar = design_internal::CorrelatedGram(j, {{0, n}}, rho)(0, 0);
      const double expected =
          (1.0 - rho * rho) / (1.0 - 2.0 * rho * std::cos(w) + rho * rho);
      EXPECT_NEAR(ar / white, expected, 5e-3 * expected)
          << "w " << w << ", rho " << rho;
    }
  }
  Eigen::MatrixXd j(200, 2);
  for (int t = 0; t < 100; ++t) {
    j(t, 0) = j(t + 100, 0) = std::sin(0.3 * t);
    j(t, 1) = j(t + 100, 1) = 1.0;
  }
  const Eigen::MatrixXd one =
      design_internal::CorrelatedGram(j.topRows(100), {{0, 100}}, 0.8);
  const Eigen::MatrixXd two =
      design_internal::CorrelatedGram(j, {{0, 100}, {100, 100}}, 0.8);
  EXPECT_LT((two - 2.0 * one).cwiseAbs().maxCoeff(), 1e-12 * one.norm());
  // rho 0: J^T J itself
  EXPECT_LT((design_internal::CorrelatedGram(j, {{0, 200}}, 0.0) -
             design_internal::Gram(j))
                .cwiseAbs()
                .maxCoeff(),
            1e-12 * one.norm());
}

// The prediction against Monte Carlo: least squares of y = a + b x_t + c
// x_t^2 (x_t a slow sine, so the columns are smooth and correlated, as
// responses are) with AR(1) noise, rho 0.8, 300 samples, 2000 draws. The
// predicted standard errors A^-1 B A^-1 must match the spread of the
// estimates within 8 % (the spread of a standard deviation over 2000 draws
// is 1.6 %); the white-noise formula A^-1 is far below it.
TEST(Design, PredictedCovarianceMatchesLeastSquaresUnderAr1Noise) {
  const int n = 300, draws = 2000;
  const double rho = 0.8;
  Eigen::MatrixXd j(n, 3);
  for (int t = 0; t < n; ++t) {
    const double x = std::sin(2.0 * M_PI * t / 120.0);
    j(t, 0) = 1.0;
    j(t, 1) = x;
    j(t, 2) = x * x;
  }
  const DesignPrediction p = design_internal::Predict(
      design_internal::Gram(j), design_internal::CorrelatedGram(j, {{0, n}}, rho),
      {1.0, 1.0, 1.0});
  const DesignPrediction white = design_internal::Predict(
      design_internal::Gram(j), design_internal::Gram(j), {1.0, 1.0, 1.0});
  ASSERT_EQ(p.rank, 3);
  const Eigen::MatrixXd solve = (j.transpose() * j).inverse() * j.transpose();
  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(3), sum2 = Eigen::VectorXd::Zero(3);
  for (int d = 0; d < draws; ++d) {
    Eigen::VectorXd e(n);
    double prev = normal(gen);
    for (int t = 0; t < n; ++t) {
      prev = t == 0 ? prev : rho * prev + std::sqrt(1.0 - rho * rho) * normal(gen);
      e(t) = prev;
    }
    const Eigen::VectorXd beta = solve * e;  // the truth is 0
    sum += beta;
    sum2 += beta.cwiseProduct(beta);
  }
  for (int i = 0; i < 3; ++i) {
    const double mean = sum(i) / draws;
    const double sd = std::sqrt(sum2(i) / draws - mean * mean);
    std::printf("parameter %d: spread %.4g, predicted %.4g, white formula "
                "%.4g\n", i, sd, p.std_error[i], white.std_error[i]);
    EXPECT_NEAR(p.std_error[i], sd, 0.08 * sd);
    EXPECT_LT(white.std_error[i], 0.6 * sd);
  }
}

// The known answer: the design's predicted standard error of the
// TLP columns' C_d (the worked example's record plan: surge and pitch over
// 40-120 s, noise 5 % of each channel's std there) against the standard
// errors of fits to records made that way by hydrofit record with two
// seeds: within 20 % (the fit estimates the noise from its residuals, 161
// samples per channel: its own spread is about 6 %). A candidate in a
// longer-period wave is ranked, and a parameter the plan cannot see is
// reported.
TEST(Design, PredictedStandardErrorsMatchFitsToRecordsMadeAsPlanned) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_design_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string example =
      testing::SourcePath("data/issc_tlp/fit_example");
  {
    std::ofstream c(dir / "t10.yaml");
    c << "base: " << example << "/truth.yaml\nwaves:\n  period: 10.0\n";
  }
  auto record_entry = [&](const std::string& name, const std::string& cs,
                          const std::string& file) {
    return "  - name: " + name + "\n    case: " + cs + "\n" +
           (file.empty() ? "" : "    file: " + file + "\n") +
           "    window: [40.0, 120.0]\n    channels:\n"
           "      - column: surge\n      - column: pitch\n";
  };
  const std::string params =
      "parameters:\n  - kind: drag\n    group: columns\n    start: 1.0\n";
  {
    std::ofstream f(dir / "design.yaml");
    f << "records:\n" << record_entry("regular", example + "/truth.yaml", "")
      << params << "design:\n  noise: 0.05\n  candidates:\n"
      << record_entry("T10", (dir / "t10.yaml").string(), "");
  }
  const testing::CliResult d = RunCli("design " + (dir / "design.yaml").string() +
                                      " --out " + (dir / "d").string() +
                                      " --quiet");
  ASSERT_EQ(d.status, 0) << d.output;
  const report::JsonValue js =
      report::ParseJson(ReadFile(dir / "d" / "design.json"), "design.json");
  const double predicted =
      js.Find("parameters")->items()[0].NumberAt("predicted_std_error");
  ASSERT_GT(predicted, 0.0);
  EXPECT_EQ(js.Find("planned")->NumberAt("jacobian_rank"), 1.0);
  ASSERT_EQ(js.Find("candidates")->items().size(), 1u);
  EXPECT_GT(js.Find("candidates")->items()[0].NumberAt("log_det_gain"), 0.0);
  EXPECT_NE(ReadFile(dir / "d" / "design.csv")
                .find("rank,set,jacobian_rank,log_det_gain [-],"
                      "se_cd.columns [-]\n0,planned,1,0,"),
            std::string::npos);
  for (int seed : {1, 2}) {
    const std::string rec = (dir / ("r" + std::to_string(seed) + ".csv")).string();
    const testing::CliResult r = RunCli(
        "record " + example + "/truth.yaml --channels surge,pitch --noise 0.05 "
        "--noise-window 40,120 --seed " + std::to_string(seed) + " --out " + rec);
    ASSERT_EQ(r.status, 0) << r.output;
    {
      std::ofstream f(dir / "fit.yaml");
      f << "records:\n" << record_entry("regular", example + "/truth.yaml", rec)
        << "parameters:\n  - kind: drag\n    group: columns\n    start: 0.8\n";
    }
    const fs::path out = dir / ("fit" + std::to_string(seed));
    const testing::CliResult fit = RunCli("fit " + (dir / "fit.yaml").string() +
                                          " --out " + out.string() + " --quiet");
    ASSERT_EQ(fit.status, 0) << fit.output;
    const report::JsonValue fj =
        report::ParseJson(ReadFile(out / "fit.json"), "fit.json");
    const double se = fj.Find("parameters")->items()[0].NumberAt("std_error");
    std::printf("seed %d: fitted SE %.4g, predicted %.4g\n", seed, se, predicted);
    EXPECT_NEAR(se, predicted, 0.2 * predicted);
  }

  // a drag coefficient of the section direction that the head-sea flow
  // does not load (the other parameter sets both directions first): rank 1
  // of 2, and the parameter named as having no effect
  {
    std::ofstream f(dir / "rank.yaml");
    f << "records:\n" << record_entry("regular", example + "/truth.yaml", "")
      << params << "  - kind: drag\n    group: columns\n    direction: y\n"
      << "    start: 1.0\ndesign:\n  noise: 0.05\n";
  }
  const testing::CliResult rank = RunCli("design " + (dir / "rank.yaml").string() +
                                         " --out " + (dir / "rank").string() +
                                         " --quiet");
  EXPECT_EQ(rank.status, 0) << rank.output;
  EXPECT_NE(rank.output.find("Jacobian rank 1 of 2"), std::string::npos)
      << rank.output;
  EXPECT_NE(rank.output.find("cannot determine every parameter (Jacobian "
                             "rank 1 of 2): cd.columns.y no effect on the "
                             "planned channels"),
            std::string::npos)
      << rank.output;

  // no design section: refused, naming the file
  const testing::CliResult none = RunCli(
      "design " + example + "/fit_cd.yaml --out " + (dir / "none").string());
  EXPECT_NE(none.status, 0);
  EXPECT_NE(none.output.find("design: missing; expected a design section"),
            std::string::npos)
      << none.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hydrofit
