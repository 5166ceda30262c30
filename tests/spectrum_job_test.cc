// Tests of the spectrum job (hydrofit/spectrum_job.h) and of `hydrofit
// spectrum` end to end: the files and their columns, units as in the
// record, the from/to window, resampling, the RAO file, the messages of bad
// input, and the command on the shipped record.

#include "hydrofit/spectrum_job.h"

#include <gtest/gtest.h>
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

#include "hydrofit/errors.h"
#include "io/json.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::kPi;

using testing::ReadFile;

std::string FirstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// The data rows of a CSV file, as numbers ("nan" included).
std::vector<std::vector<double>> CsvRows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::stringstream ss(text);
  std::string line;
  std::getline(ss, line);  // header
  while (std::getline(ss, line)) {
    std::vector<double> row;
    for (const std::string& c : SplitCsv(line)) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  return rows;
}

using testing::CliResult;
using testing::RunCli;

// A record with a wave elevation eta [m] (12 cosines of amplitude 0.5 at
// omega_j = (13 + 4 j) 2 pi / 200 s, 0.41 to 1.79 rad/s), a pitch [deg] =
// G eta(t - tau) (a gain and a delay: RAO G deg/m, phase -omega tau) and a
// force [kN] = 3 eta (S_force = 9 S_eta in kN^2). With Welch segments of
// 200 s every line falls on a bin, and a Hann-tapered line on bin m leaks
// into bins m - 1 .. m + 1 only: lines 4 bins apart do not mix, so the
// estimates at the line bins are exact (up to rounding): m0 = 12 x 0.5^2 /
// 2 = 1.5 m^2, the RAO G exp(-i omega tau).
constexpr double kGain = 0.8, kDelay = 0.7;
constexpr double kDt = 0.2;
constexpr int kSamples = 6000;  // 1200 s

class SpectrumJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hydrofit_spectrum_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // eta at time t
  static double Eta(double t) {
    double eta = 0.0;
    for (int j = 0; j < 12; ++j) {
      const double w = (13 + 4 * j) * 2.0 * kPi / 200.0;
      eta += 0.5 * std::cos(w * t + 1.7 * j * j);
    }
    return eta;
  }

  fs::path WriteRecord(const std::string& name,
                       const std::function<double(int)>& time) {
    std::ostringstream os;
    os.precision(12);
    os << "# a synthetic record\ntime [s],eta [m],pitch [deg],force [kN]\n";
    for (int i = 0; i < kSamples; ++i) {
      const double t = time(i);
      os << t << "," << Eta(t) << "," << kGain * Eta(t - kDelay) << ","
         << 3.0 * Eta(t) << "\n";
    }
    const fs::path p = dir_ / name;
    std::ofstream(p) << os.str();
    return p;
  }
  fs::path WriteRecord() {
    return WriteRecord("record.csv", [](int i) { return i * kDt; });
  }

  std::string ErrorOf(const fs::path& record, const SpectrumJobOptions& o) {
    try {
      RunSpectrumJob(record.string(), (dir_ / "out").string(), o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  }

  fs::path dir_;
};

TEST_F(SpectrumJobTest, WritesSpectraStatisticsAndRaoInRecordUnits) {
  const fs::path record = WriteRecord();
  SpectrumJobOptions o;
  o.progress = false;
  o.welch.segment_duration = 200.0;
  o.rao_input = "eta";
  const fs::path out = dir_ / "out";
  const SpectrumJobResult r = RunSpectrumJob(record.string(), out.string(), o);
  ASSERT_EQ(r.channels, (std::vector<std::string>{"eta", "pitch", "force"}));
  EXPECT_EQ(r.units, (std::vector<std::string>{"m", "deg", "kN"}));
  EXPECT_EQ(r.samples, static_cast<size_t>(kSamples));
  EXPECT_NEAR(r.dt, kDt, 1e-12);
  EXPECT_EQ(r.welch.segment_samples, 1000);
  EXPECT_EQ(r.welch.segments, 1 + (kSamples - 1000) / 500);
  EXPECT_FALSE(r.resampled);

  // spectrum.csv: the documented header, L/2 + 1 rows
  const std::string csv = ReadFile(out / "spectrum.csv");
  EXPECT_EQ(FirstLine(csv),
            "omega [rad/s],frequency [Hz],S_eta [m^2 s/rad],"
            "S_pitch [deg^2 s/rad],S_force [kN^2 s/rad]");
  const std::vector<std::vector<double>> rows = CsvRows(csv);
  ASSERT_EQ(rows.size(), 501u);
  const double dw = 2.0 * kPi / 200.0;
  double m0_eta = 0.0, m0_force = 0.0;
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 5u);
    EXPECT_NEAR(rows[k][0], k * dw, 1e-9 * (1.0 + k * dw));  // %.10g
    EXPECT_NEAR(rows[k][1], k * dw / (2.0 * kPi), 1e-9 * (1.0 + k * dw));
    // force [kN] = 3 eta [m]: the density is in kN^2, not N^2
    EXPECT_NEAR(rows[k][4], 9.0 * rows[k][2], 1e-8 * (1.0 + rows[k][4]));
    m0_eta += rows[k][2] * dw;
    m0_force += rows[k][4] * dw;
  }
  EXPECT_NEAR(m0_eta / 1.5, 1.0, 1e-6);
  EXPECT_NEAR(r.moments[0].m0 / 1.5, 1.0, 1e-9);
  EXPECT_NEAR(r.moments[0].hs, 4.0 * std::sqrt(1.5),
              0.01 * 4.0 * std::sqrt(1.5));
  EXPECT_NEAR(r.moments[2].m0 / m0_eta, 9.0, 1e-6);
  EXPECT_NEAR(r.statistics[1].std, kGain * r.statistics[0].std,
              0.01 * r.statistics[1].std);

  // rao.csv: pitch/eta = G deg/m with phase -omega tau at the lines;
  // force/eta = 3 kN/m, phase 0, coherence 1 wherever eta has energy
  const std::string rao = ReadFile(out / "rao.csv");
  EXPECT_EQ(FirstLine(rao),
            "omega [rad/s],frequency [Hz],rao_pitch [deg/m],phase_pitch [deg],"
            "coherence_pitch [-],rao_force [kN/m],phase_force [deg],"
            "coherence_force [-]");
  const std::vector<std::vector<double>> rao_rows = CsvRows(rao);
  ASSERT_EQ(rao_rows.size(), 501u);
  for (int j = 0; j < 12; ++j) {
    const std::vector<double>& row = rao_rows[13 + 4 * j];
    ASSERT_EQ(row.size(), 8u);
    EXPECT_NEAR(row[2], kGain, 1e-6) << row[0];
    const double phase = -row[0] * kDelay;
    EXPECT_NEAR(std::remainder(row[3] * kPi / 180.0 - phase, 2.0 * kPi), 0.0,
                1e-6)
        << row[0];
    EXPECT_NEAR(row[4], 1.0, 1e-6) << row[0];
  }
  // force/eta at the bins of the lines and their neighbours (elsewhere both
  // are rounding noise, ~1e-24 of the lines' density)
  for (int j = 0; j < 12; ++j) {
    for (int d = -1; d <= 1; ++d) {
      const std::vector<double>& row = rao_rows[13 + 4 * j + d];
      EXPECT_NEAR(row[5], 3.0, 1e-6) << row[0];
      EXPECT_NEAR(row[6], 0.0, 1e-6) << row[0];
      EXPECT_NEAR(row[7], 1.0, 1e-9) << row[0];
      if (d != 0) {
        EXPECT_NEAR(row[2], kGain, 1e-6) << row[0];  // the line's H
      }
    }
  }

  // spectrum.json: the documented keys
  const std::string js = ReadFile(out / "spectrum.json");
  for (const char* key :
       {"\"hydrofit_version\"",
        "\"record\"",
        "\"window_s\": [0, 1199.8]",
        "\"samples\": 6000",
        "\"time_step_s\": 0.2",
        "\"resampled\": false",
        "\"welch\": {\"window\": \"hann\", \"detrend\": \"mean\", "
        "\"segment_samples\": 1000, \"segment_s\": 200, \"overlap\": 0.5, "
        "\"step_samples\": 500, \"segments\": 11, \"samples_used\": 6000, "
        "\"delta_omega_rad_s\": 0.03141592654, \"delta_frequency_hz\": 0.005, "
        "\"noise_bandwidth_rad_s\": 0.04712388",
        "\"statistics\": {\"samples\": 6000, \"mean\": ",
        "\"std\": ",
        "\"time_of_min_s\": ",
        "\"time_of_max_s\": ",
        "\"up_crossings\": ",
        "\"zero_crossing_period_s\": ",
        "\"waves\": ",
        "\"max_wave_height\": ",
        "\"significant_double_amplitude\": ",
        "\"spectrum\": {\"m0\": ",
        "\"m1\": ",
        "\"m2\": ",
        "\"m4\": ",
        "\"hs\": ",
        "\"tp_s\": ",
        "\"omega_peak_rad_s\": ",
        "\"omega_peak_bin_rad_s\": ",
        "\"tz_s\": ",
        "\"tm01_s\": ",
        "\"bandwidth\": ",
        "\"m0_over_variance\": ",
        "\"pitch\": {\"unit\": \"deg/m\", \"coherent_bins\": ",
        "\"peak_amplitude\": ",
        "\"omega_at_peak_rad_s\": ",
        "\"phase_at_peak_deg\": "}) {
    EXPECT_NE(js.find(key), std::string::npos) << key << "\n" << js;
  }
  const json::Json parsed = json::Parse(js, "spectrum.json");
  EXPECT_EQ(parsed["channels"]["eta"]["unit"], "m") << js;
  EXPECT_EQ(parsed["channels"]["eta"]["spectrum_column"], "S_eta [m^2 s/rad]");
  EXPECT_EQ(parsed["rao"]["input"], "eta") << js;
  EXPECT_EQ(parsed["rao"]["input_unit"], "m");
  EXPECT_EQ(parsed["rao"]["coherence_threshold"], 0.9);
  EXPECT_TRUE(parsed["rao"]["channels"].is_object());
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos)
        << e.path();
  }
}

