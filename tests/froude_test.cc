// Tests of Froude scaling (src/scaling/froude.cc): the factor of every
// dimension against its closed form; every number of a scaled case against a
// table of dimensions kept here (an unclassified key fails, so a field added
// to the case but forgotten by ScaleCase shows up); the round trip model ->
// full -> model to 1e-12; a model-scale Morison simulation against its
// full-scale version; a potential case's natural periods and added mass with
// its scaled database; records (OpenFAST and CSV) and the command line.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/froude.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

constexpr double kLambda = 50.0;
constexpr double kRhoModel = 1000.0, kRhoFull = 1025.0;
constexpr double kF = kRhoFull / kRhoModel;

FroudeScale Scale(ScaleDirection d, double lambda = kLambda) {
  FroudeScale s;
  s.factor = lambda;
  s.rho_model = kRhoModel;
  s.rho_full = kRhoFull;
  s.direction = d;
  return s;
}
const FroudeScale kToFull = Scale(ScaleDirection::kToFull);
const FroudeScale kToModel = Scale(ScaleDirection::kToModel);

std::string Root() { return HYDROFIT_SOURCE_DIR; }

fs::path ScratchDir() { return testing::ScratchDir("froude"); }

// Relative agreement; the factors are products of a few correctly rounded
// pow() results, so 1e-14 is a few ulps of margin.
void ExpectRel(double actual, double expected, double tol,
               const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tol * std::abs(expected))
      << what << ": " << actual << " vs " << expected;
}

// ---------------------------------------------------------------------------
// The table of factors (the issue's list), lambda = 50, rho 1000 -> 1025.

TEST(Froude, EveryDimensionAgainstItsClosedForm) {
  const double l = kLambda, sl = std::sqrt(kLambda);
  const struct {
    const char* name;
    Dimension d;
    double to_full;
  } table[] = {
      {"length", froude::kLength, l},
      {"time", froude::kTime, sl},
      {"velocity", froude::kVelocity, sl},
      {"acceleration", froude::kAcceleration, 1.0},
      {"angle", froude::kAngle, 1.0},
      {"angular velocity", froude::kAngularVelocity, 1.0 / sl},
      {"mass", froude::kMass, l * l * l * kF},
      {"force", froude::kForce, l * l * l * kF},
      {"moment", froude::kMoment, l * l * l * l * kF},
      {"linear stiffness", froude::kLinearStiffness, l * l * kF},
      {"rotational stiffness", froude::kRotationalStiffness, l * l * l * l * kF},
      {"linear damping", froude::kLinearDamping, l * l * sl * kF},
      {"quadratic damping", froude::kQuadraticDamping, l * l * kF},
      {"inertia", froude::kInertia, l * l * l * l * l * kF},
      {"frequency", froude::kFrequency, 1.0 / sl},
      {"elevation spectrum", froude::kElevationSpectrum, l * l * sl},
      {"density", froude::kDensity, kF},
      {"pressure", froude::kPressure, l * kF},
      {"power", froude::kPower, l * l * l * sl * kF},
  };
  for (const auto& row : table) {
    ExpectRel(FroudeFactor(row.d, kToFull), row.to_full, 1e-14, row.name);
    ExpectRel(FroudeFactor(row.d, kToModel), 1.0 / row.to_full, 1e-14,
              row.name);
  }
  EXPECT_EQ(FroudeFactor(froude::kAcceleration, kToFull), 1.0);  // g exactly kept
  EXPECT_EQ(FroudeFactor(froude::kAngle, kToModel), 1.0);
  // Defaults stated in the header and docs/scaling.md.
  const FroudeScale defaults;
  EXPECT_EQ(defaults.rho_model, 1000.0);
  EXPECT_EQ(defaults.rho_full, 1025.0);
}

TEST(Froude, BadScaleNamesTheOption) {
  FroudeScale s = kToFull;
  s.factor = 0.0;
  try {
    CheckFroudeScale(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--factor: got 0, expected"),
              std::string::npos)
        << e.what();
  }
  s = kToFull;
  s.rho_full = -1;
  EXPECT_THROW(CheckFroudeScale(s), InputError);
}

// ---------------------------------------------------------------------------
// Cases.

// A model-scale case (1:50, fresh water) in which every numeric key has a
// value that is not 0 (0 would hide a missing factor); `waves` is the waves
// block.
// A potential.constant block in which every number is nonzero (the full
// 6x6 matrices, all six excitation entries); `when` is its frequency or
// period line.
std::string ConstantBlock(const std::string& when) {
  std::string text = "method: potential\npotential:\n  constant:\n    " +
                     when + "\n    heading_deg: 20\n";
  for (const char* key : {"added_mass", "damping"}) {
    text += std::string("    ") + key + ":\n";
    for (int i = 0; i < 6; ++i) {
      text += "      - [";
      for (int j = 0; j < 6; ++j) {
        const double x = (i == j ? 50.0 : 1.0) * (1 + i + 6 * j) *
                         (key[0] == 'a' ? 1.0 : 3.0);
        text += (j ? ", " : "") + std::to_string(x);
      }
      text += "]\n";
    }
  }
  text += "    excitation:\n";
  const char* dofs[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) {
    text += std::string("      ") + dofs[i] + ": {magnitude: " +
            std::to_string(100.0 * (i + 1)) + ", phase_deg: " +
            std::to_string(-30.0 + 11.0 * i) + "}\n";
  }
  text += "    excitation_kind: scattering\n"
          "  reference_point: [0.01, 0.02, -0.03]\n"
          "  radiation: body_frame\n"
          "  added_mass_scale: [1.1, 1.2, 1.3, 1.4, 1.5, 1.6]\n";
  return text;
}

