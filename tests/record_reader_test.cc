// Tests of reading record files (src/io/record_reader.cc): every unit and its
// factor to SI, comments and blank lines, comma, tab and blank delimiters,
// spreadsheet exports (BOM, CRLF, quoted cells), a 100k-row file, and the
// message of every kind of mistake: file, line, column number and name, the
// offending text and what was expected.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string DataPath(const std::string& name) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/tests/data/fit/" + name;
}

// A directory of this test process for the files the tests write, removed
// when the tests end.
fs::path ScratchDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() /
                       ("hydrofit_record_reader_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

class RemoveScratchDir : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(ScratchDir(), ec);
  }
};
::testing::Environment* const kRemoveScratchDir =
    ::testing::AddGlobalTestEnvironment(new RemoveScratchDir);

// Writes `text` to a file named after the running test; returns its path.
std::string WriteRecord(const std::string& text) {
  const ::testing::TestInfo* info =
      ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path path = ScratchDir() / (std::string(info->name()) + ".csv");
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// Each value equal to within a few ulps (SI factors such as 1e-3 are not
// exact).
void ExpectColumn(const std::vector<double>& actual,
                  const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) {
    EXPECT_DOUBLE_EQ(actual[i], expected[i]) << "row " << i;
  }
}

// ---------------------------------------------------------------------------
// Valid files.

TEST(RecordReader, FixtureWithUnitsAndComments) {
  const RecordTable t = ReadRecordCsv(DataPath("tiny_record.csv"));
  EXPECT_EQ(t.source, DataPath("tiny_record.csv"));
  EXPECT_EQ(t.names, (std::vector<std::string>{"t", "surge", "pitch",
                                               "tension_1", "heave_measured"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "m", "deg", "kN", "mm"}));
  ASSERT_EQ(t.columns.size(), 5u);
  for (const std::vector<double>& c : t.columns) ASSERT_EQ(c.size(), 3u);
  ExpectColumn(t.columns[0], {0.0, 0.1, 0.2});
  ExpectColumn(t.columns[1], {0.0, 0.01, 0.02});
  EXPECT_DOUBLE_EQ(t.columns[2][1], 0.5 * kDeg);
  EXPECT_DOUBLE_EQ(t.columns[2][2], kDeg);
  ExpectColumn(t.columns[3], {1.0e6, 1.001e6, 1.002e6});
  EXPECT_DOUBLE_EQ(t.columns[4][2], 0.01);
  EXPECT_DOUBLE_EQ(t.si_factor[2], kDeg);
  EXPECT_EQ(t.si_factor[3], 1e3);
  EXPECT_EQ(t.si_factor[4], 1e-3);
}

TEST(RecordReader, EveryUnitToSi) {
  const std::vector<std::pair<std::string, double>> units = {
      {"m", 1.0},     {"mm", 1e-3},   {"cm", 1e-2},    {"km", 1e3},
      {"s", 1.0},     {"ms", 1e-3},   {"deg", kDeg},   {"rad", 1.0},
      {"N", 1.0},     {"kN", 1e3},    {"MN", 1e6},     {"N m", 1.0},
      {"kN m", 1e3},  {"MN m", 1e6},  {"Nm", 1.0},     {"kNm", 1e3},
      {"m/s", 1.0},   {"mm/s", 1e-3}, {"deg/s", kDeg}, {"rad/s", 1.0},
      {"m/s^2", 1.0}, {"m/s2", 1.0},  {"kg", 1.0},     {"t", 1e3},
      {"-", 1.0},     {"", 1.0},      {"Pa", 1.0},     {"kPa", 1e3},
  };
  std::string header, row;
  for (size_t i = 0; i < units.size(); ++i) {
    header += (i ? ", " : "") + ("c" + std::to_string(i)) + " [" +
              units[i].first + "]";
    row += (i ? ", " : "") + std::string("2.5");
  }
  header += ", bare";  // no unit at all: SI
  row += ", 2.5";
  const RecordTable t = ReadRecordCsv(WriteRecord(header + "\n" + row + "\n"));
  ASSERT_EQ(t.names.size(), units.size() + 1);
  for (size_t i = 0; i < units.size(); ++i) {
    SCOPED_TRACE("unit '" + units[i].first + "'");
    EXPECT_EQ(t.names[i], "c" + std::to_string(i));
    EXPECT_EQ(t.units[i], units[i].first);
    EXPECT_DOUBLE_EQ(t.si_factor[i], units[i].second);
    EXPECT_DOUBLE_EQ(t.columns[i][0], 2.5 * units[i].second);
  }
  EXPECT_EQ(t.names.back(), "bare");
  EXPECT_EQ(t.units.back(), "");
  EXPECT_EQ(t.si_factor.back(), 1.0);
}

