// A measured elevation record as the incident sea (waves type measured):
// decomposition by FFT, reconstruction at the probe, propagation by linear
// dispersion to another position, and the case keys and their errors.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "hydrofit/waves.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::kPi;
constexpr double kDepth = 1.0;  // a flume
constexpr double kG = 9.80665;

// The elevation of components by the direct sum (the tests' own oracle,
// independent of LinearWaveField): sum a cos(k x_beta - omega t + eps).
double ComponentsElevation(const std::vector<WaveComponent>& components,
                           const Eigen::Vector2d& xy, double t) {
  double eta = 0.0;
  for (const WaveComponent& c : components) {
    const double s = xy.x() * std::cos(c.heading) + xy.y() * std::sin(c.heading);
    eta += c.amplitude * std::cos(c.k * s - c.omega * t + c.phase);
  }
  return eta;
}

// Four components of a flume sea (periods 0.9-1.5 s, amplitudes 4-12 mm)
// travelling along +x, at frequencies that are not on the FFT grid of the
// record's window.
std::vector<WaveComponent> FlumeSea() {
  std::vector<WaveComponent> c;
  const double periods[4] = {1.5123, 1.2087, 1.0391, 0.9017};
  const double amplitudes[4] = {0.012, 0.008, 0.005, 0.004};
  const double phases[4] = {0.3, 2.1, -1.2, 4.0};
  for (int i = 0; i < 4; ++i) {
    WaveComponent w;
    w.amplitude = amplitudes[i];
    w.omega = 2.0 * kPi / periods[i];
    w.k = WaveNumber(w.omega, kDepth, kG);
    w.phase = phases[i];
    c.push_back(w);
  }
  return c;
}

struct Record {
  std::vector<double> t, eta;
};

Record Sample(const std::vector<WaveComponent>& sea, const Eigen::Vector2d& at,
              double duration, double dt) {
  Record r;
  const int n = static_cast<int>(std::round(duration / dt));
  for (int i = 0; i < n; ++i) {
    r.t.push_back(i * dt);
    r.eta.push_back(ComponentsElevation(sea, at, i * dt));
  }
  return r;
}

double RelativeRms(const std::vector<double>& a, const std::vector<double>& b,
                   size_t from, size_t to) {
  double err = 0.0, ref = 0.0;
  for (size_t i = from; i < to; ++i) {
    err += (a[i] - b[i]) * (a[i] - b[i]);
    ref += b[i] * b[i];
  }
  return std::sqrt(err / ref);
}

TEST(MeasuredWaves, AGridComponentIsRecoveredExactly) {
  // A component at a grid frequency (n 2 pi / T_w), untapered: its amplitude
  // and phase come back to round-off, the other bins are empty.
  const double dt = 0.01, duration = 40.0;
  WaveComponent w;
  w.amplitude = 0.02;
  w.omega = 50 * 2.0 * kPi / duration;  // 1.25 Hz
  w.k = WaveNumber(w.omega, kDepth, kG);
  w.phase = 0.7;
  const Eigen::Vector2d probe(-3.0, 0.0);
  const Record r = Sample({w}, probe, duration, dt);
  MeasuredElevationOptions o;
  o.probe = probe;
  o.taper_fraction = 0.0;
  o.omega_max = 10.0;
  MeasuredElevationInfo info;
  const std::vector<WaveComponent> c =
      DecomposeElevation(r.t, r.eta, o, kDepth, kG, &info);
  double biggest = 0.0, second = 0.0;
  const WaveComponent* found = nullptr;
  for (const WaveComponent& x : c) {
    if (x.amplitude > biggest) {
      second = biggest;
      biggest = x.amplitude;
      found = &x;
    } else {
      second = std::max(second, x.amplitude);
    }
  }
  ASSERT_NE(found, nullptr);
  EXPECT_NEAR(found->omega, w.omega, 1e-12);
  EXPECT_NEAR(found->amplitude, w.amplitude, 1e-12);
  EXPECT_NEAR(std::remainder(found->phase - w.phase, 2.0 * kPi), 0.0, 1e-9);
  EXPECT_LT(second, 1e-12);
  EXPECT_NEAR(info.window, duration, 1e-9);
  EXPECT_LT(info.probe_rms_error, 1e-10);
}

