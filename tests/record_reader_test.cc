// Tests of reading record files (src/io/record_reader.cc): every unit and its
// factor to SI, comments and blank lines, comma, tab and blank delimiters,
// spreadsheet exports (BOM, CRLF, quoted cells), index columns, OpenFAST text
// outputs, xz-compressed files (shipped and compressed here with liblzma), a
// 100k-row file, and the message of every kind of mistake: file, line, column
// number and name, the offending text and what was expected.

#include <gtest/gtest.h>
#include <lzma.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <initializer_list>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string DataPath(const std::string& name) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/tests/data/fit/" + name;
}

std::string RecordsPath(const std::string& name) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/tests/data/records/" + name;
}


fs::path ScratchDir() { return testing::ScratchDir("record_reader"); }

// Writes `text` to a file named after the running test with the extension
// `ext`; returns its path.
std::string WriteRecord(const std::string& text,
                        const std::string& ext = ".csv") {
  const ::testing::TestInfo* info =
      ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path path = ScratchDir() / (std::string(info->name()) + ext);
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

// Reading `text` throws InputError whose message starts with
// "<file>:<line>: " and contains every part.
::testing::AssertionResult FailsWith(const std::string& text, int line,
                                     std::initializer_list<std::string> parts,
                                     const std::string& ext = ".csv") {
  const std::string file = WriteRecord(text, ext);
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
      {"kg m", 1.0},  {"kg m^2", 1.0}, {"m^2", 1.0},   {"m^3", 1.0},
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

TEST(RecordReader, ReadsTheTimeSeriesOfSimulate) {
  // Every column hydrofit simulate writes has a unit the reader knows, so
  // its timeseries.csv is a record (for spectrum, decay and fits against
  // another run): the shipped TLP case, shortened, all 77 columns.
  const fs::path dir = fs::temp_directory_path() /
                       ("hydrofit_rr_sim_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base =
      std::string(HYDROFIT_SOURCE_DIR) + "/data/issc_tlp/regular_current.yaml";
  {
    std::ofstream c(dir / "short.yaml");
    c << "base: " << base << "\nsimulation:\n  duration: 2.0\n";
  }
  const std::string cmd = std::string(HYDROFIT_CLI) + " simulate " +
                          (dir / "short.yaml").string() + " --out " +
                          (dir / "run").string() + " --quiet > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const RecordTable t = ReadRecordCsv((dir / "run" / "timeseries.csv").string());
  EXPECT_EQ(t.names.size(), 77u);
  EXPECT_EQ(t.names.front(), "time");
  EXPECT_EQ(t.names.back(), "wetted_volume");
  fs::remove_all(dir);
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
// Unit table.

TEST(RecordReader, UnitDimensions) {
  // Exponents of kg, m, s of each kind of unit (what Froude scaling uses).
  struct Expected {
    const char* unit;
    int mass, length, time;
  };
  for (const Expected& e : std::vector<Expected>{{"mm", 0, 1, 0},
                                                 {"ms", 0, 0, 1},
                                                 {"deg", 0, 0, 0},
                                                 {"kN", 1, 1, -2},
                                                 {"kN-m", 1, 2, -2},
                                                 {"N m", 1, 2, -2},
                                                 {"mm/s", 0, 1, -1},
                                                 {"deg/s", 0, 0, -1},
                                                 {"rpm", 0, 0, -1},
                                                 {"m/s^2", 0, 1, -2},
                                                 {"rad/s^2", 0, 0, -2},
                                                 {"t", 1, 0, 0},
                                                 {"kPa", 1, -1, -2},
                                                 {"kW", 1, 2, -3},
                                                 {"-", 0, 0, 0}}) {
    SCOPED_TRACE(e.unit);
    const RecordUnit* u = FindRecordUnit(e.unit);
    ASSERT_NE(u, nullptr);
    EXPECT_TRUE(u->dimension_known);
    EXPECT_EQ(u->mass, e.mass);
    EXPECT_EQ(u->length, e.length);
    EXPECT_EQ(u->time, e.time);
  }
  ASSERT_NE(FindRecordUnit(""), nullptr);
  EXPECT_FALSE(FindRecordUnit("")->dimension_known);
  EXPECT_EQ(FindRecordUnit("ft"), nullptr);
  EXPECT_DOUBLE_EQ(FindRecordUnit("rpm")->si_factor, 2.0 * kPi / 60.0);
  EXPECT_GE(RecordUnits().size(), 38u);
}

// ---------------------------------------------------------------------------
// Index columns.

TEST(RecordReader, PandasIndexColumnIsDropped) {
  const RecordTable t = ReadRecord(RecordsPath("indexed.csv"));
  EXPECT_EQ(t.format, "delimited");
  EXPECT_FALSE(t.compressed);
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "Heave", "Pitch",
                                               "Fairlead tension"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "m", "deg", "kN"}));
  ASSERT_EQ(t.columns.size(), 4u);
  ExpectColumn(t.columns[0], {0.0, 0.1, 0.2});
  ExpectColumn(t.columns[1], {0.010, 0.012, 0.011});
  EXPECT_DOUBLE_EQ(t.columns[2][1], 0.45 * kDeg);
  ExpectColumn(t.columns[3], {1.2e6, 1.2015e6, 1.203e6});
}

TEST(RecordReader, NamedIndexColumnIsDroppedEvenIfNotNumeric) {
  const RecordTable t = ReadRecord(
      WriteRecord("Index  time [s]  surge [m]\nrow-a  0  1\nrow-b  0.5  2\n",
                  ".txt"));
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "surge"}));
  ExpectColumn(t.columns[0], {0.0, 0.5});
  ExpectColumn(t.columns[1], {1.0, 2.0});
}