std::string ModelCaseText(const std::string& waves, bool potential,
                          const std::string& constant = "") {
  std::string text = R"(name: every field
environment:
  water_depth: 6.0
  water_density: 1000
  gravity: 9.81
platform:
  mass: 300.0
  cog: [0.01, -0.02, -0.1]
  inertia: [[40.0, 0.5, 0.2], [0.5, 41.0, 0.3], [0.2, 0.3, 50.0]]
members:
  - name: column
    group: columns
    end_a: [0.01, 0.02, -0.7]
    end_b: [0.015, 0.025, 0.4]
    diameter: 0.34
    cd: 0.7
    ca: 0.9
    end_ca: 0.5
    end_cd: 0.3
    element_length: 0.05
  - name: pontoon
    group: pontoons
    end_a: [-0.6, 0.01, -0.6]
    end_b: [0.6, 0.02, -0.59]
    section: rectangular
    width: 0.15
    height: 0.1
    up: [0.1, 0.3, 1.0]
    cd: [0.7, 0.8]
    ca: [0.9, 0.95]
    end_ca: 0.4
    end_cd: 0.2
    elements: 12
tendons:
  - name: t1
    fairlead: [0.6, 0.02, -0.59]
    anchor: [0.61, 0.01, -6.0]
    pretension: 900.0
    stiffness: 2.0e5
  - name: t2
    fairlead: [-0.6, 0.01, -0.6]
    anchor: [-0.61, 0.02, -6.0]
    pretension: 800.0
    ea: 1.0e6
current:
  speed: 0.12
  direction_deg: 30
  profile: power_law
  exponent: 0.2
restoring:
  stiffness_matrix: [[1, 2, 3, 4, 5, 6], [7, 8, 9, 10, 11, 12],
                     [13, 14, 15, 16, 17, 18], [19, 20, 21, 22, 23, 24],
                     [25, 26, 27, 28, 29, 30], [31, 32, 33, 34, 35, 36]]
  linear_damping: [[1.5, 2, 3, 4, 5, 6], [7, 8, 9, 10, 11, 12],
                   [13, 14, 15, 16, 17, 18], [19, 20, 21, 22, 23, 24],
                   [25, 26, 27, 28, 29, 30], [31, 32, 33, 34, 35, 36]]
  quadratic_damping: [[2.5, 2, 3, 4, 5, 6], [7, 8, 9, 10, 11, 12],
                      [13, 14, 15, 16, 17, 18], [19, 20, 21, 22, 23, 24],
                      [25, 26, 27, 28, 29, 30], [31, 32, 33, 34, 35, 36]]
  constant_force: [1, 2, 3, 4, 5, 6]
simulation:
  duration: 10.0
  time_step: 0.005
  output_step: 0.01
  ramp_time: 1.5
  initial_displacement: {surge: 0.01, sway: 0.02, heave: 0.003, roll_deg: 0.5, pitch_deg: 0.6, yaw_deg: 0.7}
  initial_velocity: {surge: 0.01, sway: 0.02, heave: 0.03, roll_deg: 1.0, pitch_deg: 2.0, yaw_deg: 3.0}
  probes: [[0.5, 0.25], [-1.0, 0.3]]
  max_translation: 2.0
  max_angle_deg: 70
)" + waves;
  if (potential) {
    text += "method: potential\npotential:\n  database: " + Root() +
            "/tests/data/bem/tiny\n  reference_point: [0.01, 0.02, -0.03]\n"
            "  ulen: 0.02\n  tau_max: 4.0\n  taper_fraction: 0.3\n"
            "  kernel_extent: 9.0\n  cutoff_factor: 2.0\n"
            "  state_space_tolerance: 0.002\n"
            "  added_mass_scale: [1.1, 1.2, 1.3, 1.4, 1.5, 1.6]\n";
  }
  if (!constant.empty()) text += ConstantBlock(constant);
  return text;
}

const char kRegular[] =
    "waves:\n  type: regular\n  heading_deg: 20\n  height: 0.1\n"
    "  period: 1.2\n  phase_deg: 40\n";
const char kComponents[] =
    "waves:\n  type: components\n  heading_deg: 20\n  components:\n"
    "    - {height: 0.05, period: 1.1, phase_deg: 10, heading_deg: 5}\n"
    "    - {height: 0.03, period: 0.9, phase_deg: 20}\n";
