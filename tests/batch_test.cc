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
#include "hydrofit/fit_job.h"
#include "hydrofit/simulate.h"
#include "app/root_failure.h"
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

// Options of a quiet batch whose every run lasts `duration` seconds.
BatchOptions QuietBatch(double duration) {
  BatchOptions o;
  o.progress = false;
  o.overrides.resize(1);
  std::string error;
  EXPECT_TRUE(ParseKeyOverride(
      "simulation.duration=" + json::NumberText(duration), &o.overrides[0],
      &error))
      << error;
  return o;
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
                "case, fit, vary, table, combine, statistics, "
                "timeseries_channels, statistics_from; did you mean "
                "'statistics'?");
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

// The plan's size is bounded before it is built (issue 17: every size
// derived from an input has a bound naming the key and the limit): at most
// 1000 varied keys, and 2e6 values in vary's lists and in the runs times
// their keys. Without the bounds a 200,000-column table took over 10
// minutes (the header's checks grow with the square of its columns), and
// ranges of 1000 keys could expand to 1e8 values.
TEST(BatchConfig, TheVariedKeysAndValuesAreBounded) {
  const std::string f = (testing::ScratchDir("batch") / "bad.yaml").string();
  const std::string csv = (testing::ScratchDir("batch") / "wide.csv").string();
  // wide.csv: a header of k0..k(n-1) and one row of 1s
  auto wide_table = [](int columns) {
    std::string header, row;
    for (int k = 0; k < columns; ++k) {
      header += (k ? "," : "") + ("k" + std::to_string(k));
      row += k ? ",1" : "1";
    }
    Write("wide.csv", header + "\n" + row + "\n");
  };
  wide_table(1001);
  EXPECT_EQ(BatchError(kCase + "table: wide.csv\nstatistics: [surge.max]\n"),
            csv + ":1: the header has 1001 columns; expected at most 1000 "
                  "varied keys");
  std::string vary = "vary:\n";
  for (int k = 0; k < 1001; ++k) {
    vary += "  k" + std::to_string(k) + ": [1]\n";
  }
  EXPECT_EQ(BatchError(kCase + vary + "statistics: [surge.max]\n"),
            f + ":2: vary: has 1001 keys; expected at most 1000 varied keys");
  // 21 ranges of 100,000 values: the 21st passes 2e6
  std::string ranges = "combine: zip\nvary:\n";
  for (int k = 0; k < 21; ++k) {
    ranges += "  k" + std::to_string(k) + ": {from: 0, to: 1, count: 100000}\n";
  }
  EXPECT_EQ(BatchError(kCase + ranges + "statistics: [surge.max]\n"),
            f + ":24: vary.k20: vary's lists reach 2100000 values here; "
                "expected at most 2000000 in all (fewer or coarser ranges, "
                "or several batches)");
  // a row of 50 columns with 50,000 seeds: 50,000 runs of 51 keys
  wide_table(50);
  EXPECT_EQ(BatchError(kCase + "table: wide.csv\n"
                               "vary: {waves.seed: {from: 1, to: 50000, "
                               "step: 1}}\nstatistics: [surge.max]\n"),
            f + ":3: vary: gives 50000 runs of 51 varied keys, 2550000 values; "
                "expected at most 2000000 (fewer runs or keys, or several "
                "batches)");
  // just inside the bounds: 1000 columns read
  wide_table(1000);
  const BatchConfig wide = ReadBatchConfig(
      Write("wide.yaml", kCase + "table: wide.csv\nstatistics: [surge.max]\n")
          .string());
  EXPECT_EQ(BatchKeys(wide).size(), 1000u);
  EXPECT_EQ(BatchRuns(wide).size(), 1u);
}