TEST(MeasuredWaves, ReconstructionAtTheProbeAndPropagationToTheBody) {
  // The check: a synthetic elevation at a probe 5 m up-wave of the
  // body, from known components off the FFT grid, decomposed (5 % taper,
  // automatic omega_max) and propagated to the body: within 1 % RMS of the
  // direct elevation there. At the probe itself the kept components
  // reproduce the record within 1 % too. Both compared over the untapered
  // part of the window, less the time the slowest component needs to travel
  // the 5 m (7.1 s at the 0.9 s component's c_g = 0.70 m/s; 8 s taken),
  // where the periodic extension of the window wraps around.
  const std::vector<WaveComponent> sea = FlumeSea();
  const double dt = 0.01, duration = 60.0;
  const Eigen::Vector2d probe(-5.0, 0.0), body(0.0, 0.0);
  const Record at_probe = Sample(sea, probe, duration, dt);
  const Record at_body = Sample(sea, body, duration, dt);
  MeasuredElevationOptions o;
  o.probe = probe;
  MeasuredElevationInfo info;
  const std::vector<WaveComponent> c =
      DecomposeElevation(at_probe.t, at_probe.eta, o, kDepth, kG, &info);
  std::vector<double> probe_rec, body_rec;
  for (double t : at_probe.t) {
    probe_rec.push_back(ComponentsElevation(c, probe, t));
    body_rec.push_back(ComponentsElevation(c, body, t));
  }
  const size_t n = at_probe.t.size();
  const size_t taper = static_cast<size_t>(0.05 * n);
  const size_t travel = static_cast<size_t>(8.0 / dt);
  const double probe_error = RelativeRms(probe_rec, at_probe.eta, taper, n - taper);
  const double body_error =
      RelativeRms(body_rec, at_body.eta, taper + travel, n - taper - travel);
  std::printf("%d components up to %.3f rad/s; RMS error at the probe %.3g, "
              "at the body %.3g; reported %.3g\n", info.n_components,
              info.omega_max, probe_error, body_error, info.probe_rms_error);
  EXPECT_LT(probe_error, 0.01);
  EXPECT_LT(body_error, 0.01);
  // reported (against the record less its mean, which is not a wave)
  EXPECT_LT(info.probe_rms_error, 0.01);
  EXPECT_NEAR(info.variance_record, 0.5 * (1.44e-4 + 0.64e-4 + 0.25e-4 + 0.16e-4),
              0.02 * 2.49e-4 / 2.0);
}

// The RMS difference between the model's sea at the probe (-5, 0) and the
// sea of FlumeSea there over 3-27 s, relative to the latter's RMS.
double ProbeRmsError(const Model& model) {
  const std::vector<WaveComponent> sea = FlumeSea();
  std::vector<SurfaceSample> s;
  double err = 0.0, ref = 0.0;
  for (int i = 300; i < 2700; ++i) {
    const double t = 0.01 * i;
    model.waves->Elevation(t, {Eigen::Vector2d(-5.0, 0.0)}, false, &s);
    const double rec = ComponentsElevation(sea, {-5.0, 0.0}, t);
    err += (s[0].height - rec) * (s[0].height - rec);
    ref += rec * rec;
  }
  return std::sqrt(err / ref);
}

class MeasuredWavesCase : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchDir("measured") /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
    // the record: probe WP_A at x = -5 m and a second probe WP_B at the body
    const std::vector<WaveComponent> sea = FlumeSea();
    std::ofstream out(dir_ / "probes.csv");
    out << "# synthetic flume record\nTime [s],WP_A [mm],WP_B [m]\n";
    out.precision(12);
    for (int i = 0; i < 3000; ++i) {
      const double t = 0.01 * i;
      out << t << "," << 1e3 * ComponentsElevation(sea, {-5.0, 0.0}, t) << ","
          << ComponentsElevation(sea, {0.0, 0.0}, t) << "\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Case(const std::string& waves_extra,
                   const std::string& duration = "20.0") const {
    return "environment: {water_depth: 1.0, water_density: 1000.0}\n"
           "platform: {mass: 10.0, cog: [0, 0, -0.05],"
           " radii_of_gyration: [0.1, 0.1, 0.1], restrained: all}\n"
           "members:\n"
           "  - {name: box, end_a: [0, 0, -0.1], end_b: [0, 0, 0.1],"
           " diameter: 0.2}\n"
           "waves:\n"
           "  type: measured\n"
           "  record: " + (dir_ / "probes.csv").string() + "\n" +
           waves_extra +
           "simulation: {duration: " + duration + ", time_step: 0.01}\n";
  }
  fs::path dir_;
};

