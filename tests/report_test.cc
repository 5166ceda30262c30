// Tests of the report module (include/hydrofit/report.h): the JSON and CSV
// readers, base64, the gnuplot renderer, and `hydrofit report` end to end on
// the outputs of simulate, irf, fit (a small hand-made fit.json and
// comparison), spectrum, decay and sensitivity (the shipped example): plots
// exist and are PNG, report.html
// embeds each of them once and holds the tables; --no-plots, a missing and a
// failing gnuplot; a headless-Chromium render when Chromium is installed.

#include "hydrofit/report.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <limits>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using report::CsvTable;
using report::JsonValue;
using report::ParseJson;
using testing::SourcePath;

// ---------------------------------------------------------------------------
// JSON

TEST(ReportJson, ParsesWhatHydrofitWrites) {
  const JsonValue v = ParseJson(R"({
  "hydrofit_version": "0.1.0",
  "samples": 4001,
  "static_imbalance_at_rest": [0, 0, 0, -1.490116119e-07, 1.2E+3, -0.5],
  "natural_periods_s": {"uncoupled": {"surge": 99.96751122}, "coupled": []},
  "warnings": [],
  "first_slack_time_s": null, "interrupted": false, "ok": true
})",
                                "summary.json");
  ASSERT_TRUE(v.is_object());
  EXPECT_EQ(v.StringAt("hydrofit_version"), "0.1.0");
  EXPECT_EQ(v.NumberAt("samples"), 4001);
  EXPECT_DOUBLE_EQ(v.NumberAt("natural_periods_s.uncoupled.surge"),
                   99.96751122);
  const JsonValue* a = v.Find("static_imbalance_at_rest");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->items().size(), 6u);
  EXPECT_DOUBLE_EQ(a->items()[3].number(), -1.490116119e-07);
  EXPECT_DOUBLE_EQ(a->items()[4].number(), 1200.0);
  EXPECT_TRUE(v.At("natural_periods_s.coupled")->is_array());
  EXPECT_TRUE(v.Find("first_slack_time_s")->is_null());
  EXPECT_TRUE(std::isnan(v.NumberAt("first_slack_time_s")));
  EXPECT_TRUE(std::isnan(v.NumberAt("no.such.key")));
  EXPECT_EQ(v.At("no.such"), nullptr);
  EXPECT_FALSE(v.Find("interrupted")->bool_value());
  EXPECT_TRUE(v.Find("ok")->bool_value());
  EXPECT_EQ(v.members().front().first, "hydrofit_version");  // file order
  EXPECT_EQ(v.Find("static_imbalance_at_rest")->ToText(),
            "[0, 0, 0, -1.49012e-07, 1200, -0.5]");
}

TEST(ReportJson, StringEscapesAndUnicode) {
  const JsonValue v = ParseJson(
      R"(["a\"b\\c\/d", "\b\f\n\r\t", "\u00e9\u20ac", "\ud83d\ude00", "é"])",
      "x");
  ASSERT_EQ(v.items().size(), 5u);
  EXPECT_EQ(v.items()[0].string(), "a\"b\\c/d");
  EXPECT_EQ(v.items()[1].string(), "\b\f\n\r\t");
  EXPECT_EQ(v.items()[2].string(), "\xc3\xa9\xe2\x82\xac");
  EXPECT_EQ(v.items()[3].string(), "\xf0\x9f\x98\x80");
  EXPECT_EQ(v.items()[4].string(), "\xc3\xa9");
  EXPECT_EQ(ParseJson(" \n 42 \n", "x").number(), 42);
  EXPECT_EQ(ParseJson("{\"a\": 1, \"a\": 2}", "x").NumberAt("a"), 2);
}

