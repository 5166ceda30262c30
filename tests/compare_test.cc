// hydrofit compare end to end: records made by hydrofit itself (RunRecordJob,
// no noise) from a 40 s version of the worked example's TLP case
// (data/issc_tlp/fit_example/truth.yaml: C_d = 1.0, current 0.91 m/s),
// sampled every 0.05 s, compared over 20-40 s (after the 20 s ramp).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/fit_job.h"
#include "hydrofit/report.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

using testing::ReadFile;
using testing::RunCli;

const char* const kChannels[] = {"surge", "pitch", "tendon_t1_tension"};

// The scratch directory with the short case and its record, made once.
fs::path Scratch() {
  static const fs::path dir = [] {
    const fs::path d = testing::ScratchDir("compare");
    std::ofstream(d / "short.yaml")
        << "base: "
        << testing::SourcePath("data/issc_tlp/fit_example/truth.yaml")
        << "\nsimulation:\n  duration: 40.0\n  output_step: 0.05\n";
    RecordJobOptions o;
    o.channels = {"surge", "pitch", "tendon_t1_tension"};
    RunRecordJob((d / "short.yaml").string(), (d / "record.csv").string(), o);
    return d;
  }();
  return dir;
}

// A fit file in the scratch directory: record `name` of case short.yaml
// against `record` over `window`, the three channels, then `parameters`
// (YAML text, "" for none).
fs::path WriteFit(const std::string& file, const std::string& record,
                  const std::string& window, const std::string& parameters) {
  const fs::path path = Scratch() / file;
  std::ofstream f(path);
  f << "name: compare test\nrecords:\n  - name: regular\n    case: short.yaml\n"
    << "    file: " << record << "\n    window: " << window
    << "\n    channels:\n";
  for (const char* c : kChannels) f << "      - column: " << c << "\n";
  f << parameters;
  return path;
}

report::JsonValue CompareJson(const fs::path& out) {
  return report::ReadJsonFile((out / "compare.json").string());
}

const report::JsonValue& Record(const report::JsonValue& js) {
  return js.Find("records")->items().at(0);
}

const report::JsonValue& Channel(const report::JsonValue& js, size_t c) {
  return Record(js).Find("channels")->items().at(c);
}

std::vector<std::string> Strings(const report::JsonValue* v) {
  std::vector<std::string> s;
  for (const report::JsonValue& x : v->items()) s.push_back(x.string());
  return s;
}

// The record file's times and channels (in the file's units), rewritten with
// times + `shift` s.
void ShiftRecord(const fs::path& from, const fs::path& to, double shift) {
  std::ifstream in(from);
  std::ofstream out(to);
  out.precision(12);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("time", 0) == 0) {
      out << line << "\n";
      continue;
    }
    const size_t comma = line.find(',');
    out << std::stod(line.substr(0, comma)) + shift << line.substr(comma)
        << "\n";
  }
}

TEST(Compare, SameCaseGivesRSquaredOne) {
  // The record is the case's own simulation, written with 10 significant
  // digits: every sample is the simulation to 5e-11 of its value. The
  // tension's mean (3.4e7 N) is the largest against its range, so its
  // NRMSE is the largest, about 1e-9; 1e-8 leaves a margin. R^2 is then
  // 1 to 1e-15 or so (checked to 1e-12).
  const fs::path fit = WriteFit("same.yaml", "record.csv", "[20.0, 40.0]", "");
  const fs::path out = Scratch() / "out_same";
  const testing::CliResult r =
      RunCli("compare " + fit.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("compare: record 'regular' (1 of 1)"),
            std::string::npos)
      << "progress on stderr: " << r.output;
  const report::JsonValue js = CompareJson(out);
  EXPECT_EQ(js.Find("parameters")->items().size(), 0u);
  EXPECT_TRUE(js.Find("values_file")->is_null());
  EXPECT_TRUE(Record(js).Find("lag")->is_null());
  EXPECT_EQ(Record(js).NumberAt("samples"), 401);  // 20 to 40 s every 0.05 s
  for (size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(kChannels[c]);
    const report::JsonValue& ch = Channel(js, c);
    EXPECT_EQ(ch.StringAt("column"), kChannels[c]);
    EXPECT_EQ(ch.NumberAt("samples"), 401);
    EXPECT_GT(ch.NumberAt("r2"), 1.0 - 1e-12);
    EXPECT_LT(ch.NumberAt("nrmse"), 1e-8);
    EXPECT_GT(ch.NumberAt("correlation"), 1.0 - 1e-12);
    EXPECT_NEAR(ch.NumberAt("std_ratio"), 1.0, 1e-8);
  }
  EXPECT_EQ(Channel(js, 1).StringAt("unit"), "deg");
  EXPECT_LT(Channel(js, 0).NumberAt("rmse"), 1e-8);  // m, surge ~ 1 m
  // the comparison file: the fit's format, with _simulated columns
  const std::string csv = ReadFile(out / "comparison_regular.csv");
  EXPECT_EQ(csv.rfind("time [s],surge_measured [m],surge_simulated [m],"
                      "pitch_measured [deg],pitch_simulated [deg],"
                      "tendon_t1_tension_measured [N],"
                      "tendon_t1_tension_simulated [N]\n",
                      0),
            0u)
      << csv.substr(0, 200);
  EXPECT_TRUE(fs::is_regular_file(out / "case_regular.yaml"));
  EXPECT_TRUE(fs::is_regular_file(out / "compare.json"));
}

