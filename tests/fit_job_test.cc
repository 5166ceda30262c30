// hydrofit fit and hydrofit record end to end, on the shipped worked example
// (data/issc_tlp/fit_example): the columns' C_d from a record made with
// C_d = 1.0 plus 5 % noise, started at 0.5.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;
};

Result RunCli(const std::string& args) {
  const std::string cmd = std::string(HYDROFIT_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) out.append(buf, n);
  return {WEXITSTATUS(pclose(pipe)), out};
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The number after "key": in a JSON text, from position `from`.
double JsonValue(const std::string& js, const std::string& key, size_t from = 0) {
  const size_t p = js.find("\"" + key + "\": ", from);
  EXPECT_NE(p, std::string::npos) << key;
  return std::stod(js.substr(p + key.size() + 4));
}

TEST(FitJob, ColumnsDragFromTheShippedRecord) {
  // One parameter, 161 samples x 3 channels: C_d comes back within 3
  // standard errors and 2 % of 1.0 (the noise is 5 % of each channel's
  // std; the record is exactly reproducible by the model otherwise).
  const fs::path out = fs::temp_directory_path() / "hydrofit_fit_job_test";
  fs::remove_all(out);
  const Result r = RunCli(
      "fit " + testing::SourcePath("data/issc_tlp/fit_example/fit_cd.yaml") +
      " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string js = ReadFile(out / "fit.json");
  const size_t param = js.find("\"name\": \"cd.columns\"");
  ASSERT_NE(param, std::string::npos) << js;
  const double value = JsonValue(js, "value", param);
  const double se = JsonValue(js, "std_error", param);
  EXPECT_NEAR(JsonValue(js, "start", param), 0.5, 1e-12);
  EXPECT_LT(std::abs(value - 1.0), 3.0 * se) << value << " +- " << se;
  EXPECT_LT(std::abs(value - 1.0), 0.02);
  EXPECT_LT(JsonValue(js, "cost_after"), JsonValue(js, "cost_before"));
  EXPECT_GT(JsonValue(js, "r2", js.find("\"column\": \"surge\"")), 0.9);
  // the comparison and the fitted case, which runs as a forward case with
  // the fitted value substituted
  const std::string cmp = ReadFile(out / "comparison_regular.csv");
  EXPECT_EQ(cmp.rfind("time [s],surge_measured [m],surge_before [m],"
                      "surge_after [m],pitch_measured [deg]",
                      0),
            0u)
      << cmp.substr(0, 120);
  const std::string fitted = ReadFile(out / "fitted_case.yaml");
  EXPECT_NE(fitted.find("group: columns"), std::string::npos);
  const Result sim = RunCli("simulate " + (out / "fitted_case.yaml").string() +
                            " --out " + (out / "forward").string() + " --quiet");
  EXPECT_EQ(sim.status, 0) << sim.output;
  fs::remove_all(out);
}

TEST(FitJob, RecordCommandIsReproducible) {
  // same seed, same noise: hydrofit record reproduces the shipped record
  const fs::path out = fs::temp_directory_path() / "hydrofit_record_test.csv";
  const Result r = RunCli(
      "record " + testing::SourcePath("data/issc_tlp/fit_example/truth.yaml") +
      " --channels surge,heave,pitch,tendon_t1_tension --noise 0.05 --seed 1 "
      "--out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // the comment line names the case path as given; compare the header
  // exactly and the numbers to 1e-6 of each column's range (the noise is
  // identical; the simulation may differ by round-off between builds)
  auto parse = [](const std::string& text, std::string* header) {
    std::vector<std::vector<double>> rows;
    std::stringstream ss(text);
    std::string line;
    while (std::getline(ss, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header->empty()) {
        *header = line;
        continue;
      }
      std::vector<double> row;
      std::stringstream ls(line);
      std::string cell;
      while (std::getline(ls, cell, ',')) row.push_back(std::stod(cell));
      rows.push_back(row);
    }
    return rows;
  };
  std::string h_made, h_shipped;
  const auto made = parse(ReadFile(out), &h_made);
  const auto shipped = parse(
      ReadFile(testing::SourcePath("data/issc_tlp/fit_example/record.csv")),
      &h_shipped);
  EXPECT_EQ(h_made, h_shipped);
  ASSERT_EQ(made.size(), shipped.size());
  ASSERT_FALSE(made.empty());
  for (size_t c = 0; c < made[0].size(); ++c) {
    double lo = shipped[0][c], hi = shipped[0][c], worst = 0.0;
    for (size_t i = 0; i < made.size(); ++i) {
      lo = std::min(lo, shipped[i][c]);
      hi = std::max(hi, shipped[i][c]);
      worst = std::max(worst, std::abs(made[i][c] - shipped[i][c]));
    }
    EXPECT_LE(worst, 1e-6 * (hi - lo)) << "column " << c;
  }
  fs::remove(out);
}

TEST(FitJob, BadFitInputNamesTheKey) {
  const fs::path dir = fs::temp_directory_path() / "hydrofit_fit_bad";
  fs::create_directories(dir);
  std::ofstream(dir / "fit.yaml")
      << "records:\n  - name: a\n    case: "
      << testing::SourcePath("data/issc_tlp/fit_example/truth.yaml")
      << "\n    file: "
      << testing::SourcePath("data/issc_tlp/fit_example/record.csv")
      << "\n    channels:\n      - column: surge\n"
         "parameters:\n  - kind: drag\n    group: colums\n    start: 1.0\n";
  const Result r = RunCli("fit " + (dir / "fit.yaml").string() + " --out " +
                          (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("parameters[0]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no member of group 'colums'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("columns, pontoons"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "fit.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hydrofit
