// Tests of src/io/yaml_read.cc, the typed reads every YAML input file goes
// through (case, fit and sensitivity files): the messages name the file,
// line, key path, the value and what was expected; and the YAML tree they
// read (src/io/yaml_tree.cc).

#include "io/yaml_read.h"

#include <gtest/gtest.h>

#include <string>

#include "hydrofit/errors.h"
#include "io/yaml_tree.h"

namespace hydrofit {
namespace io_internal {
namespace {

YamlNodePtr Load(const std::string& text) {
  return LoadYamlTree(text, "f.yaml", {"test", "a, b", "a name"});
}

// The message the read throws ("" if none).
template <typename F>
std::string Error(F read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlRead, NumbersWithTheirBoundAndUnit) {
  const YamlNodePtr root = Load("d: 10\nneg: -1\nzero: 0\nword: abc\n"
                                "inf: .inf\nhuge: 1e400\nlist: [1, 2]\n");
  const MapReader m(*root, "", {"d", "neg", "zero", "word", "inf", "huge",
                                "list"});
  const Quantity diameter{"a diameter", "m", Bound::kPositive};
  EXPECT_EQ(m.NeedNumber("d", diameter), 10.0);
  EXPECT_EQ(Error([&] { m.NeedNumber("neg", diameter); }),
            "f.yaml:2: neg: must be positive; got -1, expected a diameter > 0 "
            "[m]");
  EXPECT_EQ(Error([&] {
              m.NeedNumber("zero", {"a depth", "m", Bound::kPositive});
            }),
            "f.yaml:3: zero: must be positive; got 0, expected a depth > 0 [m]");
  EXPECT_EQ(Error([&] {
              m.NeedNumber("neg", {"a gap", "m", Bound::kNonNegative});
            }),
            "f.yaml:2: neg: must not be negative; got -1, expected a gap >= 0 "
            "[m]");
  EXPECT_EQ(Error([&] { m.NeedNumber("word", diameter); }),
            "f.yaml:4: word: not a number; got 'abc', expected a number (a "
            "diameter > 0 [m])");
  EXPECT_EQ(Error([&] { m.NeedNumber("word", {"a number", ""}); }),
            "f.yaml:4: word: not a number; got 'abc', expected a number");
  EXPECT_EQ(Error([&] { m.NeedNumber("inf", diameter); }),
            "f.yaml:5: inf: must be a finite number; got .inf, expected a "
            "diameter > 0 [m]");
  EXPECT_EQ(Error([&] { m.NeedNumber("huge", diameter); }),
            "f.yaml:6: huge: out of the range of a double; got 1e400, expected "
            "a diameter > 0 [m]");
  EXPECT_EQ(Error([&] { m.NeedNumber("list", diameter); }),
            "f.yaml:7: list: wrong type; got [1, 2], expected a number (a "
            "diameter > 0 [m])");
  EXPECT_EQ(Error([&] { m.NeedNumber("missing", diameter); }),
            "f.yaml:1: missing required top-level key 'missing' [m]");
}

TEST(YamlRead, IntegersAlsoWrittenAsNumbers) {
  const YamlNodePtr root =
      Load("a: 12\nb: 1e3\nc: 2.5\nd: 0\ne: 5000\nf: 1e400\ng: .nan\n"
           "h: 99999999999999999999\n");
  const MapReader m(*root, "s", {"a", "b", "c", "d", "e", "f", "g", "h"});
  auto read = [&](const char* key) {
    return ReadInteger(*m.Find(key), m.Sub(key), "a count", 1, 1000);
  };
  EXPECT_EQ(read("a"), 12);
  EXPECT_EQ(read("b"), 1000);
  EXPECT_EQ(Error([&] { read("c"); }),
            "f.yaml:3: s.c: must be an integer; got 2.5, expected a count, an "
            "integer >= 1");
  EXPECT_EQ(Error([&] { read("d"); }),
            "f.yaml:4: s.d: too small; got 0, expected a count, an integer >= "
            "1");
  const std::string too_large = ", expected a count, an integer >= 1 and <= "
                                "1000";
  EXPECT_EQ(Error([&] { read("e"); }),
            "f.yaml:5: s.e: too large; got 5000" + too_large);
  // beyond a double, and beyond a long long: too large, not "wrong type"
  EXPECT_EQ(Error([&] { read("f"); }),
            "f.yaml:6: s.f: too large; got 1e400" + too_large);
  EXPECT_EQ(Error([&] { read("h"); }),
            "f.yaml:8: s.h: too large; got 99999999999999999999" + too_large);
  EXPECT_EQ(Error([&] { read("g"); }),
            "f.yaml:7: s.g: wrong type; got .nan, expected a count, an "
            "integer >= 1");
}

TEST(YamlRead, BooleansStringsAndLists) {
  const YamlNodePtr root =
      Load("yes_: on\nquoted: 'true'\nname: ''\nlist: [a]\nmap: {k: 1}\n");
  const MapReader m(*root, "", {"yes_", "quoted", "name", "list", "map"});
  EXPECT_TRUE(ReadBool(*m.Find("yes_"), "yes_"));
  EXPECT_EQ(Error([&] { ReadBool(*m.Find("quoted"), "quoted"); }),
            "f.yaml:2: quoted: wrong type; got 'true', expected true or false "
            "(unquoted)");
  EXPECT_EQ(Error([&] { ReadString(*m.Find("name"), "name", "a name"); }),
            "f.yaml:3: name: must not be empty; got an empty string, expected "
            "a name");
  EXPECT_EQ(ReadString(*m.Find("name"), "name", "a name", true), "");
  EXPECT_EQ(ReadList(*m.Find("list"), "list", "names", 1).size(), 1u);
  EXPECT_EQ(Error([&] { ReadList(*m.Find("list"), "list", "names", 2); }),
            "f.yaml:4: list: needs at least 2 items; got ['a'], expected a "
            "list of names");
  EXPECT_EQ(Error([&] { ReadList(*m.Find("map"), "map", "names"); }),
            "f.yaml:5: map: wrong type; got a map with keys k, expected a list "
            "of names");
}

TEST(YamlRead, MapsCheckTheirKeys) {
  const YamlNodePtr root = Load("waves:\n  type: regular\n  hieght: 4\n");
  EXPECT_EQ(Error([&] {
              MapReader(*root->FindValue("waves"), "waves", {"type", "height"});
            }),
            "f.yaml:3: waves: unknown key 'hieght'; allowed keys: type, "
            "height; did you mean 'height'?");
  const MapReader lax(*root->FindValue("waves"), "waves", {"type"}, false);
  EXPECT_EQ(Error([&] { lax.NeedExpecting("period", "a period [s]"); }),
            "f.yaml:1: waves: missing required key 'period'; expected a period "
            "[s]");
  EXPECT_EQ(Error([&] {
              lax.CheckVariantKeys("type", "regular", {"type"},
                                   {{"regular", {"height"}},
                                    {"irregular", {"hieght", "hs"}}});
            }),
            "f.yaml:3: waves.hieght: does not apply to type regular (it is a "
            "key of type irregular); got 4, expected only the keys of type "
            "regular: type, height");
  EXPECT_EQ(Error([&] { MapReader(*root->FindValue("waves")->FindValue("type"),
                                  "waves.type", {"a"}); }),
            "f.yaml:2: waves.type: wrong type; got 'regular', expected a map "
            "with keys a");
}

// Maps of many keys (a hostile or generated file; the value limit allows
// 100,000): each key was looked up among the ones before it, so a map of
// 80,000 keys took 12 s to read, and merging a base as long as quadratic
// too. Now the keys are indexed: the duplicate is still found with the line
// of its first use, and a merge keeps the base's order with the override's
// values.
TEST(YamlTree, ManyKeysAreIndexedNotSearched) {
  constexpr int kKeys = 50000;
  std::string text;
  for (int i = 0; i < kKeys; ++i) text += "k" + std::to_string(i) + ": 1\n";
  const YamlNodePtr base = Load(text);
  ASSERT_EQ(base->entries.size(), static_cast<size_t>(kKeys));
  EXPECT_EQ(base->entries[kKeys - 1].key, "k49999");
  EXPECT_EQ(Error([&] { Load(text + "k123: 2\n"); }),
            "f.yaml:50001: duplicate key 'k123'; got it again here, expected "
            "each key once (first given on line 124)");
  std::string over_text = "extra: 3\n";
  for (int i = 0; i < kKeys; i += 2) {
    over_text += "k" + std::to_string(i) + ": 2\n";
  }
  const YamlNodePtr merged = MergeYaml(base, Load(over_text));
  ASSERT_EQ(merged->entries.size(), static_cast<size_t>(kKeys + 1));
  EXPECT_EQ(merged->entries[0].key, "k0");
  EXPECT_EQ(merged->entries[0].value->text, "2");
  EXPECT_EQ(merged->entries[1].value->text, "1");
  EXPECT_EQ(merged->entries[kKeys].key, "extra");
}

}  // namespace
}  // namespace io_internal
}  // namespace hydrofit
