// hydrofit fit and hydrofit record end to end, on the shipped worked example
// (data/issc_tlp/fit_example): the columns' C_d from a record made with
// C_d = 1.0 plus 5 % noise, started at 0.5.

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hydrofit/report.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

using testing::ReadFile;
using testing::RunCli;
using Result = testing::CliResult;

// The number after "key": in a JSON text, from position `from`.
double JsonValue(const std::string& js, const std::string& key, size_t from = 0) {
  const size_t p = js.find("\"" + key + "\": ", from);
  EXPECT_NE(p, std::string::npos) << key;
  return std::stod(js.substr(p + key.size() + 4));
}

TEST(FitJob, ChannelMapUndoesASignAnOffsetAndUnits) {
  // The shipped record rewritten as a lab might log it: surge in mm with
  // the opposite sign and a zero 250 mm off (its mean over the first 4 s,
  // before the ramped waves move the platform, taken out by offset.calm).
  // With scale -1 and that offset the measured column of
  // comparison_regular.csv is the original record's surge, less its own
  // mean over those 4 s (to 1e-6 m: the digits of the two CSV files).
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_job_map_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string example = testing::SourcePath("data/issc_tlp/fit_example");
  std::ifstream in(example + "/record.csv");
  std::ofstream rec(dir / "lab.csv");
  std::string line;
  std::vector<double> t, surge;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("time", 0) == 0) {
      rec << "time [s],surge_lab [mm]\n";
      continue;
    }
    std::stringstream ss(line);
    std::string a, b;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    t.push_back(std::stod(a));
    surge.push_back(std::stod(b));
    rec.precision(12);
    rec << t.back() << "," << -1e3 * (surge.back() + 0.25) << "\n";
  }
  rec.close();
  double calm = 0.0;
  int n_calm = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= 4.0) {
      calm += surge[i];
      ++n_calm;
    }
  }
  calm /= n_calm;
  {
    std::ofstream c(dir / "short.yaml");
    c << "base: " << example << "/truth.yaml\nsimulation:\n  duration: 30.0\n";
    std::ofstream f(dir / "fit.yaml");
    f << "records:\n  - name: regular\n    case: short.yaml\n"
         "    file: lab.csv\n    window: [20.0, 30.0]\n    channels:\n"
         "      - column: surge_lab\n        quantity: surge\n"
         "        scale: -1\n        offset: {calm: [0.0, 4.0]}\n"
         "parameters:\n  - kind: drag\n    group: columns\n    start: 1.0\n"
         "solver:\n  max_iterations: 1\n";
  }
  const Result r = RunCli("fit " + (dir / "fit.yaml").string() + " --out " +
                          (dir / "out").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream cmp(dir / "out" / "comparison_regular.csv");
  std::getline(cmp, line);  // header
  int rows = 0;
  double worst = 0.0;
  while (std::getline(cmp, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string a, b;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    const double time = std::stod(a), measured = std::stod(b);
    const size_t k = static_cast<size_t>(
        std::find_if(t.begin(), t.end(),
                     [&](double x) { return std::abs(x - time) < 1e-9; }) -
        t.begin());
    ASSERT_LT(k, t.size()) << time;
    worst = std::max(worst, std::abs(measured - (surge[k] - calm)));
    ++rows;
  }
  EXPECT_GT(rows, 10);
  EXPECT_LT(worst, 1e-6);
  fs::remove_all(dir);
}

// Writes DIR/NAME a fit file on the shipped worked example
// (data/issc_tlp/fit_example: truth.yaml and record.csv over 40-120 s),
// with the channels (one "- column: X" line each) and the columns' C_d
// parameter lines after "group: columns" (start, bounds), and returns its
// path.
fs::path ExampleFit(const fs::path& dir, const std::string& name,
                    const std::vector<std::string>& columns,
                    const std::string& drag_lines) {
  const std::string example =
      testing::SourcePath("data/issc_tlp/fit_example");
  std::ofstream f(dir / name);
  f << "records:\n  - name: regular\n    case: " << example
    << "/truth.yaml\n    file: " << example
    << "/record.csv\n    window: [40.0, 120.0]\n    channels:\n";
  for (const std::string& c : columns) f << "      - column: " << c << "\n";
  f << "parameters:\n  - kind: drag\n    group: columns\n" << drag_lines;
  return dir / name;
}

// A fit whose start values make the simulation diverge says so (issue 17:
// it printed "diverged at trial parameters; the solver will step back" and
// then "failed at the solution"): the shipped example started at
// C_d = 1e7, exit 2, the record, the parameter and its start named.
TEST(FitJob, AFitThatDivergesAtItsStartSaysSo) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_job_start_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ExampleFit(dir, "fit.yaml", {"surge"}, "    start: 1e7\n    upper: 1e8\n");
  const Result r = RunCli("fit " + (dir / "fit.yaml").string() + " --out " +
                          (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("fit: record 'regular': the simulation diverged at "
                          "the start values (cd.columns = 1e+07)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("will step back"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("failed at the solution"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "fit.json"));
  fs::remove_all(dir);
}

TEST(FitJob, AParameterEndingOnItsBoundIsMarkedAndWarned) {
  // The shipped record (true C_d 1.0) fitted with C_d capped at 0.8: the
  // solver holds it on the cap (stderr says so), fit.json marks it
  // at_bound "upper", and a warning says it rests there.
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_job_bound_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ExampleFit(dir, "fit.yaml", {"surge", "pitch"},
             "    start: 0.5\n    upper: 0.8\n");
  const Result r = RunCli("fit " + (dir / "fit.yaml").string() + " --out " +
                          (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fit: holding cd.columns at its upper bound 0.8"),
            std::string::npos)
      << r.output;
  const std::string js = ReadFile(dir / "out" / "fit.json");
  const report::JsonValue fit =
      report::ParseJson(js, (dir / "out" / "fit.json").string());
  const report::JsonValue& p = fit.Find("parameters")->items()[0];
  EXPECT_EQ(p.NumberAt("value"), 0.8);
  ASSERT_NE(p.Find("at_bound"), nullptr);
  ASSERT_TRUE(p.Find("at_bound")->is_string());
  EXPECT_EQ(p.Find("at_bound")->string(), "upper");
  EXPECT_NE(js.find("cd.columns = 0.8 rests on its upper bound"),
            std::string::npos)
      << js;
  fs::remove_all(dir);
}

// A fitted tau_max is checked for passivity at the fitted value (issue 12,
// item 3): the ISSC TLP by the potential method in calm water, a surge
// decay from 2 m (no current; 150 s, about 1.5 cycles), recorded by
// `hydrofit record` at tau_max 30 s (where the memory is active in surge,
// passivity_test) and fitted for tau_max started at 32 s within
// [28, 36] s. The record holds the truth, so the fit lands near 30 s, where
// the memory is active too: the fit's warnings say so, naming the
// parameter, its fitted value, the record and surge.
TEST(FitJob, AFittedTauMaxIsCheckedForPassivity) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_job_passive_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "decay.yaml");
    f << "base: "
      << testing::SourcePath("data/issc_tlp/regular_current_potential.yaml")
      << "\nwaves:\ncurrent:\nsimulation:\n  duration: 150.0\n"
         "  output_step: 1.0\n  initial_displacement: {surge: 2.0}\n";
  }
  const Result rec = RunCli("record " + (dir / "decay.yaml").string() +
                            " --channels surge --noise 0.01 --seed 3 --out " +
                            (dir / "record.csv").string());
  ASSERT_EQ(rec.status, 0) << rec.output;
  {
    std::ofstream f(dir / "fit.yaml");
    f << "records:\n  - name: decay\n    case: decay.yaml\n"
         "    file: record.csv\n    channels:\n      - column: surge\n"
         "parameters:\n  - kind: tau_max\n    start: 32.0\n"
         "    lower: 28.0\n    upper: 36.0\n";
  }
  const Result r = RunCli("fit " + (dir / "fit.yaml").string() + " --out " +
                          (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string js = ReadFile(dir / "out" / "fit.json");
  const size_t w = js.find("tau_max fitted to ");
  ASSERT_NE(w, std::string::npos) << js;
  const std::string line = js.substr(w, js.find('\n', w) - w);
  std::printf("%s\n", line.substr(0, 120).c_str());
  EXPECT_NE(line.find("record decay: radiation memory active"),
            std::string::npos) << line;
  EXPECT_NE(line.find("surge B11"), std::string::npos) << line;
  fs::remove_all(dir);
}

// Residual whiteness: the shipped record (white noise on the truth) fitted
// with C_d free leaves white residuals (fit.json: lag-1 autocorrelation
// within 4 / sqrt(n) of 0, Ljung-Box p above the 1 % warning level; the
// record's noise is fixed, so this is one draw, p 0.1-0.7 when written);
// with C_d held at 0.8 (truth 1.0) the misfit is structure at the wave
// period: both channels' Ljung-Box p fall far below 1e-6 (1e-10 and 1e-127
// when written), pitch's lag-1 autocorrelation (0.28) is above the 2-sigma
// white bound 2 / sqrt(161) = 0.16, and a warning names the record, the
// channel and the frequency of the structure.
TEST(FitJob, ResidualsThatAreNotWhiteAreWarned) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_job_white_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto fit = [&](const std::string& name, const std::string& bound) {
    ExampleFit(dir, name + ".yaml", {"surge", "pitch"}, "    start: 0.5\n" + bound);
    const Result r = RunCli("fit " + (dir / (name + ".yaml")).string() +
                            " --out " + (dir / name).string() + " --quiet");
    EXPECT_EQ(r.status, 0) << r.output;
    const std::string path = (dir / name / "fit.json").string();
    return std::make_pair(ReadFile(path), r.output);
  };
  const auto [free_js, free_out] = fit("free", "");

  EXPECT_EQ(free_js.find("residuals not white"), std::string::npos) << free_js;
  const report::JsonValue free_fit = report::ParseJson(free_js, "free");
  for (const report::JsonValue& ch :
       free_fit.Find("records")->items()[0].Find("channels")->items()) {
    const double n = ch.NumberAt("samples");
    EXPECT_LT(std::abs(ch.NumberAt("residual_lag1_autocorrelation")),
              4.0 / std::sqrt(n));
    EXPECT_GE(ch.Find("ljung_box")->NumberAt("p_value"), 0.01);
    EXPECT_EQ(ch.Find("ljung_box")->NumberAt("lags"), 20);
  }
  const auto [held_js, held_out] = fit("held", "    upper: 0.8\n");
  const report::JsonValue held_fit = report::ParseJson(held_js, "held");
  const std::vector<report::JsonValue>& held_channels =
      held_fit.Find("records")->items()[0].Find("channels")->items();
  for (const report::JsonValue& ch : held_channels) {
    EXPECT_LT(ch.Find("ljung_box")->NumberAt("p_value"), 1e-6);
  }
  EXPECT_GT(held_channels[1].NumberAt("residual_lag1_autocorrelation"),
            2.0 / std::sqrt(held_channels[1].NumberAt("samples")));
  // where: too little drag misses the drag's odd harmonics; pitch's
  // residual spectrum peaks at the third, 3 / 7 s = 0.43 Hz, within one
  // Welch bin (8 segments of 80 s / 4.5: 0.057 Hz), well above its median
  const report::JsonValue* pitch_spectrum =
      held_channels[1].Find("residual_spectrum");
  ASSERT_NE(pitch_spectrum, nullptr);
  ASSERT_TRUE(pitch_spectrum->is_object());
  EXPECT_NEAR(pitch_spectrum->NumberAt("peak_hz"), 3.0 / 7.0, 0.06);
  EXPECT_GT(pitch_spectrum->NumberAt("peak_over_median"), 10.0);
  EXPECT_EQ(pitch_spectrum->Find("frequency_hz")->items().size(),
            pitch_spectrum->Find("residual")->items().size());
  EXPECT_NE(held_js.find("channel pitch: residuals not white"), std::string::npos);
  EXPECT_NE(held_js.find("the model misses structure at 0.457 Hz"),
            std::string::npos)
      << held_js;
  for (const char* channel : {"surge", "pitch"}) {
    EXPECT_NE(held_js.find(std::string("record regular, channel ") + channel +
                           ": residuals not white"),
              std::string::npos)
        << held_js;
  }
  fs::remove_all(dir);
}

// hydrofit fit --profile: the shipped record with C_d free, its profile-
// likelihood interval in fit.json close to value +- 1.96 SE for this nearly
// linear one-parameter problem (within 10 % of the half-width), printed;
// an unknown name is refused before the fit, which then writes nothing.
TEST(FitJob, ProfileIntervalOnTheCommandLine) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_job_profile_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ExampleFit(dir, "free.yaml", {"surge", "pitch"}, "    start: 0.5\n");
  {
    const Result r = RunCli("fit " + (dir / "free.yaml").string() + " --out " +
                            (dir / "profiled").string() +
                            " --quiet --profile cd.columns");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("cd.columns                   profile 95 % "
                            "interval ["),
              std::string::npos)
        << r.output;
    const report::JsonValue js = report::ParseJson(
        ReadFile(dir / "profiled" / "fit.json"), "profiled");
    const report::JsonValue& p = js.Find("parameters")->items()[0];
    const report::JsonValue* profile = p.Find("profile");
    ASSERT_NE(profile, nullptr);
    ASSERT_TRUE(profile->is_object());
    const double half = 1.96 * p.NumberAt("std_error");
    const std::vector<report::JsonValue>& ci = profile->Find("ci95")->items();
    EXPECT_NEAR(ci[0].number(), p.NumberAt("value") - half, 0.1 * half);
    EXPECT_NEAR(ci[1].number(), p.NumberAt("value") + half, 0.1 * half);
    EXPECT_FALSE(profile->Find("lower_at_bound")->bool_value());
    EXPECT_GE(profile->Find("points")->items().size(), 2u);
    const Result bad = RunCli("fit " + (dir / "free.yaml").string() +
                              " --out " + (dir / "bad").string() +
                              " --quiet --profile cd.column");
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.output.find("--profile: no parameter 'cd.column' in"),
              std::string::npos)
        << bad.output;
    EXPECT_FALSE(fs::exists(dir / "bad" / "fit.json"));
  }
  fs::remove_all(dir);
}