// A table of runs (table: FILE.csv): the header's key paths, a run per row
// (comments, blank lines, spaces and a quoted cell with commas allowed),
// every row with each of vary's combinations, the table's keys first.
TEST(BatchConfig, ATableOfRunsAloneAndWithVary) {
  Write("runs.csv",
        "# sea states\n"
        "waves.hs, waves.tp ,current.speed\n"
        "\n"
        "6.0,12.0,0.5\r\n"
        " 9.0 , 14.0 , \"0.7\"\n");
  const BatchConfig c = ReadBatchConfig(
      Write("table.yaml", kCase + "table: runs.csv\nstatistics: [surge.max]\n")
          .string());
  EXPECT_EQ(c.table_keys, (std::vector<std::string>{"waves.hs", "waves.tp",
                                                    "current.speed"}));
  EXPECT_EQ(BatchKeys(c), c.table_keys);
  const auto runs = BatchRuns(c);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1], (std::vector<std::string>{"9.0", "14.0", "0.7"}));
  EXPECT_EQ(c.table_file, (testing::ScratchDir("batch") / "runs.csv").string());

  const BatchConfig both = ReadBatchConfig(
      Write("both.yaml", kCase +
                             "table: runs.csv\nvary: {waves.seed: [1, 2, 3]}\n"
                             "statistics: [surge.max]\n")
          .string());
  const auto product = BatchRuns(both);
  ASSERT_EQ(product.size(), 6u);
  EXPECT_EQ(BatchKeys(both).back(), "waves.seed");
  EXPECT_EQ(product[0], (std::vector<std::string>{"6.0", "12.0", "0.5", "1"}));
  EXPECT_EQ(product[5], (std::vector<std::string>{"9.0", "14.0", "0.7", "3"}));

  // a quoted cell keeps its commas
  Write("list.csv", "waves.heading_deg,simulation.initial_displacement\n"
                    "0,\"[0.5, 0, 0, 0, 0, 0]\"\n");
  const BatchConfig q = ReadBatchConfig(
      Write("list.yaml", kCase + "table: list.csv\nstatistics: [surge.max]\n")
          .string());
  EXPECT_EQ(BatchRuns(q)[0][1], "[0.5, 0, 0, 0, 0, 0]");
}

// A table's mistakes name the CSV file, its line and the key.
TEST(BatchConfig, TableMistakesNameTheFileLineAndKey) {
  const std::string csv = (testing::ScratchDir("batch") / "t.csv").string();
  auto table_error = [&](const std::string& table, const std::string& extra) {
    Write("t.csv", table);
    return BatchError(kCase + "table: t.csv\n" + extra +
                      "statistics: [surge.max]\n");
  };
  EXPECT_EQ(table_error("waves.hs,waves.tp\n6,12\n9\n", ""),
            csv + ":3: the row has 1 cell; expected 2, one per key of the "
                  "header (waves.hs, waves.tp)");
  EXPECT_EQ(table_error("waves.hs,waves.tp\n6,\n", ""),
            csv + ":2: waves.tp: the cell is empty; expected a value");
  EXPECT_EQ(table_error("waves.hs,,waves.tp\n", ""),
            csv + ":1: column 2 of the header is empty; expected a key path "
                  "(waves.hs) per column");
  EXPECT_EQ(table_error("waves.hs,waves.hs\n1,2\n", ""),
            csv + ":1: the key 'waves.hs' heads two columns; expected each "
                  "key once");
  EXPECT_EQ(table_error("waves.seed\n1\n", "vary: {waves.seed: [1, 2]}\n"),
            csv + ":1: the key 'waves.seed' is a column here and in vary of " +
                (testing::ScratchDir("batch") / "bad.yaml").string() +
                "; expected it in one of them");
  EXPECT_EQ(table_error("# only a comment\n", ""),
            csv + ": no header; expected a line of key paths (waves.hs, "
                  "waves.tp) and a row of values per run");
  EXPECT_EQ(table_error("waves.hs\n", ""),
            csv + ": no rows under the header; expected a row per run");
  EXPECT_EQ(table_error("waves.hs\n\"6\n", ""),
            csv + ":2: a quoted cell does not close; got '\"6'");
  const std::string bad = (testing::ScratchDir("batch") / "bad.yaml").string();
  EXPECT_EQ(BatchError(kCase + "table: nowhere.csv\nstatistics: [surge.max]\n")
                .rfind(bad + ": table: cannot open '" +
                           (testing::ScratchDir("batch") / "nowhere.csv").string() +
                           "': ",
                       0),
            0u);
  EXPECT_NE(BatchError(kCase + "statistics: [surge.max]\n")
                .find("or a table of runs (table: runs.csv)"),
            std::string::npos);
}

// A table's run equals the case with the row's values: its statistics are
// a simulation's with those overrides, and a bad value in a row fails that
// run alone, named by the table.
TEST(BatchRun, ATableRowIsTheCaseWithItsValues) {
  Write("rows.csv", "waves.hs,waves.tp\n6,12\n-1,12\n");
  const fs::path batch = Write(
      "rows.yaml", kCase + "table: rows.csv\nstatistics: [surge.std]\n");
  BatchOptions o = QuietBatch(40);
  o.threads = 2;
  const fs::path dir = testing::ScratchDir("batch") / "rows";
  const BatchResult r = RunBatch(batch.string(), dir.string(), o);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[0].status, "ok") << r.runs[0].error;
  EXPECT_EQ(r.runs[1].status, "failed");
  EXPECT_NE(r.runs[1].error.find("waves.hs"), std::string::npos)
      << r.runs[1].error;
  EXPECT_EQ(r.failed, 1);
  SimulateOptions so;
  so.progress = false;
  so.overrides = o.overrides;
  std::string error;
  for (const char* kv : {"waves.hs=6", "waves.tp=12"}) {
    so.overrides.emplace_back();
    ASSERT_TRUE(ParseKeyOverride(kv, &so.overrides.back(), &error));
  }
  so.channel_patterns = {"surge"};
  RunSimulate(kCase.substr(6, kCase.size() - 7), (dir / "single").string(), so);
  const json::Json single =
      json::ReadFile((dir / "single" / "summary.json").string());
  EXPECT_EQ(r.runs[0].statistics[0],
            single.at("channels").at("surge").at("std").get<double>());
  const std::string csv = ReadFile(r.csv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "run [-],status [-],waves.hs [-],waves.tp [-],surge.std [m],"
            "wall_time [s],error [-]");
  const json::Json js = json::ReadFile(r.json);
  EXPECT_EQ(js.at("keys"), json::Json({"waves.hs", "waves.tp"}));
  EXPECT_EQ(js.at("table").at("rows"), 2);
}