const char kIrregular[] =
    "waves:\n  type: irregular\n  heading_deg: 20\n  spectrum: jonswap\n"
    "  hs: 0.12\n  tp: 1.4\n  gamma: 2.5\n  n_components: 50\n"
    "  omega_min: 2.5\n  omega_max: 12.0\n  seed: 7\n";

// Every scalar leaf of a YAML tree by key path ("a.b[2][3]").
void Leaves(const YAML::Node& n, const std::string& path,
            std::map<std::string, std::string>* out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      Leaves(kv.second, path.empty() ? key : path + "." + key, out);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) {
      Leaves(n[i], path + "[" + std::to_string(i) + "]", out);
    }
  } else if (n.IsScalar()) {
    (*out)[path] = n.Scalar();
  }
}

std::map<std::string, std::string> LeavesOf(const CaseConfig& c) {
  std::map<std::string, std::string> out;
  Leaves(YAML::Load(WriteCaseYaml(c)), "", &out);
  return out;
}

bool IsNumber(const std::string& s, double* x) {
  char* end = nullptr;
  *x = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

// The factor to full scale of each numeric key of a written case, derived
// here independently of froude.cc. Returns false for a key not in the table.
// Dimensionless keys have factor 1.
bool ExpectedFactor(const std::string& key, double* factor) {
  const double l = kLambda, sl = std::sqrt(kLambda);
  std::smatch m;
  // 6x6 matrices: entry (i, j) maps displacement / velocity j to load i.
  static const std::regex kMatrix(
      R"(restoring\.(stiffness_matrix|linear_damping|quadratic_damping)\[(\d)\]\[(\d)\])");
  if (std::regex_match(key, m, kMatrix)) {
    const bool moment = std::stoi(m[2]) >= 3, angle = std::stoi(m[3]) >= 3;
    const double load = moment ? l * l * l * l * kF : l * l * l * kF;
    const std::string which = m[1];
    // per metre or per radian; per m/s or per rad/s; per (m/s)^2 or (rad/s)^2
    const double per = which == "stiffness_matrix" ? (angle ? 1.0 : l)
                       : which == "linear_damping" ? (angle ? 1.0 / sl : sl)
                                                   : (angle ? 1.0 / l : l);
    *factor = load / per;
    return true;
  }
  // potential.constant: A maps acceleration j (m/s^2, factor 1; rad/s^2,
  // 1 / lambda) to load i, B velocity j (m/s, sqrt(lambda); rad/s,
  // 1 / sqrt(lambda)); the excitation is a load per metre of amplitude
  static const std::regex kConstantMatrix(
      R"(potential\.constant\.(added_mass|damping)\[(\d)\]\[(\d)\])");
  if (std::regex_match(key, m, kConstantMatrix)) {
    const bool moment = std::stoi(m[2]) >= 3, angle = std::stoi(m[3]) >= 3;
    const double load = moment ? l * l * l * l * kF : l * l * l * kF;
    const double per = m[1] == "added_mass" ? (angle ? 1.0 / l : 1.0)
                                            : (angle ? 1.0 / sl : sl);
    *factor = load / per;
    return true;
  }
  static const std::regex kExcitation(
      R"(potential\.constant\.excitation\.(surge|sway|heave|roll|pitch|yaw)\.(magnitude|phase_deg))");
  if (std::regex_match(key, m, kExcitation)) {
    const std::string dof = m[1];
    const bool moment = dof == "roll" || dof == "pitch" || dof == "yaw";
    *factor = m[2] == "phase_deg" ? 1.0
              : moment            ? l * l * l * kF
                                  : l * l * kF;
    return true;
  }
  static const std::regex kConstant(R"(restoring\.constant_force\[(\d)\])");
  if (std::regex_match(key, m, kConstant)) {
    *factor = std::stoi(m[1]) >= 3 ? l * l * l * l * kF : l * l * l * kF;
    return true;
  }
  static const std::vector<std::pair<std::regex, double>> table = {
      {std::regex(R"(environment\.water_depth)"), l},
      {std::regex(R"(environment\.gravity)"), 1.0},
      {std::regex(R"(platform\.mass)"), l * l * l * kF},
      {std::regex(R"(platform\.cog\[\d\])"), l},
      {std::regex(R"(platform\.radii_of_gyration\[\d\])"), l},
      {std::regex(R"(platform\.inertia\[\d\]\[\d\])"), l * l * l * l * l * kF},
      {std::regex(R"(members\[\d+\]\.(end_a|end_b)\[\d\])"), l},
      {std::regex(R"(members\[\d+\]\.(diameter|width|height|element_length))"),
       l},
      {std::regex(R"(members\[\d+\]\.(up\[\d\]|cd(\[\d\])?|ca(\[\d\])?|end_ca|end_cd|elements))"),
       1.0},
      {std::regex(R"(tendons\[\d+\]\.(fairlead|anchor)\[\d\])"), l},
      {std::regex(R"(tendons\[\d+\]\.(pretension|ea))"), l * l * l * kF},
      {std::regex(R"(tendons\[\d+\]\.stiffness)"), l * l * kF},
      {std::regex(R"(waves\.(heading_deg|phase_deg|gamma|n_components|seed))"),
       1.0},
      {std::regex(R"(waves\.(height|hs))"), l},
      {std::regex(R"(waves\.(period|tp))"), sl},
      {std::regex(R"(waves\.(omega_min|omega_max))"), 1.0 / sl},
      {std::regex(R"(waves\.components\[\d+\]\.height)"), l},
      {std::regex(R"(waves\.components\[\d+\]\.period)"), sl},
      {std::regex(R"(waves\.components\[\d+\]\.(phase_deg|heading_deg))"), 1.0},
      {std::regex(R"(current\.speed)"), sl},
      {std::regex(R"(current\.(direction_deg|exponent))"), 1.0},
      {std::regex(R"(potential\.(reference_point\[\d\]|ulen))"), l},
      {std::regex(R"(potential\.(tau_max|kernel_extent))"), sl},
      {std::regex(R"(potential\.constant\.frequency)"), 1.0 / sl},
      {std::regex(R"(potential\.constant\.period)"), sl},
      {std::regex(R"(potential\.constant\.heading_deg)"), 1.0},
      {std::regex(R"(potential\.(taper_fraction|cutoff_factor|state_space_tolerance|added_mass_scale\[\d\]))"),
       1.0},
      {std::regex(R"(simulation\.(duration|time_step|output_step|ramp_time))"),
       sl},
      {std::regex(R"(simulation\.initial_displacement\.(surge|sway|heave))"), l},
      {std::regex(R"(simulation\.initial_displacement\.(roll|pitch|yaw)_deg)"),
       1.0},
      {std::regex(R"(simulation\.initial_velocity\.(surge|sway|heave))"), sl},
      {std::regex(R"(simulation\.initial_velocity\.(roll|pitch|yaw)_deg)"),
       1.0 / sl},
      {std::regex(R"(simulation\.probes\[\d+\]\[\d\])"), l},
      {std::regex(R"(simulation\.max_translation)"), l},
      {std::regex(R"(simulation\.max_angle_deg)"), 1.0},
  };
  for (const auto& [pattern, f] : table) {
    if (std::regex_match(key, pattern)) {
      *factor = f;
      return true;
    }
  }
  return false;
}

struct CaseVariant {
  const char* name;
  const char* waves;
  bool potential;
  const char* constant;  // potential.constant's frequency or period line
};
const CaseVariant kVariants[] = {
    {"regular", kRegular, false, ""},
    {"components", kComponents, false, ""},
    {"irregular", kIrregular, false, ""},
    {"potential", kRegular, true, ""},
    {"constant (frequency)", kRegular, false, "frequency: 5.2"},
    {"constant (period)", kRegular, false, "period: 1.2"}};

TEST(FroudeCase, EveryNumberScaledByItsDimension) {
  for (const CaseVariant& v : kVariants) {
    SCOPED_TRACE(v.name);
    const CaseConfig model =
        ParseCase(ModelCaseText(v.waves, v.potential, v.constant),
                  "model.yaml");
    const CaseConfig full = ScaleCase(model, kToFull);
    const auto before = LeavesOf(model), after = LeavesOf(full);
    ASSERT_EQ(before.size(), after.size());
    int numbers = 0;
    for (const auto& [key, text] : before) {
      ASSERT_TRUE(after.count(key)) << key;
      double x0 = 0.0, x1 = 0.0;
      if (!IsNumber(text, &x0)) {
        // names, enumerators, flags, paths: unchanged
        EXPECT_EQ(after.at(key), text) << key;
        continue;
      }
      ASSERT_TRUE(IsNumber(after.at(key), &x1)) << key;
      ++numbers;
      if (key == "environment.water_density") {
        EXPECT_EQ(x0, kRhoModel);
        EXPECT_EQ(x1, kRhoFull);
        continue;
      }
      double f = 0.0;
      ASSERT_TRUE(ExpectedFactor(key, &f))
          << "the key '" << key << "' has no dimension in this test's table: "
          << "a new case field? Scale it in ScaleCase (src/scaling/froude.cc) "
          << "and classify it here";
      // Every value in the case is nonzero, so a forgotten factor shows.
      EXPECT_NE(x0, 0.0) << key << ": make it nonzero in ModelCaseText";
      // The written numbers read back exactly, so only the factor's own
      // rounding (a few ulps) and the degree conversion remain: 1e-13.
      ExpectRel(x1, f * x0, 1e-13, key);
    }
    EXPECT_GT(numbers, 150);
  }
}

TEST(FroudeCase, RoundTripToMachinePrecision) {
  for (const CaseVariant& v : kVariants) {
    SCOPED_TRACE(v.name);
    const CaseConfig model =
        ParseCase(ModelCaseText(v.waves, v.potential, v.constant),
                  "model.yaml");
    for (double lambda : {50.0, 7.3, 0.37}) {
      const CaseConfig back = ScaleCase(
          ScaleCase(model, Scale(ScaleDirection::kToFull, lambda)),
          Scale(ScaleDirection::kToModel, lambda));
      const auto a = LeavesOf(model), b = LeavesOf(back);
      ASSERT_EQ(a.size(), b.size());
      double worst = 0.0;
      for (const auto& [key, text] : a) {
        double x0, x1;
        if (!IsNumber(text, &x0)) {
          EXPECT_EQ(b.at(key), text) << key;
          continue;
        }
        ASSERT_TRUE(IsNumber(b.at(key), &x1)) << key;
        // x f / f: two roundings of the factor and two of the products.
        ExpectRel(x1, x0, 1e-12, key);
        if (x0 != 0.0) worst = std::max(worst, std::abs(x1 / x0 - 1.0));
      }
      std::printf("%s, lambda %g: worst relative round-trip error %.2e\n",
                  v.name, lambda, worst);
    }
  }
}

TEST(FroudeCase, WaterDensityMustMatchTheScaleScaledFrom) {
  // The case says 1000 kg/m^3 (model); scaling it from full scale (1025) is
  // a mistake.
  const CaseConfig model = ParseCase(ModelCaseText(kRegular, false), "m.yaml");
  try {
    ScaleCase(model, kToModel);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("m.yaml: environment.water_density: the case's water "
                     "density is 1000 kg/m^3 but it is to be scaled from full "
                     "scale with --rho-full 1025; expected them equal"),
              std::string::npos)
        << m;
  }
}