TEST(RecordReader, BlankSeparatedWithUnitsContainingBlanks) {
  const RecordTable t = ReadRecordCsv(DataPath("blanks.txt"));
  EXPECT_EQ(t.names,
            (std::vector<std::string>{"time", "moment", "heave", "roll"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "kN m", "cm", ""}));
  ExpectColumn(t.columns[0], {0.0, 0.1});
  ExpectColumn(t.columns[1], {1500.0, -2000.0});
  ExpectColumn(t.columns[2], {0.1, 0.2});  // +20 cm
  ExpectColumn(t.columns[3], {0.1, -0.2});
}

TEST(RecordReader, TabSeparatedNamesWithBlanks) {
  const RecordTable t = ReadRecordCsv(DataPath("tabs.tsv"));
  EXPECT_EQ(t.names, (std::vector<std::string>{"t", "wave probe 1", "rate"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "m", "deg/s"}));
  ExpectColumn(t.columns[1], {0.5, -0.5});
  EXPECT_DOUBLE_EQ(t.columns[2][0], 90.0 * kDeg);
  EXPECT_DOUBLE_EQ(t.columns[2][1], -45.0 * kDeg);
}

TEST(RecordReader, SpreadsheetExport) {
  // UTF-8 byte order mark, CRLF line ends, quoted header cells.
  const RecordTable t = ReadRecordCsv(DataPath("spreadsheet.csv"));
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "surge", "yaw"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "mm", "deg"}));
  ExpectColumn(t.columns[1], {1.0, -2.5});
  EXPECT_DOUBLE_EQ(t.columns[2][0], kPi);
}

TEST(RecordReader, SpacesAroundCellsAndUnitsAreStripped) {
  const RecordTable t = ReadRecordCsv(
      WriteRecord("  # indented comment\n\n time [ s ] ,surge[mm],  heave  \n"
                  "\t0 ,  1e3 , -2 \n  # another\n1,+2.5E+3,.5\n\n"));
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "surge", "heave"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "mm", ""}));
  ExpectColumn(t.columns[0], {0.0, 1.0});
  ExpectColumn(t.columns[1], {1.0, 2.5});
  ExpectColumn(t.columns[2], {-2.0, 0.5});
}

TEST(RecordReader, LastLineWithoutNewline) {
  const RecordTable t = ReadRecordCsv(WriteRecord("a,b\n1,2\n3,4"));
  ExpectColumn(t.columns[1], {2.0, 4.0});
}