TEST(Compare, KnownParameterChangeMatchesIndependentErrors) {
  // C_d of the columns 0.7 instead of the record's 1.0. The errors of
  // compare.json are checked against those computed here from two files
  // written independently: the record, and the time series of
  // `hydrofit simulate DIR/case_regular.yaml` (the case compare wrote, with
  // C_d = 0.7 in it). Both have 10 significant digits, and compare.json
  // prints 10: agreement to 1e-6 relative (1e-7 absolute near 0) is far
  // above round-off and far below the errors themselves (R^2 well below 1).
  const fs::path fit = WriteFit(
      "changed.yaml", "record.csv", "[20.0, 40.0]",
      "parameters:\n  - kind: drag\n    group: columns\n    start: 0.7\n");
  const fs::path out = Scratch() / "out_changed";
  const testing::CliResult r =
      RunCli("compare " + fit.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("compare: record"), std::string::npos)
      << "--quiet: " << r.output;
  const testing::CliResult sim =
      RunCli("simulate " + (out / "case_regular.yaml").string() + " --out " +
             (out / "sim").string() + " --quiet");
  ASSERT_EQ(sim.status, 0) << sim.output;
  const report::CsvTable rec =
      report::ReadCsvTable((Scratch() / "record.csv").string());
  const report::CsvTable ts =
      report::ReadCsvTable((out / "sim" / "timeseries.csv").string());
  const std::vector<double>& t_rec = rec.Column("time");
  const std::vector<double>& t_sim = ts.Column("time");
  const report::JsonValue js = CompareJson(out);
  const report::JsonValue& p = js.Find("parameters")->items().at(0);
  EXPECT_EQ(p.StringAt("name"), "cd.columns");
  EXPECT_EQ(p.NumberAt("value"), 0.7);
  EXPECT_EQ(p.StringAt("source"), "start");
  for (size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(kChannels[c]);
    std::vector<double> m, s;
    for (size_t i = 0; i < t_rec.size(); ++i) {
      if (t_rec[i] < 20.0 - 1e-9 || t_rec[i] > 40.0 + 1e-9) continue;
      // the same output grid: the record row's time is a simulation row's
      const size_t k = static_cast<size_t>(
          std::lower_bound(t_sim.begin(), t_sim.end(), t_rec[i] - 1e-9) -
          t_sim.begin());
      ASSERT_LT(k, t_sim.size());
      ASSERT_NEAR(t_sim[k], t_rec[i], 1e-9);
      m.push_back(rec.Column(kChannels[c])[i]);
      s.push_back(ts.Column(kChannels[c])[k]);
    }
    const double n = static_cast<double>(m.size());
    double mm = 0, ms = 0, lo = m[0], hi = m[0];
    for (size_t i = 0; i < m.size(); ++i) {
      mm += m[i] / n;
      ms += s[i] / n;
      lo = std::min(lo, m[i]);
      hi = std::max(hi, m[i]);
    }
    double sse = 0, se = 0, vm = 0, vs = 0, cov = 0;
    for (size_t i = 0; i < m.size(); ++i) {
      sse += (s[i] - m[i]) * (s[i] - m[i]);
      se += s[i] - m[i];
      vm += (m[i] - mm) * (m[i] - mm);
      vs += (s[i] - ms) * (s[i] - ms);
      cov += (m[i] - mm) * (s[i] - ms);
    }
    const double rmse = std::sqrt(sse / n);
    const report::JsonValue& ch = Channel(js, c);
    auto near = [](double got, double want) {
      EXPECT_NEAR(got, want, 1e-6 * std::abs(want) + 1e-7)
          << "got " << got << ", independently " << want;
    };
    EXPECT_EQ(ch.NumberAt("samples"), n);
    near(ch.NumberAt("rmse"), rmse);
    near(ch.NumberAt("nrmse"), rmse / (hi - lo));
    near(ch.NumberAt("r2"), 1.0 - sse / vm);
    near(ch.NumberAt("correlation"), cov / std::sqrt(vm * vs));
    near(ch.NumberAt("std_ratio"), std::sqrt(vs / vm));
    near(ch.NumberAt("mean_error"), se / n);
    EXPECT_LT(ch.NumberAt("r2"), 0.999) << "the change must show";
  }
  // the comparison file's simulated column is that simulation too
  const report::CsvTable cmp =
      report::ReadCsvTable((out / "comparison_regular.csv").string());
  const std::vector<double>& surge = cmp.Column("surge_simulated");
  ASSERT_EQ(surge.size(), 401u);
  const size_t k0 = static_cast<size_t>(
      std::lower_bound(t_sim.begin(), t_sim.end(), 20.0 - 1e-9) - t_sim.begin());
  for (size_t i = 0; i < surge.size(); ++i) {
    ASSERT_NEAR(surge[i], ts.Column("surge")[k0 + i],
                1e-8 * std::abs(ts.Column("surge")[k0 + i]) + 1e-10)
        << "row " << i;
  }
}