// ---------------------------------------------------------------------------
// Physics: the full-scale simulation is the model-scale one scaled.

// Samples of a simulation: time, surge, heave, pitch, yaw, surge velocity,
// tension t1 (the channels compared).
std::vector<std::array<double, 7>> Simulate(const CaseConfig& c) {
  const Model model = BuildModel(c);
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  std::vector<std::array<double, 7>> out;
  sim.Run([&](const StepRecord<double>& r) {
    out.push_back({r.time, r.state(kPos), r.state(kPos + 2),
                   r.state(kAngle + 1), r.state(kAngle + 2), r.state(kVel),
                   r.details.tendon_tension.at(0)});
  });
  return out;
}

TEST(FroudeCase, FullScaleResponseIsTheModelResponseScaled) {
  // A full-scale TLP in a regular wave with current, all the extra
  // restoring and damping (the roll stiffness stands in for the tendons a
  // real TLP has off the x axis) and an initial offset, typed here; its 1:50
  // model made by ScaleCase. Froude similarity is exact for this model (no
  // Reynolds dependence: the drag coefficients are constants), so the two
  // simulations must agree sample by sample at t_full = sqrt(50) t_model.
  const std::string full_text = R"(name: physics check
environment: {water_depth: 300, water_density: 1025}
platform:
  mass: 6.0e6
  cog: [0, 0, -5]
  radii_of_gyration: [30, 31, 35]
members:
  - {name: column, end_a: [0, 0, -35], end_b: [0, 0, 20], diameter: 17, cd: 0.6, ca: 0.9, element_length: 2.5}
  - {name: pontoon, end_a: [-30, 0, -30], end_b: [30, 0, -30], section: rectangular, width: 7.5, height: 5, cd: [1.2, 1.5], elements: 12}
tendons:
  - {name: t1, fairlead: [30, 0, -30], anchor: [30, 0, -300], pretension: 2.0e7, ea: 6.0e9}
  - {name: t2, fairlead: [-30, 0, -30], anchor: [-30, 0, -300], pretension: 2.3e7, stiffness: 2.2e7}
waves: {type: regular, heading_deg: 15, height: 6, period: 9}
current: {speed: 0.8, direction_deg: 10, profile: power_law}
restoring:
  linear_damping: [[2e5, 0, 0, 0, 0, 0], [0, 2e5, 0, 0, 0, 0], [0, 0, 1e5, 0, 0, 0], [0, 0, 0, 1e8, 0, 0], [0, 0, 0, 0, 1e8, 0], [0, 0, 0, 0, 0, 5e8]]
  quadratic_damping: [[3e4, 0, 0, 0, 0, 0], [0, 3e4, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 1e10]]
  stiffness_matrix: [[1e4, 0, 0, 0, 0, 0], [0, 1e4, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 2e9, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 2e8]]
  constant_force: [1e5, 0, 0, 0, 0, 1e6]
simulation:
  duration: 60
  time_step: 0.05
  output_step: 0.5
  ramp_time: 10
  initial_displacement: {surge: 2.0, yaw_deg: 1.0}
  initial_velocity: {heave: 0.05, pitch_deg: 0.1}
)";
  const CaseConfig full = ParseCase(full_text, "full.yaml");
  const CaseConfig model = ScaleCase(full, kToModel);
  const auto f = Simulate(full), m = Simulate(model);
  ASSERT_EQ(f.size(), m.size());
  ASSERT_GT(f.size(), 100u);
  const double l = kLambda, sl = std::sqrt(kLambda);
  // time, surge, heave, pitch, yaw, surge velocity, tension
  const double factor[7] = {sl, l, l, 1.0, 1.0, sl, l * l * l * kF};
  const char* names[7] = {"time", "surge", "heave", "pitch", "yaw",
                          "surge velocity", "tension t1"};
  for (int k = 0; k < 7; ++k) {
    double peak = 0.0, worst = 0.0;
    for (const auto& row : f) peak = std::max(peak, std::abs(row[k]));
    for (size_t i = 0; i < f.size(); ++i) {
      worst = std::max(worst, std::abs(f[i][k] - factor[k] * m[i][k]));
    }
    std::printf("%-15s peak %.4g, worst |full - factor x model| %.3g (%.2e "
                "of the peak)\n",
                names[k], peak, worst, worst / peak);
    // Both runs do the same arithmetic on numbers that differ by the
    // factors, so only rounding differs, amplified a little over 120 steps;
    // the drag smoothing speed (1e-6 m/s at both scales) perturbs the drag
    // by ~(1e-6 / 0.01)^2 relative. 1e-8 of the peak is far above both and
    // far below any real mismatch (a missing factor is O(1)).
    EXPECT_LE(worst, 1e-8 * peak) << names[k];
  }
}

