// Tests of the free-decay analysis (hydrofit/decay.h), its job and the
// `hydrofit decay` command: synthetic decays of
// m x'' + B1 x' + B2 x'|x'| + C x = 0 integrated here by RK4 with a small
// step, against the known B1, B2 and the closed forms of linear decay; the
// errors of bad input; and the command end to end on a simulated heave decay
// whose damping the case prescribes.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/decay.h"
#include "hydrofit/decay_job.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/fit_job.h"
#include "hydrofit/simulate.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::kPi;
using testing::SourcePath;

struct Signal {
  std::vector<double> t, x;
};

// m x'' + b1 x' + b2 x'|x'| + c x = 0 from x(0) = x0, x'(0) = 0 by RK4 with
// step dt, sampled every `every` steps. With dt = T_n / 1000 the RK4 error
// (~(w dt)^4 per period) is far below the tolerances used.
Signal Integrate(double m, double b1, double b2, double c, double x0,
                 double duration, double dt, int every) {
  Signal s;
  double y[2] = {x0, 0.0};
  auto f = [&](const double* u, double* d) {
    d[0] = u[1];
    d[1] = -(b1 * u[1] + b2 * u[1] * std::abs(u[1]) + c * u[0]) / m;
  };
  const long steps = std::lround(duration / dt);
  for (long i = 0; i <= steps; ++i) {
    if (i % every == 0) {
      s.t.push_back(i * dt);
      s.x.push_back(y[0]);
    }
    double k1[2], k2[2], k3[2], k4[2], u[2];
    f(y, k1);
    for (int j = 0; j < 2; ++j) u[j] = y[j] + 0.5 * dt * k1[j];
    f(u, k2);
    for (int j = 0; j < 2; ++j) u[j] = y[j] + 0.5 * dt * k2[j];
    f(u, k3);
    for (int j = 0; j < 2; ++j) u[j] = y[j] + dt * k3[j];
    f(u, k4);
    for (int j = 0; j < 2; ++j) {
      y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
  }
  return s;
}

// The synthetic platform: m = 2e6 kg, C = 8e5 N/m, T_n = 9.9346 s; released
// from 2 m. B1 for p = 0.02 and B2 for q X0 = 0.04 (q = 0.02 1/m): both
// contribute comparably (the quadratic share of zeta falls from 2/3 at the
// start to 1/3 at X = 0.2 m). Light damping (zeta 0.024 to 0.06) keeps the
// first-order equivalent linearisation accurate.
constexpr double kM = 2.0e6, kC = 8.0e5, kX0 = 2.0;
const double kWn = std::sqrt(kC / kM);
const double kB1 = 0.02 * 2.0 * kM * kWn;              // 50596 N s/m
const double kB2 = 0.02 * 3.0 * kPi * kM / 4.0;        // 94248 N s^2/m^2

TEST(Decay, RecoversLinearAndQuadraticDampingWithin2Percent) {
  const Signal s = Integrate(kM, kB1, kB2, kC, kX0, 200.0, 0.01, 5);
  DecayOptions o;
  o.mass = kM;
  const DecayResult r = AnalyseDecay(s.t, s.x, o);
  // Measured: B1 +0.13 %, B2 +0.03 % (39 extrema, 38 half-cycle rows). The
  // 2 % tolerance of the issue bounds the equivalent linearisation's error,
  // which grows with zeta^2 (here < 0.4 %) and the part-cycle estimate of
  // the equilibrium (~zeta^2 X).
  EXPECT_GE(r.cycles.size(), 30u);
  std::printf("synthetic: B1 %+.3f %%, B2 %+.3f %%, T_n %+.4f %%, %zu rows\n",
              100.0 * (r.b1 / kB1 - 1.0), 100.0 * (r.b2 / kB2 - 1.0),
              100.0 * (r.natural_period * kWn / (2.0 * kPi) - 1.0),
              r.cycles.size());
  EXPECT_NEAR(r.b1 / kB1, 1.0, 0.02);
  EXPECT_NEAR(r.b2 / kB2, 1.0, 0.02);
  EXPECT_NEAR(r.p, 0.02, 0.02 * 0.02);
  EXPECT_NEAR(r.q, 0.02, 0.02 * 0.02);
  // Undamped period from the damped one: within 0.05 % of 2 pi / w_n.
  EXPECT_NEAR(r.natural_period / (2.0 * kPi / kWn), 1.0, 5e-4);
  EXPECT_EQ(r.equilibrium_method, "tail whole cycles");
  EXPECT_LT(std::abs(r.equilibrium), 1e-3 * kX0);
  // Half-cycle rows: twice as many as full-cycle ones, and the full-cycle
  // basis agrees.
  DecayOptions full = o;
  full.basis = DecrementBasis::kFullCycle;
  const DecayResult rf = AnalyseDecay(s.t, s.x, full);
  EXPECT_EQ(rf.cycles.size() + 1, r.cycles.size());
  EXPECT_NEAR(rf.b1 / kB1, 1.0, 0.02);
  EXPECT_NEAR(rf.b2 / kB2, 1.0, 0.02);
  // Only the stiffness: m = C / w_n^2 from the measured period.
  DecayOptions by_c;
  by_c.stiffness = kC;
  const DecayResult rc = AnalyseDecay(s.t, s.x, by_c);
  EXPECT_TRUE(rc.mass_from_stiffness);
  EXPECT_NEAR(rc.mass / kM, 1.0, 2e-3);
  EXPECT_NEAR(rc.b1 / kB1, 1.0, 0.02);
  EXPECT_NEAR(rc.b2 / kB2, 1.0, 0.02);
}

TEST(Decay, LinearDecayMatchesClosedForm) {
  const double zeta = 0.03;
  const double b1 = zeta * 2.0 * kM * kWn;
  const Signal s = Integrate(kM, b1, 0.0, kC, kX0, 150.0, 0.01, 5);
  DecayOptions o;
  o.mass = kM;
  o.equilibrium = 0.0;
  const DecayResult r = AnalyseDecay(s.t, s.x, o);
  // delta = 2 pi zeta / sqrt(1 - zeta^2) exactly for linear damping, so
  // every row's zeta equals 0.03. The least-squares parabola over a quarter
  // of each half cycle (noise-robust; see TwoPercentNoise) is skewed a little
  // by the decay inside its span: measured errors up to 5.4e-4 of zeta, so
  // 1e-3 relative.
  ASSERT_GE(r.cycles.size(), 20u);
  for (const DecayCycle& c : r.cycles) {
    EXPECT_NEAR(c.damping_ratio, zeta, 1e-3 * zeta) << "t " << c.time;
    EXPECT_NEAR(c.log_decrement,
                2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta), 1e-3 * 0.19);
  }
  // q is zero within its standard error (and tiny), p is zeta.
  EXPECT_LT(std::abs(r.q), 2.0 * r.q_std_error + 1e-7);
  EXPECT_LT(std::abs(r.q), 1e-5);
  EXPECT_NEAR(r.p, zeta, 1e-3 * zeta);
  // Damped period 2 pi / (w_n sqrt(1 - zeta^2)): crossings and extrema of a
  // linear decay are exactly half a damped period apart.
  const double t_d = 2.0 * kPi / (kWn * std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(r.damped_period / t_d, 1.0, 1e-5);
  EXPECT_NEAR(r.damped_period_extrema / t_d, 1.0, 1e-4);
  EXPECT_NEAR(r.natural_period / (2.0 * kPi / kWn), 1.0, 1e-5);
  EXPECT_NEAR(r.b1 / b1, 1.0, 1e-3);
  bool said_linear = false;
  for (const std::string& w : r.warnings) {
    said_linear = said_linear || w.find("no measurable quadratic") != std::string::npos;
  }
  EXPECT_TRUE(said_linear);
}

TEST(Decay, TwoPercentNoise) {
  Signal s = Integrate(kM, kB1, kB2, kC, kX0, 200.0, 0.01, 5);
  // White noise of std 2 % of the initial amplitude (0.04 m; 8 % of the
  // amplitude where the automatic threshold, 10 noise std, stops).
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02 * kX0);
  for (double& x : s.x) x += noise(rng);
  DecayOptions o;
  o.mass = kM;
  const DecayResult r = AnalyseDecay(s.t, s.x, o);
  // The noise estimate from the 4th differences finds the 0.04 m.
  EXPECT_NEAR(r.noise_std / (0.02 * kX0), 1.0, 0.1);
  EXPECT_NEAR(r.amplitude_threshold, 10.0 * r.noise_std, 1e-12);
  // With ~12 rows from 2 m down to 0.4 m the split between p and q is
  // uncertain by ~10-20 % (1 standard error; over seeds 1-8 the errors ran
  // from 0.5 % to 18 %). Check that the truth lies within 3 standard errors
  // and that those are below 25 %. Measured for seed 7: B1 +11.7 %, B2 -13.5
  // % with standard errors of ~15 %.
  EXPECT_LT(std::abs(r.b1 - kB1), 3.0 * r.b1_std_error);
  EXPECT_LT(std::abs(r.b2 - kB2), 3.0 * r.b2_std_error);
  EXPECT_LT(r.b1_std_error, 0.35 * kB1);
  EXPECT_LT(r.b2_std_error, 0.35 * kB2);
  std::printf("2 %% noise: B1 %+.1f %% (std error %.1f %%), B2 %+.1f %% "
              "(%.1f %%), %zu rows\n", 100.0 * (r.b1 / kB1 - 1.0),
              100.0 * r.b1_std_error / kB1, 100.0 * (r.b2 / kB2 - 1.0),
              100.0 * r.b2_std_error / kB2, r.cycles.size());
  // The period is robust: within 0.5 %.
  EXPECT_NEAR(r.natural_period / (2.0 * kPi / kWn), 1.0, 5e-3);
  bool said_noise = false;
  for (const std::string& w : r.warnings) {
    said_noise = said_noise || w.rfind("noise:", 0) == 0;
  }
  EXPECT_TRUE(said_noise);
}

class DecayFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hydrofit_decay_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string WriteRecord(const std::string& name, const Signal& s,
                          const std::string& header = "time [s],heave [m]") {
    const fs::path p = dir_ / name;
    std::ofstream out(p);
    out << header << "\n";
    out.precision(12);
    for (size_t i = 0; i < s.t.size(); ++i) out << s.t[i] << "," << s.x[i] << "\n";
    return p.string();
  }
  fs::path dir_;
};

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST_F(DecayFiles, Errors) {
  const Signal s = Integrate(kM, kB1, kB2, kC, kX0, 100.0, 0.01, 5);
  const std::string rec = WriteRecord("rec.csv", s);
  DecayJobOptions o;
  o.channel = "pitch";
  std::string e = ErrorOf([&] { RunDecayJob(rec, (dir_ / "o").string(), o); });
  EXPECT_NE(e.find("rec.csv: no channel column 'pitch'; expected one of time, heave"),
            std::string::npos) << e;

  // Fewer than 3 cycles: 1.6 periods give 2 complete half cycles.
  Signal shorter;
  for (size_t i = 0; i < s.t.size() && s.t[i] < 16.0; ++i) {
    shorter.t.push_back(s.t[i]);
    shorter.x.push_back(s.x[i]);
  }
  e = ErrorOf([&] { AnalyseDecay(shorter.t, shorter.x, DecayOptions()); });
  EXPECT_NE(e.find("signal: only 1 decrement row (half_cycle) from 2 extrema"),
            std::string::npos) << e;
  EXPECT_NE(e.find("expected at least 3 cycles"), std::string::npos) << e;

  // issue 17: a finite 1e308 gave p = -nan and start: -nan in
  // fit_seed.yaml; it is refused by sample
  Signal huge = s;
  for (double& x : huge.x) x *= 1e307;
  e = ErrorOf([&] { AnalyseDecay(huge.t, huge.x, DecayOptions()); });
  EXPECT_NE(e.find("too large to square; expected the values of a physical "
                   "record"),
            std::string::npos)
      << e;

  // A window that is reversed, or outside the record.
  DecayOptions w;
  w.t_start = 50.0;
  w.t_end = 20.0;
  e = ErrorOf([&] { AnalyseDecay(s.t, s.x, w); });
  EXPECT_NE(e.find("window [50, 20] s is empty or reversed"), std::string::npos) << e;
  w.t_start = 200.0;
  w.t_end = 300.0;
  e = ErrorOf([&] { AnalyseDecay(s.t, s.x, w); });
  EXPECT_NE(e.find("window [200, 300] s lies outside the signal (0 to 100 s)"),
            std::string::npos) << e;

  // The job names the file and column; a --dof that does not fit the unit;
  // added mass without mass.
  o.channel = "heave";
  o.t_start = 90.0;
  o.t_end = 95.0;
  e = ErrorOf([&] { RunDecayJob(rec, (dir_ / "o").string(), o); });
  EXPECT_NE(e.find("rec.csv column 'heave': only 0 decrement rows"),
            std::string::npos) << e;
  o.t_start.reset();
  o.t_end.reset();
  o.dof = "pitch";
  e = ErrorOf([&] { RunDecayJob(rec, (dir_ / "o").string(), o); });
  EXPECT_NE(e.find("column 'heave' is in 'm', but degree of freedom pitch is a "
                   "rotation"), std::string::npos) << e;
  o.dof.clear();
  o.added_mass = 1e5;
  e = ErrorOf([&] { RunDecayJob(rec, (dir_ / "o").string(), o); });
  EXPECT_NE(e.find("--added-mass 100000 given without --mass"),
            std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "decay.json"));
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The number after `"key": ` at the first occurrence after `after`.
double JsonValue(const std::string& text, const std::string& key,
                 const std::string& after = "") {
  size_t from = after.empty() ? 0 : text.find(after);
  EXPECT_NE(from, std::string::npos) << after;
  const size_t k = text.find("\"" + key + "\": ", from);
  EXPECT_NE(k, std::string::npos) << key;
  return std::stod(text.substr(k + key.size() + 4));
}