TEST_F(SpectrumJobTest, ChannelsWindowAndResampling) {
  SpectrumJobOptions o;
  o.progress = false;
  o.channels = {"pitch"};
  o.from = 100.0;
  o.to = 700.0;
  const fs::path out = dir_ / "out";
  const SpectrumJobResult r =
      RunSpectrumJob(WriteRecord().string(), out.string(), o);
  EXPECT_EQ(r.channels, std::vector<std::string>{"pitch"});
  EXPECT_EQ(r.samples, 3001u);  // 100 s to 700 s at 0.2 s, both ends
  // 8 segments by default: floor(3001 / 4.5) = 666 samples
  EXPECT_EQ(r.welch.segment_samples, 666);
  EXPECT_EQ(r.welch.segments, 8);
  EXPECT_EQ(FirstLine(ReadFile(out / "spectrum.csv")),
            "omega [rad/s],frequency [Hz],S_pitch [deg^2 s/rad]");
  EXPECT_NE(ReadFile(out / "spectrum.json").find("\"window_s\": [100, 700]"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / "rao.csv"));
  EXPECT_EQ(r.rao_csv, "");

  // issue 17: a finite 1e308 wrote rows of nan; it is refused by column
  // and time
  {
    const fs::path huge = dir_ / "huge.csv";
    std::ofstream f(huge);
    f << "time [s],x [m]\n";
    for (int i = 0; i < 64; ++i) f << i * kDt << "," << (i == 7 ? 1e308 : 0.1 * i) << "\n";
    f.close();
    SpectrumJobOptions h;
    h.progress = false;
    EXPECT_NE(ErrorOf(huge, h).find("column 'x', t = "), std::string::npos)
        << ErrorOf(huge, h);
    EXPECT_NE(ErrorOf(huge, h).find("is too large to square"), std::string::npos);
  }

  // jittered times (+- 10 % of dt) are an error, unless resampled
  std::mt19937_64 gen(3);
  const fs::path uneven = WriteRecord("uneven.csv", [&](int i) {
    const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    return i * kDt + (i > 0 && i < kSamples - 1 ? 0.1 * kDt * (u - 0.5) : 0.0);
  });
  SpectrumJobOptions u;
  u.progress = false;
  EXPECT_NE(ErrorOf(uneven, u).find("column 'time': the sampling is not "
                                    "uniform"),
            std::string::npos)
      << ErrorOf(uneven, u);
  u.resample = true;
  u.welch.segment_duration = 200.0;
  const SpectrumJobResult rr = RunSpectrumJob(uneven.string(), out.string(), u);
  EXPECT_TRUE(rr.resampled);
  EXPECT_NEAR(rr.dt, kDt, 1e-12);
  EXPECT_EQ(rr.samples, static_cast<size_t>(kSamples));
  // the grid points lie within f = 5 % of dt from a sample, where linear
  // interpolation loses f (1 - f) (omega dt)^2 of a line's variance: < 0.6 %
  // for the fastest line (1.79 rad/s at 0.2 s)
  EXPECT_NEAR(rr.moments[0].m0 / 1.5, 1.0, 0.006);
  EXPECT_NE(ReadFile(out / "spectrum.json").find("\"resampled\": true"),
            std::string::npos);
}