TEST(FroudeCase, PotentialCaseWithItsScaledDatabase) {
  // The shipped full-scale ISSC TLP by the potential method, scaled to a
  // 1:50 model with its database: the natural periods must scale by
  // sqrt(50) and the infinite-frequency added mass by 50^3 (1000/1025) in
  // surge, 50^5 (1000/1025) in pitch.
  const CaseConfig full =
      ReadCase(Root() + "/data/issc_tlp/regular_current_potential.yaml");
  ASSERT_EQ(full.method, Method::kPotential);
  CaseConfig model = ScaleCase(full, kToModel);
  const std::string base = (ScratchDir() / "issc_model.bem").string();
  EXPECT_EQ(WriteScaledDatabase(full.potential, base, kToModel), base);
  model.potential.database = base;
  const Model mf = BuildModel(full), mm = BuildModel(model);
  const NaturalPeriods &pf = mf.natural_periods, &pm = mm.natural_periods;
  ASSERT_EQ(pf.coupled.size(), pm.coupled.size());
  ASSERT_GE(pf.coupled.size(), 4u);
  const double sl = std::sqrt(kLambda), l = kLambda;
  // The periods come from a finite-difference stiffness with the same steps
  // (1 mm, 1e-5 rad) at both scales, i.e. 50 times larger relative to the
  // model: the truncation differs, measured 4.5e-6 in surge; 2e-5.
  for (size_t i = 0; i < pf.coupled.size(); ++i) {
    ExpectRel(pf.coupled[i], sl * pm.coupled[i], 2e-5,
              "coupled period " + std::to_string(i));
  }
  // A_inf from the kernel (Ogilvie, averaged over the scaled frequencies):
  // the same arithmetic on scaled numbers, 1e-9.
  const Matrix6d& af = mf.potential.added_mass_infinite;
  const Matrix6d& am = mm.potential.added_mass_infinite;
  ExpectRel(af(0, 0), l * l * l * kF * am(0, 0), 1e-9, "A_inf surge");
  ExpectRel(af(2, 2), l * l * l * kF * am(2, 2), 1e-9, "A_inf heave");
  ExpectRel(af(4, 4), l * l * l * l * l * kF * am(4, 4), 1e-9, "A_inf pitch");
  ExpectRel(af(0, 4), l * l * l * l * kF * am(0, 4), 1e-9, "A_inf surge-pitch");
  std::printf("natural periods full %.4f s, model %.4f s (x sqrt(50) = %.4f)\n",
              pf.coupled[0], pm.coupled[0], sl * pm.coupled[0]);
}