TEST(RecordReader, IndexColumnStillCountsInMessages) {
  // The row has one field too few counting the index; the bad cell's column
  // number is the file's (the index is column 1).
  EXPECT_TRUE(FailsWith("Unnamed: 0,time [s],surge [m]\n0,0,1\n1,0.1\n", 3,
                        {"wrong number of fields; got 2 in '1,0.1', expected "
                         "3 as in the header (line 1)"}));
  EXPECT_TRUE(FailsWith(",time [s],surge [m]\n0,0,x\n", 2,
                        {"column 3 'surge': not a number; got 'x'"}));
}

// ---------------------------------------------------------------------------
// OpenFAST text outputs.

void ExpectOpenFastSample(const RecordTable& t) {
  EXPECT_EQ(t.format, "openfast");
  EXPECT_EQ(t.names,
            (std::vector<std::string>{"time", "PtfmSurge", "PtfmHeave",
                                      "PtfmPitch", "PtfmRVyi", "PtfmTAzi",
                                      "Wave1Elev", "FAIRTEN1", "TwrBsMyt",
                                      "RotSpeed", "RtTSR"}));
  EXPECT_EQ(t.units,
            (std::vector<std::string>{"s", "m", "m", "deg", "deg/s", "m/s^2",
                                      "m", "kN", "kN-m", "rpm", "-"}));
  ASSERT_EQ(t.columns.size(), 11u);
  for (const std::vector<double>& c : t.columns) ASSERT_EQ(c.size(), 6u);
  ExpectColumn(t.columns[0], {0.0, 0.1, 0.2, 0.3, 0.4, 0.5});
  // Row 2 of the file: 0.1000 2.588E-02 2.427E-03 4.003E-01 1.882E+00
  // -9.582E-02 4.045E-02 1.229E+00 3.662E-01 1.210E+01 7.000E+00.
  EXPECT_DOUBLE_EQ(t.columns[1][1], 2.588e-2);
  EXPECT_DOUBLE_EQ(t.columns[3][1], 4.003e-1 * kDeg);
  EXPECT_DOUBLE_EQ(t.columns[4][1], 1.882 * kDeg);
  EXPECT_DOUBLE_EQ(t.columns[5][1], -9.582e-2);
  EXPECT_DOUBLE_EQ(t.columns[7][1], 1.229e3);
  EXPECT_DOUBLE_EQ(t.columns[8][1], 3.662e2);     // kN-m -> N m
  EXPECT_DOUBLE_EQ(t.columns[9][1], 12.1 * 2.0 * kPi / 60.0);  // rad/s
  EXPECT_DOUBLE_EQ(t.columns[10][1], 7.0);
  EXPECT_EQ(t.si_factor[8], 1e3);
}

