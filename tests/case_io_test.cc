// Tests of reading and writing case files (src/io/case_reader.cc,
// src/io/case_writer.cc): values and defaults of a full case, bases, the
// writer's round trip, and the message of every kind of input mistake.

#include "hydrofit/case_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "hydrofit/case_config.h"
#include "hydrofit/errors.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
double Rad(double deg) { return deg * kPi / 180.0; }

std::string DataPath(const std::string& name) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/tests/data/" + name;
}

// ---------------------------------------------------------------------------
// Helpers for the error tests.

constexpr char kFile[] = "cases/tlp.yaml";

// A small valid case, section by section; tests replace one section.
struct CaseText {
  std::string head = "name: test\n";
  std::string environment = "environment:\n  water_depth: 100\n";
  std::string platform =
      "platform:\n"
      "  mass: 1.0e7\n"
      "  cog: [0, 0, -5]\n"
      "  radii_of_gyration: [20, 20, 25]\n";
  std::string members =
      "members:\n"
      "  - name: column\n"
      "    end_a: [0, 0, -20]\n"
      "    end_b: [0, 0, 10]\n"
      "    diameter: 10\n";
  std::string extra;  // tendons, waves, current, restoring
  std::string simulation =
      "simulation:\n"
      "  duration: 10\n"
      "  time_step: 0.1\n";

  std::string Text() const {
    return head + environment + platform + members + extra + simulation;
  }
};