TEST(FitJob, ColumnsDragFromTheShippedRecord) {
  // One parameter, 161 samples x 3 channels: C_d comes back within 3
  // standard errors and 2 % of 1.0 (the noise is 5 % of each channel's
  // std; the record is exactly reproducible by the model otherwise).
  const fs::path out = fs::temp_directory_path() / ("hydrofit_fit_job_test_" + std::to_string(::getpid()));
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
  // the solver's history: iterations + noise_passes entries from the start
  // (each noise pass starts where the last one ended, under the same
  // iteration number, its cost with the new weights), the last cost
  // cost_after (printed with %.10g); within a pass the cost never rises
  const report::JsonValue fit =
      report::ParseJson(js, (out / "fit.json").string());
  const report::JsonValue* history = fit.Find("iterations_history");
  ASSERT_NE(history, nullptr);
  ASSERT_TRUE(history->is_array());
  const std::vector<report::JsonValue>& h = history->items();
  const int passes = static_cast<int>(fit.NumberAt("noise_passes"));
  EXPECT_GE(passes, 2);  // three channels, each with its own noise
  EXPECT_TRUE(fit.Find("noise_converged")->bool_value());
  ASSERT_EQ(h.size(), static_cast<size_t>(fit.NumberAt("iterations")) + passes);
  ASSERT_GE(h.size(), 2u);
  EXPECT_EQ(h.back().NumberAt("cost"), fit.NumberAt("cost_after"));
  EXPECT_EQ(h.back().NumberAt("pass"), passes - 1);
  double best = h.front().NumberAt("cost");
  int iteration = 0;
  for (size_t k = 0; k < h.size(); ++k) {
    if (k > 0 && h[k].NumberAt("pass") != h[k - 1].NumberAt("pass")) {
      EXPECT_EQ(h[k].NumberAt("pass"), h[k - 1].NumberAt("pass") + 1);
      best = h[k].NumberAt("cost");  // new weights
    } else if (k > 0) {
      ++iteration;
    }
    EXPECT_EQ(h[k].NumberAt("iteration"), static_cast<double>(iteration));
    const double cost = h[k].NumberAt("cost");
    EXPECT_LE(cost, best) << "the cost kept never rises, iteration " << k;
    best = std::min(best, cost);
    for (const char* key : {"cost_change", "gradient_max_norm", "step_norm",
                            "trust_region_radius"}) {
      EXPECT_FALSE(std::isnan(h[k].NumberAt(key))) << key << " at " << k;
    }
    ASSERT_NE(h[k].Find("step_is_successful"), nullptr);
  }
  EXPECT_TRUE(h.front().Find("step_is_successful")->bool_value());
  // C_d ends inside its bounds [0, 3]: at_bound null
  const report::JsonValue* params = fit.Find("parameters");
  ASSERT_NE(params, nullptr);
  ASSERT_EQ(params->items().size(), 1u);
  const report::JsonValue* at_bound = params->items()[0].Find("at_bound");
  ASSERT_NE(at_bound, nullptr);
  EXPECT_TRUE(at_bound->is_null());
  EXPECT_LT(h.back().NumberAt("gradient_max_norm"),
            h.front().NumberAt("gradient_max_norm"));
  // ... drawn by hydrofit report as the convergence figure
  if (!report::FindGnuplot("").empty()) {
    const Result rep = RunCli("report " + out.string());
    EXPECT_EQ(rep.status, 0) << rep.output;
    EXPECT_TRUE(fs::is_regular_file(out / "plots" / "fit_convergence.png"))
        << rep.output;
    EXPECT_NE(ReadFile(out / "report.html").find("iterations_history)"),
              std::string::npos);
  }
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

// A channel that does not vary in the window (here at a nonzero constant,
// whose variance is round-off, about 1e-32 of its square) has no std to
// start weight auto or signal from: the fit refuses it by name, before any
// solve, and asks for a given weight or noise.
TEST(FitJob, ConstantChannelIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_constant_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream rec(dir / "flat.csv");
    rec << "time [s],surge [m]\n";
    for (int i = 0; i <= 100; ++i) rec << 0.5 * i << ",1.0\n";
  }
  // issue 17: finite values whose squares overflow gave weight 1 / inf = 0,
  // the record ignored and the start values reported "+- 0", exit 0
  {
    std::ofstream rec(dir / "huge.csv");
    rec << "time [s],surge [m]\n";
    for (int i = 0; i <= 100; ++i) rec << 0.5 * i << "," << (i % 2 ? 1e308 : -1e308) << "\n";
  }
  {
    std::ofstream f(dir / "huge.yaml");
    f << "records:\n  - name: huge\n    case: "
      << testing::SourcePath("data/issc_tlp/fit_example/truth.yaml")
      << "\n    file: huge.csv\n    channels:\n      - column: surge\n"
         "parameters:\n  - kind: drag\n    group: columns\n    start: 1\n";
  }
  const Result huge = RunCli("fit " + (dir / "huge.yaml").string() + " --out " +
                             (dir / "out").string() + " --quiet");
  EXPECT_NE(huge.status, 0);
  EXPECT_NE(huge.output.find("'surge' has values too large for their spread "
                             "to be computed"),
            std::string::npos)
      << huge.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "fit.json"));
  for (const char* weight : {"auto", "signal"}) {
    std::ofstream f(dir / "fit.yaml");
    f << "records:\n  - name: flat\n    case: "
      << testing::SourcePath("data/issc_tlp/fit_example/truth.yaml")
      << "\n    file: flat.csv\n    channels:\n      - column: surge\n"
         "        weight: " << weight << "\n"
         "parameters:\n  - kind: drag\n    group: columns\n    start: 1\n";
    f.close();
    const Result r = RunCli("fit " + (dir / "fit.yaml").string() + " --out " +
                            (dir / "out").string() + " --quiet");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("'surge' is constant in the window, so weight " +
                            std::string(weight)),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "fit.json"));
  }
  fs::remove_all(dir);
}