TEST(RecordReader, HundredThousandRows) {
  const int rows = 100000;
  std::string text =
      "time [s], surge [m], heave [m], pitch [deg], "
      "t1 [kN], t2 [kN], t3 [kN]\n";
  text.reserve(rows * 64);
  char line[256];
  for (int i = 0; i < rows; ++i) {
    const double t = 0.01 * i;
    std::snprintf(line, sizeof(line), "%.2f,%.6g,%.6g,%.6g,%.8g,%.8g,%.8g\n", t,
                  std::sin(t), 0.1 * std::cos(t), 0.5 * std::sin(2 * t),
                  1e4 + t, 1e4 - t, 1e4 * std::cos(t));
    text += line;
  }
  const std::string path = WriteRecord(text);
  const auto begin = std::chrono::steady_clock::now();
  const RecordTable table = ReadRecordCsv(path);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
          .count();
  std::printf("100k rows x 7 columns read in %.3f s\n", seconds);
  ASSERT_EQ(table.columns.size(), 7u);
  ASSERT_EQ(table.columns[0].size(), static_cast<size_t>(rows));
  EXPECT_DOUBLE_EQ(table.columns[0][rows - 1], 0.01 * (rows - 1));
  EXPECT_NEAR(table.columns[3][1234], 0.5 * std::sin(2 * 12.34) * kDeg, 1e-8);
  EXPECT_NEAR(table.columns[4][rows - 1], 1e7 + 1e3 * 0.01 * (rows - 1), 1e-2);
  // Generous: a few tens of ms in Release, a few hundred in Debug.
  EXPECT_LT(seconds, 5.0);
}

// ---------------------------------------------------------------------------
// Mistakes.