// 1-based line of the first line containing `fragment`.
int LineOf(const std::string& text, const std::string& fragment) {
  const size_t pos = text.find(fragment);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "fragment '" << fragment << "' not in the test case";
    return -1;
  }
  int line = 1;
  for (size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

// Parsing `text` as cases/tlp.yaml throws InputError whose message starts
// with "cases/tlp.yaml:<line of line_fragment>: " and contains every part.
::testing::AssertionResult FailsWith(const std::string& text,
                                     const std::string& line_fragment,
                                     std::initializer_list<std::string> parts) {
  std::string message;
  try {
    ParseCase(text, kFile);
    return ::testing::AssertionFailure() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::string prefix = std::string(kFile) + ":" +
                             std::to_string(LineOf(text, line_fragment)) + ": ";
  if (message.compare(0, prefix.size(), prefix) != 0) {
    return ::testing::AssertionFailure()
           << "message does not start with '" << prefix << "':\n  " << message;
  }
  for (const std::string& part : parts) {
    if (message.find(part) == std::string::npos) {
      return ::testing::AssertionFailure()
             << "message lacks '" << part << "':\n  " << message;
    }
  }
  return ::testing::AssertionSuccess() << message;
}

CaseText WithMembers(const std::string& members) {
  CaseText c;
  c.members = members;
  return c;
}

CaseText WithExtra(const std::string& extra) {
  CaseText c;
  c.extra = extra;
  return c;
}

// ---------------------------------------------------------------------------
// Comparison of whole cases (all fields but the `line` of members and
// tendons, which point into the file a case was read from).

void ExpectSameCase(const CaseConfig& a, const CaseConfig& b) {
  EXPECT_EQ(a.source_file, b.source_file);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.environment.water_depth, b.environment.water_depth);
  EXPECT_EQ(a.environment.water_density, b.environment.water_density);
  EXPECT_EQ(a.environment.gravity, b.environment.gravity);

  EXPECT_EQ(a.platform.name, b.platform.name);
  EXPECT_EQ(a.platform.mass, b.platform.mass);
  EXPECT_EQ(a.platform.cog, b.platform.cog);
  ASSERT_EQ(a.platform.radii_of_gyration.has_value(),
            b.platform.radii_of_gyration.has_value());
  if (a.platform.radii_of_gyration) {
    EXPECT_EQ(*a.platform.radii_of_gyration, *b.platform.radii_of_gyration);
  }
  ASSERT_EQ(a.platform.inertia.has_value(), b.platform.inertia.has_value());
  if (a.platform.inertia) EXPECT_EQ(*a.platform.inertia, *b.platform.inertia);

  ASSERT_EQ(a.members.size(), b.members.size());
  for (size_t i = 0; i < a.members.size(); ++i) {
    SCOPED_TRACE("member " + std::to_string(i));
    const MemberConfig& x = a.members[i];
    const MemberConfig& y = b.members[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.group, y.group);
    EXPECT_EQ(x.end_a, y.end_a);
    EXPECT_EQ(x.end_b, y.end_b);
    EXPECT_EQ(x.section, y.section);
    EXPECT_EQ(x.diameter, y.diameter);
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    ASSERT_EQ(x.up.has_value(), y.up.has_value());
    if (x.up) EXPECT_EQ(*x.up, *y.up);
    EXPECT_EQ(x.cd, y.cd);
    EXPECT_EQ(x.ca, y.ca);
    EXPECT_EQ(x.end_ca, y.end_ca);
    EXPECT_EQ(x.end_cd, y.end_cd);
    EXPECT_EQ(x.end_loads, y.end_loads);
    EXPECT_EQ(x.mac_camy_fuchs, y.mac_camy_fuchs);
    EXPECT_EQ(x.elements, y.elements);
    EXPECT_EQ(x.element_length, y.element_length);
  }

  ASSERT_EQ(a.tendons.size(), b.tendons.size());
  for (size_t i = 0; i < a.tendons.size(); ++i) {
    SCOPED_TRACE("tendon " + std::to_string(i));
    const TendonConfig& x = a.tendons[i];
    const TendonConfig& y = b.tendons[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.fairlead, y.fairlead);
    EXPECT_EQ(x.anchor, y.anchor);
    EXPECT_EQ(x.pretension, y.pretension);
    EXPECT_EQ(x.pretension_auto, y.pretension_auto);
    EXPECT_EQ(x.stiffness, y.stiffness);
    EXPECT_EQ(x.ea, y.ea);
  }

  const WavesConfig& w = a.waves;
  const WavesConfig& v = b.waves;
  EXPECT_EQ(w.type, v.type);
  EXPECT_EQ(w.heading_rad, v.heading_rad);
  EXPECT_EQ(w.stretching, v.stretching);
  EXPECT_EQ(w.height, v.height);
  EXPECT_EQ(w.period, v.period);
  EXPECT_EQ(w.phase_rad, v.phase_rad);
  ASSERT_EQ(w.components.size(), v.components.size());
  for (size_t i = 0; i < w.components.size(); ++i) {
    SCOPED_TRACE("component " + std::to_string(i));
    EXPECT_EQ(w.components[i].height, v.components[i].height);
    EXPECT_EQ(w.components[i].period, v.components[i].period);
    EXPECT_EQ(w.components[i].phase_rad, v.components[i].phase_rad);
    EXPECT_EQ(w.components[i].heading_rad, v.components[i].heading_rad);
  }
  EXPECT_EQ(w.spectrum, v.spectrum);
  EXPECT_EQ(w.hs, v.hs);
  EXPECT_EQ(w.tp, v.tp);
  EXPECT_EQ(w.gamma, v.gamma);
  EXPECT_EQ(w.n_components, v.n_components);
  EXPECT_EQ(w.omega_min, v.omega_min);
  EXPECT_EQ(w.omega_max, v.omega_max);
  EXPECT_EQ(w.seed, v.seed);

  EXPECT_EQ(a.current.speed, b.current.speed);
  EXPECT_EQ(a.current.direction_rad, b.current.direction_rad);
  EXPECT_EQ(a.current.profile, b.current.profile);
  EXPECT_EQ(a.current.exponent, b.current.exponent);

  EXPECT_EQ(a.restoring.stiffness, b.restoring.stiffness);
  EXPECT_EQ(a.restoring.linear_damping, b.restoring.linear_damping);
  EXPECT_EQ(a.restoring.quadratic_damping, b.restoring.quadratic_damping);
  EXPECT_EQ(a.restoring.constant_force, b.restoring.constant_force);

  const SimulationConfig& s = a.simulation;
  const SimulationConfig& t = b.simulation;
  EXPECT_EQ(s.duration, t.duration);
  EXPECT_EQ(s.time_step, t.time_step);
  EXPECT_EQ(s.output_step, t.output_step);
  EXPECT_EQ(s.ramp_time, t.ramp_time);
  EXPECT_EQ(s.initial_displacement, t.initial_displacement);
  EXPECT_EQ(s.initial_velocity, t.initial_velocity);
  ASSERT_EQ(s.probes.size(), t.probes.size());
  for (size_t i = 0; i < s.probes.size(); ++i)
    EXPECT_EQ(s.probes[i], t.probes[i]);
  EXPECT_EQ(s.max_translation, t.max_translation);
  EXPECT_EQ(s.max_angle_rad, t.max_angle_rad);
}

// Writes, reads back and compares.
void ExpectRoundTrip(const CaseConfig& c) {
  const std::string yaml = WriteCaseYaml(c);
  SCOPED_TRACE(yaml);
  CaseConfig back;
  try {
    back = ParseCase(yaml, c.source_file);
  } catch (const InputError& e) {
    FAIL() << "the written case does not read back: " << e.what();
  }
  ExpectSameCase(c, back);
  // Writing is deterministic: the second generation is the same text.
  EXPECT_EQ(WriteCaseYaml(back), yaml);
}

// ---------------------------------------------------------------------------
// A full valid case.

TEST(CaseReader, FullCaseValues) {
  const CaseConfig c = ReadCase(DataPath("tlp_full.yaml"));
  EXPECT_EQ(c.source_file, DataPath("tlp_full.yaml"));
  EXPECT_EQ(c.name, "paper_tlp");
  EXPECT_EQ(c.method, Method::kMorison);
  EXPECT_EQ(c.environment.water_depth, 300.0);
  EXPECT_EQ(c.environment.water_density, 1025.0);
  EXPECT_EQ(c.environment.gravity, 9.81);

  EXPECT_EQ(c.platform.name, "TLP");
  EXPECT_EQ(c.platform.mass, 4.0e7);
  EXPECT_EQ(c.platform.cog, Eigen::Vector3d(0, 0, -5.5));
  ASSERT_TRUE(c.platform.radii_of_gyration.has_value());
  EXPECT_EQ(*c.platform.radii_of_gyration, Eigen::Vector3d(35.1, 35.1, 40.2));
  EXPECT_FALSE(c.platform.inertia.has_value());

  ASSERT_EQ(c.members.size(), 3u);
  const MemberConfig& col = c.members[0];
  EXPECT_EQ(col.name, "column_1");
  EXPECT_EQ(col.group, "columns");
  EXPECT_EQ(col.line, 16);
  EXPECT_EQ(col.end_a, Eigen::Vector3d(-30, -30, -35));
  EXPECT_EQ(col.end_b, Eigen::Vector3d(-30, -30, 20));
  EXPECT_EQ(col.section, SectionType::kCircular);
  EXPECT_EQ(col.diameter, 17.0);
  EXPECT_EQ(col.cd, (std::array<double, 2>{0.6, 0.6}));
  EXPECT_EQ(col.ca, (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(col.end_ca, 0.5);
  EXPECT_EQ(col.end_cd, 0.2);
  EXPECT_EQ(col.end_loads, (std::array<bool, 2>{true, false}));
  EXPECT_EQ(col.elements, 0);
  EXPECT_EQ(col.element_length, 2.5);
  EXPECT_FALSE(col.up.has_value());

  // Defaults of a member that gives only the required keys.
  const MemberConfig& col2 = c.members[1];
  EXPECT_EQ(col2.line, 27);
  EXPECT_EQ(col2.cd, (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(col2.ca, (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(col2.end_ca, 0.0);
  EXPECT_EQ(col2.end_cd, 0.0);
  EXPECT_EQ(col2.end_loads, (std::array<bool, 2>{true, true}));
  EXPECT_EQ(col2.elements, 0);
  EXPECT_EQ(col2.element_length, 1.0);

  const MemberConfig& pontoon = c.members[2];
  EXPECT_EQ(pontoon.section, SectionType::kRectangular);
  EXPECT_EQ(pontoon.width, 8.0);
  EXPECT_EQ(pontoon.height, 10.0);
  EXPECT_EQ(pontoon.diameter, 0.0);
  ASSERT_TRUE(pontoon.up.has_value());
  EXPECT_EQ(*pontoon.up, Eigen::Vector3d(0, 0.2, 1));
  EXPECT_EQ(pontoon.cd, (std::array<double, 2>{2.0, 1.5}));
  EXPECT_EQ(pontoon.ca, (std::array<double, 2>{1.0, 0.8}));
  EXPECT_EQ(pontoon.end_loads, (std::array<bool, 2>{false, false}));
  EXPECT_EQ(pontoon.elements, 12);

  ASSERT_EQ(c.tendons.size(), 2u);
  EXPECT_EQ(c.tendons[0].name, "tendon_1");
  EXPECT_EQ(c.tendons[0].line, 45);
  EXPECT_TRUE(c.tendons[0].pretension_auto);
  EXPECT_EQ(c.tendons[0].ea, 6.0e9);
  EXPECT_FALSE(c.tendons[0].stiffness.has_value());
  EXPECT_EQ(c.tendons[1].stiffness, 2.2e7);
  EXPECT_FALSE(c.tendons[1].ea.has_value());
  EXPECT_EQ(c.tendons[1].anchor, Eigen::Vector3d(30, -30, -300));

  const WavesConfig& w = c.waves;
  EXPECT_EQ(w.type, WaveType::kIrregular);
  EXPECT_DOUBLE_EQ(w.heading_rad, kPi / 6);
  EXPECT_EQ(w.heading_rad, Rad(30));
  EXPECT_EQ(w.stretching, Stretching::kExtrapolation);
  EXPECT_EQ(w.spectrum, SpectrumType::kJonswap);
  EXPECT_EQ(w.hs, 11.4);
  EXPECT_EQ(w.tp, 15.0);
  EXPECT_EQ(w.gamma, 2.5);
  EXPECT_EQ(w.n_components, 300);
  EXPECT_EQ(w.omega_min, 0.2);
  EXPECT_EQ(w.omega_max, 1.6);
  EXPECT_EQ(w.seed, 42u);

  EXPECT_EQ(c.current.speed, 0.5);
  EXPECT_DOUBLE_EQ(c.current.direction_rad, kPi / 4);
  EXPECT_EQ(c.current.profile, CurrentProfile::kPowerLaw);
  EXPECT_EQ(c.current.exponent, 0.142857);

  EXPECT_TRUE(c.restoring.stiffness.isZero(0));
  EXPECT_EQ(c.restoring.linear_damping(3, 3), 3.0e8);
  EXPECT_EQ(c.restoring.linear_damping(0, 1), 0.0);
  EXPECT_TRUE(c.restoring.quadratic_damping.isZero(0));
  Vector6d force;
  force << 1.0e5, 0, 0, 0, -2.0e6, 0;
  EXPECT_EQ(c.restoring.constant_force, force);

  const SimulationConfig& s = c.simulation;
  EXPECT_EQ(s.duration, 1000.0);
  EXPECT_EQ(s.time_step, 0.05);
  EXPECT_EQ(s.output_step, 0.25);
  EXPECT_EQ(s.ramp_time, 50.0);
  Vector6d x0, v0;
  x0 << 2, 0, 0, 0, Rad(1.5), 0;
  v0 << 0, 0, 0.1, 0, 0, Rad(2);
  EXPECT_EQ(s.initial_displacement, x0);
  EXPECT_EQ(s.initial_velocity, v0);
  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_EQ(s.probes[1], Eigen::Vector2d(50, -10));
  EXPECT_EQ(s.max_translation, 150.0);
  EXPECT_DOUBLE_EQ(s.max_angle_rad, kPi / 6);
}

TEST(CaseReader, MinimalCaseGetsDefaults) {
  const CaseConfig c = ParseCase(CaseText().Text(), kFile);
  const CaseConfig defaults;
  EXPECT_EQ(c.source_file, kFile);
  EXPECT_EQ(c.environment.water_density, 1025.0);
  EXPECT_EQ(c.environment.gravity, 9.80665);
  EXPECT_EQ(c.platform.name, "");
  EXPECT_EQ(c.members[0].group, "default");
  EXPECT_EQ(c.members[0].section, SectionType::kCircular);
  EXPECT_TRUE(c.tendons.empty());
  EXPECT_EQ(c.waves.type, WaveType::kNone);
  EXPECT_EQ(c.waves.stretching, Stretching::kWheeler);
  EXPECT_EQ(c.current.speed, 0.0);
  EXPECT_EQ(c.current.profile, CurrentProfile::kUniform);
  EXPECT_EQ(c.current.exponent, 1.0 / 7.0);
  EXPECT_TRUE(c.restoring.stiffness.isZero(0));
  EXPECT_EQ(c.simulation.output_step, 0.0);
  EXPECT_EQ(c.simulation.ramp_time, 0.0);
  EXPECT_TRUE(c.simulation.initial_displacement.isZero(0));
  EXPECT_TRUE(c.simulation.probes.empty());
  // The divergence limit on translations defaults to the water depth.
  EXPECT_EQ(c.simulation.max_translation, 100.0);
  EXPECT_EQ(c.simulation.max_angle_rad, defaults.simulation.max_angle_rad);
  EXPECT_EQ(c.simulation.max_angle_rad, Rad(80));
}

TEST(CaseReader, InertiaMatrixInsteadOfRadii) {
  CaseText t;
  t.platform =
      "platform:\n"
      "  mass: 1.0e7\n"
      "  cog: [0, 0, -5]\n"
      "  inertia: [[4.0e9, 1.0e7, 0], [1.0e7, 4.0e9, 0], [0, 0, 6.0e9]]\n";
  const CaseConfig c = ParseCase(t.Text(), kFile);
  ASSERT_TRUE(c.platform.inertia.has_value());
  EXPECT_FALSE(c.platform.radii_of_gyration.has_value());
  EXPECT_EQ((*c.platform.inertia)(0, 1), 1.0e7);
  EXPECT_EQ((*c.platform.inertia)(2, 2), 6.0e9);
}

TEST(CaseReader, WaveTypes) {
  {
    const CaseConfig c = ParseCase(
        WithExtra("waves:\n  type: regular\n  height: 5\n  period: 7\n"
                  "  phase_deg: 90\n  stretching: none\n")
            .Text(),
        kFile);
    EXPECT_EQ(c.waves.type, WaveType::kRegular);
    EXPECT_EQ(c.waves.height, 5.0);
    EXPECT_EQ(c.waves.period, 7.0);
    EXPECT_EQ(c.waves.phase_rad, Rad(90));
    EXPECT_EQ(c.waves.stretching, Stretching::kNone);
  }
  {
    const CaseConfig c =
        ParseCase(WithExtra("waves:\n  type: bichromatic\n  heading_deg: -20\n"
                            "  components:\n"
                            "    - {height: 5, period: 7}\n"
                            "    - {height: 5, period: 7.5, phase_deg: 45, "
                            "heading_deg: 10}\n")
                      .Text(),
                  kFile);
    EXPECT_EQ(c.waves.type, WaveType::kBichromatic);
    ASSERT_EQ(c.waves.components.size(), 2u);
    EXPECT_EQ(c.waves.heading_rad, Rad(-20));
    EXPECT_FALSE(c.waves.components[0].heading_rad.has_value());
    EXPECT_EQ(c.waves.components[1].period, 7.5);
    EXPECT_EQ(c.waves.components[1].phase_rad, Rad(45));
    EXPECT_EQ(c.waves.components[1].heading_rad, Rad(10));
  }
  {
    const CaseConfig c = ParseCase(
        WithExtra("waves:\n  type: irregular\n  spectrum: pierson_moskowitz\n"
                  "  hs: 6\n")
            .Text(),
        kFile);
    EXPECT_EQ(c.waves.spectrum, SpectrumType::kPiersonMoskowitz);
    EXPECT_EQ(c.waves.hs, 6.0);
    EXPECT_EQ(c.waves.tp, 0.0);
    EXPECT_EQ(c.waves.gamma, 3.3);
    EXPECT_EQ(c.waves.n_components, 200);
    EXPECT_EQ(c.waves.seed, 1u);
  }
}

TEST(WaveTypeNames, ParseAndNameAgree) {
  for (WaveType t :
       {WaveType::kNone, WaveType::kRegular, WaveType::kBichromatic,
        WaveType::kComponents, WaveType::kIrregular}) {
    WaveType back = WaveType::kNone;
    ASSERT_TRUE(ParseWaveType(WaveTypeName(t), &back)) << WaveTypeName(t);
    EXPECT_EQ(back, t);
  }
  EXPECT_EQ(WaveTypeName(WaveType::kIrregular), "irregular");
  WaveType t;
  EXPECT_FALSE(ParseWaveType("Regular", &t));
  EXPECT_FALSE(ParseWaveType("", &t));
}

// ---------------------------------------------------------------------------
// Bases.

TEST(CaseBase, DerivedCaseOverridesItsBase) {
  const CaseConfig c = ReadCase(DataPath("derived_irregular.yaml"));
  EXPECT_EQ(c.name, "derived_irregular");
  // Maps are merged key by key.
  EXPECT_EQ(c.environment.water_depth, 450.0);
  EXPECT_EQ(c.environment.water_density, 1025.0);
  EXPECT_EQ(c.platform.mass, 4.0e7);
  EXPECT_EQ(c.platform.cog, Eigen::Vector3d(0, 0, -5));
  // Lists are replaced whole: the base's column had cd 0.6.
  ASSERT_EQ(c.members.size(), 2u);
  EXPECT_EQ(c.members[0].diameter, 18.0);
  EXPECT_EQ(c.members[0].cd, (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(c.members[1].name, "pontoon");
  ASSERT_EQ(c.tendons.size(), 1u);
  EXPECT_EQ(c.tendons[0].pretension, 1.0e7);
  // The wave type changed; the base's regular-wave keys were removed with
  // empty values; heading_deg is inherited.
  EXPECT_EQ(c.waves.type, WaveType::kIrregular);
  EXPECT_EQ(c.waves.spectrum, SpectrumType::kBretschneider);
  EXPECT_EQ(c.waves.hs, 11.4);
  EXPECT_EQ(c.waves.height, 0.0);
  EXPECT_EQ(c.waves.heading_rad, Rad(10));
  EXPECT_EQ(c.current.speed, 0.3);
  EXPECT_EQ(c.simulation.duration, 200.0);
  EXPECT_EQ(c.simulation.time_step, 0.05);
  EXPECT_EQ(c.simulation.ramp_time, 20.0);
  // The default of max_translation follows the merged depth.
  EXPECT_EQ(c.simulation.max_translation, 450.0);
}

TEST(CaseBase, ChainedBasesResolveRelativeToEachFile) {
  const fs::path old_cwd = fs::current_path();
  // Read from three working directories; the bases are found relative to
  // the file that names them each time.
  for (const fs::path& cwd :
       {fs::path(HYDROFIT_SOURCE_DIR), fs::path(HYDROFIT_SOURCE_DIR) / "tests",
        fs::temp_directory_path()}) {
    SCOPED_TRACE(cwd.string());
    fs::current_path(cwd);
    const std::string path =
        cwd == fs::temp_directory_path()
            ? DataPath("sub/chained.yaml")
            : fs::relative(DataPath("sub/chained.yaml"), cwd).string();
    CaseConfig c;
    try {
      c = ReadCase(path);
    } catch (const InputError& e) {
      fs::current_path(old_cwd);
      FAIL() << e.what();
    }
    EXPECT_EQ(c.name, "chained");
    EXPECT_EQ(c.simulation.time_step, 0.1);   // chained.yaml
    EXPECT_EQ(c.simulation.duration, 200.0);  // derived_irregular.yaml
    EXPECT_EQ(c.simulation.ramp_time, 20.0);  // base_tlp.yaml
    EXPECT_EQ(c.environment.water_depth, 450.0);
    EXPECT_EQ(c.members.size(), 2u);
  }
  fs::current_path(old_cwd);
}

TEST(CaseBase, ParseCaseResolvesBaseRelativeToSourceName) {
  const std::string text = "base: base_tlp.yaml\nname: from_text\n";
  const CaseConfig c = ParseCase(text, DataPath("in_memory.yaml"));
  EXPECT_EQ(c.name, "from_text");
  EXPECT_EQ(c.environment.water_depth, 300.0);
}

TEST(CaseBase, CycleIsReported) {
  try {
    ReadCase(DataPath("cycle_a.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cycle_b.yaml:2: base: the chain of bases is a cycle"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("cycle_a.yaml -> "), std::string::npos) << m;
    EXPECT_NE(m.find("got 'cycle_a.yaml'"), std::string::npos) << m;
  }
}

TEST(CaseBase, SelfBaseIsACycle) {
  EXPECT_TRUE(FailsWith("name: x\nbase: tlp.yaml\n", "base:",
                        {"base: the chain of bases is a cycle",
                         "cases/tlp.yaml -> cases/tlp.yaml"}));
}

TEST(CaseBase, MistakeInBaseNamesTheBaseFile) {
  try {
    ReadCase(DataPath("uses_bad_base.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    const std::string expected =
        DataPath("bad_base.yaml") +
        ":4: environment.water_density: must be positive; got -1025, "
        "expected a water density > 0 [kg/m^3] (in a base of " +
        DataPath("uses_bad_base.yaml") + ")";
    EXPECT_EQ(m, expected);
  }
}

TEST(CaseBase, InheritedKeyOfAnotherWaveTypeSaysHowToRemoveIt) {
  try {
    ReadCase(DataPath("inherits_regular_keys.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    // base_tlp.yaml line 25 is "  height: 5".
    EXPECT_EQ(m.rfind(DataPath("base_tlp.yaml") + ":25: waves.height: does not "
                                                  "apply to waves of type "
                                                  "irregular",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("got 5"), std::string::npos) << m;
    EXPECT_NE(m.find("an empty value 'height:' in " +
                     DataPath("inherits_regular_keys.yaml") + " removes it"),
              std::string::npos)
        << m;
  }
}

TEST(CaseBase, MissingBaseFile) {
  try {
    ReadCase(DataPath("missing_base.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), DataPath("missing_base.yaml") +
                                         ":2: base: cannot open case file '" +
                                         DataPath("no_such_base.yaml") +
                                         "': No such file or directory");
  }
}

TEST(CaseBase, BaseMustBeAPath) {
  EXPECT_TRUE(FailsWith("base: [a.yaml]\n", "base:",
                        {"base: wrong type; got ['a.yaml']",
                         "expected the path of a base case file"}));
}

// ---------------------------------------------------------------------------
// The writer.

TEST(CaseWriter, FullCaseRoundTrips) {
  const CaseConfig c = ReadCase(DataPath("tlp_full.yaml"));
  ExpectRoundTrip(c);
  const std::string yaml = WriteCaseYaml(c);
  EXPECT_EQ(yaml.find("base:"), std::string::npos);
  EXPECT_NE(yaml.find("pretension: auto"), std::string::npos);
  EXPECT_NE(yaml.find("heading_deg: 30\n"), std::string::npos);
  EXPECT_NE(yaml.find("max_angle_deg: 30\n"), std::string::npos);
  EXPECT_NE(yaml.find("quadratic_damping:"), std::string::npos);
  EXPECT_NE(yaml.find("stiffness_matrix:"), std::string::npos);
}

TEST(CaseWriter, DerivedCaseRoundTripsWithoutBase) {
  const CaseConfig c = ReadCase(DataPath("sub/chained.yaml"));
  ExpectRoundTrip(c);
  EXPECT_EQ(WriteCaseYaml(c).find("base:"), std::string::npos);
}

TEST(CaseWriter, DefaultsAreWrittenAndOptionalsOmitted) {
  const CaseConfig c = ParseCase(CaseText().Text(), kFile);
  ExpectRoundTrip(c);
  const std::string yaml = WriteCaseYaml(c);
  for (const char* key :
       {"water_density: 1025", "gravity: 9.80665", "group: default",
        "section: circular", "cd: 1", "end_loads: true", "element_length: 1",
        "type: none", "stretching: wheeler", "profile: uniform",
        "output_step: 0", "max_translation: 100", "max_angle_deg: 80\n",
        "constant_force: [0, 0, 0, 0, 0, 0]", "tendons: []", "probes: []"}) {
    EXPECT_NE(yaml.find(key), std::string::npos) << key << "\n" << yaml;
  }
  for (const char* key :
       {"    up:", "  exponent:", "    elements:", "  inertia:", "  tp:"}) {
    EXPECT_EQ(yaml.find(key), std::string::npos) << key << "\n" << yaml;
  }
}

TEST(CaseWriter, EveryOptionRoundTrips) {
  const std::vector<std::string> extras = {
      // Tendons with numeric pretension, stiffness and ea; regular waves.
      "tendons:\n"
      "  - {name: a, fairlead: [0, 0, -20], anchor: [0, 0, -100], "
      "pretension: 0.1, stiffness: 3.3e6}\n"
      "  - {name: b, fairlead: [1, 0, -20], anchor: [1, 0, -100], "
      "pretension: 0, ea: 1.0e9}\n"
      "waves: {type: regular, height: 0.3, period: 1.1, phase_deg: 33.3, "
      "heading_deg: -170.7, stretching: vertical}\n",
      // Bichromatic with per-component headings.
      "waves:\n  type: bichromatic\n  components:\n"
      "    - {height: 5, period: 7, phase_deg: 0.1, heading_deg: 359.9}\n"
      "    - {height: 5, period: 7.5, phase_deg: 1e-7}\n",
      // Components, one with zero height.
      "waves:\n  type: components\n  stretching: extrapolation\n"
      "  components:\n"
      "    - {height: 0, period: 3}\n"
      "    - {height: 1.7, period: 12.3, heading_deg: 12.345678901234}\n"
      "    - {height: 0.01, period: 100}\n",
      // Irregular sea of each spectrum.
      "waves: {type: irregular, spectrum: bretschneider, hs: 11.4, tp: 15, "
      "n_components: 7, seed: 18446744073709551615}\n",
      "waves: {type: irregular, spectrum: jonswap, hs: 2, tp: 8, gamma: 1, "
      "omega_min: 0.3}\n",
      "waves: {type: irregular, spectrum: pierson_moskowitz, hs: 3, "
      "omega_max: 2.5, seed: 0}\n",
      // Current profiles and every restoring matrix.
      "current: {speed: 1.25, direction_deg: 270, profile: uniform}\n"
      "restoring:\n"
      "  stiffness_matrix: [[1, 2, 3, 4, 5, 6], [0, 1, 0, 0, 0, 0], "
      "[0, 0, 1, 0, 0, 0], [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], "
      "[0, 0, 0, 0, 0, -1]]\n"
      "  quadratic_damping: [[0.5, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], "
      "[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], "
      "[0, 0, 0, 0, 0, 7e12]]\n",
      "current: {speed: 0.7, profile: power_law, exponent: 1}\n",
  };
  for (const std::string& extra : extras) {
    SCOPED_TRACE(extra);
    CaseText t = WithExtra(extra);
    t.platform =
        "platform:\n  name: 'name: with # odd chars'\n  mass: 123456.789\n"
        "  cog: [0.1, -0.2, -5.3]\n"
        "  inertia: [[4.1e9, -1.3e7, 0], [-1.3e7, 4.2e9, 0], [0, 0, 6.3e9]]\n";
    t.members =
        "members:\n"
        "  - {name: c, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 0.3,"
        " cd: 0.65, ca: 0.97, end_ca: 0.6, end_cd: 4.8, end_loads: [false, "
        "true], elements: 7}\n"
        "  - {name: r1, group: pontoons, end_a: [-10, 0, -20], end_b: [10, 0, "
        "-20], section: rectangular, width: 2.5, height: 3.5, cd: [2.1, 1.9], "
        "ca: 0.1, element_length: 0.7}\n"
        "  - {name: r2, end_a: [0, 0, -20], end_b: [0, 0, 0], section: "
        "rectangular, width: 1, height: 2, up: [1, 1, 0], ca: [0, 3]}\n";
    t.simulation =
        "simulation:\n  duration: 33.3\n  time_step: 0.01\n"
        "  output_step: 0.07\n  ramp_time: 1.5\n"
        "  initial_displacement: {surge: 0.1, sway: -0.2, heave: 0.3, "
        "roll_deg: 0.4, pitch_deg: -0.5, yaw_deg: 179.9}\n"
        "  initial_velocity: {surge: 1e-3, roll_deg: 0.01, yaw_deg: -3}\n"
        "  probes: [[0.1, 0.2], [-300, 4e3]]\n"
        "  max_translation: 0.9\n  max_angle_deg: 89.99\n";
    CaseConfig c;
    try {
      c = ParseCase(t.Text(), kFile);
    } catch (const InputError& e) {
      FAIL() << e.what();
    }
    ExpectRoundTrip(c);
  }
}

TEST(CaseWriter, AnglesReadBackToTheSameRadians) {
  // Many awkward degree values: each must come back bit for bit.
  CaseConfig c = ParseCase(CaseText().Text(), kFile);
  c.waves.type = WaveType::kComponents;
  for (int i = 0; i < 2000; ++i) {
    WaveComponentConfig w;
    w.height = 1.0;
    w.period = 1.0 + i * 0.01;
    const double deg = -360.0 + 0.7234567 * i + 1e-9 * i * i;
    w.phase_rad = Rad(deg);
    w.heading_rad = Rad(1.0 / (i + 1));
    c.waves.components.push_back(w);
  }
  ExpectRoundTrip(c);
}

TEST(CaseWriter, NumbersRoundTripExactly) {
  CaseConfig c = ParseCase(CaseText().Text(), kFile);
  c.platform.mass = 1.0 / 3.0;
  c.platform.cog = Eigen::Vector3d(0.1 + 0.2, -1e-300, 5e-324);
  c.environment.gravity = 9.80665 * (1 + 1e-16);
  c.members[0].diameter = 1e300;
  c.name = "null";  // must stay a string
  c.platform.name = "";
  c.members[0].name = "123";
  c.members[0].group = "true";
  ExpectRoundTrip(c);
}

// ---------------------------------------------------------------------------
// Errors: file level.

TEST(CaseErrors, UnreadableFile) {
  try {
    ReadCase("x.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot open case file 'x.yaml': No such file or directory");
  }
}

TEST(CaseErrors, YamlSyntax) {
  const std::string text =
      "name: x\nenvironment:\n  water_depth: [1, 2\n"
      "platform: 3\n";
  EXPECT_TRUE(FailsWith(text, "platform", {"YAML syntax error", "column"}));
  const std::string bad_indent =
      "name: x\nenvironment:\n  water_depth: 1\n"
      "   gravity: 2\n";
  EXPECT_TRUE(FailsWith(bad_indent, "gravity",
                        {"YAML syntax error: illegal map value"}));
}

TEST(CaseErrors, EmptyFileAndTopLevelNotAMap) {
  EXPECT_TRUE(FailsWith("# nothing\n", "# nothing",
                        {"the case file is empty", "environment"}));
  EXPECT_TRUE(FailsWith("- a\n- b\n", "- a",
                        {"wrong type at the top level; got ['a', 'b']",
                         "expected a map of case keys"}));
}

TEST(CaseErrors, SecondDocument) {
  const std::string text = CaseText().Text() + "---\nname: again\n";
  EXPECT_TRUE(FailsWith(text, "name: again", {"second YAML document"}));
}

// yaml-cpp 0.7 reads a ',' at the start of a line under a block map as an
// endless series of empty documents (YAML::LoadAll never returned, taking
// memory as it went: found by fuzz/case_reader_fuzz.cc); now an error at
// that line
TEST(CaseErrors, CommaLineDoesNotHangTheReader) {
  EXPECT_TRUE(FailsWith(" a: b\n,\n", ",",
                        {"YAML syntax error: this line cannot be read as a "
                         "key, a value or a list item"}));
  EXPECT_TRUE(FailsWith("# the shape fuzzing found\n    name: x\n   ,# a "
                        "comment\n",
                        ",#", {"YAML syntax error: this line cannot be read"}));
}

TEST(CaseErrors, RecursiveAlias) {
  EXPECT_TRUE(FailsWith("name: &a [*a]\n",
                        "name:", {"nested too deeply", "recursive alias"}));
}

TEST(CaseErrors, DuplicateKey) {
  CaseText t;
  t.environment = "environment:\n  water_depth: 100\n  water_depth: 200\n";
  EXPECT_TRUE(FailsWith(
      t.Text(), "water_depth: 200",
      {"environment: duplicate key 'water_depth'", "first given on line 3"}));
}

// members[].mac_camy_fuchs: false by default and then not written; true
// read, written and read back; not a boolean names the key and the value
TEST(CaseMembers, MacCamyFuchsKey) {
  const std::string member =
      "members:\n  - name: column\n    end_a: [0, 0, -20]\n"
      "    end_b: [0, 0, 10]\n    diameter: 10\n";
  const CaseConfig plain = ParseCase(WithMembers(member).Text(), kFile);
  EXPECT_FALSE(plain.members[0].mac_camy_fuchs);
  EXPECT_EQ(WriteCaseYaml(plain).find("mac_camy_fuchs"), std::string::npos);
  const CaseConfig c = ParseCase(
      WithMembers(member + "    mac_camy_fuchs: true\n").Text(), kFile);
  EXPECT_TRUE(c.members[0].mac_camy_fuchs);
  const std::string yaml = WriteCaseYaml(c);
  EXPECT_NE(yaml.find("mac_camy_fuchs: true"), std::string::npos) << yaml;
  EXPECT_TRUE(ParseCase(yaml, kFile).members[0].mac_camy_fuchs);
  EXPECT_TRUE(FailsWith(
      WithMembers(member + "    mac_camy_fuchs: maybe\n").Text(),
      "mac_camy_fuchs",
      {"members[0].mac_camy_fuchs", "got 'maybe', expected true or false"}));
}

// Errors: keys.

TEST(CaseErrors, UnknownKeyWithHint) {
  const std::string text = WithMembers(
                               "members:\n  - name: column\n"
                               "    end_a: [0, 0, -20]\n    end_b: [0, 0, 10]\n"
                               "    diamter: 10\n")
                               .Text();
  EXPECT_TRUE(
      FailsWith(text, "diamter",
                {"members[0]: unknown key 'diamter'; allowed keys: name, "
                 "group, end_a, end_b, section, diameter,",
                 "did you mean 'diameter'?"}));
}

TEST(CaseErrors, UnknownTopLevelKey) {
  CaseText t;
  t.head = "name: x\nenviroment: {}\n";
  EXPECT_TRUE(FailsWith(t.Text(), "enviroment",
                        {"unknown top-level key 'enviroment'",
                         "allowed keys: name, method, base, environment",
                         "did you mean 'environment'?"}));
}

TEST(CaseErrors, AngleWithoutUnitSuffix) {
  EXPECT_TRUE(FailsWith(
      WithExtra("current:\n  speed: 1\n  direction: 30\n").Text(), "direction:",
      {"current: unknown key 'direction'", "did you mean 'direction_deg'?",
       "degrees"}));
  EXPECT_TRUE(
      FailsWith(WithExtra("waves:\n  type: none\n  heading_rad: 1\n").Text(),
                "heading_rad", {"did you mean 'heading_deg'?"}));
}

TEST(CaseErrors, MissingRequiredKey) {
  CaseText t;
  t.platform = "platform:\n  cog: [0, 0, -5]\n  radii_of_gyration: [1, 1, 1]\n";
  const std::string text = t.Text();
  try {
    ParseCase(text, kFile);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cases/tlp.yaml:" + std::to_string(LineOf(text, "platform:")) +
                  ": platform: missing required key 'mass' [kg]");
  }
  CaseText no_sim;
  no_sim.simulation = "";
  EXPECT_TRUE(FailsWith(no_sim.Text(), "name: test",
                        {"missing required top-level key 'simulation'"}));
  CaseText no_depth;
  no_depth.environment = "environment:\n  gravity: 9.8\n";
  EXPECT_TRUE(FailsWith(
      no_depth.Text(),
      "environment:", {"environment: missing required key 'water_depth' [m]"}));
}

// Errors: types and values.

TEST(CaseErrors, NegativeDiameterExactMessage) {
  const std::string text = WithMembers(
                               "members:\n  - name: a\n"
                               "    end_a: [0, 0, -20]\n    end_b: [0, 0, 10]\n"
                               "    diameter: 10\n"
                               "  - name: b\n"
                               "    end_a: [0, 0, -20]\n    end_b: [0, 0, 10]\n"
                               "    diameter: 10\n"
                               "  - name: c\n"
                               "    end_a: [0, 0, -20]\n    end_b: [0, 0, 10]\n"
                               "    diameter: -2\n")
                               .Text();
  try {
    ParseCase(text, kFile);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cases/tlp.yaml:" + std::to_string(LineOf(text, "diameter: -2")) +
                  ": members[2].diameter: must be positive; got -2, expected "
                  "a diameter > 0 [m]");
  }
}

TEST(CaseErrors, NotANumber) {
  CaseText t;
  t.environment = "environment:\n  water_depth: deep\n";
  EXPECT_TRUE(FailsWith(t.Text(), "deep",
                        {"environment.water_depth: not a number; got 'deep', "
                         "expected a number (a water depth > 0 [m])"}));
  t.environment = "environment:\n  water_depth: 100 m\n";
  EXPECT_TRUE(
      FailsWith(t.Text(), "100 m", {"got '100 m'", "expected a number"}));
  t.environment = "environment:\n  water_depth: [100]\n";
  EXPECT_TRUE(FailsWith(t.Text(), "[100]",
                        {"environment.water_depth: wrong type; got [100], "
                         "expected a number"}));
  t.environment = "environment:\n  water_depth:\n";
  EXPECT_TRUE(FailsWith(
      t.Text(), "water_depth:", {"got an empty value", "expected a number"}));
}

TEST(CaseReader, QuotedNumbersAndYamlBooleans) {
  CaseText t;
  t.environment = "environment:\n  water_depth: '100'\n  gravity: +9.8\n";
  t.members =
      "members:\n  - {name: 7, end_a: [0, 0, -1e1], end_b: [0, 0, .5], "
      "diameter: 2., end_loads: [yes, False], elements: 1e1}\n";
  const CaseConfig c = ParseCase(t.Text(), kFile);
  EXPECT_EQ(c.environment.water_depth, 100.0);
  EXPECT_EQ(c.environment.gravity, 9.8);
  EXPECT_EQ(c.members[0].name, "7");
  EXPECT_EQ(c.members[0].end_a.z(), -10.0);
  EXPECT_EQ(c.members[0].end_b.z(), 0.5);
  EXPECT_EQ(c.members[0].diameter, 2.0);
  EXPECT_EQ(c.members[0].end_loads, (std::array<bool, 2>{true, false}));
  EXPECT_EQ(c.members[0].elements, 10);  // an integral number
}

TEST(CaseErrors, NonFiniteNumbers) {
  for (const char* value : {".nan", ".inf", "-.inf", "nan", "inf", ".NaN"}) {
    CaseText t;
    t.environment =
        std::string("environment:\n  water_depth: 100\n  gravity: ") + value +
        "\n";
    EXPECT_TRUE(
        FailsWith(t.Text(), "gravity",
                  {"environment.gravity: must be a finite number; got " +
                       std::string(value),
                   "expected a gravitational acceleration > 0 [m/s^2]"}));
  }
  CaseText t;
  t.environment = "environment:\n  water_depth: 1e999\n";
  EXPECT_TRUE(FailsWith(t.Text(), "1e999", {"out of the range", "got 1e999"}));
}

TEST(CaseErrors, WrongVectorShape) {
  EXPECT_TRUE(FailsWith(WithMembers("members:\n  - name: a\n"
                                    "    end_a: [0, 1]\n    end_b: [0, 0, 10]\n"
                                    "    diameter: 1\n")
                            .Text(),
                        "end_a",
                        {"members[0].end_a: wrong type; got [0, 1], expected a "
                         "list of 3 numbers (x, y, z) [m]"}));
  EXPECT_TRUE(
      FailsWith(WithMembers("members:\n  - name: a\n"
                            "    end_a: [0, x, 1]\n    end_b: [0, 0, 10]\n"
                            "    diameter: 1\n")
                    .Text(),
                "end_a", {"members[0].end_a[1]: not a number; got 'x'"}));
}

TEST(CaseErrors, MembersMustBeAList) {
  EXPECT_TRUE(FailsWith(WithMembers("members:\n  name: a\n").Text(), "members:",
                        {"members: wrong type; got a map with keys name",
                         "expected a list of members"}));
  EXPECT_TRUE(FailsWith(WithMembers("members: []\n").Text(), "members: []",
                        {"members: needs at least one member"}));
}

// Errors: platform.

TEST(CaseErrors, PlatformInertiaChoice) {
  CaseText both;
  both.platform =
      "platform:\n  mass: 1\n  cog: [0, 0, 0]\n  radii_of_gyration: [1, 1, 1]\n"
      "  inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n";
  EXPECT_TRUE(FailsWith(both.Text(), "inertia:",
                        {"platform.inertia: give exactly one of "
                         "radii_of_gyration or inertia; got both"}));
  CaseText neither;
  neither.platform = "platform:\n  mass: 1\n  cog: [0, 0, 0]\n";
  EXPECT_TRUE(FailsWith(neither.Text(), "platform:",
                        {"platform: missing required key 'radii_of_gyration' "
                         "[m] or 'inertia' [kg m^2]"}));
}

TEST(CaseErrors, RadiusOfGyrationMustBePositive) {
  CaseText t;
  t.platform =
      "platform:\n  mass: 1\n  cog: [0, 0, 0]\n"
      "  radii_of_gyration: [1, 0, 1]\n";
  EXPECT_TRUE(FailsWith(t.Text(), "radii",
                        {"platform.radii_of_gyration[1]: must be positive; got "
                         "0, expected a radius of gyration > 0 [m]"}));
}

TEST(CaseErrors, InertiaNotSymmetricOrNotPositiveDefinite) {
  CaseText t;
  t.platform =
      "platform:\n  mass: 1\n  cog: [0, 0, 0]\n"
      "  inertia:\n    - [1, 0.5, 0]\n    - [0.4, 1, 0]\n"
      "    - [0, 0, 1]\n";
  EXPECT_TRUE(FailsWith(t.Text(), "[0.4, 1, 0]",
                        {"platform.inertia[1][0]: the inertia matrix must be "
                         "symmetric; got 0.4, expected 0.5 as "
                         "platform.inertia[0][1]"}));
  t.platform =
      "platform:\n  mass: 1\n  cog: [0, 0, 0]\n"
      "  inertia: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]\n";
  EXPECT_TRUE(
      FailsWith(t.Text(), "inertia:",
                {"platform.inertia: must be positive definite; got "
                 "[[1, 2, 0], [2, 1, 0], [0, 0, 1]] with eigenvalues -1",
                 "expected an inertia matrix about the CG"}));
  t.platform =
      "platform:\n  mass: 1\n  cog: [0, 0, 0]\n"
      "  inertia: [[1, 0], [0, 1]]\n";
  EXPECT_TRUE(FailsWith(
      t.Text(),
      "inertia:", {"platform.inertia: wrong type", "expected a 3x3 matrix"}));
}

// Errors: members.

TEST(CaseErrors, DuplicateMemberName) {
  const std::string text =
      WithMembers(
          "members:\n"
          "  - {name: a, end_a: [0, 0, 0], end_b: [0, 0, 1], diameter: 1}\n"
          "  - {name: a, end_a: [0, 0, 0], end_b: [0, 0, 2], diameter: 1}\n")
          .Text();
  EXPECT_TRUE(
      FailsWith(text, "end_b: [0, 0, 2]",
                {"members[1].name: duplicate member name; got 'a'",
                 "members[0] on line " +
                     std::to_string(LineOf(text, "end_b: [0, 0, 1]"))}));
}

TEST(CaseErrors, MemberOfZeroLength) {
  EXPECT_TRUE(
      FailsWith(WithMembers("members:\n  - name: a\n    end_a: [1, 2, 3]\n"
                            "    end_b: [1, 2, 3]\n    diameter: 1\n")
                    .Text(),
                "end_b",
                {"members[0].end_b: must differ from end_a; got [1, 2, 3]",
                 "expected a member of non-zero length"}));
}

TEST(CaseErrors, SectionKeysMustMatchTheSection) {
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    section: rectangular\n"
                  "    width: 1\n    height: 1\n    diameter: 3\n")
          .Text(),
      "diameter",
      {"members[0].diameter: applies only to circular sections; got 3",
       "expected width and height for a rectangular member"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    width: 1\n")
          .Text(),
      "width",
      {"members[0].width: applies only to rectangular sections; got 1"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    up: [1, 0, 0]\n")
          .Text(),
      "up:", {"members[0].up: applies only to rectangular sections"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    section: rectangular\n"
                  "    width: 1\n")
          .Text(),
      "- name: a", {"members[0]: missing required key 'height' [m]"}));
  EXPECT_TRUE(
      FailsWith(WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                            "    end_b: [0, 0, 1]\n    section: square\n")
                    .Text(),
                "square",
                {"members[0].section: unknown section 'square'; expected one "
                 "of circular, "
                 "rectangular"}));
}

TEST(CaseErrors, UpParallelToAxis) {
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, -10]\n"
                  "    end_b: [0, 0, 0]\n    section: rectangular\n"
                  "    width: 1\n    height: 2\n    up: [0, 0, -3]\n")
          .Text(),
      "up:",
      {"members[0].up: must not be parallel to the member axis; got [0, 0, -3]",
       "expected a vector with a component normal to end_b - end_a = [0, 0, "
       "10]"}));
}

TEST(CaseErrors, CoefficientPairs) {
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    cd: [1, 2]\n")
          .Text(),
      "cd:",
      {"members[0].cd: a [y, z] pair applies only to rectangular sections; got "
       "[1, 2]",
       "expected one number (a drag coefficient >= 0) for a circular member"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    ca: -0.1\n")
          .Text(),
      "ca:",
      {"members[0].ca: must not be negative; got -0.1, expected an added-mass "
       "coefficient >= 0"}));
  EXPECT_TRUE(
      FailsWith(WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                            "    end_b: [0, 0, 1]\n    section: rectangular\n"
                            "    width: 1\n    height: 1\n    cd: [1, 2, 3]\n")
                    .Text(),
                "cd:", {"members[0].cd: wrong type; got [1, 2, 3]", "[y, z]"}));
}

TEST(CaseErrors, EndLoads) {
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    end_loads: 1\n")
          .Text(),
      "end_loads",
      {"members[0].end_loads: wrong type; got 1, expected true, false or a "
       "list of 2 of them"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n"
                  "    end_loads: [true, maybe]\n")
          .Text(),
      "end_loads",
      {"members[0].end_loads[1]: wrong type; got 'maybe', expected true or "
       "false"}));
}

TEST(CaseErrors, Discretisation) {
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    elements: 4\n"
                  "    element_length: 0.5\n")
          .Text(),
      "element_length",
      {"members[0].element_length: give elements or element_length, not "
       "both"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    elements: 0\n")
          .Text(),
      "elements",
      {"members[0].elements: too small; got 0, expected a number of elements, "
       "an integer >= 1"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n    elements: 2.5\n")
          .Text(),
      "elements", {"members[0].elements: must be an integer; got 2.5"}));
  EXPECT_TRUE(FailsWith(
      WithMembers("members:\n  - name: a\n    end_a: [0, 0, 0]\n"
                  "    end_b: [0, 0, 1]\n    diameter: 3\n"
                  "    element_length: 0\n")
          .Text(),
      "element_length",
      {"members[0].element_length: must be positive; got 0, expected an "
       "element length > 0 [m]"}));
}

// Errors: tendons.

const char kTendonHead[] =
    "tendons:\n"
    "  - name: t1\n"
    "    fairlead: [0, 0, -20]\n"
    "    anchor: [0, 0, -100]\n";

TEST(CaseErrors, TendonPretension) {
  EXPECT_TRUE(FailsWith(
      WithExtra(std::string(kTendonHead) + "    pretension: atuo\n    ea: 1\n")
          .Text(),
      "atuo",
      {"tendons[0].pretension: wrong type; got 'atuo', expected a pretension "
       ">= 0 [N] or auto; did you mean 'auto'?"}));
  EXPECT_TRUE(FailsWith(
      WithExtra(std::string(kTendonHead) + "    pretension: -5\n    ea: 1\n")
          .Text(),
      "pretension: -5",
      {"tendons[0].pretension: must not be negative; got -5, expected a "
       "pretension >= 0 [N]"}));
  EXPECT_TRUE(FailsWith(
      WithExtra(std::string(kTendonHead) + "    ea: 1\n").Text(), "- name: t1",
      {"tendons[0]: missing required key 'pretension' [N]"}));
}

TEST(CaseErrors, TendonsAllAutoOrNone) {
  const std::string text =
      WithExtra(std::string(kTendonHead) +
                "    pretension: auto\n    ea: 1\n"
                "  - {name: t2, fairlead: [1, 0, -20], anchor: [1, 0, -100], "
                "pretension: 5.0e6, ea: 1}\n")
          .Text();
  EXPECT_TRUE(FailsWith(text, "name: t2",
                        {"tendons[1].pretension: either all tendons have "
                         "pretension auto or none; got 5.0e6, expected auto "
                         "as for tendons[0] on line " +
                         std::to_string(LineOf(text, "- name: t1"))}));
}

TEST(CaseErrors, TendonStiffnessChoice) {
  EXPECT_TRUE(FailsWith(
      WithExtra(std::string(kTendonHead) +
                "    pretension: 1\n    stiffness: 1\n    ea: 2\n")
          .Text(),
      "ea: 2",
      {"tendons[0].ea: give exactly one of stiffness or ea; got both"}));
  EXPECT_TRUE(FailsWith(
      WithExtra(std::string(kTendonHead) + "    pretension: 1\n").Text(),
      "- name: t1",
      {"tendons[0]: missing required key 'stiffness' [N/m] or 'ea' [N]"}));
  EXPECT_TRUE(FailsWith(
      WithExtra(std::string(kTendonHead) + "    pretension: 1\n    ea: 0\n")
          .Text(),
      "ea: 0",
      {"tendons[0].ea: must be positive; got 0, expected an axial rigidity EA "
       "> 0 [N]"}));
}

TEST(CaseErrors, DuplicateTendonNameAndZeroLength) {
  EXPECT_TRUE(FailsWith(
      WithExtra(std::string(kTendonHead) +
                "    pretension: 1\n    ea: 1\n"
                "  - {name: t1, fairlead: [1, 0, -20], anchor: [1, 0, -100], "
                "pretension: 1, ea: 1}\n")
          .Text(),
      "{name: t1", {"tendons[1].name: duplicate tendon name; got 't1'"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("tendons:\n  - {name: t, fairlead: [0, 0, -20], "
                "anchor: [0, 0, -20], pretension: 1, ea: 1}\n")
          .Text(),
      "name: t,", {"tendons[0].anchor: must differ from the fairlead"}));
}

// Errors: waves.

TEST(CaseErrors, WavesTypeRequiredAndKnown) {
  EXPECT_TRUE(FailsWith(WithExtra("waves:\n  height: 3\n").Text(), "waves:",
                        {"waves: missing required key 'type' (one of none, "
                         "regular, bichromatic, components, irregular, measured)"}));
  EXPECT_TRUE(
      FailsWith(WithExtra("waves:\n  type: regualr\n").Text(), "regualr",
                {"waves.type: unknown wave type 'regualr'; expected one "
                 "of none, regular, bichromatic, components, irregular, measured; "
                 "did you mean 'regular'?"}));
}

TEST(CaseErrors, UnknownSpectrum) {
  const std::string text =
      WithExtra(
          "waves:\n  type: irregular\n  spectrum: bretshneider\n"
          "  hs: 1\n  tp: 2\n")
          .Text();
  try {
    ParseCase(text, kFile);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cases/tlp.yaml:" + std::to_string(LineOf(text, "bretshneider")) +
                  ": waves.spectrum: unknown spectrum 'bretshneider'; expected "
                  "one of bretschneider, jonswap, pierson_moskowitz; did you "
                  "mean 'bretschneider'?");
  }
}

TEST(CaseErrors, WaveKeyOfAnotherType) {
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: regular\n  height: 3\n  period: 8\n  hs: 3\n")
          .Text(),
      "hs:",
      {"waves.hs: does not apply to waves of type regular (it is a key of type "
       "irregular); got 3, expected only the keys of type regular: type, "
       "heading_deg, stretching, height, period, phase_deg"}));
  EXPECT_TRUE(
      FailsWith(WithExtra("waves:\n  type: regular\n  height: 3\n  period: 8\n"
                          "  perod: 3\n")
                    .Text(),
                "perod",
                {"waves: unknown key 'perod'; allowed keys for type regular:",
                 "did you mean 'period'?"}));
}

TEST(CaseErrors, RegularWaveValues) {
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: regular\n  height: 0\n  period: 8\n").Text(),
      "height: 0",
      {"waves.height: must be positive; got 0, expected a wave height (crest "
       "to trough) > 0 [m]"}));
  EXPECT_TRUE(
      FailsWith(WithExtra("waves:\n  type: regular\n  height: 1\n").Text(),
                "waves:", {"waves: missing required key 'period' [s]"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: regular\n  height: 1\n  period: 8\n"
                "  stretching: wheelr\n")
          .Text(),
      "wheelr",
      {"waves.stretching: unknown stretching 'wheelr'; expected one of none, "
       "vertical, extrapolation, wheeler; did you mean 'wheeler'?"}));
}