TEST(Compare, ValuesByNameListsUnmatched) {
  // A fit.json (the fields hydrofit fit writes: name, unit, value) with the
  // record's C_d = 1.0 and a ca.columns that the fit file does not have;
  // the fit file starts C_d at 0.5 and has a current_speed (0.91 m/s, the
  // record's) that the fit.json lacks. With the values, the case is the
  // record's own: R^2 = 1 as in SameCaseGivesRSquaredOne.
  const fs::path values = Scratch() / "fit.json";
  std::ofstream(values)
      << "{\n  \"parameters\": [\n"
         "    {\"name\": \"cd.columns\", \"unit\": \"-\", \"start\": 0.5, "
         "\"value\": 1.0, \"std_error\": 0.01},\n"
         "    {\"name\": \"ca.columns\", \"unit\": \"-\", \"value\": 2.0}\n"
         "  ]\n}\n";
  const fs::path fit = WriteFit(
      "values.yaml", "record.csv", "[20.0, 40.0]",
      "parameters:\n  - kind: drag\n    group: columns\n    start: 0.5\n"
      "  - kind: current_speed\n    start: 0.91\n");
  const fs::path out = Scratch() / "out_values";
  const testing::CliResult r =
      RunCli("compare " + fit.string() + " --values " + values.string() +
             " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  // listed on stderr even with --quiet
  EXPECT_NE(r.output.find("current_speed is not in " + values.string()),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("ca.columns of " + values.string() +
                          " is not a parameter of"),
            std::string::npos)
      << r.output;
  const report::JsonValue js = CompareJson(out);
  EXPECT_EQ(js.StringAt("values_file"), values.string());
  const auto& p = js.Find("parameters")->items();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].StringAt("name"), "cd.columns");
  EXPECT_EQ(p[0].NumberAt("value"), 1.0);
  EXPECT_EQ(p[0].NumberAt("start"), 0.5);
  EXPECT_EQ(p[0].StringAt("source"), "values");
  EXPECT_EQ(p[1].StringAt("name"), "current_speed");
  EXPECT_EQ(p[1].NumberAt("value"), 0.91);
  EXPECT_EQ(p[1].StringAt("source"), "start");
  EXPECT_EQ(Strings(js.Find("not_in_values")),
            std::vector<std::string>{"current_speed"});
  EXPECT_EQ(Strings(js.Find("not_in_fit_file")),
            std::vector<std::string>{"ca.columns"});
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_GT(Channel(js, c).NumberAt("r2"), 1.0 - 1e-12) << kChannels[c];
  }
  // the case written has the value from fit.json
  const std::string yaml = ReadFile(out / "case_regular.yaml");
  EXPECT_NE(yaml.find("1 from " + values.string() + ", 1 at their start"),
            std::string::npos)
      << yaml.substr(0, 300);

  // a value of another unit under the same name is refused
  const fs::path wrong = Scratch() / "wrong_unit.json";
  std::ofstream(wrong) << "{\"parameters\": [{\"name\": \"cd.columns\", "
                          "\"unit\": \"m/s\", \"value\": 1.0}]}\n";
  const testing::CliResult u =
      RunCli("compare " + fit.string() + " --values " + wrong.string() +
             " --out " + (Scratch() / "out_wrong").string() + " --quiet");
  EXPECT_EQ(u.status, 1) << u.output;
  EXPECT_NE(u.output.find("parameters[0] ('cd.columns')"), std::string::npos)
      << u.output;
  EXPECT_NE(u.output.find("gives it in 'm/s'; expected '-'"), std::string::npos)
      << u.output;
  EXPECT_FALSE(fs::exists(Scratch() / "out_wrong"));
}