TEST_F(SpectrumJobTest, BadInputMessages) {
  const fs::path record = WriteRecord();
  SpectrumJobOptions o;
  o.progress = false;
  o.channels = {"pitch", "roll"};
  std::string m = ErrorOf(record, o);
  EXPECT_NE(m.find("record.csv: --channels: no column 'roll'; expected one "
                   "of time, eta, pitch, force"),
            std::string::npos)
      << m;
  o.channels = {"pitch", "pitch"};
  EXPECT_NE(ErrorOf(record, o).find("'pitch' is named twice"),
            std::string::npos);
  o.channels = {"time"};
  EXPECT_NE(ErrorOf(record, o).find("'time' is the time column"),
            std::string::npos);
  o.channels.clear();
  o.time_column = "t";
  m = ErrorOf(record, o);
  EXPECT_NE(m.find("record.csv: time column: no column 't'; expected one of "
                   "time, eta, pitch, force"),
            std::string::npos)
      << m;
  o.time_column = "time";
  o.welch.segment_duration = 2000.0;
  m = ErrorOf(record, o);
  EXPECT_NE(m.find("record.csv (0 s to 1199.8 s): Welch spectrum: segment: "
                   "got 10000 samples (2000 s), longer than the record; "
                   "expected at most its 6000 samples (1200 s at dt = 0.2 s)"),
            std::string::npos)
      << m;
  o.welch.segment_duration = 0.0;
  o.from = 2000.0;
  m = ErrorOf(record, o);
  EXPECT_NE(m.find("window 2000 s to 1199.8 s: 0 samples in it; expected at "
                   "least 4 (the record's times run from 0 s to 1199.8 s)"),
            std::string::npos)
      << m;
  o.from.reset();
  o.rao_input = "wave";
  m = ErrorOf(record, o);
  EXPECT_NE(m.find("--rao-input: no column 'wave'; expected one of the "
                   "channels eta, pitch, force"),
            std::string::npos)
      << m;
  m = ErrorOf(dir_ / "missing.csv", SpectrumJobOptions());
  EXPECT_NE(m.find("missing.csv"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "spectrum.csv"));
}

// ------------------------------------------------------------ the CLI