TEST(RecordReader, OpenFastOut) {
  const RecordTable t = ReadRecord(RecordsPath("openfast_sample.out"));
  EXPECT_FALSE(t.compressed);
  ExpectOpenFastSample(t);
  // The old entry point reads it too (fit_job.cc calls it).
  const RecordTable old = ReadRecordCsv(RecordsPath("openfast_sample.out"));
  EXPECT_EQ(old.names, t.names);
  EXPECT_EQ(old.columns, t.columns);
}

TEST(RecordReader, OpenFastDetectedByContent) {
  // No .out extension and no free text: the names line and the unit line in
  // parentheses give it away. Blank-separated rather than tab-separated.
  const RecordTable t = ReadRecord(WriteRecord(
      "Time  PtfmSurge  TwrBsMyt\n(s)  (m)  (N-m)\n0.0  1.0  5\n0.1  2.0  6\n",
      ".txt"));
  EXPECT_EQ(t.format, "openfast");
  EXPECT_EQ(t.names,
            (std::vector<std::string>{"time", "PtfmSurge", "TwrBsMyt"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "m", "N-m"}));
  ExpectColumn(t.columns[2], {5.0, 6.0});
}

TEST(RecordReader, OpenFastWithoutFreeText) {
  const RecordTable t =
      ReadRecord(WriteRecord("Time\tWave1Elev\n(s)\t(m)\n0\t0.5\n", ".out"));
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "Wave1Elev"}));
  ExpectColumn(t.columns[1], {0.5});
}

// ---------------------------------------------------------------------------
// xz.

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in),
                     std::istreambuf_iterator<char>());
}

// Compresses with liblzma's one-shot encoder (preset 6, CRC64 check).
std::string Compress(const std::string& data) {
  std::string out(lzma_stream_buffer_bound(data.size()), '\0');
  size_t used = 0;
  const lzma_ret ret = lzma_easy_buffer_encode(
      6, LZMA_CHECK_CRC64, nullptr,
      reinterpret_cast<const uint8_t*>(data.data()), data.size(),
      reinterpret_cast<uint8_t*>(&out[0]), &used, out.size());
  EXPECT_EQ(ret, LZMA_OK);
  out.resize(used);
  return out;
}

void ExpectSameTable(const RecordTable& a, const RecordTable& b) {
  EXPECT_EQ(a.format, b.format);
  EXPECT_EQ(a.names, b.names);
  EXPECT_EQ(a.units, b.units);
  EXPECT_EQ(a.si_factor, b.si_factor);
  EXPECT_EQ(a.columns, b.columns);  // bit for bit
}

TEST(RecordReader, ShippedXzReadsAsThePlainFile) {
  const RecordTable plain_out = ReadRecord(RecordsPath("openfast_sample.out"));
  const RecordTable xz_out = ReadRecord(RecordsPath("openfast_sample.out.xz"));
  EXPECT_TRUE(xz_out.compressed);
  EXPECT_EQ(xz_out.source, RecordsPath("openfast_sample.out.xz"));
  ExpectSameTable(xz_out, plain_out);
  ExpectOpenFastSample(xz_out);
  const RecordTable plain_csv = ReadRecord(RecordsPath("indexed.csv"));
  const RecordTable xz_csv = ReadRecord(RecordsPath("indexed.csv.xz"));
  EXPECT_TRUE(xz_csv.compressed);
  ExpectSameTable(xz_csv, plain_csv);
}