TEST(CaseErrors, PiersonMoskowitzWithTp) {
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: irregular\n  spectrum: pierson_moskowitz\n"
                "  hs: 3\n  tp: 10\n")
          .Text(),
      "tp: 10",
      {"waves.tp: not used with spectrum pierson_moskowitz",
       "one-parameter fully developed sea", "got 10",
       "use spectrum bretschneider to give both hs and tp"}));
}

TEST(CaseErrors, IrregularSeaValues) {
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: irregular\n  spectrum: jonswap\n  hs: 3\n")
          .Text(),
      "waves:",
      {"waves: missing required key 'tp' [s] (spectrum jonswap needs hs and "
       "tp)"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: irregular\n  spectrum: bretschneider\n"
                "  hs: 3\n  tp: 9\n  gamma: 3\n")
          .Text(),
      "gamma",
      {"waves.gamma: applies only to spectrum jonswap; got 3, expected no "
       "gamma for spectrum bretschneider"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: irregular\n  spectrum: jonswap\n"
                "  hs: 3\n  tp: 9\n  gamma: 0.5\n")
          .Text(),
      "gamma",
      {"waves.gamma: out of range; got 0.5, expected a peak enhancement factor "
       "1 <= gamma <= 10"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: irregular\n  spectrum: jonswap\n  tp: 9\n")
          .Text(),
      "waves:", {"waves: missing required key 'hs' [m]"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: irregular\n  spectrum: jonswap\n"
                "  hs: 3\n  tp: 9\n  omega_min: 1.2\n  omega_max: 0.8\n")
          .Text(),
      "omega_max",
      {"waves.omega_max: must exceed omega_min; got 0.8, expected omega_max > "
       "omega_min = 1.2 [rad/s]"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: irregular\n  spectrum: jonswap\n"
                "  hs: 3\n  tp: 9\n  n_components: 0\n")
          .Text(),
      "n_components",
      {"waves.n_components: too small; got 0, expected a number of components, "
       "an integer >= 1"}));
  EXPECT_TRUE(
      FailsWith(WithExtra("waves:\n  type: irregular\n  spectrum: jonswap\n"
                          "  hs: 3\n  tp: 9\n  seed: -4\n")
                    .Text(),
                "seed",
                {"waves.seed: must not be negative; got -4, expected a seed, a "
                 "non-negative integer"}));
  EXPECT_TRUE(
      FailsWith(WithExtra("waves:\n  type: irregular\n  spectrum: jonswap\n"
                          "  hs: 3\n  tp: 9\n  seed: 1.5\n")
                    .Text(),
                "seed", {"waves.seed: wrong type; got 1.5, expected a seed"}));
}

