// End-to-end tests of the hydrofit command line: outputs of a successful
// run, exit codes and messages of bad input and of a diverged run, and that a
// failed run leaves nothing that looks complete.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <netcdf.h>

#include "hydrofit/fit_config.h"
#include "hydrofit/simulate.h"
#include "io/json.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

using testing::ReadFile;
using testing::RunCli;
using Result = testing::CliResult;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hydrofit_cli_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  // The shipped one-parameter fit shortened to 50 s (the solver's first
  // iteration takes a few seconds, so an interrupt sent at its first line
  // lands inside it): DIR/fit.yaml over DIR/short.yaml.
  fs::path ShortExampleFit() {
    const std::string example =
        testing::SourcePath("data/issc_tlp/fit_example");
    Write("short.yaml", "base: " + example + "/truth.yaml\n"
          "simulation:\n  duration: 50.0\n");
    return Write("fit.yaml",
        "records:\n  - name: regular\n    case: short.yaml\n"
        "    file: " + example + "/record.csv\n    window: [30.0, 50.0]\n"
        "    channels:\n      - column: surge\n"
        "parameters:\n  - kind: drag\n    group: columns\n    start: 0.5\n");
  }

  fs::path dir_;
};

const char kSmallCase[] = R"(name: small cylinder
environment:
  water_depth: 50.0
platform:
  mass: 402517.0
  cog: [0.0, 0.0, -3.0]
  radii_of_gyration: [3.0, 3.0, 3.5]
members:
  - name: hull
    end_a: [0.0, 0.0, -5.0]
    end_b: [0.0, 0.0, 5.0]
    diameter: 10.0
    cd: 1.0
    ca: 1.0
    end_ca: 0.6
    element_length: 0.5
waves:
  type: regular
  height: 1.0
  period: 6.0
current:
  speed: 0.5
simulation:
  duration: 30.0
  time_step: 0.05
  output_step: 0.1
  ramp_time: 5.0
  probes: [[10.0, 0.0]]
)";

TEST_F(CliTest, SimulateWritesAllOutputs) {
  const fs::path c = Write("case.yaml", kSmallCase);
  const fs::path out = dir_ / "out";
  const Result r = RunCli("simulate " + c.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("timeseries.csv"), std::string::npos) << r.output;

  const std::string csv = ReadFile(out / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("time [s],surge [m],sway [m],heave [m],roll [deg],"
                         "pitch [deg],yaw [deg],surge_vel [m/s]",
                         0),
            0u)
      << header;
  for (const char* col :
       {"wave_elevation [m]", "probe_1_elevation [m]", "fk_fx [N]",
        "inertia_fx [N]", "drag_fx [N]", "damping_fx [N]", "tendon_fx [N]",
        "added_mass_surge [kg]", "added_mass_pitch [kg m^2]",
        "heave_acc [m/s^2]"}) {
    EXPECT_NE(header.find(col), std::string::npos) << col;
  }
  // 30 s at 0.1 s: 301 rows plus the header
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 302);

  const std::string summary = ReadFile(out / "summary.json");
  for (const char* key :
       {"\"wall_time_s\"", "\"channels\"", "\"surge\": {\"unit\": \"m\", "
        "\"mean\"", "\"natural_periods_s\"", "\"hydrofit_version\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  }
  const std::string resolved = ReadFile(out / "case.resolved.yaml");
  EXPECT_NE(resolved.find("stretching: wheeler"), std::string::npos)
      << resolved;
  // no temporary files left behind
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos)
        << e.path();
  }

  // the resolved case runs as it is and gives the same time series
  const fs::path out2 = dir_ / "out2";
  const Result r2 = RunCli("simulate " + (out / "case.resolved.yaml").string() +
                           " --out " + out2.string() + " --quiet");
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_EQ(ReadFile(out2 / "timeseries.csv"), csv);
}

// The i-th comma-separated column of each line of a CSV text.
std::vector<std::string> CsvColumn(const std::string& csv, size_t column) {
  std::vector<std::string> out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    out.push_back(column < cells.size() ? cells[column] : "<missing>");
  }
  return out;
}

