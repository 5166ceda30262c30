// Tests of src/io/json.cc: the numbers and layout of every JSON file hydrofit
// writes, and that what it writes reads back (the parser's messages are
// tested in report_test.cc).

#include "io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/overrides.h"

namespace hydrofit {
namespace {

using json::Json;

TEST(Json, NumbersHaveTenSignificantDigits) {
  EXPECT_EQ(json::NumberText(0.0), "0");
  EXPECT_EQ(json::NumberText(-0.0), "0");  // never "-0"
  EXPECT_EQ(json::NumberText(1.5), "1.5");
  EXPECT_EQ(json::NumberText(-2.0), "-2");
  EXPECT_EQ(json::NumberText(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(json::NumberText(0.1 + 0.2), "0.3");  // not 0.30000000000000004
  EXPECT_EQ(json::NumberText(1e-7), "1e-07");
  EXPECT_EQ(json::NumberText(9.80665), "9.80665");
  EXPECT_EQ(json::NumberText(6.02214076e23), "6.02214076e+23");
  EXPECT_EQ(json::NumberText(123456789012.0), "1.23456789e+11");
  // nlohmann's own printer gives 0.7029802255000001 for this one
  EXPECT_EQ(json::Dump({{"x", json::Number(0.7029802255)}}),
            "{\n  \"x\": 0.7029802255\n}\n");
  // a JSON file never holds nan or inf
  EXPECT_EQ(json::NumberText(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(json::NumberText(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json::NumberText(-std::numeric_limits<double>::infinity()), "null");
  // the value written is the value of printf's %.10g, whatever the text
  char buf[64];
  for (double x : {3.141592653589793, -1e300, 0.1, 1e-320, 2.5e-5, 7.0 / 3e8,
                   -123456.789012345, 99.96751122}) {
    std::snprintf(buf, sizeof(buf), "%.10g", x);
    EXPECT_EQ(json::Number(x).get<double>(), std::strtod(buf, nullptr)) << x;
    EXPECT_EQ(json::NumberText(x), buf) << x;
  }
  // and Dump writes every float so, even one not rounded by Number
  std::mt19937 random(7);
  std::uniform_real_distribution<double> exponent(-30.0, 22.0);
  for (int k = 0; k < 2000; ++k) {
    const double x = std::pow(10.0, exponent(random)) * (k % 2 ? -1 : 1);
    std::snprintf(buf, sizeof(buf), "{\n  \"x\": %.10g\n}\n", x);
    EXPECT_EQ(json::Dump({{"x", x}}), buf) << x;
    EXPECT_EQ(json::Dump({{"x", json::Number(x)}}), buf) << x;
  }
}

TEST(Json, VectorsMatricesAndNamedNumbers) {
  EXPECT_EQ(json::Numbers(std::vector<double>{1, 0.5, NAN}),
            Json::parse("[1, 0.5, null]"));
  Eigen::Vector3d v(1, 2, 3);
  EXPECT_EQ(json::Numbers(v), Json::parse("[1, 2, 3]"));
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6.000000000001;
  EXPECT_EQ(json::Matrix(m), Json::parse("[[1, 2, 3], [4, 5, 6]]"));
  EXPECT_EQ(json::NamedNumbers({"cd", "ca", "extra"}, {1.25, 0.5}).dump(),
            "{\"cd\":1.25,\"ca\":0.5}");
  std::vector<KeyOverride> overrides(2);
  overrides[0].text = "waves.height=4";
  overrides[1].text = "name=a \"b\"";
  EXPECT_EQ(json::Overrides(overrides).dump(),
            "[\"waves.height=4\",\"name=a \\\"b\\\"\"]");
}

TEST(Json, DumpPutsRowsOnOneLineAndExpandsTheRest) {
  Json j;
  j["name"] = "tlp";
  j["empty"] = Json::array();
  j["none"] = Json::object();
  j["vector"] = json::Numbers(std::vector<double>(40, 0.123456789));
  j["short"] = {{"mean", 1}, {"std", 0.5}};
  Json rows = Json::array();
  for (int i = 0; i < 3; ++i) {
    rows.push_back({{"iteration", i},
                    {"cost", 1.234567891},
                    {"cost_change", -0.001234567891},
                    {"gradient_max_norm", 12.34567891},
                    {"ci95", {0.5, 1.5}}});
  }
  j["history"] = rows;
  Eigen::MatrixXd a = Eigen::MatrixXd::Constant(6, 6, 1.234567891);
  a(0, 0) = 1;
  j["matrix"] = json::Matrix(a);
  j["nested"] = {{"tau_max_s", 10}, {"matrix", json::Matrix(a)}};
  j["ok"] = true;
  j["missing"] = nullptr;
  const std::string text = json::Dump(j);
  // rows stay on one line however long: a list of numbers, an object of
  // scalars and lists of them
  EXPECT_NE(text.find("  \"vector\": [0.123456789, 0.123456789"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  \"short\": {\"mean\": 1, \"std\": 0.5},\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  \"history\": [\n    {\"iteration\": 0, \"cost\": "
                      "1.234567891, \"cost_change\": -0.001234567891, "
                      "\"gradient_max_norm\": 12.34567891, \"ci95\": [0.5, "
                      "1.5]},\n    {\"iteration\": 1,"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  \"empty\": [],\n  \"none\": {},\n"), std::string::npos)
      << text;
  // a matrix over 100 characters is a row to a line
  EXPECT_NE(text.find("  \"matrix\": [\n    [1, 1.234567891, 1.234567891, "
                      "1.234567891, 1.234567891, 1.234567891],\n    [1.234567891,"),
            std::string::npos)
      << text;
  // and an object holding one is expanded, one member to a line
  EXPECT_NE(text.find("  \"nested\": {\n    \"tau_max_s\": 10,\n    "
                      "\"matrix\": [\n      [1, "),
            std::string::npos)
      << text;
  EXPECT_EQ(text.substr(0, 18), "{\n  \"name\": \"tlp\",");
  const std::string end = "  \"missing\": null\n}\n";
  EXPECT_EQ(text.substr(text.size() - end.size()), end);
  // and it reads back as the same value
  EXPECT_EQ(json::Parse(text, "x"), j);
}

TEST(Json, StringsAreEscapedAndInvalidUtf8Replaced) {
  Json j = {{"path", "cases/tlp \xc3\xa9.yaml"},
            {"quote", "a\"b\\c\n\t"},
            {"control", std::string("\x01\x1f nul\0x", 8)},
            {"latin1", "caf\xe9"}};
  const std::string text = json::Dump(j);
  EXPECT_NE(text.find("\"cases/tlp \xc3\xa9.yaml\""), std::string::npos);
  EXPECT_NE(text.find("\"a\\\"b\\\\c\\n\\t\""), std::string::npos);
  EXPECT_NE(text.find("\"\\u0001\\u001f nul\\u0000x\""), std::string::npos);
  // a byte that is not UTF-8 (a Latin-1 file name) becomes U+FFFD rather
  // than an invalid file or an exception
  EXPECT_NE(text.find("\"caf\xef\xbf\xbd\""), std::string::npos) << text;
  const Json back = json::Parse(text, "x");
  EXPECT_EQ(back["quote"], "a\"b\\c\n\t");
  EXPECT_EQ(back["control"].get<std::string>().size(), 8u);
}

TEST(Json, ParseKeepsFileOrderAndNamesTheSource) {
  const Json j = json::Parse("{\"b\": 1, \"a\": [true, null, \"x\"]}", "f");
  EXPECT_EQ(j.begin().key(), "b");
  EXPECT_TRUE(j["a"][1].is_null());
  try {
    json::ReadFile("/nonexistent/summary.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "/nonexistent/summary.json: cannot be read (No such file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hydrofit
