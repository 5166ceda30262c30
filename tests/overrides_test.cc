// Tests of the command line's key overrides (`--set KEY.PATH=VALUE`,
// include/hydrofit/overrides.h, src/io/yaml_tree.cc): what they change in a
// case (on top of its base) and a fit file, and the messages for an
// override that cannot apply or whose value the reader refuses.

#include "hydrofit/overrides.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::SourcePath;

const std::string kCase = SourcePath("data/issc_tlp/regular_current.yaml");

std::vector<KeyOverride> Overrides(const std::vector<std::string>& texts) {
  std::vector<KeyOverride> out;
  for (const std::string& t : texts) {
    KeyOverride o;
    std::string error;
    EXPECT_TRUE(ParseKeyOverride(t, &o, &error)) << t << ": " << error;
    out.push_back(o);
  }
  return out;
}

// The message of the InputError that reading the case with the overrides
// throws ("" if it reads).
std::string CaseError(const std::vector<std::string>& texts) {
  try {
    ReadCase(kCase, Overrides(texts));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseKeyOverride, SplitsAtTheFirstEquals) {
  KeyOverride o;
  std::string error;
  ASSERT_TRUE(ParseKeyOverride("name=a=b", &o, &error));
  EXPECT_EQ(o.path, "name");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_EQ(o.text, "name=a=b");
  ASSERT_TRUE(ParseKeyOverride("members[2].cd=", &o, &error));
  EXPECT_EQ(o.path, "members[2].cd");
  EXPECT_EQ(o.value, "");
  for (const char* bad : {"waves.height", "=4", "waves..height=1",
                          "waves.=1", "members[x].cd=1", "members[].cd=1",
                          "[0]=1", "a b=1"}) {
    EXPECT_FALSE(ParseKeyOverride(bad, &o, &error)) << bad;
    EXPECT_NE(error.find(std::string("got '") + bad + "'"), std::string::npos)
        << error;
    EXPECT_NE(error.find("expected KEY.PATH=VALUE"), std::string::npos);
  }
}

TEST(Overrides, ReplaceValuesOfTheCaseAndItsBase) {
  const CaseConfig plain = ReadCase(kCase);
  // waves.height is the case's own, members.0.cd comes from its base
  const CaseConfig c = ReadCase(
      kCase, Overrides({"waves.height=4.5", "members.0.cd=0.6",
                        "members[1].ca=0.9", "simulation.duration=30",
                        "name=short run"}));
  EXPECT_EQ(c.waves.height, 4.5);
  EXPECT_EQ(c.members[0].cd[0], 0.6);
  EXPECT_EQ(c.members[1].ca[0], 0.9);
  EXPECT_EQ(c.members[2].cd, plain.members[2].cd);
  EXPECT_EQ(c.simulation.duration, 30.0);
  EXPECT_EQ(c.name, "short run");
  EXPECT_EQ(c.waves.period, plain.waves.period);
  // later overrides win; a flow map replaces the whole value
  const CaseConfig d = ReadCase(
      kCase, Overrides({"current.speed=0.5", "current.speed=0.25",
                        "current={speed: 0.1, direction_deg: 90}"}));
  EXPECT_EQ(d.current.speed, 0.1);
}

TEST(Overrides, AnEmptyValueRemovesTheKey) {
  // without the case's current the base has none: no current at all
  const CaseConfig c = ReadCase(kCase, Overrides({"current="}));
  EXPECT_EQ(c.current.speed, 0.0);
  // a removed required key is reported missing, at the map
  const std::string e = CaseError({"waves.period="});
  EXPECT_NE(e.find("missing required key 'period'"), std::string::npos) << e;
}

TEST(Overrides, ABadValueNamesTheOverride) {
  // the reader's own checks, with the override for file and no line
  EXPECT_EQ(CaseError({"waves.height=abc"}).rfind(
                "--set waves.height=abc: waves.height: not a number; got "
                "'abc', expected",
                0),
            0u)
      << CaseError({"waves.height=abc"});
  const std::string neg = CaseError({"waves.height=-1"});
  EXPECT_EQ(neg.rfind("--set waves.height=-1: waves.height: ", 0), 0u) << neg;
  // a misspelt key is an unknown key, with the suggestion
  const std::string typo = CaseError({"waves.heigth=2"});
  EXPECT_EQ(typo.rfind("--set waves.heigth=2: waves: unknown key 'heigth'", 0),
            0u)
      << typo;
  EXPECT_NE(typo.find("did you mean 'height'?"), std::string::npos) << typo;
  // a value that is not YAML
  const std::string flow = CaseError({"waves.height=[1, 2"});
  EXPECT_EQ(flow.rfind("--set waves.height=[1, 2: waves.height: the value is "
                       "not YAML",
                       0),
            0u)
      << flow;
}

TEST(Overrides, APathThatCannotApplyIsRefused) {
  const std::string past = CaseError({"members.40.cd=1"});
  EXPECT_EQ(past.rfind("--set members.40.cd=1: members: is a list of ", 0), 0u)
      << past;
  EXPECT_NE(past.find("got '40', expected an index from 0 to"),
            std::string::npos)
      << past;
  const std::string word = CaseError({"members.first.cd=1"});
  EXPECT_NE(word.find("got 'first', expected an index"), std::string::npos)
      << word;
  // below a scalar: names where the scalar is
  const std::string below = CaseError({"waves.height.value=1"});
  EXPECT_EQ(below.rfind("--set waves.height.value=1: waves.height: is 5.0 (",
                        0),
            0u)
      << below;
  EXPECT_NE(below.find("regular_current.yaml:7), not a map or list"),
            std::string::npos)
      << below;
}

TEST(Overrides, FitFileKeys) {
  FitReadOptions read;
  read.overrides = Overrides({"solver.max_iterations=3",
                              "parameters.0.start=1.5"});
  const FitConfig f =
      ReadFitConfig(SourcePath("tests/data/fit/minimal.yaml"), read);
  EXPECT_EQ(f.solver.max_iterations, 3);
  EXPECT_EQ(f.parameters[0].start, 1.5);
  read.overrides = Overrides({"solver.max_iterations=many"});
  try {
    ReadFitConfig(SourcePath("tests/data/fit/minimal.yaml"), read);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "--set solver.max_iterations=many: solver.max_iterations: ",
                  0),
              0u)
        << e.what();
  }
}

// A value a --set gave is named by the override, without a line of the file
// whose key it replaced and without calling it inherited from the base (the
// mass is in the case's base; the message used to say "--set ...:<line>"
// and "(inherited from the base; ...)").
TEST(CaseOverrides, ARefusedValueIsNamedByItsOverrideAlone) {
  const std::string e = CaseError({"platform.mass=1e13"});
  EXPECT_EQ(e.rfind("--set platform.mass=1e13: platform.mass: out of range; "
                    "got 1e13, expected a mass of at most 1e12 kg",
                    0),
            0u)
      << e;
  EXPECT_EQ(e.find("inherited"), std::string::npos) << e;
}

}  // namespace
}  // namespace hydrofit