TEST(FroudeCase, ConstantCoefficientsCaseResponseScales) {
  // The shipped model-scale example with constant coefficients (the NTNU
  // section, fresh water) scaled to full scale (1:50, 1025 kg/m^3) by
  // RunScale: no database is written, the scaled case reads back with its
  // block scaled, and its simulation is the model's scaled sample by sample
  // (sway, heave x lambda, roll x 1, at t x sqrt(lambda)): Froude similarity
  // is exact here (no drag), so only rounding differs: 1e-8 of the peak, as
  // for the Morison case above.
  const std::string in =
      Root() + "/data/constant_coefficients/ntnu_section_regular.yaml";
  const std::string out = (ScratchDir() / "constant_full.yaml").string();
  const ScaleResult r = RunScale(in, out, kToFull);
  EXPECT_TRUE(r.database.empty());
  EXPECT_FALSE(fs::exists(ScratchDir() / "constant_full.bem.1"));
  const CaseConfig model = ReadCase(in), full = ReadCase(out);
  ASSERT_TRUE(full.potential.constant);
  const double l = kLambda, sl = std::sqrt(kLambda);
  ExpectRel(full.potential.constant->period,
            sl * model.potential.constant->period, 1e-14, "period");
  ExpectRel(full.potential.constant->added_mass(3, 3),
            l * l * l * l * l * kF * model.potential.constant->added_mass(3, 3),
            1e-14, "A44");
  ExpectRel(full.potential.constant->excitation_magnitude(1),
            l * l * kF * model.potential.constant->excitation_magnitude(1),
            1e-14, "X2");
  auto simulate = [](const CaseConfig& c) {
    const Model m = BuildModel(c);
    const Parameters<double> p = Parameters<double>::FromModel(m);
    Simulator<double> sim(m, p);
    std::vector<std::array<double, 4>> rows;
    sim.Run([&](const StepRecord<double>& rec) {
      rows.push_back({rec.time, rec.state(kPos + 1) - m.cog_g(1),
                      rec.state(kPos + 2) - m.cog_g(2), rec.state(kAngle)});
    });
    return rows;
  };
  const auto f = simulate(full), m = simulate(model);
  ASSERT_EQ(f.size(), m.size());
  ASSERT_GT(f.size(), 100u);
  const double factor[4] = {sl, l, l, 1.0};
  const char* names[4] = {"time", "sway", "heave", "roll"};
  for (int k = 0; k < 4; ++k) {
    double peak = 0.0, worst = 0.0;
    for (const auto& row : f) peak = std::max(peak, std::abs(row[k]));
    for (size_t i = 0; i < f.size(); ++i) {
      worst = std::max(worst, std::abs(f[i][k] - factor[k] * m[i][k]));
    }
    std::printf("constant coefficients, %-5s peak %.4g, worst |full - factor "
                "x model| %.3g (%.2e of the peak)\n",
                names[k], peak, worst, worst / peak);
    EXPECT_LE(worst, 1e-8 * peak) << names[k];
  }
}