TEST_F(CliTest, SimulateChannelsSelectsColumnsByNameAndGlob) {
  // --channels heave,probe_*,drag_f?: time first, then the channels matched
  // in timeseries.csv's own order, each column the same text as in the full
  // run's file; summary.json keeps every channel and lists the columns
  const fs::path c = Write("case.yaml", kSmallCase);
  const fs::path all = dir_ / "all", some = dir_ / "some";
  ASSERT_EQ(RunCli("simulate " + c.string() + " --out " + all.string() +
                   " --quiet").status, 0);
  const Result r = RunCli("simulate " + c.string() + " --out " +
                          some.string() +
                          " --quiet --channels=drag_f?,heave,probe_*");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string full = ReadFile(all / "timeseries.csv");
  const std::string part = ReadFile(some / "timeseries.csv");
  const std::string header = part.substr(0, part.find('\n'));
  EXPECT_EQ(header,
            "time [s],heave [m],probe_1_elevation [m],drag_fx [N],"
            "drag_fy [N],drag_fz [N]");
  const std::string full_header = full.substr(0, full.find('\n'));
  size_t k = 0;
  for (const std::string& want :
       {"time [s]", "heave [m]", "probe_1_elevation [m]", "drag_fx [N]",
        "drag_fy [N]", "drag_fz [N]"}) {
    // the full file's column of that name
    size_t j = 0;
    for (std::string h = full_header; ; ++j) {
      const size_t comma = h.find(',');
      if (h.substr(0, comma) == want) break;
      ASSERT_NE(comma, std::string::npos) << want;
      h = h.substr(comma + 1);
    }
    EXPECT_EQ(CsvColumn(part, k), CsvColumn(full, j)) << want;
    ++k;
  }
  const std::string summary = ReadFile(some / "summary.json");
  EXPECT_NE(summary.find("\"timeseries_columns\": [\"time\", \"heave\", "
                         "\"probe_1_elevation\", \"drag_fx\", \"drag_fy\", "
                         "\"drag_fz\"]"),
            std::string::npos);
  EXPECT_NE(summary.find("\"wetted_volume\": {\"unit\""), std::string::npos);
}

TEST_F(CliTest, SimulateChannelsThatMatchNothingAreRefusedBeforeTheRun) {
  const fs::path c = Write("case.yaml", kSmallCase);
  const fs::path out = dir_ / "out";
  const Result r = RunCli("simulate " + c.string() + " --out " +
                          out.string() + " --channels heave,heav_acc");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--channels: 'heav_acc' matches no channel of this "
                          "case; expected a channel name or a glob"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("did you mean 'heave_acc'?"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  const Result e = RunCli("simulate " + c.string() + " --out " +
                          out.string() + " --channels heave,");
  EXPECT_EQ(e.status, 1);
  EXPECT_NE(e.output.find("no empty item"), std::string::npos) << e.output;
}

TEST_F(CliTest, SimulateOpenFastOutputReadsBackAsTheCsv) {
  // --openfast writes timeseries.out beside the CSV: OpenFAST's layout
  // (free text, Time and the names tab-separated, units in parentheses),
  // which hydrofit's own OpenFAST record reader reads back: every column's
  // name, unit (blanks spelled '-') and values equal the CSV's. Both print
  // 9 significant digits of the same double: 1e-8 relative.
  const fs::path c = Write("case.yaml", kSmallCase);
  const fs::path out = dir_ / "out";
  const Result r = RunCli("simulate " + c.string() + " --out " +
                          out.string() + " --quiet --openfast");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("OpenFAST:    " + (out / "timeseries.out").string()),
            std::string::npos)
      << r.output;
  const RecordTable csv = ReadRecord((out / "timeseries.csv").string());
  const RecordTable of = ReadRecord((out / "timeseries.out").string());
  EXPECT_EQ(of.format, "openfast");
  ASSERT_EQ(of.names, csv.names);
  ASSERT_EQ(of.columns.size(), csv.columns.size());
  for (size_t k = 0; k < csv.names.size(); ++k) {
    EXPECT_EQ(of.units[k], OpenFastUnit(csv.units[k])) << csv.names[k];
    const RecordUnit* a = FindRecordUnit(of.units[k]);
    const RecordUnit* b = FindRecordUnit(csv.units[k]);
    ASSERT_NE(a, nullptr) << of.units[k];
    ASSERT_NE(b, nullptr) << csv.units[k];
    EXPECT_EQ(a->si_factor, b->si_factor) << csv.names[k];
    ASSERT_EQ(of.columns[k].size(), csv.columns[k].size());
    for (size_t i = 0; i < csv.columns[k].size(); ++i) {
      EXPECT_NEAR(of.columns[k][i], csv.columns[k][i],
                  1e-8 * std::abs(csv.columns[k][i]) + 1e-300)
          << csv.names[k] << " row " << i;
    }
  }
  // with --channels, the same selection
  const fs::path some = dir_ / "some";
  ASSERT_EQ(RunCli("simulate " + c.string() + " --out " + some.string() +
                   " --quiet --openfast --channels heave,added_mass_pitch")
                .status,
            0);
  const RecordTable sel = ReadRecord((some / "timeseries.out").string());
  EXPECT_EQ(sel.names,
            (std::vector<std::string>{"time", "heave", "added_mass_pitch"}));
  EXPECT_EQ(sel.units[2], "kg-m^2");
}