// A batch of fits (fit: instead of case:): its statistics are fit.json's,
// a parameter's value or std_error and the fit's cost and iterations; the
// keys that only a case batch has are refused.
TEST(BatchConfig, AFitBatchAndItsStatistics) {
  const std::string fit =
      "fit: " + SourcePath("data/issc_tlp/fit_example/fit_cd.yaml") + "\n";
  const BatchConfig c = ReadBatchConfig(
      Write("fits.yaml", fit +
                             "vary: {parameters.0.start: [0.4, 1.5]}\n"
                             "statistics: [cd.columns.value, "
                             "cd.columns.std_error, fit.cost, fit.iterations]\n")
          .string());
  EXPECT_EQ(c.fit_file, SourcePath("data/issc_tlp/fit_example/fit_cd.yaml"));
  EXPECT_TRUE(c.case_file.empty());
  EXPECT_EQ(c.statistics.size(), 4u);
  EXPECT_TRUE(c.timeseries_channels.empty());
  const std::string f = (testing::ScratchDir("batch") / "bad.yaml").string();
  EXPECT_EQ(BatchError(fit + "vary: {parameters.0.start: [1]}\n"
                             "statistics: [cd.columns.max]\n"),
            f + ":3: statistics[0]: not a statistic of a fit; got "
                "'cd.columns.max', expected a parameter's name (as fit.json "
                "has it), '.', and value or std_error (cd.columns.value), or "
                "fit.cost or fit.iterations");
  EXPECT_EQ(BatchError(fit + kCase + "vary: {waves.seed: [1]}\n"
                             "statistics: [surge.max]\n"),
            f + ":1: fit: a batch runs a case or a fit file; got both case "
                "and fit, expected one of them");
  EXPECT_EQ(BatchError(fit + "vary: {parameters.0.start: [1]}\n"
                             "statistics: [cd.columns.value]\n"
                             "statistics_from: 10\n"),
            f + ":4: statistics_from: not a key of a fit batch; got "
                "statistics_from, expected it only with case: (a fit's "
                "statistics come from its fit.json)");
}

// A fit batch's run is the fit of the fit file with the run's values: two
// starts of the worked C_d fit, side by side, each equal to a fit run by
// itself with that start, and both at the same minimum.
TEST(BatchRun, AFitBatchRunIsTheFitWithItsValues) {
  const fs::path batch = Write(
      "fits.yaml",
      "fit: " + SourcePath("data/issc_tlp/fit_example/fit_cd.yaml") +
          "\nvary: {parameters.0.start: [0.4, 1.5]}\n"
          "statistics: [cd.columns.value, fit.iterations]\n");
  BatchOptions o;
  o.progress = false;
  o.threads = 2;
  const fs::path dir = testing::ScratchDir("batch") / "fits";
  const BatchResult r = RunBatch(batch.string(), dir.string(), o);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const BatchRunResult& run : r.runs) {
    ASSERT_EQ(run.status, "ok") << run.error;
    EXPECT_TRUE(fs::exists(fs::path(run.folder) / "fit.json"));
    EXPECT_TRUE(fs::exists(fs::path(run.folder) / "complete.json"));
  }
  EXPECT_EQ(r.statistic_units[0], "-");
  // the worked example's minimum, 0.99703 (fit_reference.md), from either
  // side: within 1e-6, the solver's tolerance on the cost
  EXPECT_NEAR(r.runs[0].statistics[0], 0.99703, 1e-5);
  EXPECT_NEAR(r.runs[1].statistics[0], r.runs[0].statistics[0], 1e-6);
  FitJobOptions fo;
  fo.progress = false;
  fo.threads = 1;
  fo.overrides.resize(1);
  std::string error;
  ASSERT_TRUE(ParseKeyOverride("parameters.0.start=1.5", &fo.overrides[0],
                               &error));
  const FitJobResult single = RunFitJob(
      SourcePath("data/issc_tlp/fit_example/fit_cd.yaml"),
      (dir / "single").string(), fo);
  // fit.json writes 10 digits, as the batch reads them
  EXPECT_EQ(json::NumberText(single.fit.value[0]),
            json::NumberText(r.runs[1].statistics[0]));
  EXPECT_EQ(single.fit.iterations, r.runs[1].statistics[1]);
  // --resume keeps both fits, read back from their fit.json
  o.resume = true;
  const BatchResult again = RunBatch(batch.string(), dir.string(), o);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again.runs[i].status, "resumed") << i;
    EXPECT_EQ(again.runs[i].statistics, r.runs[i].statistics) << i;
  }
  const json::Json js = json::ReadFile(r.json);
  EXPECT_TRUE(js.at("case_file").is_null());
  EXPECT_EQ(js.at("fit_file"),
            SourcePath("data/issc_tlp/fit_example/fit_cd.yaml"));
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
  // the standard error of the location: sqrt(1.16782 / n) beta
  EXPECT_NEAR(max.location_std_error, std::sqrt(1.16782 / 4.0) * beta, 1e-5);
}