// ---------------------------------------------------------------------------
// Records.

std::string RecordsPath(const std::string& name) {
  return Root() + "/tests/data/records/" + name;
}

TEST(FroudeRecord, OpenFastColumnsByTheirUnits) {
  const RecordTable model = ReadRecord(RecordsPath("openfast_sample.out"));
  const RecordTable full = ScaleRecord(model, kToFull);
  const double l = kLambda, sl = std::sqrt(kLambda);
  // units: s, m, m, deg, deg/s, m/s^2, m, kN, kN-m, rpm, -
  const double expected[] = {sl, l, l, 1.0, 1.0 / sl, 1.0, l,
                             l * l * l * kF, l * l * l * l * kF, 1.0 / sl, 1.0};
  ASSERT_EQ(full.columns.size(), 11u);
  for (size_t k = 0; k < 11; ++k) {
    for (size_t i = 0; i < full.columns[k].size(); ++i) {
      ExpectRel(full.columns[k][i], expected[k] * model.columns[k][i], 1e-14,
                full.names[k]);
    }
  }
  EXPECT_EQ(full.names, model.names);
  EXPECT_EQ(full.units, model.units);
}

TEST(FroudeRecord, WrittenAndReadBackRoundTrip) {
  for (const std::string name :
       {"openfast_sample.out", "indexed.csv.xz", "openfast_sample.out.xz"}) {
    SCOPED_TRACE(name);
    const RecordTable model = ReadRecord(RecordsPath(name));
    const std::string path = (ScratchDir() / (name + ".full.csv")).string();
    WriteRecordCsv(ScaleRecord(model, kToFull), path, {"a comment"});
    const RecordTable full = ReadRecord(path);
    EXPECT_EQ(full.format, "delimited");
    EXPECT_EQ(full.names, model.names);
    EXPECT_EQ(full.units, model.units);
    ExpectRel(full.columns[0].back(), std::sqrt(kLambda) *
                                          model.columns[0].back(),
              1e-14, "last time");
    const RecordTable back = ScaleRecord(full, kToModel);
    double worst = 0.0;
    for (size_t k = 0; k < model.columns.size(); ++k) {
      for (size_t i = 0; i < model.columns[k].size(); ++i) {
        const double x0 = model.columns[k][i], x1 = back.columns[k][i];
        // shortest round-trip decimals, so only the factors' roundings
        ExpectRel(x1, x0, 1e-12, model.names[k]);
        if (x0 != 0.0) worst = std::max(worst, std::abs(x1 / x0 - 1.0));
      }
    }
    std::printf("%s: worst relative round-trip error %.2e\n", name.c_str(),
                worst);
  }
}

TEST(FroudeRecord, ColumnWithoutUnitIsAnError) {
  const std::string path = (ScratchDir() / "no_unit.csv").string();
  std::ofstream(path) << "time [s],heave\n0,1\n";
  try {
    ScaleRecord(ReadRecord(path), kToFull);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": column 2 'heave': no unit, so its dimension is "
                     "unknown; expected a unit in the header (e.g. [m], [kN], "
                     "[deg], or [-] for a dimensionless column) to scale it by");
  }
}

// ---------------------------------------------------------------------------
// The command.