// The message of the InputError that parsing `text` throws ("" if none).
std::string JsonError(const std::string& text) {
  try {
    ParseJson(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The messages are nlohmann::json's after our "source: line L, column C: "
// (io/json.cc); these pin the position and the part a user acts on.
TEST(ReportJson, ErrorsNameLineColumnAndExpectation) {
  EXPECT_EQ(JsonError("{\n  \"a\": 1,\n  \"b\" 2\n}"),
            "f.json: line 3, column 7: syntax error while parsing object "
            "separator - unexpected number literal; expected ':'");
  EXPECT_EQ(JsonError("[1, 2"),
            "f.json: line 1, column 6: syntax error while parsing array - "
            "unexpected end of input; expected ']'");
  EXPECT_EQ(JsonError("{\"a\": 1,}"),
            "f.json: line 1, column 9: syntax error while parsing object key "
            "- unexpected '}'; expected string literal");
  EXPECT_EQ(JsonError("[01]"),
            "f.json: line 1, column 3: syntax error while parsing array - "
            "unexpected number literal; expected ']'");
  EXPECT_NE(JsonError("[1.]").find("line 1, column 4: syntax error while "
                                   "parsing value - invalid number; expected "
                                   "digit after '.'"),
            std::string::npos);
  EXPECT_EQ(JsonError("[nan]"),
            "f.json: line 1, column 3: syntax error while parsing value - "
            "invalid literal; last read: '[na'; expected a value: an object, "
            "array, string, number, true, false or null (JSON has no NaN or "
            "Infinity)");
  EXPECT_NE(JsonError("{} x").find("line 1, column 4:"), std::string::npos);
  EXPECT_NE(JsonError("{} x").find("expected end of input"), std::string::npos);
  EXPECT_NE(JsonError("\"a\nb\"").find("line 1, column 3: syntax error while "
                                       "parsing value - invalid string: "
                                       "control character U+000A (LF) must "
                                       "be escaped"),
            std::string::npos);
  EXPECT_NE(JsonError("\"\\x\"").find("forbidden character after backslash"),
            std::string::npos);
  EXPECT_NE(JsonError("\"\\ud83d\"").find("surrogate U+D800..U+DBFF must be "
                                          "followed by U+DC00..U+DFFF"),
            std::string::npos);
  EXPECT_NE(JsonError("\"\\u12g4\"").find("must be followed by 4 hex digits"),
            std::string::npos);
  EXPECT_EQ(JsonError(""),
            "f.json: line 1, column 1: syntax error while parsing value - "
            "unexpected end of input; expected '[', '{', or a literal");
  EXPECT_EQ(JsonError("[1e999]"), "f.json: number overflow parsing '1e999'");
  EXPECT_EQ(JsonError(std::string(500, '[')),
            "f.json: nesting deeper than 200 levels");
  EXPECT_EQ(JsonError(std::string(200, '[') + std::string(200, ']')), "");
  EXPECT_EQ(JsonError(std::string(201, '[') + std::string(201, ']')),
            "f.json: nesting deeper than 200 levels");
  EXPECT_EQ(JsonError("[1, -0.5e-3, true, null, {\"k\": []}]"), "");
}

TEST(ReportJson, ReadJsonFileNamesAMissingFile) {
  try {
    report::ReadJsonFile("/nonexistent/fit.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("/nonexistent/fit.json: cannot be read"),
        std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------
// CSV, base64, HTML

class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = fs::temp_directory_path() /
            ("hydrofit_report_test_" + std::to_string(::getpid()) + "_" + tag);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

 private:
  fs::path path_;
};

TEST(ReportCsv, ReadsAnyUnitCommentsAndNan) {
  TempDir tmp("csv");
  const fs::path p =
      tmp.Write("t.csv",
                "# hydrofit decay x.csv\n"
                "time [s],added_mass_roll [kg m^2],wetted_volume [m^3],flag\n"
                "0,1.5e10,100,nan\n"
                "\n"
                "0.1, -2 ,101,\n");
  const CsvTable t = report::ReadCsvTable(p.string());
  ASSERT_EQ(t.comments.size(), 1u);
  EXPECT_EQ(t.comments[0], "hydrofit decay x.csv");
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "added_mass_roll",
                                               "wetted_volume", "flag"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "kg m^2", "m^3", ""}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.Column("added_mass_roll")[1], -2.0);
  EXPECT_TRUE(std::isnan(t.Column("flag")[0]));
  EXPECT_TRUE(std::isnan(t.Column("flag")[1]));
  EXPECT_EQ(t.Find("nope"), -1);
  EXPECT_THROW(t.Column("nope"), InputError);
}

TEST(ReportCsv, ErrorsNameFileLineAndColumn) {
  TempDir tmp("csv_errors");
  const fs::path bad = tmp.Write("bad.csv", "time [s],x [m]\n0,1\n0.1,abc\n");
  try {
    report::ReadCsvTable(bad.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    // the record reader's messages (one reader of delimited tables)
    EXPECT_EQ(std::string(e.what()),
              bad.string() +
                  ":3: column 2 'x': not a number; got 'abc', expected a "
                  "number [m]");
  }
  const fs::path short_row = tmp.Write("short.csv", "time [s],x [m]\n0\n");
  try {
    report::ReadCsvTable(short_row.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              short_row.string() +
                  ":2: wrong number of fields; got 1 in '0', expected 2 as "
                  "in the header (line 1)");
  }
}

// What hydrofit writes for a value it does not have reads as NaN, any unit
// is kept as written, comments before the header are kept, and a header
// without rows is a table of none.
TEST(ReportCsv, HydrofitsOwnTablesAsWritten) {
  TempDir tmp("csv_own");
  const fs::path f = tmp.Write(
      "own.csv",
      "# made by a test\r\n\r\ntime [s],x [furlong],y\r\n0,nan,1e400\r\n"
      "0.5,,-inf\r\n1,null,2.5\r\n");
  const report::CsvTable t = report::ReadCsvTable(f.string());
  ASSERT_EQ(t.names, (std::vector<std::string>{"time", "x", "y"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "furlong", ""}));
  EXPECT_EQ(t.comments, (std::vector<std::string>{"made by a test"}));
  ASSERT_EQ(t.rows(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isnan(t.columns[1][i])) << i;
  EXPECT_EQ(t.columns[2][0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.columns[2][1], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.columns[2][2], 2.5);
  const fs::path empty = tmp.Write("empty.csv", "time [s],x [m]\n");
  EXPECT_EQ(report::ReadCsvTable(empty.string()).rows(), 0u);
}

TEST(ReportHtml, Base64AndEscape) {
  EXPECT_EQ(report::Base64(""), "");
  EXPECT_EQ(report::Base64("f"), "Zg==");
  EXPECT_EQ(report::Base64("fo"), "Zm8=");
  EXPECT_EQ(report::Base64("foo"), "Zm9v");
  EXPECT_EQ(report::Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(report::Base64(std::string("\x89PNG\r\n\x1a\n", 8)),
            "iVBORw0KGgo=");
  EXPECT_EQ(report::HtmlEscape("<a href=\"x\">R&D's</a>"),
            "&lt;a href=&quot;x&quot;&gt;R&amp;D&#39;s&lt;/a&gt;");
}

// ---------------------------------------------------------------------------
// gnuplot

bool IsPng(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[8] = {0};
  in.read(magic, 8);
  return in && std::string(magic, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(ReportGnuplot, FindsProgramsAndRejectsMissingOnes) {
  EXPECT_EQ(report::FindGnuplot("/nonexistent/gnuplot"), "");
  EXPECT_EQ(report::FindGnuplot("no-such-program-hydrofit"), "");
  EXPECT_NE(report::FindGnuplot("sh"), "");  // found on PATH
}

TEST(ReportGnuplot, ScriptQuotesLabelsAndSkipsEmptySeries) {
  TempDir tmp("script");
  report::Figure f;
  f.file = "a.png";
  report::Panel p;
  p.title = "it's";
  p.series.push_back({"all NaN", {0, 1}, {NAN, NAN}, "lines"});
  f.panels.push_back(p);
  const std::string gp = report::WriteGnuplotInputs({f}, tmp.path().string());
  EXPECT_NE(gp.find("set title 'it''s'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("no data"), std::string::npos) << gp;  // nothing to plot
  EXPECT_NE(gp.find("noenhanced"), std::string::npos);
}

TEST(ReportGnuplot, RoundOffIsDrawnFlatNotAutoscaled) {
  // A symmetric case's sway is round-off (1e-14 m); a constant carries
  // round-off too. Both get a fixed y range and a label; a signal does not.
  TempDir tmp("flat");
  auto script = [&](std::vector<double> y, double floor) {
    report::Figure f;
    f.file = "a.png";
    report::Panel p;
    p.noise_floor = floor;
    std::vector<double> x(y.size());
    for (size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
    p.series.push_back({"", x, y, "lines"});
    f.panels.push_back(p);
    return report::WriteGnuplotInputs({f}, tmp.path().string());
  };
  const std::string noise = script({1e-14, -3e-14, 2e-14}, 1e-9);
  EXPECT_NE(noise.find("set yrange [-1:1]"), std::string::npos) << noise;
  EXPECT_NE(noise.find("round-off"), std::string::npos);
  const std::string constant = script({3.0, 3.0 + 4e-15, 3.0 - 4e-15}, 0.0);
  EXPECT_NE(constant.find("constant 3"), std::string::npos) << constant;
  EXPECT_NE(constant.find("set yrange [2.85:3.15]"), std::string::npos)
      << constant;
  const std::string signal = script({1e-14, -3e-14, 2e-14}, 0.0);  // no floor
  EXPECT_EQ(signal.find("round-off"), std::string::npos) << signal;
  const std::string wave = script({0.0, 1.0, -1.0}, 1e-9);
  EXPECT_EQ(wave.find("round-off"), std::string::npos) << wave;
}

TEST(ReportGnuplot, RendersPanelsBarsAndHeatMap) {
  const std::string gnuplot = report::FindGnuplot("");
  if (gnuplot.empty()) GTEST_SKIP() << "gnuplot not found; install gnuplot-nox";
  TempDir tmp("render");
  std::vector<report::Figure> figures(2);
  figures[0].file = "panels.png";
  figures[0].columns = 2;
  report::Panel line, bars;
  line.title = "sin_x (underscores stay)";
  std::vector<double> x, y;
  for (int i = 0; i < 30000; ++i) {  // decimated to the envelope
    x.push_back(0.001 * i);
    y.push_back(std::sin(x.back()));
  }
  line.series.push_back({"sin", x, y, "lines"});
  line.series.push_back({"pts", {0, 1, 2}, {0, 1, 0}, "points"});
  line.log_y = true;  // no positive value in one series, some in another
  bars.series.push_back({"effect", {-0.3, 0.8, 0.1}, {0, 1, 2}, "bars"});
  bars.y_tick_labels = {"cd", "ca", "current"};
  figures[0].panels = {line, bars};
  figures[1].file = "heat.png";
  figures[1].has_heat_map = true;
  figures[1].heat_map.labels = {"a", "b"};
  figures[1].heat_map.values = {{1, -0.4}, {-0.4, 1}};
  report::RenderFigures(figures, gnuplot, (tmp.path() / "plots").string());
  for (const char* name : {"panels.png", "heat.png"}) {
    const fs::path p = tmp.path() / "plots" / name;
    EXPECT_TRUE(IsPng(p)) << p;
    EXPECT_GT(fs::file_size(p), 2000u) << p;
    EXPECT_FALSE(fs::exists(p.string() + ".partial"));
  }
}

// ---------------------------------------------------------------------------
// The command, end to end

struct CliRun {
  int status;
  std::string out, err;
};

CliRun Cli(const std::string& args, const std::string& env = "") {
  static int n = 0;
  const fs::path base = fs::temp_directory_path() /
                        ("hydrofit_report_test_" + std::to_string(::getpid()) +
                         "_cli" + std::to_string(n++));
  const std::string cmd = env + (env.empty() ? "" : " ") + "'" + HYDROFIT_CLI +
                          "' " + args + " > '" + base.string() + ".out' 2> '" +
                          base.string() + ".err'";
  const int status = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    std::error_code ec;
    fs::remove(p, ec);
    return ss.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          slurp(base.string() + ".out"), slurp(base.string() + ".err")};
}

using testing::ReadFile;

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + what.size())) {
    ++n;
  }
  return n;
}

// The outputs of the producing commands, made once for the whole suite.
class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir("suite");
    const fs::path root = HYDROFIT_SOURCE_DIR;
    // a 40 s run of the shipped regular-wave case (4 tendons, current)
    tmp_->Write(
        "short.yaml",
        "base: " + (root / "data/issc_tlp/regular_current.yaml").string() +
            "\nsimulation:\n  duration: 40.0\n");
    // batches of the Bretschneider case: four seeds; 2 x 2 sea states
    const std::string bretschneider =
        (root / "data/issc_tlp/bretschneider_current.yaml").string();
    tmp_->Write("batch_seeds.yaml",
                "name: four seeds\ncase: " + bretschneider +
                    "\nvary: {waves.seed: [1, 2, 3, 4]}\n"
                    "statistics: [tendon_t1_tension.max, surge.min, "
                    "surge.std]\nstatistics_from: ramp\n");
    tmp_->Write("batch_matrix.yaml",
                "name: two by two\ncase: " + bretschneider +
                    "\nvary: {waves.hs: [6, 9], waves.tp: [12, 15]}\n"
                    "statistics: [surge.max]\n");
    const std::string d = tmp_->path().string();
    runs_ = new std::vector<CliRun>{
        Cli("simulate '" + d + "/short.yaml' --out '" + d + "/sim' --quiet"),
        Cli("irf '" + (root / "data/issc_tlp/issc_tlp_h450").string() +
            "' --out '" + d + "/irf'"),
        Cli("spectrum '" +
            (root / "data/issc_tlp/fit_example/record.csv").string() +
            "' --rao-input heave --segment 40 --quiet --out '" + d + "/spec'"),
        Cli("decay '" + (root / "data/decay_example/record.csv").string() +
            "' --channel heave --mass 402516.56 --out '" + d + "/decay'"),
        Cli("sensitivity '" +
            (root / "data/issc_tlp/sensitivity_example/case.yaml").string() +
            "' --params '" +
            (root / "data/issc_tlp/sensitivity_example/params.yaml").string() +
            "' --out '" + d + "/sens'"),
        Cli("batch '" + d + "/batch_seeds.yaml' --out '" + d +
            "/batch_seeds' --quiet --set simulation.duration=40"),
        Cli("batch '" + d + "/batch_matrix.yaml' --out '" + d +
            "/batch_matrix' --quiet --set simulation.duration=40")};
    // fit: a hand-made fit.json and comparison in the documented format (a
    // real fit takes about a minute), two parameters for the heat map
    tmp_->Write("fit/fit.json", R"({
  "hydrofit_version": "0.1.0", "fit_file": "nowhere/fit.yaml", "name": "two",
  "interrupted": false, "termination": "CONVERGENCE: test", "iterations": 4,
  "cost_before": 300.5, "cost_after": 1.25, "residuals": 60,
  "parameters_count": 2, "residual_variance": 0.01, "jacobian_rank": 2,
  "derivatives": "automatic",
  "iterations_history": [
    {"iteration": 0, "cost": 300.5, "cost_change": 0, "gradient_max_norm": 800,
     "step_norm": 0, "trust_region_radius": 10000, "step_is_successful": true},
    {"iteration": 1, "cost": 40.25, "cost_change": 260.25,
     "gradient_max_norm": 90, "step_norm": 0.4, "trust_region_radius": 30000,
     "step_is_successful": true},
    {"iteration": 2, "cost": 40.25, "cost_change": -3.5,
     "gradient_max_norm": 90, "step_norm": 0.2, "trust_region_radius": 15000,
     "step_is_successful": false},
    {"iteration": 3, "cost": 2.5, "cost_change": 37.75,
     "gradient_max_norm": 4, "step_norm": 0.1, "trust_region_radius": 45000,
     "step_is_successful": true},
    {"iteration": 4, "cost": 1.25, "cost_change": 1.25,
     "gradient_max_norm": 0.01, "step_norm": 0.001,
     "trust_region_radius": 135000, "step_is_successful": true}],
  "parameters": [
    {"name": "cd.columns", "unit": "-", "start": 0.5, "value": 0.987654,
     "std_error": 0.002, "ci95": [0.98373, 0.99157], "lower": 0, "upper": 3},
    {"name": "current_speed", "unit": "m/s", "start": 0.5, "value": 0.91,
     "std_error": 0.01, "ci95": [0.8904, 0.9296], "lower": 0, "upper": null}],
  "correlation": [[1, -0.625], [-0.625, 1]],
  "warnings": ["a test warning <with> markup & more"],
  "records": [{"name": "regular", "residual": "time_series", "channels": [
    {"column": "surge", "weight": 1, "samples": 30, "rmse": 0.1, "unit": "m",
     "nrmse": 0.02, "r2": 0.99},
    {"column": "tendon_t1_tension", "weight": 1e-6, "samples": 30,
     "rmse": 4e4, "unit": "N", "nrmse": 0.01, "r2": 0.98}]}],
  "wall_time_s": 1.5
}
)");
    std::string csv =
        "time [s],surge_measured [m],surge_before [m],surge_after [m],"
        "tendon_t1_tension_measured [N],tendon_t1_tension_before [N],"
        "tendon_t1_tension_after [N]\n";
    for (int i = 0; i < 30; ++i) {
      const double t = 0.5 * i, s = std::sin(0.9 * t);
      char row[256];
      std::snprintf(row, sizeof(row), "%g,%g,%g,%g,%g,%g,%g\n", t,
                    5 + s + 0.05 * std::cos(7.0 * i), 4 + 0.8 * s, 5 + s,
                    3.4e7 + 1e6 * s, 3.4e7 + 0.8e6 * s, 3.4e7 + 1e6 * s);
      csv += row;
    }
    tmp_->Write("fit/comparison_regular.csv", csv);
    tmp_->Write("fit/fitted_case_regular.yaml",
                "# fitted by a test\nname: x\n");
  }
  static void TearDownTestSuite() {
    delete tmp_;
    delete runs_;
    tmp_ = nullptr;
    runs_ = nullptr;
  }
  void SetUp() override {
    for (const CliRun& r : *runs_) {
      ASSERT_EQ(r.status, 0) << r.out << r.err;
    }
  }
  static fs::path Dir(const std::string& name) { return tmp_->path() / name; }

  // Runs `hydrofit report` on a copy of `name` (each test its own), checks
  // that it succeeds, that every figure is a PNG, that the HTML embeds each
  // one once and lists it; returns the HTML.
  static std::string ReportOf(const std::string& name,
                              const std::vector<std::string>& expected_pngs,
                              size_t* figures_out = nullptr) {
    const fs::path src = Dir(name);
    const fs::path dir = tmp_->path() / ("report_" + name);
    fs::remove_all(dir);
    fs::copy(src, dir, fs::copy_options::recursive);
    const CliRun r = Cli("report '" + dir.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.err, "") << "no messages on stderr with gnuplot present";
    const std::string html = ReadFile(dir / "report.html");
    EXPECT_FALSE(html.empty());
    EXPECT_FALSE(fs::exists(dir / "report.html.partial"));
    std::set<std::string> pngs;
    if (fs::is_directory(dir / "plots")) {
      for (const auto& e : fs::directory_iterator(dir / "plots")) {
        pngs.insert(e.path().filename().string());
        EXPECT_TRUE(IsPng(e.path())) << e.path();
        EXPECT_GT(fs::file_size(e.path()), 5000u) << e.path();
      }
    }
    for (const std::string& p : expected_pngs) {
      EXPECT_TRUE(pngs.count(p)) << name << ": no plots/" << p;
    }
    EXPECT_EQ(Count(html, "data:image/png;base64,"), pngs.size())
        << "one embedded image per PNG file";
    EXPECT_EQ(Count(html, "<figure "), pngs.size());
    for (const std::string& p : pngs) {
      // listed in the contents and under its figure
      EXPECT_EQ(Count(html, "<code>plots/" + p + "</code>"), 2u) << p;
      // the embedded bytes are the file's
      EXPECT_NE(html.find(report::Base64(ReadFile(dir / "plots" / p))),
                std::string::npos)
          << p;
    }
    EXPECT_NE(html.find("<table>"), std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("http://"), std::string::npos);
    EXPECT_EQ(html.find("https://"), std::string::npos);
    EXPECT_NE(r.out.find("report: " + (dir / "report.html").string()),
              std::string::npos)
        << r.out;
    if (figures_out != nullptr) *figures_out = pngs.size();
    return html;
  }

  static bool HaveGnuplot() { return !report::FindGnuplot("").empty(); }

  static TempDir* tmp_;
  static std::vector<CliRun>* runs_;
};

TempDir* ReportCli::tmp_ = nullptr;
std::vector<CliRun>* ReportCli::runs_ = nullptr;

#define REQUIRE_GNUPLOT()                                                     \
  if (!HaveGnuplot()) {                                                       \
    GTEST_SKIP() << "gnuplot not found (install gnuplot-nox): the figures "   \
                    "cannot be checked; the no-gnuplot path is tested apart"; \
  }

TEST_F(ReportCli, Simulate) {
  REQUIRE_GNUPLOT();
  const std::string html =
      ReportOf("sim", {"motions.png", "waves.png", "tendons.png"});
  EXPECT_NE(html.find("Statistics of the motions"), std::string::npos);
  EXPECT_NE(html.find("<td>tendon_t4_tension</td>"), std::string::npos);
  EXPECT_NE(html.find("Natural periods"), std::string::npos);
  EXPECT_NE(html.find("case.resolved.yaml"), std::string::npos);
  EXPECT_NE(html.find("name: ISSC TLP, regular 5 m 7 s"), std::string::npos)
      << "the resolved case is embedded";
  EXPECT_NE(html.find("<title>hydrofit report: ISSC TLP"), std::string::npos);
}

TEST_F(ReportCli, Irf) {
  REQUIRE_GNUPLOT();
  const std::string html =
      ReportOf("irf", {"irf_kernels.png", "irf_kernels_coupling.png",
                       "irf_added_mass.png", "irf_damping.png"});
  EXPECT_NE(html.find("A_inf Ogilvie"), std::string::npos);
  EXPECT_NE(html.find("issc_tlp_h450"), std::string::npos);
  EXPECT_NE(html.find("the tail past w_N"), std::string::npos)  // warnings
      << "irf.json's warnings are listed";
}

TEST_F(ReportCli, FitHandMade) {
  REQUIRE_GNUPLOT();
  const std::string html =
      ReportOf("fit", {"fit_convergence.png", "fit_comparison_regular.png",
                       "fit_correlation.png"});
  EXPECT_NE(html.find("<td>cd.columns</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"n\">0.987654</td>"), std::string::npos);
  EXPECT_NE(html.find("0.98373 .. 0.99157"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"n\">-0.625</td>"), std::string::npos);
  EXPECT_NE(html.find("a test warning &lt;with&gt; markup &amp; more"),
            std::string::npos);
  // the convergence table of iterations_history, the rejected step marked
  EXPECT_NE(html.find("Iterations (5 rows; fit.json, iterations_history)"),
            std::string::npos);
  EXPECT_EQ(Count(html, "  rejected\n"), 1u);
  EXPECT_EQ(Count(html, "  accepted\n"), 4u);
  EXPECT_EQ(html.find("has no iterations_history"), std::string::npos);
  EXPECT_LT(html.find("plots/fit_convergence.png"),
            html.find("plots/fit_comparison_regular.png"));
  EXPECT_NE(html.find("# fitted by a test"), std::string::npos);
  EXPECT_NE(html.find("nowhere/fit.yaml (not found from here"),
            std::string::npos);
}

TEST_F(ReportCli, Spectrum) {
  REQUIRE_GNUPLOT();
  const std::string html =
      ReportOf("spec", {"spectrum_psd.png", "spectrum_rao.png"});
  EXPECT_NE(html.find("Spectral moments"), std::string::npos);
  EXPECT_NE(html.find("Transfer functions against heave"), std::string::npos);
}

TEST_F(ReportCli, Decay) {
  REQUIRE_GNUPLOT();
  // the record path in decay.json is absolute here, so it is plotted too
  const std::string html =
      ReportOf("decay", {"decay_damping.png", "decay_record.png"});
  EXPECT_NE(html.find("Dimensional damping"), std::string::npos);
  EXPECT_NE(html.find("<td>B2</td>"), std::string::npos);
  EXPECT_NE(html.find("kind: quadratic_damping"), std::string::npos)
      << "fit_seed.yaml is embedded";
}

// A fit.json of an older hydrofit, without iterations_history: a note in
// place of the convergence figure.
TEST_F(ReportCli, FitWithoutIterationsHistory) {
  const fs::path dir = tmp_->path() / "fit_old";
  fs::remove_all(dir);
  fs::copy(Dir("fit"), dir);
  std::string js = ReadFile(dir / "fit.json");
  const size_t a = js.find("  \"iterations_history\"");
  const size_t b = js.find("  \"parameters\": [");
  ASSERT_TRUE(a != std::string::npos && b != std::string::npos && a < b);
  js.erase(a, b - a);
  tmp_->Write("fit_old/fit.json", js);
  const CliRun r = Cli("report '" + dir.string() + "' --no-plots");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 figures (2 not drawn)"), std::string::npos) << r.out;
  const std::string html = ReadFile(dir / "report.html");
  EXPECT_NE(html.find("this fit.json has no iterations_history"),
            std::string::npos);
  EXPECT_EQ(html.find("fit_convergence.png"), std::string::npos);
}

// The shipped sensitivity example (hydrofit sensitivity, run in the suite's
// set-up): tornado charts, sweeps, the tables and the inputs.
TEST_F(ReportCli, Sensitivity) {
  REQUIRE_GNUPLOT();
  size_t figures = 0;
  const std::string html = ReportOf(
      "sens", {"sensitivity_tornado.png", "sensitivity_sweeps.png"}, &figures);
  EXPECT_EQ(figures, 2u);
  const JsonValue j =
      report::ReadJsonFile((Dir("sens") / "sensitivity.json").string());
  EXPECT_NE(html.find("<title>hydrofit report: sensitivity " +
                      report::HtmlEscape(j.StringAt("name"))),
            std::string::npos);
  // one row per (statistic, parameter) with the derivative, elasticity and
  // rank of sensitivity.json
  const JsonValue* stats = j.Find("statistics");
  ASSERT_NE(stats, nullptr);
  ASSERT_EQ(stats->items().size(), 5u);
  size_t rows = 0;
  for (const JsonValue& st : stats->items()) {
    for (const JsonValue& e : st.Find("sensitivities")->items()) {
      const std::string row =
          "<td>" + st.StringAt("name") + "</td><td>" +
          e.StringAt("parameter") + "</td><td class=\"n\">" +
          e.Find("derivative")->ToText() + "</td>";
      EXPECT_NE(html.find(row), std::string::npos) << row;
      ++rows;
    }
  }
  EXPECT_EQ(rows, 15u);
  EXPECT_NE(html.find("Derivatives, elasticities and ranks"),
            std::string::npos);
  EXPECT_NE(html.find("Tornado charts"), std::string::npos);
  EXPECT_NE(html.find("kind: current_speed"), std::string::npos)
      << "params.yaml is embedded";
  EXPECT_NE(html.find("&quot;jet_passes&quot;"), std::string::npos)
      << "sensitivity.json is embedded";
  EXPECT_EQ(html.find("(not found from here"), std::string::npos);
  // the tornado has one panel per statistic, two to a row: 3 rows of 250 px
  // plus 60 px
  const std::string png =
      ReadFile(tmp_->path() / "report_sens" / "plots" /
               "sensitivity_tornado.png");
  ASSERT_GT(png.size(), 24u);
  const auto byte = [&](int k) { return static_cast<unsigned char>(png[k]); };
  EXPECT_EQ((byte(20) << 24) | (byte(21) << 16) | (byte(22) << 8) | byte(23),
            810);
}

// A seed study's report (issue 16): its table of statistics over the seeds
// as batch.json has them, the statistics per seed with their mean and
// interval, and the extremes on Gumbel paper (a max and a min; surge.std
// has no Gumbel fit).
TEST_F(ReportCli, BatchSeeds) {
  REQUIRE_GNUPLOT();
  size_t figures = 0;
  const std::string html = ReportOf(
      "batch_seeds", {"batch_statistics.png", "batch_gumbel.png"}, &figures);
  EXPECT_EQ(figures, 2u);
  EXPECT_NE(html.find("<title>hydrofit report: batch four seeds"),
            std::string::npos);
  const JsonValue j =
      report::ReadJsonFile((Dir("batch_seeds") / "batch.json").string());
  const JsonValue* st = j.Find("summary")->items()[0].Find("statistics");
  ASSERT_NE(st, nullptr);
  for (const char* name : {"tendon_t1_tension.max", "surge.min", "surge.std"}) {
    const JsonValue& v = *st->Find(name);
    const std::string row = "<tr><td>all runs</td><td>" + std::string(name) +
                            " [" + v.StringAt("unit") +
                            "]</td><td class=\"n\">4</td><td class=\"n\">" +
                            v.Find("mean")->ToText() + "</td>";
    EXPECT_NE(html.find(row), std::string::npos) << row;
  }
  // the Gumbel mode with its interval, as batch.json has them
  const JsonValue* gumbel = st->Find("surge.min")->Find("gumbel");
  const JsonValue* ci = gumbel->Find("most_probable_ci95");
  EXPECT_NE(html.find(gumbel->Find("most_probable")->ToText() + " (95 %: " +
                      ci->items()[0].ToText() + " .. " +
                      ci->items()[1].ToText() + "; scale " +
                      gumbel->Find("scale")->ToText() + ")"),
            std::string::npos);
  EXPECT_EQ(html.find("Runs that failed"), std::string::npos);
  EXPECT_EQ(html.find("did not finish"), std::string::npos);
  // the Gumbel paper: two panels (the max and the min) side by side
  const std::string png = ReadFile(tmp_->path() / "report_batch_seeds" /
                                   "plots" / "batch_gumbel.png");
  ASSERT_GT(png.size(), 24u);
  const auto byte = [&](int k) { return static_cast<unsigned char>(png[k]); };
  EXPECT_EQ((byte(20) << 24) | (byte(21) << 16) | (byte(22) << 8) | byte(23),
            380);
}

// A sea-state matrix's report: a group per sea state, the statistic against
// the first key with a line per value of the second, no Gumbel paper; and
// a batch with a failed run lists it with its error.
TEST_F(ReportCli, BatchMatrixAndAFailedRun) {
  REQUIRE_GNUPLOT();
  size_t figures = 0;
  const std::string html =
      ReportOf("batch_matrix", {"batch_statistics.png"}, &figures);
  EXPECT_EQ(figures, 1u);
  for (const char* group : {"waves.hs = 6, waves.tp = 12",
                            "waves.hs = 9, waves.tp = 15"}) {
    EXPECT_NE(html.find("<tr><td>" + std::string(group) +
                        "</td><td>surge.max [m]</td><td class=\"n\">1</td>"),
              std::string::npos)
        << group;
  }
  EXPECT_NE(html.find("Each statistic against waves.hs"), std::string::npos);
  // a batch that did not finish says so
  {
    const fs::path dir = tmp_->path() / "report_batch_matrix";
    std::string js = ReadFile(dir / "batch.json");
    const size_t at = js.find("\"complete\": true");
    ASSERT_NE(at, std::string::npos);
    js.replace(at, 16, "\"complete\": false");
    std::ofstream(dir / "batch.json") << js;
    const CliRun r = Cli("report '" + dir.string() + "' --no-plots");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(ReadFile(dir / "report.html").find("did not finish"),
              std::string::npos);
  }

  tmp_->Write("batch_failed.yaml",
              "case: " + (fs::path(HYDROFIT_SOURCE_DIR) /
                          "data/issc_tlp/bretschneider_current.yaml")
                             .string() +
                  "\nvary: {waves.hs: [6, -1]}\nstatistics: [surge.max]\n");
  const fs::path out = tmp_->path() / "batch_failed";
  const CliRun b = Cli("batch '" + (tmp_->path() / "batch_failed.yaml").string() +
                       "' --out '" + out.string() +
                       "' --quiet --report --set simulation.duration=40");
  EXPECT_EQ(b.status, 4) << b.out << b.err;
  EXPECT_NE(b.out.find("report:"), std::string::npos) << b.out;
  const std::string failed = ReadFile(out / "report.html");
  EXPECT_NE(failed.find("Runs that failed"), std::string::npos);
  EXPECT_NE(failed.find("<tr><td class=\"n\">2</td><td>waves.hs = -1</td>"
                        "<td>--set waves.hs=-1: waves.hs: must be positive"),
            std::string::npos);
}

TEST_F(ReportCli, SeveralOutputsInOneDirectoryAndOutAndTitle) {
  REQUIRE_GNUPLOT();
  const fs::path dir = tmp_->path() / "mixed";
  fs::remove_all(dir);
  fs::copy(Dir("spec"), dir);
  for (const char* f : {"decay.json", "decay_cycles.csv"}) {
    fs::copy(Dir("decay") / f, dir / f);
  }
  const fs::path out = tmp_->path() / "elsewhere" / "r.html";
  const CliRun r = Cli("report '" + dir.string() + "' --out '" + out.string() +
                       "' --title 'Two <things>' --width 600");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("spectrum, decay"), std::string::npos) << r.out;
  const std::string html = ReadFile(out);
  EXPECT_NE(html.find("<title>Two &lt;things&gt;</title>"), std::string::npos);
  EXPECT_TRUE(IsPng(out.parent_path() / "plots" / "spectrum_psd.png"));
  EXPECT_TRUE(IsPng(out.parent_path() / "plots" / "decay_damping.png"));
  // the PNG's IHDR width, big-endian at byte 16
  const std::string png =
      ReadFile(out.parent_path() / "plots" / "spectrum_psd.png");
  ASSERT_GT(png.size(), 24u);
  const auto byte = [&](int k) { return static_cast<unsigned char>(png[k]); };
  EXPECT_EQ((byte(16) << 24) | (byte(17) << 16) | (byte(18) << 8) | byte(19),
            600);
  EXPECT_EQ(Cli("report '" + dir.string() + "' --width 20").status, 1);
  EXPECT_FALSE(fs::exists(dir / "plots")) << "DIR itself is only read";
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_LT(html.find("id=\"spectrum\""), html.find("id=\"decay\""));
}

// --no-plots and a missing gnuplot: the report with its tables, no figures,
// exit 0; the missing gnuplot says so on stderr.
TEST_F(ReportCli, NoPlotsAndMissingGnuplot) {
  for (const bool missing : {false, true}) {
    SCOPED_TRACE(missing ? "HYDROFIT_GNUPLOT=/nonexistent" : "--no-plots");
    const fs::path dir = tmp_->path() / (missing ? "nognuplot" : "noplots");
    fs::remove_all(dir);
    fs::copy(Dir("fit"), dir);
    const CliRun r = missing ? Cli("report '" + dir.string() + "'",
                                   "HYDROFIT_GNUPLOT=/nonexistent/gnuplot")
                             : Cli("report '" + dir.string() + "' --no-plots");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    if (missing) {
      EXPECT_EQ(r.err,
                "hydrofit report: plots skipped: gnuplot not found; install "
                "gnuplot-nox (HYDROFIT_GNUPLOT=/nonexistent/gnuplot)\n");
    } else {
      EXPECT_EQ(r.err, "");
    }
    EXPECT_NE(r.out.find("0 figures (3 not drawn)"), std::string::npos)
        << r.out;
    const std::string html = ReadFile(dir / "report.html");
    EXPECT_EQ(Count(html, "data:image/png"), 0u);
    EXPECT_EQ(Count(html, "<div class=\"missing\">"), 3u);
    EXPECT_EQ(Count(html, "(not drawn)"), 3u);
    EXPECT_NE(html.find("<td>cd.columns</td>"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "plots"));
    if (missing) {
      EXPECT_NE(html.find("gnuplot was not found"), std::string::npos);
    }
  }
}

TEST_F(ReportCli, FailingGnuplotIsAnErrorWithItsMessages) {
  const fs::path fake = tmp_->Write(
      "fake_gnuplot.sh",
      "#!/bin/sh\necho 'line 7: undefined variable: oops' >&2\nexit 1\n");
  fs::permissions(fake, fs::perms::owner_all);
  const fs::path dir = tmp_->path() / "failing";
  fs::remove_all(dir);
  fs::copy(Dir("decay"), dir);
  const CliRun r = Cli("report '" + dir.string() + "'",
                       "HYDROFIT_GNUPLOT='" + fake.string() + "'");
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("exited with status 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 7: undefined variable: oops"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST_F(ReportCli, BadInput) {
  const fs::path empty = tmp_->path() / "empty";
  fs::create_directories(empty);
  CliRun r = Cli("report '" + empty.string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no hydrofit outputs found; expected timeseries.csv"),
            std::string::npos)
      << r.err;
  r = Cli("report /nonexistent/dir");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent/dir: no such directory"),
            std::string::npos)
      << r.err;
  const fs::path broken = tmp_->path() / "broken";
  tmp_->Write("broken/decay.json", "{\n  \"a\": [1, 2,\n}\n");
  r = Cli("report '" + broken.string() + "' --no-plots");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(broken.string() +
                       "/decay.json: line 3, column 1: syntax error while "
                       "parsing value - unexpected '}'"),
            std::string::npos)
      << r.err;
  r = Cli("report '" + empty.string() + "' --bogus");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown option '--bogus'"), std::string::npos);
  r = Cli("report --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: hydrofit report DIR"), std::string::npos);
  r = Cli("--help");
  EXPECT_NE(r.out.find("report DIR"), std::string::npos) << "listed in help";
}

// The report renders in a real browser without network access: a
// screenshot that is a real picture, no message on the page's console, and
// every image decoded (checked from a page that holds the report in a frame:
// each img complete with a natural width). scripts/setup.sh installs
// Debian's chromium; without it (another machine) the test is skipped.
TEST_F(ReportCli, RendersInHeadlessChromium) {
  std::string browser;
  for (const char* name : {"chromium", "chromium-browser"}) {
    if (!report::FindGnuplot(name).empty()) browser = name;  // on PATH
  }
  if (browser.empty()) {
    GTEST_SKIP() << "chromium (or chromium-browser) is not on PATH: the "
                    "headless render of report.html is not checked";
  }
  const fs::path dir = tmp_->path() / "chromium";
  fs::remove_all(dir);
  fs::copy(Dir("decay"), dir);
  ASSERT_EQ(Cli("report '" + dir.string() + "'").status, 0);
  const std::string headless =
      browser + " --headless --disable-gpu --no-sandbox --no-first-run ";
  const std::string url = "'file://" + (dir / "report.html").string() + "'";
  // the screenshot
  const fs::path shot = dir / "shot.png";
  std::string cmd = headless + "--screenshot='" + shot.string() +
                    "' --window-size=1000,1400 " + url + " > /dev/null 2>&1";
  int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  EXPECT_TRUE(IsPng(shot));
  EXPECT_GT(fs::file_size(shot), 10000u);
  // the console: headless Chromium logs each message as INFO:CONSOLE
  const fs::path log = dir / "console.txt";
  cmd = headless + "--enable-logging=stderr --v=0 --dump-dom " + url +
        " > /dev/null 2> '" + log.string() + "'";
  status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  std::istringstream console(testing::ReadFile(log));
  std::string line;
  while (std::getline(console, line)) {
    EXPECT_EQ(line.find(":CONSOLE"), std::string::npos) << line;
  }
  // the images, from a frame's parent
  {
    std::ofstream page(dir / "images.html");
    page << "<!DOCTYPE html><html><body><iframe id=\"f\" src=\"report.html\" "
            "width=\"1000\" height=\"1400\"></iframe><script>\n"
            "document.getElementById('f').onload = function () {\n"
            "  var imgs = this.contentDocument.images, bad = 0;\n"
            "  for (var i = 0; i < imgs.length; ++i) {\n"
            "    if (!imgs[i].complete || imgs[i].naturalWidth === 0) ++bad;\n"
            "  }\n"
            "  var p = document.createElement('pre');\n"
            "  p.id = 'result';\n"
            "  p.textContent = 'images ' + imgs.length + ' broken ' + bad;\n"
            "  document.body.appendChild(p);\n"
            "};\n</script></body></html>\n";
  }
  const fs::path dom = dir / "images_dom.html";
  cmd = headless + "--allow-file-access-from-files --virtual-time-budget=10000 "
                   "--dump-dom 'file://" +
        (dir / "images.html").string() + "' > '" + dom.string() +
        "' 2> /dev/null";
  status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  const std::string dumped = testing::ReadFile(dom);
  const std::regex result(R"(images (\d+) broken (\d+))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dumped, m, result)) << dumped.substr(0, 2000);
  const std::string html = testing::ReadFile(dir / "report.html");
  size_t expected_images = 0;
  for (size_t pos = html.find("<img"); pos != std::string::npos;
       pos = html.find("<img", pos + 1)) {
    ++expected_images;
  }
  EXPECT_GT(expected_images, 0u);
  EXPECT_EQ(std::stoul(m[1].str()), expected_images);
  EXPECT_EQ(m[2].str(), "0") << "images that did not load";
}

}  // namespace
}  // namespace hydrofit