TEST(Compare, MaxLagFindsAKnownShift) {
  // The record's times moved 0.35 s later: the record lags the simulation by
  // 0.35 s, so the best lag (the simulation at t + lag) is -0.35 s, 7 steps
  // of the record's 0.05 s, on the search grid: found to round-off, and R^2
  // there is 1 as for the unshifted record. `parameters: []` is accepted.
  ShiftRecord(Scratch() / "record.csv", Scratch() / "shifted.csv", 0.35);
  const fs::path fit = WriteFit("lag.yaml", "shifted.csv", "[20.0, 40.0]",
                                "parameters: []\n");
  const fs::path out = Scratch() / "out_lag";
  const testing::CliResult r = RunCli("compare " + fit.string() +
                                      " --max-lag 0.6 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const report::JsonValue js = CompareJson(out);
  const report::JsonValue* lag = Record(js).Find("lag");
  ASSERT_TRUE(lag != nullptr && lag->is_object()) << r.output;
  EXPECT_NEAR(lag->NumberAt("best_lag_s"), -0.35, 1e-9);
  EXPECT_NEAR(lag->NumberAt("step_s"), 0.05, 1e-9);
  EXPECT_FALSE(lag->Find("at_bound")->bool_value());
  EXPECT_GT(lag->NumberAt("r2_mean_at_lag"), 1.0 - 1e-12);
  EXPECT_LT(Record(js).NumberAt("r2_mean"), 0.9) << "without the lag";
  for (size_t c = 0; c < 3; ++c) {
    const report::JsonValue& l = lag->Find("channels")->items().at(c);
    EXPECT_GT(l.NumberAt("r2"), 1.0 - 1e-12) << kChannels[c];
    EXPECT_LT(Channel(js, c).NumberAt("r2"), l.NumberAt("r2")) << kChannels[c];
  }
  const std::string csv = ReadFile(out / "comparison_regular.csv");
  EXPECT_EQ(csv.rfind("time [s],surge_measured [m],surge_simulated [m],"
                      "surge_at_lag [m],",
                      0),
            0u)
      << csv.substr(0, 200);
  EXPECT_NE(r.output.find("best lag -0.35 s"), std::string::npos) << r.output;

  // between grid points: 0.37 s. The parabola through the three best grid
  // lags puts it within 1 ms, a fiftieth of the step (measured: 8e-6 s; the
  // R^2 curve departs from a parabola near its top by terms of the order of
  // the step cubed), and R^2 there is 1 to the linear interpolation of the
  // simulation between its 0.05 s samples (measured: 1 - 1e-10).
  ShiftRecord(Scratch() / "record.csv", Scratch() / "shifted37.csv", 0.37);
  const fs::path fit37 = WriteFit("lag37.yaml", "shifted37.csv",
                                  "[20.0, 40.0]", "");
  const fs::path out37 = Scratch() / "out_lag37";
  const testing::CliResult r37 = RunCli(
      "compare " + fit37.string() + " --max-lag 0.6 --quiet --out " +
      out37.string());
  ASSERT_EQ(r37.status, 0) << r37.output;
  const report::JsonValue js37 = CompareJson(out37);
  const report::JsonValue* lag37 = Record(js37).Find("lag");
  EXPECT_NEAR(lag37->NumberAt("best_lag_s"), -0.37, 1e-3);
  EXPECT_GT(lag37->NumberAt("r2_mean_at_lag"), 1.0 - 1e-6);

  // a bound below the lag: the best is at the bound, and said so
  const fs::path out_b = Scratch() / "out_lag_bound";
  const testing::CliResult b = RunCli(
      "compare " + fit.string() + " --max-lag 0.2 --quiet --out " +
      out_b.string());
  ASSERT_EQ(b.status, 0) << b.output;
  const report::JsonValue js_b = CompareJson(out_b);
  EXPECT_NEAR(Record(js_b).Find("lag")->NumberAt("best_lag_s"), -0.2, 1e-9);
  EXPECT_TRUE(Record(js_b).Find("lag")->Find("at_bound")->bool_value());
  EXPECT_EQ(js_b.Find("warnings")->items().size(), 1u);
  EXPECT_NE(b.output.find("warning: record 'regular': the best lag -0.2 s is "
                          "at the bound"),
            std::string::npos)
      << b.output;

  // hydrofit report draws the comparison of a compare directory
  const testing::CliResult rep =
      RunCli("report " + out.string() +
             (report::FindGnuplot("").empty() ? " --no-plots" : ""));
  ASSERT_EQ(rep.status, 0) << rep.output;
  const std::string html = ReadFile(out / "report.html");
  EXPECT_NE(html.find("Comparison with records (hydrofit compare)"),
            std::string::npos);
  EXPECT_EQ(html.find("Fit (hydrofit fit)"), std::string::npos)
      << "a compare directory is not a fit's";
  if (!report::FindGnuplot("").empty()) {
    EXPECT_TRUE(
        fs::is_regular_file(out / "plots" / "compare_comparison_regular.png"))
        << rep.output;
  }
}

TEST(Compare, BadInputIsRefusedAndWritesNothing) {
  const fs::path fit = WriteFit("bad.yaml", "record.csv", "[20.0, 40.0]", "");
  struct Case {
    std::string args;
    std::vector<std::string> expect;
  };
  const fs::path missing = Scratch() / "nothere.json";
  const fs::path broken = Scratch() / "broken.json";
  std::ofstream(broken) << "{\"parameters\": [{\"name\": \"cd.columns\",\n";
  const fs::path no_params = Scratch() / "no_params.json";
  std::ofstream(no_params) << "{\"values\": []}\n";
  const fs::path late = WriteFit("late.yaml", "record.csv", "[50.0, 60.0]", "");
  const std::vector<Case> cases = {
      {"--values " + missing.string(),
       {"--values " + missing.string() + ": file not found",
        "expected a fit.json written by hydrofit fit"}},
      {"--values " + broken.string(),
       {"--values " + broken.string() + ": line 2, column 1: syntax error "
        "while parsing object key - unexpected end of input",
        "must be a fit.json written by hydrofit fit"}},
      {"--values " + no_params.string(),
       {"no \"parameters\"; expected a fit.json"}},
      {"--bogus", {"hydrofit compare: unknown option '--bogus'"}},
      {"--max-lag -1", {"--max-lag: got -1, expected a lag bound >= 0 [s]"}},
      {"--max-lag", {"--max-lag needs a value"}},
      // issue 17: 1e9 s overflowed the lag count and crashed
      {"--max-lag 1e9",
       {"--max-lag: got 1e+09 s, expected at most the length of record "
        "regular's window"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const fs::path out = Scratch() / "out_bad";
    const testing::CliResult r = RunCli("compare " + fit.string() +
                                        " --out " + out.string() + " " + c.args);
    EXPECT_EQ(r.status, 1) << r.output;
    for (const std::string& e : c.expect) {
      EXPECT_NE(r.output.find(e), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(out)) << "nothing is written on an error";
  }
  // a window after the end of the simulation (40 s)
  const testing::CliResult r = RunCli("compare " + late.string() + " --out " +
                                      (Scratch() / "out_late").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("late.yaml:3: records[0] ('regular').window: no "
                          "overlap between the window [50, 60] s"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(Scratch() / "out_late"));
  // hydrofit fit still needs a parameter
  const testing::CliResult f =
      RunCli("fit " + fit.string() + " --out " + (Scratch() / "out_fit").string());
  EXPECT_EQ(f.status, 1) << f.output;
  EXPECT_NE(f.output.find("missing required top-level key 'parameters'"),
            std::string::npos)
      << f.output;
}

}  // namespace
}  // namespace hydrofit
