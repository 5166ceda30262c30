// Sizes and values derived from input numbers are bounded (issue 17): a
// number that passes its sign check but would overflow a count, exhaust
// the memory or break the physics is refused with a message naming the key,
// the value and the limit, instead of crashing or giving a silent wrong
// result.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

// The floating cylinder of docs/examples with one key replaced.
std::string Cylinder(const std::string& environment,
                     const std::string& member_extra,
                     const std::string& simulation) {
  return "environment:\n  water_depth: 50.0\n" + environment +
         "platform:\n  mass: 402516.56\n  cog: [0.0, 0.0, -3.0]\n"
         "  radii_of_gyration: [3.0, 3.0, 3.5]\n"
         "members:\n  - name: hull\n    end_a: [0.0, 0.0, -5.0]\n"
         "    end_b: [0.0, 0.0, 5.0]\n    diameter: 10.0\n" +
         member_extra + "simulation:\n" + simulation;
}

// The message of the InputError that reading or building the case throws,
// or "" when none is thrown.
std::string ErrorOf(const std::string& yaml) {
  try {
    BuildModel(ParseCase(yaml, "case.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The message of the DivergenceError that running the case throws, or ""
// when the run completes.
std::string DivergenceOf(const std::string& yaml) {
  const Model model = BuildModel(ParseCase(yaml, "case.yaml"));
  const Parameters<double> params = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, params);
  try {
    sim.Run([](const StepRecord<double>&) {});
  } catch (const DivergenceError& e) {
    return e.what();
  }
  return "";
}

const char kSimulation[] = "  duration: 60.0\n  time_step: 0.05\n";

TEST(InputBounds, GravityThatPassesPositiveButBreaksTheDispersion) {
  // 5e-324 > 0 passed and then aborted on a CHECK (exit 134)
  const std::string e =
      ErrorOf(Cylinder("  gravity: 5e-324\n", "", kSimulation));
  EXPECT_NE(e.find("environment.gravity: out of range; got 5e-324, expected "
                   "a gravitational acceleration between 0.1 and 100 m/s^2"),
            std::string::npos)
      << e;
  EXPECT_EQ(ErrorOf(Cylinder("  gravity: 1.62\n", "", kSimulation)), "");
}

TEST(InputBounds, StepsBeyondTheLimitAreRefused) {
  // 1e10 steps overflowed an int: steps = -2147483648, exit 0, empty output
  const std::string e =
      ErrorOf(Cylinder("", "", "  duration: 1e6\n  time_step: 1e-4\n"));
  EXPECT_NE(e.find("simulation.time_step: duration 1e+06 s at time_step "
                   "0.0001 s is 1e+10 steps; expected at most 1e+09"),
            std::string::npos)
      << e;
}

TEST(InputBounds, SingleOutputSampleIsRefused) {
  // output_step > duration left one sample: fit, compare and record read
  // times[-1] (ASan: heap-buffer-overflow in fit.cc) and exited 0
  const std::string e = ErrorOf(Cylinder(
      "", "", "  duration: 1.0\n  time_step: 0.05\n  output_step: 5.0\n"));
  EXPECT_NE(e.find("simulation.output_step: must not exceed the duration; got "
                   "5.0, expected an output step <= duration = 1.0 [s]"),
            std::string::npos)
      << e;
  EXPECT_EQ(ErrorOf(Cylinder(
                "", "", "  duration: 1.0\n  time_step: 0.05\n  output_step: 1.0\n")),
            "");
}

TEST(InputBounds, MassThatOverflowsTheWeight) {
  // 1e308 passed "> 0", overflowed the weight to inf, and the run stopped
  // with "surge velocity is not finite (0)"
  const std::string yaml = Cylinder("", "", kSimulation);
  std::string huge = yaml;
  huge.replace(huge.find("mass: 402516.56"), 15, "mass: 1e308");
  const std::string e = ErrorOf(huge);
  EXPECT_NE(e.find("platform.mass: out of range; got 1e308, expected a mass "
                   "of at most 1e12 kg"),
            std::string::npos)
      << e;
}

// A body with no restoring in surge, carried off by a current until it
// passes simulation.max_translation, has drifted: the message says so
// (issue 17: it was reported as a divergence with advice to halve the time
// step, which would not help).
TEST(InputBounds, ADriftIsNotReportedAsABlowUp) {
  std::string yaml = Cylinder("", "", "  duration: 200.0\n  time_step: 0.05\n"
                              "  max_translation: 5.0\n");
  yaml.replace(yaml.find("members:"), 8,
               "  restrained: [sway, heave, roll, pitch, yaw]\n"
               "current:\n  speed: 1.0\nmembers:");
  const std::string m = DivergenceOf(yaml);
  EXPECT_NE(m.find("surge = 5.0"), std::string::npos) << m;
  EXPECT_NE(m.find("a drift, not a numerical blow-up. surge has no "
                   "restoring at rest"),
            std::string::npos)
      << m;
  EXPECT_EQ(m.find("time step"), std::string::npos) << m;
}

// A prescribed surge record that goes past simulation.max_translation is
// said to be the record's, not a drift or a blow-up.
TEST(InputBounds, APrescribedMotionPastTheLimitIsSaidToBeTheRecords) {
  const fs::path dir = fs::temp_directory_path() / ("hydrofit_bounds_motion_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "motion.csv");
    f << "time,x\n";
    for (int i = 0; i <= 200; ++i) f << 0.1 * i << "," << 0.5 * 0.1 * i << "\n";
  }
  std::string yaml = Cylinder("", "", "  duration: 20.0\n  time_step: 0.05\n"
                              "  max_translation: 5.0\n");
  yaml.replace(yaml.find("members:"), 8,
               "  restrained: [sway, heave, roll, pitch, yaw]\n"
               "motion:\n  record: " + (dir / "motion.csv").string() +
               "\n  dofs: {surge: x}\nmembers:");
  const std::string m = DivergenceOf(yaml);
  EXPECT_NE(m.find("surge is prescribed (motion.dofs), so the motion record "
                   "itself goes past the limit"),
            std::string::npos)
      << m;
  fs::remove_all(dir);
}

TEST(InputBounds, ElementLengthThatWouldMakeTooManyElements) {
  // 1e-9 m silently became a single element
  const std::string e = ErrorOf(
      Cylinder("", "    element_length: 1e-9\n", kSimulation));
  EXPECT_NE(e.find("members[0] ('hull').element_length: got 1e-09 m, which "
                   "cuts the 10 m member into 1e+10 elements; expected at "
                   "most 10000 (element_length >= 0.001 m)"),
            std::string::npos)
      << e;
  EXPECT_EQ(ErrorOf(Cylinder("", "    element_length: 0.01\n", kSimulation)),
            "");
}

// Each member's `elements` may be up to 1e6, but the members together are
// bounded too: ten members of a million elements each took 7.5 GB and 95 s
// to build, a hundred would exhaust the memory.
TEST(InputBounds, ManyMembersOfAMillionElementsAreRefused) {
  std::string members;
  for (int i = 0; i < 3; ++i) {
    members += "  - name: leg" + std::to_string(i) +
               "\n    end_a: [0.0, 0.0, -5.0]\n    end_b: [0.0, 0.0, 5.0]\n"
               "    diameter: 1.0\n    elements: 400000\n";
  }
  const std::string e = ErrorOf(Cylinder("", members, kSimulation));
  // the third leg passes the bound (the hull's 10 elements and 1.2e6)
  EXPECT_NE(e.find("members[3] ('leg2').elements: its 400000 elements bring "
                   "the members to 1.20001e+06 elements in all; expected at "
                   "most 1e+06 (fewer or longer elements)"),
            std::string::npos)
      << e;
}

TEST(InputBounds, ComponentCountIsBounded) {
  // 1e9 components threw std::bad_alloc (exit 3) without naming the key
  const std::string e = ErrorOf(Cylinder(
      "", "",
      std::string(kSimulation)) +
      "waves:\n  type: irregular\n  spectrum: jonswap\n  hs: 2.0\n"
      "  tp: 8.0\n  n_components: 1e9\n");
  EXPECT_NE(e.find("waves.n_components: too large; got 1e9"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("100000"), std::string::npos) << e;
}

// A YAML alias bomb: seven lines that alias each other stand for 1e7
// values; expanded into the readers' trees they took seconds and GBs
// before any key was checked. Both readers stop at 100,000 values,
// naming the file and the path reached.
TEST(InputBounds, AliasBombIsStoppedEarly) {
  const fs::path file = fs::temp_directory_path() / "hydrofit_alias_bomb.yaml";
  {
    std::ofstream f(file);
    f << "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
    const char* names = "abcdefg";
    for (int k = 1; k < 7; ++k) {
      f << names[k] << ": &" << names[k] << " [";
      for (int j = 0; j < 10; ++j) f << (j ? ", " : "") << "*" << names[k - 1];
      f << "]\n";
    }
  }
  for (int reader = 0; reader < 2; ++reader) {
    try {
      if (reader == 0) {
        ReadCase(file.string());
      } else {
        ReadFitConfig(file.string());
      }
      ADD_FAILURE() << "no InputError from reader " << reader;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(
                    "more than 100000 values (aliases expanded over and "
                    "over?)"),
                std::string::npos)
          << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(file.string(), 0), 0u) << e.what();
    }
  }
  fs::remove(file);
}

// A device read as a case (hydrofit simulate /dev/zero read forever): the
// readers stop past 64 MiB.
TEST(InputBounds, ADeviceIsNotReadForever) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  try {
    ReadCase("/dev/zero");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "cannot open case file '/dev/zero': larger than 64 MiB"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hydrofit