TEST_F(SpectrumJobTest, CliOnTheShippedRecord) {
  const std::string record =
      testing::SourcePath("data/issc_tlp/fit_example/record.csv");
  const fs::path out = dir_ / "out";
  const CliResult r = RunCli("spectrum " + record + " --out " + out.string() +
                             " --segment 40 --window hamming --overlap 0.6");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("spectrum.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("spectrum.json"), std::string::npos) << r.output;
  const std::string csv = ReadFile(out / "spectrum.csv");
  EXPECT_EQ(FirstLine(csv),
            "omega [rad/s],frequency [Hz],S_surge [m^2 s/rad],"
            "S_heave [m^2 s/rad],S_pitch [deg^2 s/rad],"
            "S_tendon_t1_tension [N^2 s/rad]");
  // 40 s at 0.5 s: 80 samples, 41 frequencies
  EXPECT_EQ(CsvRows(csv).size(), 41u);
  const std::string js = ReadFile(out / "spectrum.json");
  for (const char* key :
       {"\"window\": \"hamming\"", "\"segment_samples\": 80",
        "\"overlap\": 0.6", "\"step_samples\": 32", "\"segments\": 6"}) {
    EXPECT_NE(js.find(key), std::string::npos) << key << "\n" << js;
  }
  const json::Json channels = json::Parse(js, "spectrum.json").at("channels");
  EXPECT_EQ(channels["surge"]["unit"], "m") << js;
  EXPECT_EQ(channels["pitch"]["unit"], "deg") << js;
  EXPECT_EQ(channels["tendon_t1_tension"]["unit"], "N") << js;
  // an RAO of pitch against heave, the two in the same 7 s wave
  const CliResult rr = RunCli("spectrum " + record + " --out " + out.string() +
                              " --channels pitch --rao-input heave --quiet");
  ASSERT_EQ(rr.status, 0) << rr.output;
  EXPECT_EQ(FirstLine(ReadFile(out / "rao.csv")),
            "omega [rad/s],frequency [Hz],rao_pitch [deg/m],phase_pitch "
            "[deg],coherence_pitch [-]");
  EXPECT_NE(rr.output.find("rao.csv"), std::string::npos) << rr.output;
  EXPECT_EQ(rr.output.find("channel(s), segments of"),  // --quiet
            std::string::npos)
      << rr.output;
}

TEST_F(SpectrumJobTest, CliErrors) {
  const std::string record =
      testing::SourcePath("data/issc_tlp/fit_example/record.csv");
  const std::string out = (dir_ / "out").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--window hanning",
            "--window: got 'hanning', expected one of hann, hamming, "
            "rectangular"},
           {"--overlap 1",
            "--overlap: got 1, expected a fraction from 0 to "
            "0.95"},
           {"--overlap half", "--overlap: got 'half', expected a number"},
           {"--segment -3", "--segment: got -3, expected a duration > 0 [s]"},
           {"--segment-samples 2.5",
            "--segment-samples: got 2.5, expected a whole number >= 4"},
           {"--detrend quadratic",
            "--detrend: got 'quadratic', expected none, mean or linear"},
           {"--frobnicate", "unknown option '--frobnicate'"},
           {"--channels surge,,heave", "--channels: got 'surge,,heave'"},
           {"--channels roll",
            "no column 'roll'; expected one of time, "
            "surge, heave, pitch, tendon_t1_tension"},
           {"--segment 500", "longer than the record"},
           {"--to", "--to needs a value"},
       }) {
    SCOPED_TRACE(c.args);
    const CliResult r =
        RunCli("spectrum " + record + " --out " + out + " " + c.args);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
  }
  CliResult r = RunCli("spectrum " + record);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("hydrofit spectrum: expected --out DIR; see"),
            std::string::npos)
      << r.output;
  // what is missing is named, all of it
  r = RunCli("spectrum");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("expected a record file and --out DIR"),
            std::string::npos)
      << r.output;
  r = RunCli("spectrum --help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"--rao-input NAME", "DIR/spectrum.csv",
                        "DIR/spectrum.json", "DIR/rao.csv", "per rad/s"}) {
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  }
  r = RunCli("--help");
  EXPECT_NE(r.output.find("spectrum RECORD --out DIR"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "spectrum.csv"));
}

}  // namespace
}  // namespace hydrofit