int RunCli(const std::string& args, std::string* output) {
  const std::string log = (ScratchDir() / "cli.log").string();
  const int status = std::system(
      (std::string(HYDROFIT_CLI) + " " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  *output = ss.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FroudeCli, ScalesARecordAndACase) {
  std::string out;
  const std::string rec = (ScratchDir() / "cli" / "full.csv").string();
  ASSERT_EQ(RunCli("scale " + RecordsPath("openfast_sample.out.xz") +
                    " --factor 50 --to full --out " + rec,
                &out),
            0)
      << out;
  EXPECT_NE(out.find("record scaled to full scale (lengths x 50)"),
            std::string::npos)
      << out;
  const RecordTable t = ReadRecord(rec);
  const RecordTable m = ReadRecord(RecordsPath("openfast_sample.out"));
  ExpectRel(t.columns[8][1], 50.0 * 50 * 50 * 50 * kF * m.columns[8][1],
            1e-14, "TwrBsMyt");

  // The shipped full-scale case to a 1:50 model and back: the YAML reads
  // back and builds, and the round trip is exact to 1e-12.
  const std::string in = Root() + "/data/issc_tlp/regular_current.yaml";
  const std::string small = (ScratchDir() / "cli" / "model.yaml").string();
  const std::string big = (ScratchDir() / "cli" / "full.yaml").string();
  ASSERT_EQ(RunCli("scale " + in + " --factor 50 --to model --out " + small, &out),
            0)
      << out;
  ASSERT_EQ(RunCli("scale " + small + " --factor 50 --to full --out " + big, &out),
            0)
      << out;
  const CaseConfig c0 = ReadCase(in), c2 = ReadCase(big);
  EXPECT_EQ(ReadCase(small).environment.water_density, 1000.0);
  BuildModel(ReadCase(small));
  const auto a = LeavesOf(c0), b = LeavesOf(c2);
  for (const auto& [key, text] : a) {
    double x0, x1;
    if (IsNumber(text, &x0) && IsNumber(b.at(key), &x1)) {
      ExpectRel(x1, x0, 1e-12, key);
    }
  }

  // A potential case: the scaled database is written beside the output and
  // the written case finds it.
  const std::string pot = (ScratchDir() / "cli" / "pot_model.yaml").string();
  ASSERT_EQ(RunCli("scale " + Root() +
                    "/data/issc_tlp/regular_current_potential.yaml --factor "
                    "50 --to model --out " + pot,
                &out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(ScratchDir() / "cli" / "pot_model.bem.1")) << out;
  EXPECT_TRUE(fs::exists(ScratchDir() / "cli" / "pot_model.bem.3")) << out;
  EXPECT_EQ(ReadCase(pot).potential.database,
            (ScratchDir() / "cli" / "pot_model.bem").string());

  // issue 17: a factor that takes a value past a double's range (a mass
  // times 1e360) wrote inf into the case, exit 0; now it names the key and
  // writes nothing (a record: the column and row)
  const std::string inf_case = (ScratchDir() / "cli" / "inf.yaml").string();
  EXPECT_EQ(RunCli("scale " + in + " --factor 1e120 --to full --rho-model "
                   "1025 --out " + inf_case, &out),
            1);
  EXPECT_NE(out.find("(the scaled case, before writing):10: platform.mass: "
                     "must be a finite number; got inf"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(inf_case));
  const std::string inf_record = (ScratchDir() / "cli" / "inf.csv").string();
  EXPECT_EQ(RunCli("scale " + RecordsPath("indexed.csv") +
                   " --factor 1e200 --to full --out " + inf_record, &out),
            1);
  EXPECT_NE(out.find("row 1: scaled by the factor it is no longer a finite "
                     "number"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(inf_record));

  // issue 17: --out the input itself (here by another spelling of its
  // path) is refused and the input kept as it was
  const std::string before = testing::ReadFile(small);
  const std::string same = (ScratchDir() / "cli" / ".." / "cli" / "model.yaml").string();
  EXPECT_EQ(RunCli("scale " + small + " --factor 2 --to full --out " + same, &out),
            1);
  EXPECT_NE(out.find("--out " + same + " is the INPUT given"), std::string::npos)
      << out;
  EXPECT_EQ(testing::ReadFile(small), before);
}

TEST(FroudeCli, BadArguments) {
  std::string out;
  const std::string in = RecordsPath("indexed.csv");
  EXPECT_EQ(RunCli("scale " + in + " --factor -2 --to full --out x.csv", &out), 1);
  EXPECT_NE(out.find("--factor: got -2, expected a finite number > 0"),
            std::string::npos)
      << out;
  EXPECT_EQ(RunCli("scale " + in + " --factor 50 --to big --out x.csv", &out), 1);
  EXPECT_NE(out.find("--to: got 'big', expected full or model"),
            std::string::npos)
      << out;
  EXPECT_EQ(RunCli("scale " + in + " --factor 50 --out x.csv", &out), 1);
  EXPECT_NE(out.find("hydrofit scale: expected --to full|model; see"),
            std::string::npos)
      << out;
  EXPECT_EQ(RunCli("scale " + RecordsPath("corrupt.csv.xz") +
                    " --factor 50 --to full --out " +
                    (ScratchDir() / "c.csv").string(),
                &out),
            1);
  EXPECT_NE(out.find("not a valid xz file"), std::string::npos) << out;
  EXPECT_EQ(RunCli("scale --help", &out), 0);
  EXPECT_NE(out.find("usage: hydrofit scale INPUT"), std::string::npos);
}

}  // namespace
}  // namespace hydrofit