TEST(CaseErrors, WaveComponents) {
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: bichromatic\n  components:\n"
                "    - {height: 5, period: 7}\n"
                "    - {height: 5, period: 7.5}\n"
                "    - {height: 5, period: 8}\n")
          .Text(),
      "components:",
      {"waves.components: bichromatic waves need exactly 2 components; got 3, "
       "expected 2"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: components\n  components: []\n").Text(),
      "components: []", {"waves.components: needs at least one component"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("waves:\n  type: components\n  components:\n"
                "    - {height: 5, period: 0}\n")
          .Text(),
      "period: 0",
      {"waves.components[0].period: must be positive; got 0, expected a wave "
       "period > 0 [s]"}));
  EXPECT_TRUE(FailsWith(WithExtra("waves:\n  type: components\n  components:\n"
                                  "    - {height: 5, period: 3, phase: 10}\n")
                            .Text(),
                        "phase: 10",
                        {"waves.components[0]: unknown key 'phase'",
                         "did you mean 'phase_deg'?"}));
}

// Errors: current, restoring.

TEST(CaseErrors, CurrentExponent) {
  EXPECT_TRUE(FailsWith(
      WithExtra("current:\n  speed: 1\n  exponent: 0.2\n").Text(), "exponent",
      {"current.exponent: applies only to profile power_law; got 0.2"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("current:\n  speed: 1\n  profile: power_law\n  exponent: 1.5\n")
          .Text(),
      "exponent",
      {"current.exponent: out of range; got 1.5, expected an exponent 0 < "
       "exponent <= 1"}));
  EXPECT_TRUE(FailsWith(WithExtra("current:\n  speed: -1\n").Text(), "speed",
                        {"current.speed: must not be negative; got -1"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("current:\n  speed: 1\n  profile: log\n").Text(), "profile",
      {"current.profile: unknown current profile 'log'; expected one of "
       "uniform, power_law"}));
}

TEST(CaseErrors, RestoringMatrices) {
  EXPECT_TRUE(FailsWith(
      WithExtra("restoring:\n  linear_damping:\n"
                "    - [1, 0, 0, 0, 0, 0]\n    - [0, 1, 0, 0, 0, 0]\n"
                "    - [0, 0, -1, 0, 0, 0]\n    - [0, 0, 0, 1, 0, 0]\n"
                "    - [0, 0, 0, 0, 1, 0]\n    - [0, 0, 0, 0, 0, 1]\n")
          .Text(),
      "[0, 0, -1",
      {"restoring.linear_damping[2][2]: a diagonal entry must not be negative",
       "got -1, expected a damping >= 0"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("restoring:\n  stiffness_matrix: [[1, 2, 3, 4, 5, 6]]\n")
          .Text(),
      "stiffness_matrix",
      {"restoring.stiffness_matrix: wrong type; got [[1, 2, 3, 4, 5, 6]], "
       "expected a 6x6 matrix: a list of 6 rows, each a list of 6 numbers"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("restoring:\n  quadratic_damping:\n"
                "    - [1, 0, 0, 0, 0, 0]\n    - [0, 1, 0, 0, 0]\n"
                "    - [0, 0, 1, 0, 0, 0]\n    - [0, 0, 0, 1, 0, 0]\n"
                "    - [0, 0, 0, 0, 1, 0]\n    - [0, 0, 0, 0, 0, 1]\n")
          .Text(),
      "[0, 1, 0, 0, 0]",
      {"restoring.quadratic_damping[1]: wrong type; got [0, 1, 0, 0, 0]"}));
  EXPECT_TRUE(FailsWith(
      WithExtra("restoring:\n  constant_force: [1, 2, 3, 4, 5]\n").Text(),
      "constant_force",
      {"restoring.constant_force: wrong type; got [1, 2, 3, 4, 5], expected a "
       "list of 6 numbers"}));
}

// Errors: simulation.

TEST(CaseErrors, SimulationSteps) {
  CaseText t;
  t.simulation = "simulation:\n  duration: 10\n  time_step: 20\n";
  EXPECT_TRUE(FailsWith(t.Text(), "time_step",
                        {"simulation.time_step: must not exceed the duration; "
                         "got 20, expected a time step <= duration = 10 [s]"}));
  t.simulation = "simulation:\n  time_step: 0.1\n";
  EXPECT_TRUE(FailsWith(t.Text(), "simulation:",
                        {"simulation: missing required key 'duration' [s]"}));
  t.simulation =
      "simulation:\n  duration: 10\n  time_step: 0.05\n"
      "  output_step: 0.12\n";
  EXPECT_TRUE(FailsWith(t.Text(), "output_step",
                        {"simulation.output_step: must be an integer multiple "
                         "of time_step; got 0.12, expected an integer multiple "
                         "of time_step = 0.05 [s], such as 0.1 or 0.15"}));
  t.simulation =
      "simulation:\n  duration: 10\n  time_step: 0.05\n"
      "  output_step: 0.01\n";
  EXPECT_TRUE(FailsWith(t.Text(), "output_step",
                        {"simulation.output_step: must not be smaller than "
                         "time_step; got 0.01"}));
  // 0.3 / 0.1 is not exactly 3 in binary; within the tolerance it is.
  t.simulation =
      "simulation:\n  duration: 10\n  time_step: 0.1\n"
      "  output_step: 0.3\n";
  EXPECT_EQ(ParseCase(t.Text(), kFile).simulation.output_step, 0.3);
}

TEST(CaseErrors, SimulationLimitsAndInitialState) {
  CaseText t;
  t.simulation =
      "simulation:\n  duration: 10\n  time_step: 0.1\n"
      "  max_angle_deg: 90\n";
  EXPECT_TRUE(FailsWith(t.Text(), "max_angle_deg",
                        {"simulation.max_angle_deg: out of range; got 90",
                         "0 < max_angle_deg < 90 [deg]"}));
  t.simulation =
      "simulation:\n  duration: 10\n  time_step: 0.1\n"
      "  max_translation: 0\n";
  EXPECT_TRUE(
      FailsWith(t.Text(), "max_translation",
                {"simulation.max_translation: must be positive; got 0"}));
  t.simulation =
      "simulation:\n  duration: 10\n  time_step: 0.1\n"
      "  initial_displacement: {surge: 1, roll: 2}\n";
  EXPECT_TRUE(FailsWith(t.Text(), "initial_displacement",
                        {"simulation.initial_displacement: unknown key 'roll'",
                         "did you mean 'roll_deg'?"}));
  t.simulation =
      "simulation:\n  duration: 10\n  time_step: 0.1\n"
      "  probes: [[0, 0], [1, 2, 3]]\n";
  EXPECT_TRUE(FailsWith(t.Text(), "probes",
                        {"simulation.probes[1]: wrong type; got [1, 2, 3], "
                         "expected a list of 2 numbers (x, y) [m]"}));
  t.simulation = "simulation:\n  duration: 10\n  time_step: 0.1\n  ramp: 5\n";
  EXPECT_TRUE(FailsWith(
      t.Text(), "ramp:",
      {"simulation: unknown key 'ramp'", "did you mean 'ramp_time'?"}));
}

TEST(CaseErrors, UnknownMethod) {
  CaseText t;
  t.head = "name: x\nmethod: boundary_element\n";
  EXPECT_TRUE(FailsWith(t.Text(), "boundary_element",
                        {"method: unknown method 'boundary_element'; expected "
                         "one of morison, potential"}));
}

TEST(CaseErrors, PotentialMethodNeedsItsSection) {
  CaseText t;
  t.head = "name: x\nmethod: potential\n";
  // a missing top-level key is reported at the top of the file
  EXPECT_TRUE(FailsWith(t.Text(), "name: x",
                        {"missing required top-level key 'potential'"}));
}

TEST(CaseErrors, PotentialSectionOnlyForPotentialMethod) {
  CaseText t;
  t.head = "name: x\npotential:\n  database: tlp\n";
  EXPECT_TRUE(FailsWith(t.Text(), "potential",
                        {"potential: applies only to method potential"}));
}

TEST(CasePotential, MemoryKeysReadWrittenWhenNotDefaultAndRoundTrip) {
  CaseText t;
  t.head = "name: x\nmethod: potential\n";
  t.extra = "potential:\n  database: tlp\n";
  const CaseConfig plain = ParseCase(t.Text(), kFile);
  EXPECT_EQ(plain.potential.memory, RadiationMemory::kConvolution);
  EXPECT_EQ(plain.potential.state_space_tolerance, 1e-3);
  // the defaults are not written (older cases read back unchanged)
  const std::string plain_yaml = WriteCaseYaml(plain);
  EXPECT_EQ(plain_yaml.find("memory:"), std::string::npos) << plain_yaml;
  EXPECT_EQ(plain_yaml.find("state_space_tolerance:"), std::string::npos);
  t.extra =
      "potential:\n  database: tlp\n  memory: state_space\n"
      "  state_space_tolerance: 0.004\n";
  const CaseConfig c = ParseCase(t.Text(), kFile);
  EXPECT_EQ(c.potential.memory, RadiationMemory::kStateSpace);
  EXPECT_EQ(c.potential.state_space_tolerance, 0.004);
  const std::string yaml = WriteCaseYaml(c);
  EXPECT_NE(yaml.find("  memory: state_space\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  state_space_tolerance: 0.004\n"), std::string::npos);
  const CaseConfig back = ParseCase(yaml, kFile);
  EXPECT_EQ(back.potential.memory, RadiationMemory::kStateSpace);
  EXPECT_EQ(back.potential.state_space_tolerance, 0.004);
  EXPECT_EQ(WriteCaseYaml(back), yaml);
}

// simulation.kinematics and kinematics_resolution: read, written back only
// when not the default, and their errors
TEST(CaseSimulation, KinematicsKeys) {
  CaseText t;
  const CaseConfig plain = ParseCase(t.Text(), kFile);
  EXPECT_EQ(plain.simulation.kinematics, KinematicsMethod::kAuto);
  EXPECT_EQ(plain.simulation.kinematics_resolution, 0.0);
  const std::string plain_yaml = WriteCaseYaml(plain);
  EXPECT_EQ(plain_yaml.find("kinematics"), std::string::npos) << plain_yaml;
  t.simulation += "  kinematics: direct\n  kinematics_resolution: 0.4\n";
  const CaseConfig c = ParseCase(t.Text(), kFile);
  EXPECT_EQ(c.simulation.kinematics, KinematicsMethod::kDirect);
  EXPECT_EQ(c.simulation.kinematics_resolution, 0.4);
  const CaseConfig back = ParseCase(WriteCaseYaml(c), kFile);
  EXPECT_EQ(back.simulation.kinematics, KinematicsMethod::kDirect);
  EXPECT_EQ(back.simulation.kinematics_resolution, 0.4);

  CaseText bad;
  bad.simulation += "  kinematics: precomp\n";
  EXPECT_TRUE(FailsWith(bad.Text(), "kinematics: precomp",
                        {"simulation.kinematics", "unknown kinematics method "
                         "'precomp'; expected one of auto, precomputed, "
                         "direct"}));
  bad = CaseText();
  bad.simulation += "  kinematics_resolution: 2\n";
  EXPECT_TRUE(FailsWith(bad.Text(), "kinematics_resolution",
                        {"simulation.kinematics_resolution", "got 2",
                         "expected 0 < kinematics_resolution <= 1 [rad]"}));
}

// potential.diffraction_position: instantaneous by default and then not
// written; mean read, written and read back; a wrong value names the key,
// the value and the choices
TEST(CasePotential, DiffractionPositionKey) {
  CaseText t;
  t.head = "name: x\nmethod: potential\n";
  t.extra = "potential:\n  database: tlp\n";
  const CaseConfig plain = ParseCase(t.Text(), kFile);
  EXPECT_EQ(plain.potential.diffraction_position,
            DiffractionPosition::kInstantaneous);
  EXPECT_EQ(WriteCaseYaml(plain).find("diffraction_position"),
            std::string::npos);
  t.extra = "potential:\n  database: tlp\n  diffraction_position: mean\n";
  const CaseConfig c = ParseCase(t.Text(), kFile);
  EXPECT_EQ(c.potential.diffraction_position, DiffractionPosition::kMean);
  const std::string yaml = WriteCaseYaml(c);
  EXPECT_NE(yaml.find("  diffraction_position: mean\n"), std::string::npos)
      << yaml;
  EXPECT_EQ(ParseCase(yaml, kFile).potential.diffraction_position,
            DiffractionPosition::kMean);
  t.extra = "potential:\n  database: tlp\n  diffraction_position: moving\n";
  EXPECT_TRUE(FailsWith(t.Text(), "diffraction_position: moving",
                        {"potential.diffraction_position",
                         "unknown diffraction position 'moving'; expected one "
                         "of instantaneous, mean"}));
}

// potential.hydrostatics: members by default and then not written; database
// read, written and read back (its excitation auto or total); the
// excitations that would drop or double the Froude-Krylov force are refused
// with the key and the value; not allowed with constant coefficients
TEST(CasePotential, HydrostaticsKey) {
  CaseText t;
  t.head = "name: x\nmethod: potential\n";
  t.extra = "potential:\n  database: tlp\n";
  const CaseConfig plain = ParseCase(t.Text(), kFile);
  EXPECT_EQ(plain.potential.hydrostatics, HydrostaticsSource::kMembers);
  EXPECT_EQ(WriteCaseYaml(plain).find("hydrostatics"), std::string::npos);
  for (const char* excitation : {"auto", "total"}) {
    t.extra = std::string("potential:\n  database: tlp\n  hydrostatics: "
                          "database\n  excitation: ") + excitation + "\n";
    const CaseConfig c = ParseCase(t.Text(), kFile);
    EXPECT_EQ(c.potential.hydrostatics, HydrostaticsSource::kDatabase);
    const std::string yaml = WriteCaseYaml(c);
    EXPECT_NE(yaml.find("  hydrostatics: database\n"), std::string::npos)
        << yaml;
    const CaseConfig back = ParseCase(yaml, kFile);
    EXPECT_EQ(back.potential.hydrostatics, HydrostaticsSource::kDatabase);
    EXPECT_EQ(back.potential.excitation, c.potential.excitation);
  }
  t.extra = "potential:\n  database: tlp\n  hydrostatics: database\n"
            "  excitation: total_minus_fk\n";
  EXPECT_TRUE(FailsWith(t.Text(), "total_minus_fk",
                        {"potential.excitation", "'total_minus_fk' with "
                         "hydrostatics: database; expected total or auto"}));
  t.extra = "potential:\n  database: tlp\n  excitation: total\n";
  EXPECT_TRUE(FailsWith(t.Text(), "excitation: total",
                        {"potential.excitation", "'total' with hydrostatics: "
                         "members (the default)"}));
  t.extra = "potential:\n  database: tlp\n  hydrostatics: linear\n";
  EXPECT_TRUE(FailsWith(t.Text(), "hydrostatics: linear",
                        {"potential.hydrostatics", "unknown hydrostatics "
                         "source 'linear'; expected one of members, database"}));
}

// conventions: hydrofit's by default and then not written; the word
// hydrodyn (both), a map of either key, written as the map and read back;
// a wrong word or value names the key and the choices
TEST(CaseConventions, ConventionsKey) {
  CaseText t;
  t.head = "name: x\n";
  const CaseConfig plain = ParseCase(t.Text(), kFile);
  EXPECT_FALSE(plain.conventions.still_water_hydrostatics);
  EXPECT_FALSE(plain.conventions.undisplaced_axes);
  EXPECT_EQ(WriteCaseYaml(plain).find("conventions"), std::string::npos);
  t.extra = "conventions: hydrodyn\n";
  const CaseConfig hd = ParseCase(t.Text(), kFile);
  EXPECT_TRUE(hd.conventions.still_water_hydrostatics);
  EXPECT_TRUE(hd.conventions.undisplaced_axes);
  const std::string yaml = WriteCaseYaml(hd);
  EXPECT_NE(yaml.find("conventions:\n  hydrostatics: still_water\n  "
                      "member_axes: undisplaced\n"),
            std::string::npos)
      << yaml;
  const CaseConfig back = ParseCase(yaml, kFile);
  EXPECT_TRUE(back.conventions.still_water_hydrostatics);
  EXPECT_TRUE(back.conventions.undisplaced_axes);
  t.extra = "conventions: {member_axes: undisplaced}\n";
  const CaseConfig axes = ParseCase(t.Text(), kFile);
  EXPECT_FALSE(axes.conventions.still_water_hydrostatics);
  EXPECT_TRUE(axes.conventions.undisplaced_axes);
  t.extra = "conventions: hydrodin\n";
  EXPECT_TRUE(FailsWith(t.Text(), "conventions: hydrodin",
                        {"conventions: unknown conventions 'hydrodin'; "
                         "expected hydrodyn, hydrofit or a map",
                         "did you mean 'hydrodyn'?"}));
  t.extra = "conventions:\n  hydrostatics: swl\n";
  EXPECT_TRUE(FailsWith(t.Text(), "hydrostatics: swl",
                        {"conventions.hydrostatics", "unknown hydrostatics "
                         "convention 'swl'; expected one of free_surface, "
                         "still_water"}));
  t.extra = "conventions:\n  axes: undisplaced\n";
  EXPECT_TRUE(FailsWith(t.Text(), "axes: undisplaced",
                        {"conventions: unknown key 'axes'"}));
}

TEST(CasePotential, MemoryKeyErrors) {
  CaseText t;
  t.head = "name: x\nmethod: potential\n";
  t.extra = "potential:\n  database: tlp\n  memory: statespace\n";
  EXPECT_TRUE(FailsWith(t.Text(), "memory: statespace",
                        {"potential.memory", "unknown radiation memory "
                         "'statespace'; expected one of convolution, "
                         "state_space", "did you mean 'state_space'"}));
  t.extra = "potential:\n  database: tlp\n  state_space_tolerance: 1.5\n";
  EXPECT_TRUE(FailsWith(t.Text(), "state_space_tolerance",
                        {"potential.state_space_tolerance", "got 1.5",
                         "expected a relative error 0 < "
                         "state_space_tolerance < 1"}));
  t.extra = "potential:\n  database: tlp\n  state_space_tolerance: fine\n";
  EXPECT_TRUE(FailsWith(t.Text(), "state_space_tolerance",
                        {"potential.state_space_tolerance"}));
  // constant coefficients have no kernel, hence no memory to choose
  t.extra =
      "potential:\n  memory: state_space\n  constant:\n    frequency: 1\n"
      "    added_mass: [[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], "
      "[0, 0, 1, 0, 0, 0], [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], "
      "[0, 0, 0, 0, 0, 1]]\n"
      "    damping: [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], "
      "[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], "
      "[0, 0, 0, 0, 0, 0]]\n";
  EXPECT_TRUE(FailsWith(t.Text(), "memory: state_space",
                        {"potential.memory: applies only to "
                         "potential.database", "expected no memory with "
                         "potential.constant"}));
}

}  // namespace
}  // namespace hydrofit