TEST_F(CliTest, SimulateStatsFromSkipsTheStart) {
  // --stats-from 12: summary.json's statistics over the rows at t >= 12 s,
  // equal to those computed here from the CSV (its 9 digits: 1e-7 of the
  // std); --stats-from ramp starts at the case's ramp_time (5 s); a start
  // past the last row is refused before anything is written
  const fs::path c = Write("case.yaml", kSmallCase);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunCli("simulate " + c.string() + " --out " + out.string() +
                   " --quiet --stats-from 12").status, 0);
  const RecordTable t = ReadRecord((out / "timeseries.csv").string());
  size_t heave = 0;
  while (t.names[heave] != "heave") ++heave;
  double sum = 0.0, sum2 = 0.0, lo = 1e300;
  long n = 0;
  for (size_t i = 0; i < t.columns[0].size(); ++i) {
    if (t.columns[0][i] < 12.0 - 1e-9) continue;
    const double x = t.columns[heave][i];
    sum += x;
    sum2 += x * x;
    lo = std::min(lo, x);
    ++n;
  }
  const double mean = sum / n;
  const double std = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  EXPECT_EQ(n, 181);  // 12.0, 12.1, ..., 30.0
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"statistics_from_s\": 12,"), std::string::npos);
  EXPECT_NE(summary.find("\"time\": {\"unit\": \"s\", \"mean\": 21, "),
            std::string::npos)
      << summary.substr(summary.find("\"time\": {"), 80);
  const size_t at = summary.find("\"heave\": {\"unit\": \"m\", \"mean\": ");
  ASSERT_NE(at, std::string::npos);
  const double got_mean = std::stod(summary.substr(at + 31));
  const size_t s_at = summary.find("\"std\": ", at);
  const double got_std = std::stod(summary.substr(s_at + 7));
  EXPECT_NEAR(got_mean, mean, 1e-7 * std);
  EXPECT_NEAR(got_std, std, 1e-6 * std);

  const fs::path ramp = dir_ / "ramp";
  ASSERT_EQ(RunCli("simulate " + c.string() + " --out " + ramp.string() +
                   " --quiet --stats-from ramp").status, 0);
  EXPECT_NE(ReadFile(ramp / "summary.json").find("\"statistics_from_s\": 5,"),
            std::string::npos);

  const fs::path late = dir_ / "late";
  const Result r = RunCli("simulate " + c.string() + " --out " +
                          late.string() + " --stats-from 31");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--stats-from: got 31 s, expected at most the last "
                          "output time, 30 s (statistics over no row)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(late));
}

// A text attribute of a NetCDF variable ("" when absent).
std::string NcText(int id, int var, const char* name) {
  size_t len = 0;
  if (nc_inq_attlen(id, var, name, &len) != NC_NOERR) return "";
  std::string v(len, '\0');
  nc_get_att_text(id, var, name, v.data());
  return v;
}