TEST_F(MeasuredWavesCase, ACheckProbeTooFarToCompareIsRefused) {
  // Issue 17: at x = 9.2e18 m the excluded span overflowed an int and
  // crashed; at 2 km it exceeded the window and reported a perfect match
  // (check_probe_rms_error 0) from no samples at all. Both are refused,
  // naming the key and the distance.
  for (const char* x : {"9.2e18", "2000.0"}) {
    try {
      BuildModel(ParseCase(
          Case(std::string("  column: WP_A\n  time_column: Time\n  probe: "
                           "[-5.0, 0.0]\n  window: [0.0, 30.0]\n"
                           "  check_column: WP_B\n  check_probe: [") +
               x + ", 0.0]\n"),
          (dir_ / "case.yaml").string()));
      ADD_FAILURE() << "no InputError for a check probe at x = " << x;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("waves.check_probe: the check "
                                           "probe is"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("leaves nothing to compare"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST_F(MeasuredWavesCase, TheModelsSeaIsTheRecordAtTheProbeAndChecksTheOther) {
  // Through the case: the record's mm are converted, the model's wave field
  // at the probe equals the record (RMS within 1 % over the untapered
  // window, as at the library level), and the second probe's error is
  // reported.
  const CaseConfig c = ParseCase(
      Case("  column: WP_A\n  time_column: Time\n  probe: [-5.0, 0.0]\n"
           "  window: [0.0, 30.0]\n"
           "  check_column: WP_B\n  check_probe: [0.0, 0.0]\n"),
      (dir_ / "case.yaml").string());
  const Model model = BuildModel(c);
  ASSERT_TRUE(model.measured_sea);
  EXPECT_EQ(model.measured_info.samples, 3000);
  EXPECT_LT(model.measured_info.probe_rms_error, 0.01);
  EXPECT_GE(model.measured_check_rms_error, 0.0);
  EXPECT_LT(model.measured_check_rms_error, 0.01);
  EXPECT_LT(ProbeRmsError(model), 0.01);
  // written and read back
  const CaseConfig back =
      ParseCase(WriteCaseYaml(c), (dir_ / "back.yaml").string());
  EXPECT_EQ(back.waves.record, c.waves.record);
  EXPECT_EQ(back.waves.column, "WP_A");
  EXPECT_EQ(back.waves.check_probe, c.waves.check_probe);
  ASSERT_TRUE(back.waves.window.has_value());
  EXPECT_EQ((*back.waves.window)[1], 30.0);
}

TEST_F(MeasuredWavesCase, ChannelMapAndUnevenSamplingOfTheRecord) {
  // (1) A probe logged with the opposite sign and a 50 mm zero offset, after
  // 5 s of calm water: scale -1 and offset {calm: [0, 4.5]} give back the
  // elevation, so the model's sea at the probe is the sea of FlumeSea
  // within 1 % RMS (the decomposition's own accuracy on this window, as in
  // the test above; without the sign it would be off by 200 %).
  // (2) A record with jittered times (steps 7-13 ms): resampled linearly at
  // the mean step, with a warning; linear interpolation errs by about
  // (w h)^2 / 8 < 1e-3 of the amplitude here, so the 1 % bound holds too.
  const std::vector<WaveComponent> sea = FlumeSea();
  {
    std::ofstream out(dir_ / "flipped.csv");
    out << "Time [s],WP_F [m]\n";
    out.precision(12);
    for (int i = 0; i < 3500; ++i) {
      const double t = 0.01 * i;
      const double eta =
          t < 5.0 ? 0.0 : ComponentsElevation(sea, {-5.0, 0.0}, t - 5.0);
      out << t << "," << 0.05 - eta << "\n";
    }
    std::ofstream jitter(dir_ / "jitter.csv");
    jitter << "Time [s],WP_A [m]\n";
    jitter.precision(12);
    for (int i = 0; i < 3000; ++i) {
      const double t = 0.01 * i + (i > 0 && i < 2999 ? 0.003 * std::sin(1.7 * i) : 0.0);
      jitter << t << "," << ComponentsElevation(sea, {-5.0, 0.0}, t) << "\n";
    }
  }
  auto waves_with = [&](const std::string& file, const std::string& keys) {
    std::string text = Case(keys);
    text.replace(text.find("probes.csv"), 10, file);
    return ParseCase(text, (dir_ / "case.yaml").string());
  };
  const CaseConfig flipped = waves_with(
      "flipped.csv",
      "  column: WP_F\n  time_column: Time\n  probe: [-5.0, 0.0]\n"
      "  window: [5.0, 35.0]\n  scale: -1\n  offset: {calm: [0, 4.5]}\n");
  EXPECT_EQ(flipped.waves.map.scale, -1.0);
  const Model model = BuildModel(flipped);
  const double flipped_error = ProbeRmsError(model);
  EXPECT_LT(flipped_error, 0.01);
  // the calm mean was taken out: the window's mean is what the sea has
  EXPECT_NEAR(model.measured_info.mean_removed, 0.0, 2e-3);
  const CaseConfig back =
      ParseCase(WriteCaseYaml(flipped), (dir_ / "back.yaml").string());
  EXPECT_EQ(back.waves.map.scale, -1.0);
  EXPECT_EQ(back.waves.map.offset_calm, flipped.waves.map.offset_calm);

  const CaseConfig jittered = waves_with(
      "jitter.csv", "  column: WP_A\n  time_column: Time\n  probe: [-5.0, 0.0]\n");
  const Model uneven = BuildModel(jittered);
  bool warned = false;
  for (const std::string& w : uneven.warnings) {
    warned = warned || w.find("unevenly sampled") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  const double uneven_error = ProbeRmsError(uneven);
  std::printf("probe RMS error: flipped + offset %.4f, jittered %.4f\n",
              flipped_error, uneven_error);
  EXPECT_LT(uneven_error, 0.01);

  auto error = [&](const std::string& keys) {
    try {
      BuildModel(waves_with("flipped.csv", keys));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string e = error("  column: WP_F\n  time_column: Time\n  scale: 0\n");
  EXPECT_NE(e.find("waves.scale: zero would erase the column; got 0"),
            std::string::npos) << e;
  e = error("  column: WP_F\n  time_column: Time\n  offset: {calm: [50, 60]}\n");
  EXPECT_NE(e.find("waves.offset.calm: no sample of the record in [50, 60] s"),
            std::string::npos) << e;
  e = error("  column: WP_F\n  time_column: Time\n  offset: {calm: [4, 1]}\n");
  EXPECT_NE(e.find("waves.offset.calm: empty window"), std::string::npos) << e;
}

TEST_F(MeasuredWavesCase, ErrorsNameTheKeyTheValueAndWhatWasExpected) {
  auto error = [&](const std::string& extra, const std::string& duration) {
    try {
      BuildModel(ParseCase(Case(extra, duration), (dir_ / "c.yaml").string()));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string e = error("  column: WP_C\n  time_column: Time\n", "20.0");
  EXPECT_NE(e.find("waves.column: no column 'WP_C' in "), std::string::npos) << e;
  EXPECT_NE(e.find("expected one of Time, WP_A, WP_B"), std::string::npos) << e;
  e = error("  column: WP_A\n  time_column: Time\n", "40.0");
  EXPECT_NE(e.find("simulation.duration: longer than the measured window: got "
                   "40 s, expected at most 30 s"), std::string::npos) << e;
  try {
    ParseCase(Case("  column: WP_A\n  check_column: WP_B\n"),
              (dir_ / "c.yaml").string());
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find(
                  "check_column and check_probe go together"),
              std::string::npos) << ex.what();
  }
  try {
    ParseCase(Case("  column: WP_A\n  height: 1.0\n"), (dir_ / "c.yaml").string());
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("does not apply to waves of type "
                                          "measured"),
              std::string::npos) << ex.what();
  }
}

}  // namespace
}  // namespace hydrofit