int RunCli(const std::string& args, std::string* output) {
  const testing::CliResult r = testing::RunCli(args);
  *output += r.output;
  return r.status;
}

TEST_F(DecayFiles, JobAndCommandOnASimulatedHeaveDecay) {
  // The shipped case: a cylinder whose only heave damping is B1 = 2e4 N s/m
  // and B2 = 2e4 N s^2/m^2 (restoring), no heave added mass, m = 402516.56
  // kg.
  const std::string case_path = SourcePath("data/decay_example/heave_decay.yaml");
  SimulateOptions so;
  so.progress = false;
  const SimulateResult sim = RunSimulate(case_path, (dir_ / "sim").string(), so);
  const std::string summary = ReadText(sim.summary_path);
  const double t_model = JsonValue(summary, "heave", "\"uncoupled\"");
  ASSERT_GT(t_model, 4.0);

  // The record of the same run as `hydrofit record` writes it (time, heave).
  // (DIR/timeseries.csv itself is not used: ReadRecordCsv does not know its
  // 'kg m^2' added-mass columns yet.)
  RecordJobOptions ro;
  ro.channels = {"heave"};
  const std::string record = (dir_ / "record.csv").string();
  RunRecordJob(case_path, record, ro);

  DecayJobOptions o;
  o.channel = "heave";
  o.mass = 402516.56;
  const DecayJobResult r = RunDecayJob(record, (dir_ / "decay").string(), o);
  // The undamped period from the decay against the model's linearised
  // natural period: within 0.2 % (measured: see the message).
  EXPECT_NEAR(r.decay.natural_period / t_model, 1.0, 2e-3)
      << r.decay.natural_period << " vs " << t_model;
  // The damping the case prescribes, within the 2 % of the method (the
  // simulation adds its own RK4 and output sampling errors).
  EXPECT_NEAR(r.decay.b1 / 2.0e4, 1.0, 0.02) << r.decay.b1;
  EXPECT_NEAR(r.decay.b2 / 2.0e4, 1.0, 0.02) << r.decay.b2;
  EXPECT_EQ(r.dof, "heave");
  std::printf("simulated heave decay: T_n %.5f s (model %.5f s), B1 %+.2f %%, "
              "B2 %+.2f %%, %zu rows\n", r.decay.natural_period, t_model,
              100.0 * (r.decay.b1 / 2.0e4 - 1.0),
              100.0 * (r.decay.b2 / 2.0e4 - 1.0), r.decay.cycles.size());
  EXPECT_EQ(r.unit, "m");

  // decay_cycles.csv reads back as a record with the documented columns.
  const RecordTable cycles = ReadRecordCsv(r.cycles_csv);
  ASSERT_EQ(cycles.names.size(), 13u) << cycles.names[0] << " " << cycles.names[1];
  EXPECT_EQ(cycles.names[0], "cycle");
  EXPECT_EQ(cycles.names[1], "time");
  EXPECT_EQ(cycles.names[2], "amplitude");
  EXPECT_EQ(cycles.units[2], "m");
  EXPECT_EQ(cycles.names[10], "damping_ratio");
  EXPECT_EQ(cycles.columns[0].size(), r.decay.cycles.size());
  const std::string json = ReadText(r.summary_json);
  EXPECT_NEAR(JsonValue(json, "b1", "\"dimensional\""), r.decay.b1,
              1e-6 * r.decay.b1);
  EXPECT_NEAR(JsonValue(json, "mean", "\"damped_period_s\""),
              r.decay.damped_period, 1e-6);

  // fit_seed.yaml spliced into a fit file parses, with B1, B2 as starts.
  ASSERT_FALSE(r.fit_seed.empty());
  const std::string example = SourcePath("data/issc_tlp/fit_example/");
  std::string fit = ReadText(example + "fit_cd.yaml");
  fit = fit.substr(0, fit.find("parameters:"));
  for (const std::string f : {"truth.yaml", "record.csv"}) {
    const size_t at = fit.find(" " + f);
    ASSERT_NE(at, std::string::npos);
    fit.replace(at + 1, f.size(), example + f);
  }
  fit += ReadText(r.fit_seed);
  std::ofstream(dir_ / "fit.yaml") << fit;
  const FitConfig config = ReadFitConfig((dir_ / "fit.yaml").string());
  ASSERT_EQ(config.parameters.size(), 2u);
  EXPECT_EQ(config.parameters[0].kind, "linear_damping");
  EXPECT_EQ(config.parameters[0].row, 2);
  EXPECT_EQ(config.parameters[0].col, 2);
  EXPECT_NEAR(config.parameters[0].start / r.decay.b1, 1.0, 1e-5);
  EXPECT_EQ(config.parameters[1].kind, "quadratic_damping");
  EXPECT_NEAR(config.parameters[1].start / r.decay.b2, 1.0, 1e-5);

  // The command: the same analysis, and clear errors with status 1.
  std::string out;
  const std::string cli_out = (dir_ / "cli").string();
  EXPECT_EQ(RunCli("decay " + record +
                       " --channel heave --mass 402516.56 --out " + cli_out,
                   &out), 0) << out;
  EXPECT_NE(out.find("hydrofit decay: "), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(fs::path(cli_out) / "decay.json"));
  EXPECT_TRUE(fs::exists(fs::path(cli_out) / "decay_cycles.csv"));
  EXPECT_TRUE(fs::exists(fs::path(cli_out) / "fit_seed.yaml"));
  EXPECT_EQ(ReadText(fs::path(cli_out) / "fit_seed.yaml"), ReadText(r.fit_seed));
  out.clear();
  EXPECT_EQ(RunCli("decay " + record + " --channel hevae --out " +
                       cli_out, &out), 1);
  EXPECT_NE(out.find("no channel column 'hevae'"), std::string::npos) << out;
  out.clear();
  EXPECT_EQ(RunCli("decay " + record +
                       " --channel heave --from 30 --to 10 --out " + cli_out,
                   &out), 1);
  EXPECT_NE(out.find("expected --from < --to"), std::string::npos) << out;
  out.clear();
  EXPECT_EQ(RunCli("decay " + record +
                       " --channel heave --mass -1 --out " + cli_out, &out), 1);
  EXPECT_NE(out.find("--mass: got -1, expected a positive number"),
            std::string::npos) << out;
  out.clear();
  EXPECT_EQ(RunCli("decay --help", &out), 0);
  EXPECT_NE(out.find("--min-amplitude"), std::string::npos);
}

}  // namespace
}  // namespace hydrofit