TEST_F(CliTest, SimulateNetCdfHoldsTheCsvWithUnitsAndATimeCoordinate) {
  // --netcdf writes timeseries.nc beside the CSV: dimension time (the rows),
  // the coordinate time(time) [s], one variable per column with its units;
  // each value the double the CSV prints to 9 digits (1e-8 relative); the
  // file is part of the run's published set (complete.json)
  const fs::path c = Write("case.yaml", kSmallCase);
  const fs::path out = dir_ / "out";
  const Result r = RunCli("simulate " + c.string() + " --out " +
                          out.string() + " --quiet --netcdf");
  ASSERT_EQ(r.status, 0) << r.output;
  const RecordTable csv = ReadRecord((out / "timeseries.csv").string());
  int id = -1;
  ASSERT_EQ(nc_open((out / "timeseries.nc").c_str(), NC_NOWRITE, &id),
            NC_NOERR);
  int dim = -1;
  size_t rows = 0;
  ASSERT_EQ(nc_inq_dimid(id, "time", &dim), NC_NOERR);
  ASSERT_EQ(nc_inq_dimlen(id, dim, &rows), NC_NOERR);
  EXPECT_EQ(rows, csv.columns[0].size());
  int nvars = 0;
  ASSERT_EQ(nc_inq_nvars(id, &nvars), NC_NOERR);
  EXPECT_EQ(static_cast<size_t>(nvars), csv.names.size());
  for (size_t k = 0; k < csv.names.size(); ++k) {
    int var = -1;
    ASSERT_EQ(nc_inq_varid(id, csv.names[k].c_str(), &var), NC_NOERR)
        << csv.names[k];
    EXPECT_EQ(NcText(id, var, "units"), csv.units[k]) << csv.names[k];
    std::vector<double> v(rows);
    ASSERT_EQ(nc_get_var_double(id, var, v.data()), NC_NOERR);
    for (size_t i = 0; i < rows; ++i) {
      // the record reader's columns are SI (deg -> rad); the file's are in
      // the units it states
      const double printed = csv.columns[k][i] / csv.si_factor[k];
      EXPECT_NEAR(v[i], printed, 1e-8 * std::abs(v[i]) + 1e-300)
          << csv.names[k] << " row " << i;
    }
  }
  int time_var = -1;
  ASSERT_EQ(nc_inq_varid(id, "time", &time_var), NC_NOERR);
  EXPECT_EQ(NcText(id, time_var, "axis"), "T");
  EXPECT_EQ(NcText(id, NC_GLOBAL, "Conventions"), "CF-1.8");
  EXPECT_EQ(NcText(id, NC_GLOBAL, "title"), "small cylinder");
  nc_close(id);
  EXPECT_NE(ReadFile(out / "complete.json").find("timeseries.nc"),
            std::string::npos);
}

TEST_F(CliTest, ReportOptionWritesTheReportAndNeverFailsTheRun) {
  // --report: the run's outputs, then report.html beside them; without
  // gnuplot the report has no figures, a message says why, the run still
  // exits 0. (The report itself is tested in report_test.)
  const fs::path c = Write("case.yaml", kSmallCase);
  const fs::path out = dir_ / "out";
  Result r = RunCli("simulate " + c.string() + " --out " + out.string() +
                    " --quiet --report");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_NE(r.output.find("report:"), std::string::npos) << r.output;
  const fs::path bare = dir_ / "bare";
  r = RunCli("simulate " + c.string() + " --out " + bare.string() +
             " --quiet --report", "HYDROFIT_GNUPLOT=/nonexistent ");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(bare / "report.html"));
  EXPECT_FALSE(fs::exists(bare / "plots" / "motions.png"));
  EXPECT_NE(r.output.find("plots skipped"), std::string::npos) << r.output;
}