TEST(RecordReader, XzMadeHereReadsAsThePlainFile) {
  for (const std::string name : {"openfast_sample.out", "indexed.csv"}) {
    SCOPED_TRACE(name);
    const std::string xz = Compress(ReadBytes(RecordsPath(name)));
    ASSERT_GT(xz.size(), 12u);
    const std::string ext = name.substr(name.find('.')) + ".xz";
    const RecordTable t = ReadRecord(WriteRecord(xz, ext));
    EXPECT_TRUE(t.compressed);
    ExpectSameTable(t, ReadRecord(RecordsPath(name)));
  }
  // Without .xz in the name, the magic bytes give it away; the format is then
  // decided by content (the OpenFAST names and unit lines).
  const RecordTable t = ReadRecord(WriteRecord(
      Compress(ReadBytes(RecordsPath("openfast_sample.out"))), ".dat"));
  EXPECT_TRUE(t.compressed);
  ExpectSameTable(t, ReadRecord(RecordsPath("openfast_sample.out")));
}

TEST(RecordReader, ErrorsInsideXzNameTheXzFileAndTheLine) {
  EXPECT_TRUE(FailsWith(Compress("time [s], surge [m]\n0,1\n0.1,abc\n"), 3,
                        {"column 2 'surge': not a number; got 'abc'"},
                        ".csv.xz"));
}

// A message that names `path` and says it is not valid xz, with `reason`.
void ExpectNotXz(const std::string& path, const std::string& reason) {
  try {
    ReadRecord(path);
    FAIL() << "no InputError for " << path;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": not a valid xz file: ", 0), 0u) << m;
    EXPECT_NE(m.find(reason), std::string::npos) << m;
    EXPECT_NE(m.find("expected an xz-compressed record"), std::string::npos)
        << m;
  }
}

TEST(RecordReaderErrors, CorruptXz) {
  ExpectNotXz(RecordsPath("corrupt.csv.xz"), "the compressed data are corrupt");
  // A byte flipped in a copy made here (the CRC64 check catches any).
  std::string xz = Compress(ReadBytes(RecordsPath("openfast_sample.out")));
  xz[xz.size() / 2] = static_cast<char>(xz[xz.size() / 2] ^ 0x01);
  ExpectNotXz(WriteRecord(xz, ".out.xz"), "corrupt");
}

TEST(RecordReaderErrors, TruncatedXz) {
  const std::string xz = Compress(ReadBytes(RecordsPath("indexed.csv")));
  ExpectNotXz(WriteRecord(xz.substr(0, xz.size() - 20), ".csv.xz"),
              "the compressed data are truncated");
}

TEST(RecordReaderErrors, PlainTextNamedXz) {
  ExpectNotXz(WriteRecord("time [s]\n0\n", ".csv.xz"),
              "not in the xz format (no xz stream header)");
}

// ---------------------------------------------------------------------------
// Mistakes.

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