// Issue 17: an --out that cannot be a directory (a file is in the way) is
// reported before the work: fit and compare fail without having run a
// single iteration or simulation (no progress line on stderr), so nothing
// computed is lost.
TEST(FitJob, AnUnusableOutIsReportedBeforeTheWork) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_job_late_out_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "file") << "in the way\n"; }
  const std::string bad = (dir / "file" / "out").string();
  const std::string fit =
      testing::SourcePath("data/issc_tlp/fit_example/fit_cd.yaml");
  for (const std::string& command : {"fit", "compare"}) {
    const Result r = RunCli(command + " " + fit + " --out " + bad);
    EXPECT_NE(r.status, 0) << command;
    EXPECT_NE(r.output.find("cannot create directory '" + bad + "'"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("iteration"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("simulat"), std::string::npos) << r.output;
  }
  fs::remove_all(dir);
}

// The columns of a record file (comment lines skipped, header dropped).
std::vector<std::vector<double>> RecordColumns(const std::string& text) {
  std::vector<std::vector<double>> cols;
  std::stringstream ss(text);
  std::string line;
  bool header = true;
  while (std::getline(ss, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream ls(line);
    std::string cell;
    for (size_t c = 0; std::getline(ls, cell, ','); ++c) {
      if (cols.size() <= c) cols.resize(c + 1);
      cols[c].push_back(std::stod(cell));
    }
  }
  return cols;
}

// hydrofit record's noise options against what they promise: a channel's
// noise is the same whatever the other channels and their order (its own
// generator); --noise-std is absolute and leaves unnamed channels clean;
// --noise-correlation gives AR(1) noise of the asked std and lag-1
// correlation; --noise-window takes the std over the window. Tolerances:
// 241 samples; the std of AR(1) noise with rho 0.8 is estimated within
// about 10 % (one sigma) from them and its lag-1 correlation within 0.04,
// so 30 % and 0.15 are 3-4 sigma; white noise's std within 4.6 %, so 20 %.
TEST(FitJob, RecordNoiseOptions) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_record_noise_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string truth =
      testing::SourcePath("data/issc_tlp/fit_example/truth.yaml");
  auto record = [&](const std::string& name, const std::string& flags) {
    const Result r = RunCli("record " + truth + " " + flags + " --out " +
                            (dir / name).string());
    EXPECT_EQ(r.status, 0) << r.output;
    return RecordColumns(ReadFile(dir / name));
  };
  const auto clean = record("clean.csv", "--channels surge,pitch");
  const auto a = record("a.csv", "--channels surge,pitch --noise-std "
                        "surge=0.01 --noise-correlation 0.8 --seed 3");
  const auto b = record("b.csv", "--channels pitch,heave,surge --noise-std "
                        "surge=0.01 --noise-correlation 0.8 --seed 3");
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 4u);
  ASSERT_EQ(a[1].size(), clean[1].size());
  EXPECT_EQ(a[1], b[3]);      // surge: the same noise in another order
  EXPECT_EQ(a[2], clean[2]);  // pitch: not named, so no noise
  const size_t n = a[1].size();
  std::vector<double> e(n);
  double mean = 0.0;
  for (size_t i = 0; i < n; ++i) mean += (e[i] = a[1][i] - clean[1][i]) / n;
  double var = 0.0, cov1 = 0.0;
  for (size_t i = 0; i < n; ++i) var += (e[i] - mean) * (e[i] - mean) / n;
  for (size_t i = 1; i < n; ++i) cov1 += (e[i] - mean) * (e[i - 1] - mean) / n;
  EXPECT_NEAR(std::sqrt(var), 0.01, 0.003);
  EXPECT_NEAR(cov1 / var, 0.8, 0.15);

  // relative to the std over a window
  const auto w = record("w.csv", "--channels surge --noise 0.1 "
                        "--noise-window 40,120 --seed 4");
  double m = 0.0, v = 0.0, ev = 0.0;
  int count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (clean[0][i] < 40.0 || clean[0][i] > 120.0) continue;
    m += clean[1][i];
    ++count;
  }
  m /= count;
  for (size_t i = 0; i < n; ++i) {
    const double d = w[1][i] - clean[1][i];
    ev += d * d / n;
    if (clean[0][i] < 40.0 || clean[0][i] > 120.0) continue;
    v += (clean[1][i] - m) * (clean[1][i] - m) / count;
  }
  EXPECT_NEAR(std::sqrt(ev), 0.1 * std::sqrt(v), 0.02 * std::sqrt(v));
  EXPECT_NE(ReadFile(dir / "w.csv").find("(noise 0.1 x std per channel over "
                                         "[40, 120] s, seed 4)"),
            std::string::npos);

  // mistakes
  for (const auto& [flags, message] :
       std::vector<std::pair<std::string, std::string>>{
           {"--channels surge,surge", "'surge' is listed twice"},
           {"--channels surge --noise-std heave=1",
            "--noise-std: 'heave=1' names a channel that is not recorded"},
           {"--channels surge --noise 0.1 --noise-std 1",
            "--noise and --noise-std both given"},
           {"--channels surge --noise-correlation 1",
            "expected a correlation in [0, 1)"},
           {"--channels surge --noise 0.1 --noise-window 100,200",
            "expected t0 < t1 inside the record (0 to 120 s"}}) {
    const Result r = RunCli("record " + truth + " " + flags + " --out " +
                            (dir / "bad.csv").string());
    EXPECT_NE(r.status, 0) << flags;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "bad.csv")) << flags;
  }
  // issue 17: --out the case file itself is refused and the case kept
  fs::copy_file(truth, dir / "case.yaml");
  const std::string before = ReadFile(dir / "case.yaml");
  const Result same = RunCli("record " + (dir / "case.yaml").string() +
                             " --channels surge --out " +
                             (dir / "." / "case.yaml").string());
  EXPECT_NE(same.status, 0);
  EXPECT_NE(same.output.find("is the case file given"), std::string::npos)
      << same.output;
  EXPECT_EQ(ReadFile(dir / "case.yaml"), before);
  fs::remove_all(dir);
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
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_fit_bad_" + std::to_string(::getpid()));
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