// The interval of the most probable extreme covers the true mode as often
// as it says: 4000 studies of 20 maxima each drawn from a Gumbel
// distribution (mode 10, scale 2, by the inverse of its distribution
// function) and 4000 of 20 minima, the interval from each. Measured: 93.5 %
// of the maxima's and 94.3 % of the minima's intervals hold the mode here,
// 93.8 to 94.6 % over six other generator seeds (the asymptotic standard
// error is a little small at n = 20; Student's quantile makes most of it
// up). Accepted from 92.5 to 97 %: the binomial spread of 4000 draws at
// 94 % is 0.4 %, and 92.5 % lies 2.5 of them below the lowest measured.
TEST(BatchStatistics, TheGumbelModeIntervalCovers) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const bool minima : {false, true}) {
    int covered = 0;
    const int studies = 4000;
    for (int k = 0; k < studies; ++k) {
      std::vector<double> x(20);
      for (double& v : x) {
        const double y = -std::log(-std::log(u(random)));  // standard maxima
        v = minima ? 10.0 - 2.0 * y : 10.0 + 2.0 * y;
      }
      const GumbelFit f = FitGumbel(x, minima);
      covered += f.location_ci95_low <= 10.0 && 10.0 <= f.location_ci95_high;
    }
    const double share = static_cast<double>(covered) / studies;
    std::printf("Gumbel %s: the mode's interval covered it in %.1f %% of %d "
                "studies\n", minima ? "minima" : "maxima", 100.0 * share,
                studies);
    EXPECT_GT(share, 0.925);
    EXPECT_LT(share, 0.97);
  }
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
  BatchOptions o = QuietBatch(40);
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
  std::string error;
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
  BatchOptions o = QuietBatch(20);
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
  BatchOptions o = QuietBatch(30);
  o.threads = 2;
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

// Under MPI the other ranks end with the root's kind of error, so with its
// exit status (main.cc: 1 input, 2 divergence, 128 + N signal, 3 other):
// each kind survives the trip through the outcome's text.
TEST(BatchRanks, TheRootsFailureCrossesWithItsKind) {
  using hydrofit::app_internal::RootFailure;
  using hydrofit::app_internal::ThrowRootFailure;
  auto cross = [](const std::exception& e) {
    return hydrofit::json::Json::parse(RootFailure(e).dump());
  };
  ThrowRootFailure(hydrofit::json::Json::parse("{\"complete\": true}"));
  try {
    ThrowRootFailure(cross(hydrofit::InputError("b.yaml:3: bad")));
    FAIL() << "no throw";
  } catch (const hydrofit::InputError& e) {
    EXPECT_STREQ(e.what(), "rank 0 stopped: b.yaml:3: bad");
  }
  try {
    ThrowRootFailure(cross(hydrofit::DivergenceError("diverged", 12.5)));
    FAIL() << "no throw";
  } catch (const hydrofit::DivergenceError& e) {
    EXPECT_EQ(e.time(), 12.5);
    EXPECT_STREQ(e.what(), "rank 0 stopped: diverged");
  }
  try {
    ThrowRootFailure(cross(hydrofit::InterruptedError("stopped", 15)));
    FAIL() << "no throw";
  } catch (const hydrofit::InterruptedError& e) {
    EXPECT_EQ(e.signal(), 15);
  }
  try {
    ThrowRootFailure(cross(std::runtime_error("disk full")));
    FAIL() << "no throw";
  } catch (const hydrofit::InputError&) {
    FAIL() << "an other error crossed as bad input";
  } catch (const hydrofit::DivergenceError&) {
    FAIL() << "an other error crossed as a divergence";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "rank 0 stopped: disk full");
  }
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