TEST_F(CliTest, BadInputNamesFileKeyAndValueAndWritesNothing) {
  std::string text = kSmallCase;
  text.replace(text.find("diameter: 10.0"), 14, "diameter: -10.0");
  const fs::path c = Write("bad.yaml", text);
  const fs::path out = dir_ / "out";
  const Result r = RunCli("simulate " + c.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.yaml:12"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("members[0].diameter"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("-10"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST_F(CliTest, UnreadableCaseFile) {
  const Result r = RunCli("simulate " + (dir_ / "missing.yaml").string() +
                          " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("missing.yaml"), std::string::npos) << r.output;
}

TEST_F(CliTest, DivergenceKeepsOnlyAPartialSeries) {
  std::string text = kSmallCase;
  // a negative heave stiffness beyond the hydrostatic one: statically
  // unstable, the heave grows like exp(2.6 t) until it passes the limit
  text += "restoring:\n  stiffness_matrix: [[0,0,0,0,0,0],[0,0,0,0,0,0],"
          "[0,0,-5.0e6,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]\n";
  text.replace(text.find("duration: 30.0"), 14, "duration: 600.0");
  const fs::path c = Write("diverge.yaml", text);
  const fs::path out = dir_ / "out";
  const Result r = RunCli("simulate " + c.string() + " --out " + out.string() +
                          " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("diverged at t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("heave"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "timeseries.csv.partial"));
}

// Runs `hydrofit ARGS...` with stderr on a pipe, sends `signal`
// `interrupts` times (50 ms apart) once `trigger` has appeared on stderr,
// and returns the wait status (-1 if the trigger never came); *err gets
// stderr.
int Interrupted(const std::vector<std::string>& args, const std::string& trigger,
                int signal, int interrupts, std::string* err_text = nullptr) {
  int err[2];
  if (pipe(err) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(err[1], 2);
    close(err[0]);
    close(err[1]);
    if (!freopen("/dev/null", "w", stdout)) _exit(127);
    std::vector<char*> argv = {const_cast<char*>(HYDROFIT_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(HYDROFIT_CLI, argv.data());
    _exit(127);
  }
  close(err[1]);
  std::string seen;
  char buf[512];
  ssize_t n;
  bool sent = false;
  while ((n = read(err[0], buf, sizeof(buf))) > 0) {
    seen.append(buf, n);
    if (!sent && seen.find(trigger) != std::string::npos) {
      for (int i = 0; i < interrupts; ++i) {
        kill(pid, signal);
        usleep(50000);
      }
      sent = true;
    }
  }
  close(err[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (err_text != nullptr) *err_text = seen;
  return sent ? status : -1;
}

// `hydrofit fit FIT --out OUT`, interrupted by `signal` once the solver's
// first iteration line has appeared.
int FitInterrupted(const fs::path& fit, const fs::path& out, int interrupts,
                   int signal = SIGINT) {
  return Interrupted({"fit", fit.string(), "--out", out.string()},
                     "iteration   0", signal, interrupts);
}

TEST_F(CliTest, CtrlCKeepsTheBestEstimateAndASecondOneAborts) {
  const fs::path fit = ShortExampleFit();
  const int once = FitInterrupted(fit, dir_ / "once", 1);
  ASSERT_TRUE(WIFEXITED(once)) << once;
  EXPECT_EQ(WEXITSTATUS(once), 0);
  const std::string json = ReadFile(dir_ / "once" / "fit.json");
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
  EXPECT_TRUE(fs::exists(dir_ / "once" / "fitted_case.yaml"));

  const int twice = FitInterrupted(fit, dir_ / "twice", 2);
  ASSERT_TRUE(WIFSIGNALED(twice)) << twice;
  EXPECT_EQ(WTERMSIG(twice), SIGINT);
  EXPECT_FALSE(fs::exists(dir_ / "twice" / "fit.json"));
}

// SIGTERM (a batch scheduler's wall-time limit) is Ctrl-C for fit (issue
// 17: it lost the whole fit): the best estimate so far is written, exit 0.
TEST_F(CliTest, SigtermDuringAFitKeepsTheBestEstimate) {
  const fs::path fit = ShortExampleFit();
  const int status = FitInterrupted(fit, dir_ / "term", 1, SIGTERM);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const std::string json = ReadFile(dir_ / "term" / "fit.json");
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
}

// simulate stops cleanly on SIGTERM or Ctrl-C (issue 17: it had no handler):
// the run ends at its next output step, nothing is written and no temporary
// file is left, the message says when, and the exit status is 128 + the
// signal. The ISSC TLP's regular-wave case lengthened to 20000 s (about a
// minute), interrupted at its first progress line (after 2 s).
// A batch stopped by Ctrl-C (issue 16): no new run starts, the running one
// stops, batch.csv and batch.json list what finished with complete: false
// and no complete.json, exit 130; --resume keeps the finished runs and runs
// the rest. Six seeds of the Bretschneider case at 300 s, one at a time,
// interrupted when the first has finished.
TEST_F(CliTest, CtrlCStopsABatchAndResumeRunsTheRest) {
  Write("seeds.yaml",
        "case: " +
            testing::SourcePath("data/issc_tlp/bretschneider_current.yaml") +
            "\nvary:\n  waves.seed: [1, 2, 3, 4, 5, 6]\n"
            "statistics: [surge.max]\n");
  const fs::path out = dir_ / "batch";
  const std::vector<std::string> args = {
      "batch", (dir_ / "seeds.yaml").string(), "--out", out.string(),
      "--threads", "1", "--set", "simulation.duration=300"};
  std::string err;
  const int status = Interrupted(args, "run 1 of 6 ok", SIGINT, 1, &err);
  ASSERT_TRUE(WIFEXITED(status)) << status << err;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << err;
  EXPECT_NE(err.find("runs finished; "), std::string::npos) << err;
  EXPECT_NE(err.find("rerun with --resume"), std::string::npos) << err;
  const std::string js = ReadFile(out / "batch.json");
  EXPECT_NE(js.find("\"complete\": false"), std::string::npos) << js;
  EXPECT_FALSE(fs::exists(out / "complete.json"));
  const std::string csv = ReadFile(out / "batch.csv");
  EXPECT_NE(csv.find("\n1,ok,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",not_run,"), std::string::npos) << csv;

  std::vector<std::string> resume = {"batch", (dir_ / "seeds.yaml").string(),
                                     "--out", out.string(), "--set",
                                     "simulation.duration=300"};
  resume.push_back("--resume");
  resume.push_back("--quiet");
  std::string line;
  for (const std::string& a : resume) line += "'" + a + "' ";
  const Result again = RunCli(line);
  EXPECT_EQ(again.status, 0) << again.output;
  const std::string done = ReadFile(out / "batch.csv");
  EXPECT_NE(done.find("\n1,resumed,1,"), std::string::npos) << done;
  EXPECT_NE(done.find("\n6,ok,6,"), std::string::npos) << done;
  EXPECT_TRUE(fs::exists(out / "complete.json"));
}

// sensitivity stops cleanly on Ctrl-C too (it took the default action):
// its run ends within 100 steps, nothing is written, exit 130.
TEST_F(CliTest, CtrlCStopsASensitivityRunAndWritesNothing) {
  const std::string folder =
      testing::SourcePath("data/issc_tlp/sensitivity_example");
  const fs::path out = dir_ / "sens";
  std::string err;
  const int status = Interrupted(
      {"sensitivity", folder + "/case.yaml", "--params", folder + "/params.yaml",
       "--no-sweep", "--set", "simulation.duration=20000", "--out",
       out.string()},
      "sensitivity: nominal run", SIGINT, 1, &err);
  ASSERT_TRUE(WIFEXITED(status)) << status << err;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << err;
  EXPECT_NE(err.find("sensitivity: interrupted at t = "), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(out / "sensitivity.json"));
}

TEST_F(CliTest, SigtermStopsASimulationAndWritesNothing) {
  Write("long.yaml", "base: " +
        testing::SourcePath("data/issc_tlp/regular_current.yaml") +
        "\nsimulation:\n  duration: 20000.0\n");
  const fs::path out = dir_ / "sim";
  std::string err;
  const int status =
      Interrupted({"simulate", (dir_ / "long.yaml").string(), "--out",
                   out.string()},
                  "simulate: t = ", SIGTERM, 1, &err);
  ASSERT_TRUE(WIFEXITED(status)) << status << err;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_NE(err.find("hydrofit simulate: interrupted by SIGTERM at t = "),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos)
        << e.path();
  }
}

TEST_F(CliTest, HelpTexts) {
  Result r = RunCli("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("simulate CASE.yaml --out DIR"), std::string::npos);
  r = RunCli("simulate --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("DIR/timeseries.csv"), std::string::npos);
  EXPECT_NE(r.output.find("DIR/summary.json"), std::string::npos);
  EXPECT_NE(r.output.find("DIR/case.resolved.yaml"), std::string::npos);
  r = RunCli("frobnicate");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos);
  r = RunCli("simulate only_a_case.yaml");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--out DIR"), std::string::npos);
}

TEST_F(CliTest, IrfWritesKernelsAndReconstruction) {
  // the WAMIT hemisphere (radius 1 m, heave): A33(inf) by Ogilvie within
  // 1 % of Hulme's 0.5 (2/3) pi rho a^3 (radiation_test checks the numbers;
  // here that the command writes them where it says)
  const fs::path out = dir_ / "irf";
  const Result r = RunCli("irf " + testing::SourcePath("data/hemisphere_r1_wamit/sphere") +
                          " --out " + out.string() + " --extent 30");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string kernel = ReadFile(out / "kernel.csv");
  EXPECT_EQ(kernel.rfind("tau [s],L11 [kg/s^2],", 0), 0u) << kernel.substr(0, 80);
  EXPECT_NE(kernel.find("L33 [kg/s^2]"), std::string::npos);
  EXPECT_NE(kernel.find("L55 [kg m^2/s^2]"), std::string::npos);
  // 30 s at 0.05 s: 601 rows and the header
  EXPECT_EQ(std::count(kernel.begin(), kernel.end(), '\n'), 602);
  const std::string rec = ReadFile(out / "reconstruction.csv");
  EXPECT_NE(rec.find("A33_database [kg],A33_kernel [kg],A33_error [-]"),
            std::string::npos);
  const json::Json js =
      json::Parse(ReadFile(out / "irf.json"), "irf.json");
  // the 6x6 matrix, row by row
  const json::Json& a_inf = js.at("added_mass_infinite_ogilvie");
  std::vector<double> values;
  for (const json::Json& row : a_inf) {
    for (const json::Json& x : row) values.push_back(x.get<double>());
  }
  ASSERT_EQ(values.size(), 36u) << a_inf;
  const double a33 = values[2 * 6 + 2];
  const double hulme = 0.5 * 2.0 / 3.0 * testing::kPi * 1025.0;
  EXPECT_NEAR(a33, hulme, 0.01 * hulme) << a_inf;
}

TEST_F(CliTest, IrfStateSpaceReportsTheRealization) {
  // --state-space: the realization of the hemisphere's kernel tapered at
  // 10 s, in irf.json (orders, errors, passivity), state_space.csv (the
  // tapered kernel beside its approximation) and the summary line; the
  // existing outputs keep their names and columns
  const fs::path out = dir_ / "irf_ss";
  const Result r = RunCli(
      "irf " + testing::SourcePath("data/hemisphere_r1_wamit/sphere") +
      " --out " + out.string() + " --extent 20 --state-space --tau-max 10");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("realization: 9 entries, total order"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("L33:"), std::string::npos) << r.output;
  const std::string js = ReadFile(out / "irf.json");
  EXPECT_EQ(json::Parse(js, "irf.json").at("state_space").at("tau_max_s"), 10)
      << js;
  for (const char* key : {"\"total_order\": ", "\"max_error\": ",
                          "\"entry\": \"L33\"", "\"passivity\"",
                          "\"min_damping_omega_rad_s\"",
                          "\"added_mass_infinite_ogilvie\": "}) {
    EXPECT_NE(js.find(key), std::string::npos) << key;
  }
  const std::string csv = ReadFile(out / "state_space.csv");
  EXPECT_EQ(csv.rfind("tau [s],L11_tapered [kg/s^2],L11_state_space [kg/s^2],",
                      0),
            0u)
      << csv.substr(0, 120);
  EXPECT_NE(csv.find("L55_tapered [kg m^2/s^2],L55_state_space [kg m^2/s^2]"),
            std::string::npos);
  // 20 s at 0.05 s: 401 rows and the header
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 402);
  const std::string kernel = ReadFile(out / "kernel.csv");
  EXPECT_EQ(kernel.rfind("tau [s],L11 [kg/s^2],", 0), 0u);
  // a tau_max past the kernel is refused
  const Result bad = RunCli(
      "irf " + testing::SourcePath("data/hemisphere_r1_wamit/sphere") +
      " --out " + (dir_ / "irf_bad").string() +
      " --extent 20 --state-space --tau-max 30");
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("--tau-max = 30 s; expected 0 < tau_max <= the "
                            "kernel extent 20 s"),
            std::string::npos)
      << bad.output;
}

TEST_F(CliTest, IrfBadDatabaseAndFlags) {
  Result r = RunCli("irf " + (dir_ / "nothing").string() + " --out " +
                    (dir_ / "o").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("nothing.1"), std::string::npos) << r.output;
  r = RunCli("irf x --out y --dt fast");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--dt: got 'fast', expected a number"),
            std::string::npos)
      << r.output;
  r = RunCli("irf --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("DIR/reconstruction.csv"), std::string::npos);
}

// --threads takes a whole number from 1 to 1024, on fit and sensitivity
TEST_F(CliTest, ThreadsFlag) {
  for (const char* bad : {"0", "two", "2000", "2.5"}) {
    Result r = RunCli("fit f.yaml --out " + (dir_ / "o").string() +
                      " --threads=" + bad);
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_NE(r.output.find("hydrofit fit: --threads: got '" +
                            std::string(bad) + "', expected a whole number"),
              std::string::npos)
        << r.output;
  }
  // an empty value is a missing one
  Result r = RunCli("fit f.yaml --out " + (dir_ / "o").string() + " --threads=");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("hydrofit fit: --threads needs a value (N); see "
                          "'hydrofit fit --help'"),
            std::string::npos)
      << r.output;
  r = RunCli("sensitivity c.yaml --params p.yaml --out o --threads -1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("hydrofit sensitivity: --threads: got '-1'"),
            std::string::npos)
      << r.output;
  r = RunCli("fit --help");
  EXPECT_NE(r.output.find("--threads N"), std::string::npos);
}

TEST_F(CliTest, PotentialMethodRunWritesRadiationAndDiffraction) {
  // the shipped regular-wave case by the potential method, shortened
  std::string text = "base: " +
      testing::SourcePath("data/issc_tlp/regular_current_potential.yaml") +
      "\nsimulation:\n  duration: 20.0\n";
  const fs::path c = Write("p.yaml", text);
  const fs::path out = dir_ / "p";
  const Result r = RunCli("simulate " + c.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = ReadFile(out / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find("radiation_fx [N]"), std::string::npos);
  EXPECT_NE(header.find("diffraction_my [N m]"), std::string::npos);
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"method\": \"potential\""), std::string::npos);
  EXPECT_NE(summary.find("\"excitation\": \"total_minus_fk"),
            std::string::npos);
  const json::Json a_inf = json::Parse(summary, "summary.json")
                               .at("potential")
                               .at("added_mass_infinite_database");
  ASSERT_EQ(a_inf.size(), 6u) << a_inf;  // the database's 6x6 rows
  EXPECT_EQ(a_inf[0].size(), 6u) << a_inf;
  // the resolved case names the database by an absolute path and runs
  const std::string resolved = ReadFile(out / "case.resolved.yaml");
  EXPECT_NE(resolved.find("database: /"), std::string::npos) << resolved;
  const Result r2 = RunCli("simulate " + (out / "case.resolved.yaml").string() +
                           " --out " + (dir_ / "p2").string() + " --quiet");
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_EQ(ReadFile(dir_ / "p2" / "timeseries.csv"), csv);
}

}  // namespace
}  // namespace hydrofit