// Reading `text` throws InputError whose message starts with
// "<file>:<line>: " and contains every part.
::testing::AssertionResult FailsWith(const std::string& text, int line,
                                     std::initializer_list<std::string> parts) {
  const std::string file = WriteRecord(text);
  std::string message;
  try {
    ReadRecordCsv(file);
    return ::testing::AssertionFailure() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::string prefix = file + ":" + std::to_string(line) + ": ";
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

TEST(RecordReaderErrors, CannotOpen) {
  const std::string missing = (ScratchDir() / "no_such_record.csv").string();
  try {
    ReadRecordCsv(missing);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open record file '" + missing +
                                         "': No such file or directory");
  }
}

TEST(RecordReaderErrors, Directory) {
  try {
    ReadRecordCsv(ScratchDir().string());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Is a directory"), std::string::npos)
        << e.what();
  }
}

TEST(RecordReaderErrors, EmptyFile) {
  EXPECT_TRUE(FailsWith("", 1,
                        {"no header line; got an empty file, expected a header "
                         "of `name [unit]` cells"}));
}

TEST(RecordReaderErrors, OnlyComments) {
  EXPECT_TRUE(FailsWith("# a\n\n  # b\n", 1,
                        {"no header line; got only comments and blank lines"}));
}

TEST(RecordReaderErrors, NoDataRows) {
  EXPECT_TRUE(FailsWith("# c\ntime [s], surge [m]\n# end\n", 2,
                        {"no data rows after the header; got none, expected "
                         "rows of 2 numbers"}));
}

TEST(RecordReaderErrors, EmptyColumnName) {
  EXPECT_TRUE(FailsWith("time [s],,surge [m]\n0,1,2\n", 1,
                        {"column 2: empty column name; got '', expected a "
                         "header cell `name [unit]` or `name`"}));
}

TEST(RecordReaderErrors, UnitWithoutName) {
  EXPECT_TRUE(FailsWith("time [s], [m]\n0,1\n", 1,
                        {"column 2: empty column name; got '[m]'"}));
}

TEST(RecordReaderErrors, UnclosedBracket) {
  EXPECT_TRUE(FailsWith("time [s], surge [m\n0,1\n", 1,
                        {"column 2: malformed header cell; got 'surge [m', "
                         "expected a header cell `name [unit]` or `name`"}));
}

TEST(RecordReaderErrors, TextAfterUnit) {
  EXPECT_TRUE(
      FailsWith("time [s], surge [m] x\n0,1\n", 1,
                {"column 2: malformed header cell; got 'surge [m] x'"}));
}

TEST(RecordReaderErrors, StrayClosingBracket) {
  EXPECT_TRUE(FailsWith("time [s], surge m]\n0,1\n", 1,
                        {"column 2: malformed header cell; got 'surge m]'"}));
}

TEST(RecordReaderErrors, DuplicateColumnName) {
  EXPECT_TRUE(FailsWith("time [s], surge [m], surge [mm]\n0,1,2\n", 1,
                        {"column 3 'surge': duplicate column name; got 'surge' "
                         "again, expected each name once (column 2 has it)"}));
}

TEST(RecordReaderErrors, UnknownUnitOnTheHeadersLine) {
  EXPECT_TRUE(
      FailsWith("# exported\n# by a logger\ntime [s], surge [ft]\n0,1\n", 3,
                {"column 2 'surge': unknown unit; got 'ft', expected "
                 "one of m, mm, cm, km, s, ms, deg, rad, N, kN, MN, "
                 "N m, kN m, MN m, Nm, kNm",
                 "m/s^2", "kPa (or none: SI)"}));
}

TEST(RecordReaderErrors, UnitIsCaseSensitive) {
  // mN is not MN: a factor of 1e9 too far to guess.
  EXPECT_TRUE(FailsWith("time [s]\tforce [mN]\n0\t1\n", 1,
                        {"column 2 'force': unknown unit; got 'mN'"}));
}

TEST(RecordReaderErrors, TooFewFields) {
  EXPECT_TRUE(FailsWith("time [s], surge [m], heave [m]\n0,1,2\n\n1,2\n", 4,
                        {"wrong number of fields; got 2 in '1,2', expected 3 "
                         "as in the header (line 1)"}));
}

TEST(RecordReaderErrors, TooManyFieldsBlankSeparated) {
  EXPECT_TRUE(FailsWith("time [s]  surge [m]\n0  1\n1  2  3\n", 3,
                        {"wrong number of fields; got 3 in '1  2  3', expected "
                         "2 as in the header (line 1)"}));
}

TEST(RecordReaderErrors, TrailingComma) {
  EXPECT_TRUE(
      FailsWith("a,b\n1,2,\n", 2,
                {"wrong number of fields; got 3 in '1,2,', expected 2"}));
}

TEST(RecordReaderErrors, EmptyField) {
  EXPECT_TRUE(FailsWith("time [s], surge [m], heave [m]\n0, ,2\n", 2,
                        {"column 2 'surge': empty field; got '', expected a "
                         "finite number [m]"}));
}

TEST(RecordReaderErrors, NotANumber) {
  EXPECT_TRUE(FailsWith("time [s], surge [m]\n0,1\n0.1,1.2.3\n", 3,
                        {"column 2 'surge': not a number; got '1.2.3', "
                         "expected a finite number [m]"}));
}

TEST(RecordReaderErrors, TextField) {
  EXPECT_TRUE(FailsWith("time [s], status\n0,ok\n", 2,
                        {"column 2 'status': not a number; got 'ok', expected "
                         "a finite number"}));
}

TEST(RecordReaderErrors, DoubleSign) {
  EXPECT_TRUE(
      FailsWith("a\n+-1\n", 2, {"column 1 'a': not a number; got '+-1'"}));
}

TEST(RecordReaderErrors, NaN) {
  EXPECT_TRUE(FailsWith("time [s], pitch [deg]\n0,NaN\n", 2,
                        {"column 2 'pitch': not finite; got 'NaN', expected a "
                         "finite number [deg]"}));
}

TEST(RecordReaderErrors, Infinity) {
  EXPECT_TRUE(FailsWith("time [s]  pitch [deg]\n0  -inf\n", 2,
                        {"column 2 'pitch': not finite; got '-inf'"}));
}

TEST(RecordReaderErrors, OutOfRange) {
  EXPECT_TRUE(FailsWith("time [s], surge [m]\n1e999, 0\n", 2,
                        {"column 1 'time': out of the range of a double; got "
                         "'1e999', expected a finite number [s]"}));
}

}  // namespace
}  // namespace hydrofit