// A header of many columns (a logger's export, or a hostile file): each
// name was compared with every one before it, so 100,000 columns took 19 s;
// the names are indexed now, and a duplicate far along still names both
// columns.
TEST(RecordReaderErrors, DuplicateColumnNameInAWideHeader) {
  std::string header = "time [s]";
  for (int k = 0; k < 50000; ++k) header += ", c" + std::to_string(k) + " [m]";
  EXPECT_TRUE(FailsWith(header + ", c7 [m]\n0" + std::string(50001, ',') +
                            "\n",
                        1,
                        {"column 50002 'c7': duplicate column name; got 'c7' "
                         "again, expected each name once (column 9 has it)"}));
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

// OpenFAST mistakes: each message names the file, the line and the column.
const char kFreeText[] =
    "\nPredictions were generated on 14-Mar-2024 using OpenFAST\n\n";

TEST(RecordReaderErrors, OpenFastNoNamesLine) {
  EXPECT_TRUE(FailsWith(std::string(kFreeText) + "t\tx\n(s)\t(m)\n0\t1\n", 1,
                        {"no line of channel names; got 6 lines none of which "
                         "starts with 'Time', expected an OpenFAST text "
                         "output: free-text lines, a line of channel names "
                         "starting with Time"},
                        ".out"));
}

TEST(RecordReaderErrors, OpenFastNoUnitLine) {
  EXPECT_TRUE(FailsWith(std::string(kFreeText) + "Time\tPtfmSurge\n", 5,
                        {"no unit line after the channel names (line 4); got "
                         "the end of the file, expected a line of 2 units in "
                         "parentheses"},
                        ".out"));
  EXPECT_TRUE(FailsWith("Time\tPtfmSurge\n\n(s)\t(m)\n", 2,
                        {"no unit line after the channel names (line 1); got "
                         "a blank line"},
                        ".out"));
}

TEST(RecordReaderErrors, OpenFastUnitWithoutParentheses) {
  EXPECT_TRUE(FailsWith(std::string(kFreeText) +
                            "Time\tPtfmSurge\tFAIRTEN1\n(s)\t(m)\tkN\n0\t1\t2\n",
                        5,
                        {"column 3 'FAIRTEN1': malformed unit cell; got 'kN', "
                         "expected a unit in parentheses such as (m), (kN-m) "
                         "or (-)"},
                        ".out"));
  EXPECT_TRUE(FailsWith("Time\tPtfmSurge\n(s)\t(m\n0\t1\n", 2,
                        {"column 2 'PtfmSurge': malformed unit cell; got '(m'"},
                        ".out"));
}

TEST(RecordReaderErrors, OpenFastUnknownUnit) {
  EXPECT_TRUE(FailsWith("Time\tPtfmSurge\tGenPwr\n(s)\t(m)\t(hp)\n0\t1\t2\n", 2,
                        {"column 3 'GenPwr': unknown unit; got 'hp', expected "
                         "one of m, mm",
                         "kN-m", "rpm"},
                        ".out"));
}

TEST(RecordReaderErrors, OpenFastUnitCount) {
  EXPECT_TRUE(FailsWith("Time\tPtfmSurge\tPtfmHeave\n(s)\t(m)\n0\t1\t2\n", 2,
                        {"wrong number of units; got 2 in '(s)\t(m)', expected "
                         "3 as there are channel names (line 1)"},
                        ".out"));
}

TEST(RecordReaderErrors, OpenFastDuplicateChannel) {
  EXPECT_TRUE(FailsWith("Time\tPtfmSurge\tPtfmSurge\n(s)\t(m)\t(m)\n0\t1\t2\n",
                        2,
                        {"column 3 'PtfmSurge': duplicate column name"},
                        ".out"));
}

TEST(RecordReaderErrors, OpenFastShortRow) {
  EXPECT_TRUE(FailsWith(std::string(kFreeText) +
                            "Time\tPtfmSurge\tPtfmHeave\n(s)\t(m)\t(m)\n"
                            "0.0\t1\t2\n0.1\t1\n",
                        7,
                        {"wrong number of fields; got 2 in '0.1\t1', expected "
                         "3 as in the header (line 5)"},
                        ".out"));
}

TEST(RecordReaderErrors, OpenFastNonNumericCell) {
  EXPECT_TRUE(FailsWith(std::string(kFreeText) +
                            "Time\tPtfmSurge\tTwrBsMyt\n(s)\t(m)\t(kN-m)\n"
                            "0.0\t1\t2\n0.1\t1\t2.0E+0x\n",
                        7,
                        {"column 3 'TwrBsMyt': not a number; got '2.0E+0x', "
                         "expected a finite number [kN-m]"},
                        ".out"));
  // The time column is reported under its new name.
  EXPECT_TRUE(FailsWith("Time\tPtfmSurge\n(s)\t(m)\nNaN\t1\n", 3,
                        {"column 1 'time': not finite; got 'NaN'"}, ".out"));
}

TEST(RecordReaderErrors, OpenFastNoRows) {
  EXPECT_TRUE(FailsWith("Time\tPtfmSurge\n(s)\t(m)\n", 2,
                        {"no data rows after the header; got none, expected "
                         "rows of 2 numbers"},
                        ".out"));
}

}  // namespace
}  // namespace hydrofit
