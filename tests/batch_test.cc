// Tests of `hydrofit batch` (include/hydrofit/batch.h, docs/batch.md): the
// batch file's plan and messages, runs equal to single simulations, threads
// equal to a serial batch to the last digit, a failed run recorded while
// the others go on, and --resume.

#include "hydrofit/batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/simulate.h"
#include "io/json.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::SourcePath;

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path p = testing::ScratchDir("batch") / name;
  std::ofstream(p) << text;
  return p;
}

std::string BatchError(const std::string& text) {
  try {
    ReadBatchConfig(Write("bad.yaml", text).string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kCase =
    "case: " + SourcePath("data/issc_tlp/bretschneider_current.yaml") + "\n";

TEST(BatchConfig, ListsRangesProductAndZip) {
  const BatchConfig c = ReadBatchConfig(
      Write("plan.yaml", kCase +
                             "vary:\n"
                             "  waves.seed: {from: 1, to: 3, step: 1}\n"
                             "  current.speed: [0, 0.5]\n"
                             "statistics: [surge.max]\n")
          .string());
  ASSERT_EQ(c.vary.size(), 2u);
  EXPECT_EQ(c.vary[0].values, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(c.vary[1].values, (std::vector<std::string>{"0", "0.5"}));
  const auto runs = BatchRuns(c);
  ASSERT_EQ(runs.size(), 6u);  // the product, the last key fastest
  EXPECT_EQ(runs[0], (std::vector<std::string>{"1", "0"}));
  EXPECT_EQ(runs[1], (std::vector<std::string>{"1", "0.5"}));
  EXPECT_EQ(runs[5], (std::vector<std::string>{"3", "0.5"}));
  EXPECT_EQ(c.timeseries_channels, std::vector<std::string>{"surge"});
  EXPECT_EQ(c.name, "plan");

  const BatchConfig z = ReadBatchConfig(
      Write("zip.yaml", kCase +
                            "combine: zip\n"
                            "vary:\n"
                            "  waves.hs: {from: 2, to: 6, count: 3}\n"
                            "  waves.tp: [8, 10, 12]\n"
                            "statistics: [surge.max]\n")
          .string());
  const auto zipped = BatchRuns(z);
  ASSERT_EQ(zipped.size(), 3u);
  EXPECT_EQ(zipped[1], (std::vector<std::string>{"4", "10"}));
}

TEST(BatchConfig, MistakesNameTheLineKeyAndExpectation) {
  const std::string f = (testing::ScratchDir("batch") / "bad.yaml").string();
  EXPECT_EQ(BatchError(kCase + "vary: {waves.seed: [1]}\nstatistcs: [a.max]\n"),
            f + ":3: unknown top-level key 'statistcs'; allowed keys: name, "
                "case, vary, combine, statistics, timeseries_channels, "
                "statistics_from; did you mean 'statistics'?");
  EXPECT_EQ(BatchError(kCase + "vary: {waves.seed: [1]}\nstatistics: [surge.median]\n"),
            f + ":3: statistics[0]: not a channel.statistic; got "
                "'surge.median', expected a channel name, '.', and one of "
                "mean, std, min, max; did you mean 'mean'?");
  EXPECT_EQ(
      BatchError(kCase +
                 "combine: zip\nvary: {waves.hs: [1, 2], waves.tp: [8]}\n"
                 "statistics: [surge.max]\n"),
      f + ":3: vary: combine zip needs lists of one length; got 2 values of "
          "waves.hs and 1 of waves.tp, expected the same number for every "
          "key");
  EXPECT_EQ(BatchError(kCase + "vary: {waves.seed: {from: 1, to: 1e9, step: "
                               "1}}\nstatistics: [surge.max]\n"),
            f + ":2: vary.waves.seed: gives 1000000000 values; expected at "
                "most 100000 (a larger step)");
  EXPECT_EQ(BatchError(kCase + "vary: {waves.seed: {from: 1, to: 3}}\n"
                               "statistics: [surge.max]\n"),
            f + ":2: vary.waves.seed: give exactly one of step or count; got "
                "a map with keys from, to, expected {from, to, step} or "
                "{from, to, count}");
  EXPECT_NE(BatchError("vary: {waves.seed: [1]}\nstatistics: [surge.max]\n")
                .find("missing required top-level key 'case'"),
            std::string::npos);
}

TEST(BatchStatistics, GumbelByMoments) {
  // a sample with mean 10 and std 2: beta = 2 sqrt(6) / pi, mu = 10 - gamma
  // beta for maxima, + for minima
  const std::vector<double> x = {8.0, 12.0, 10.0 - std::sqrt(2.0),
                                 10.0 + std::sqrt(2.0)};
  double m = 0.0, ss = 0.0;
  for (double v : x) m += v / 4.0;
  for (double v : x) ss += (v - m) * (v - m);
  const double s = std::sqrt(ss / 3.0);
  const double beta = s * std::sqrt(6.0) / 3.14159265358979323846;
  const GumbelFit max = FitGumbel(x);
  EXPECT_NEAR(max.scale, beta, 1e-12);
  EXPECT_NEAR(max.location, m - 0.5772156649 * beta, 1e-9);
  EXPECT_NEAR(FitGumbel(x, true).location, m + 0.5772156649 * beta, 1e-9);
  // the maxima of many realisations of an exponential variable: their
  // distribution tends to a Gumbel whose mode is ln(N) (unit rate), and the
  // fit of 2000 maxima of N = 1000 draws finds it within 2 % (the moment
  // estimators' spread at this sample size is about 1 %)
  std::mt19937 random(3);
  std::exponential_distribution<double> e(1.0);
  std::vector<double> maxima;
  for (int k = 0; k < 2000; ++k) {
    double top = 0.0;
    for (int i = 0; i < 1000; ++i) top = std::max(top, e(random));
    maxima.push_back(top);
  }
  const GumbelFit f = FitGumbel(maxima);
  EXPECT_NEAR(f.location, std::log(1000.0), 0.02 * std::log(1000.0));
  EXPECT_NEAR(f.scale, 1.0, 0.05);
  EXPECT_TRUE(std::isnan(FitGumbel({1.0}).location));
}

TEST(BatchStatistics, StudentQuantiles) {
  // published values of t_{0.975} (4 decimals); beyond 10 degrees of
  // freedom the expansion's error is far below the 1e-4 asked
  EXPECT_NEAR(StudentT975(1), 12.7062, 1e-4);
  EXPECT_NEAR(StudentT975(3), 3.1824, 1e-4);
  EXPECT_NEAR(StudentT975(10), 2.2281, 1e-4);
  EXPECT_NEAR(StudentT975(11), 2.2010, 1e-4);
  EXPECT_NEAR(StudentT975(15), 2.1314, 1e-4);
  EXPECT_NEAR(StudentT975(19), 2.0930, 1e-4);
  EXPECT_NEAR(StudentT975(30), 2.0423, 1e-4);
  EXPECT_NEAR(StudentT975(100), 1.9840, 1e-4);
  EXPECT_TRUE(std::isnan(StudentT975(0)));
}

// The batch's run folders, statistics and rows: run 2 (seed 2) equals a
// simulation of the case with that seed, and two threads write the same
// table as one, but for the wall times.
TEST(BatchRun, RunsEqualSimulationsAndThreadsEqualSerial) {
  const fs::path batch = Write(
      "seeds.yaml", kCase +
                        "vary: {waves.seed: [1, 2, 3]}\n"
                        "statistics: [tendon_t1_tension.max, surge.std]\n"
                        "statistics_from: ramp\n");
  BatchOptions o;
  o.progress = false;
  o.overrides.resize(1);
  std::string error;
  ASSERT_TRUE(ParseKeyOverride("simulation.duration=40", &o.overrides[0],
                               &error));
  const fs::path dir = testing::ScratchDir("batch");
  o.threads = 1;
  const BatchResult serial = RunBatch(batch.string(), (dir / "s").string(), o);
  o.threads = 2;
  const BatchResult parallel = RunBatch(batch.string(), (dir / "p").string(), o);
  ASSERT_EQ(serial.runs.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(serial.runs[i].status, "ok") << serial.runs[i].error;
    EXPECT_EQ(serial.runs[i].statistics, parallel.runs[i].statistics) << i;
  }
  EXPECT_NE(serial.runs[0].statistics[0], serial.runs[1].statistics[0]);
  // the tables without their wall-time column
  auto strip = [](const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    std::string line;
    while (std::getline(in, line)) {
      const size_t last = line.rfind(',');
      const size_t wall = line.rfind(',', last - 1);
      out += line.substr(0, wall) + "\n";
    }
    return out;
  };
  EXPECT_EQ(strip(ReadFile(serial.csv)), strip(ReadFile(parallel.csv)));
  EXPECT_TRUE(fs::exists(dir / "s" / "complete.json"));

  SimulateOptions so;
  so.progress = false;
  so.stats_from = -1.0;
  so.overrides = o.overrides;
  KeyOverride seed;
  ASSERT_TRUE(ParseKeyOverride("waves.seed=2", &seed, &error));
  so.overrides.push_back(seed);
  RunSimulate(SourcePath("data/issc_tlp/bretschneider_current.yaml"),
              (dir / "single").string(), so);
  const json::Json summary =
      json::ReadFile((dir / "single" / "summary.json").string());
  EXPECT_EQ(serial.runs[1].statistics[0],
            summary["channels"]["tendon_t1_tension"]["max"].get<double>());
  EXPECT_EQ(serial.statistic_units[0], "N");
  const json::Json js = json::ReadFile(serial.json);
  ASSERT_EQ(js["summary"].size(), 1u);  // seeds only: one group
  const json::Json& sd = js["summary"][0]["statistics"]["surge.std"];
  EXPECT_EQ(sd["runs"], 3);
  double m = 0.0;
  for (const BatchRunResult& run : serial.runs) m += run.statistics[1] / 3.0;
  EXPECT_NEAR(sd["mean"].get<double>(), m, 1e-9 * m);
  // the interval: mean +- t_{0.975, 2} s / sqrt(3)
  // (batch.json's numbers have 10 digits: their difference is good to
  // about 1e-9 of the larger)
  const double half = 4.302653 * sd["std"].get<double>() / std::sqrt(3.0);
  EXPECT_NEAR(sd["ci95_of_mean"][1].get<double>() - sd["mean"].get<double>(),
              half, 1e-8 * (m + half));
  EXPECT_TRUE(js["complete"].get<bool>());
}

// The spread is over the seeds within each combination of the other keys.
TEST(BatchRun, TheSummaryGroupsTheSeedsOfEachSeaState) {
  const fs::path batch = Write(
      "groups.yaml", kCase +
                         "vary: {waves.hs: [4, 8], waves.seed: [1, 2, 3]}\n"
                         "statistics: [surge.max]\n");
  BatchOptions o;
  o.progress = false;
  o.overrides.resize(1);
  std::string error;
  ASSERT_TRUE(ParseKeyOverride("simulation.duration=20", &o.overrides[0],
                               &error));
  const BatchResult r = RunBatch(
      batch.string(), (testing::ScratchDir("batch") / "g").string(), o);
  const json::Json js = json::ReadFile(r.json);
  ASSERT_EQ(js["summary"].size(), 2u);
  EXPECT_EQ(js["summary"][1]["values"]["waves.hs"], "8");
  EXPECT_EQ(js["summary"][1]["runs"], 3);
  const json::Json& s = js["summary"][1]["statistics"]["surge.max"];
  double mean = 0.0;
  for (int i = 3; i < 6; ++i) mean += r.runs[i].statistics[0] / 3.0;
  EXPECT_NEAR(s["mean"].get<double>(), mean, 1e-9 * std::abs(mean));
  EXPECT_TRUE(s.contains("gumbel"));  // a max over 3 seeds
  EXPECT_GT(s["mean"].get<double>(),
            js["summary"][0]["statistics"]["surge.max"]["mean"].get<double>());
}

// A run that fails (a negative wave height) is a row with its error; the
// others run; --resume keeps the finished runs and reruns a missing one.
TEST(BatchRun, AFailedRunIsRecordedAndResumeRunsTheRest) {
  const fs::path batch = Write(
      "heights.yaml", kCase +
                          "vary: {waves.hs: [2, -1, 4]}\n"
                          "statistics: [surge.max]\n");
  BatchOptions o;
  o.progress = false;
  o.threads = 2;
  o.overrides.resize(1);
  std::string error;
  ASSERT_TRUE(ParseKeyOverride("simulation.duration=30", &o.overrides[0],
                               &error));
  const fs::path dir = testing::ScratchDir("batch") / "h";
  const BatchResult r = RunBatch(batch.string(), dir.string(), o);
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(r.runs[0].status, "ok");
  EXPECT_EQ(r.runs[1].status, "failed");
  EXPECT_NE(r.runs[1].error.find("waves.hs: must be positive; got -1"),
            std::string::npos)
      << r.runs[1].error;
  EXPECT_EQ(r.runs[2].status, "ok");
  EXPECT_NE(ReadFile(r.csv).find("\n2,failed,-1,nan,"), std::string::npos)
      << ReadFile(r.csv);

  fs::remove(dir / "runs" / "0003" / "complete.json");
  o.resume = true;
  const BatchResult again = RunBatch(batch.string(), dir.string(), o);
  EXPECT_EQ(again.runs[0].status, "resumed");
  EXPECT_EQ(again.runs[1].status, "failed");  // failed runs are run again
  EXPECT_EQ(again.runs[2].status, "ok");
  EXPECT_EQ(again.runs[0].statistics, r.runs[0].statistics);
  EXPECT_EQ(again.runs[2].statistics, r.runs[2].statistics);
}

TEST(BatchCli, ExitStatusSaysWhetherARunFailed) {
  const fs::path dir = testing::ScratchDir("batch");
  const testing::CliResult ok = testing::RunCli(
      "batch " + Write("two.yaml", kCase + "vary: {waves.seed: [1, 2]}\n"
                                           "statistics: [surge.max]\n")
                     .string() +
      " --set simulation.duration=20 --out " + (dir / "cli_ok").string() +
      " --quiet");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("hydrofit batch: 2 runs, 0 failed"),
            std::string::npos)
      << ok.output;
  const testing::CliResult failed = testing::RunCli(
      "batch " + Write("fail.yaml", kCase + "vary: {waves.hs: [-1]}\n"
                                            "statistics: [surge.max]\n")
                     .string() +
      " --set simulation.duration=20 --out " + (dir / "cli_fail").string() +
      " --quiet");
  EXPECT_EQ(failed.status, 4) << failed.output;
  EXPECT_TRUE(fs::exists(dir / "cli_fail" / "batch.csv"));
}

}  // namespace
}  // namespace hydrofit
