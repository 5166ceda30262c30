// Tests of reading fit files (src/io/fit_reader.cc): the values, defaults,
// unit conversions, derived names and resolved paths of full and minimal fit
// files (tests/data/fit/), and the message of every kind of mistake: file,
// line, key path, offending value and expectation.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <system_error>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
double Rad(double deg) { return deg * kPi / 180.0; }

std::string SourcePath(const std::string& relative) {
  return (fs::path(HYDROFIT_SOURCE_DIR) / relative).lexically_normal().string();
}

const std::string kCase = SourcePath("data/issc_tlp/regular_current.yaml");
const std::string kRecord = SourcePath("tests/data/fit/tiny_record.csv");

// Changes the working directory for the life of the object.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& dir) : old_(fs::current_path()) {
    fs::current_path(dir);
  }
  ~WorkingDirectory() { fs::current_path(old_); }

 private:
  fs::path old_;
};


fs::path ScratchDir() { return testing::ScratchDir("fit_reader"); }

// Writes `text` to a file named after the running test; returns its path.
std::string WriteFit(const std::string& text, const std::string& suffix = "") {
  const ::testing::TestInfo* info =
      ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path path = ScratchDir() / (std::string(info->test_suite_name()) +
                                        "." + info->name() + suffix + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

// ---------------------------------------------------------------------------
// Valid files.

TEST(FitReader, FullFileValues) {
  const FitConfig c = ReadFitConfig(SourcePath("tests/data/fit/full.yaml"));
  EXPECT_EQ(c.source_file, SourcePath("tests/data/fit/full.yaml"));
  EXPECT_EQ(c.name, "ISSC TLP, drag and damping");

  ASSERT_EQ(c.records.size(), 3u);
  const FitRecordConfig& r0 = c.records[0];
  EXPECT_EQ(r0.name, "regular");
  EXPECT_EQ(r0.line, 5);
  EXPECT_EQ(r0.case_file, kCase);
  EXPECT_EQ(r0.file, kRecord);
  EXPECT_EQ(r0.time_column, "t");
  ASSERT_TRUE(r0.window_start.has_value());
  EXPECT_EQ(*r0.window_start, 10.0);
  EXPECT_EQ(*r0.window_end, 300.5);
  EXPECT_EQ(r0.residual, ResidualKind::kTimeSeries);
  EXPECT_TRUE(r0.bands.empty());
  EXPECT_TRUE(r0.statistics.empty());
  ASSERT_EQ(r0.channels.size(), 3u);
  EXPECT_EQ(r0.channels[0].column, "surge");
  EXPECT_EQ(r0.channels[0].quantity, "surge");
  EXPECT_EQ(r0.channels[0].weight_rule, FitChannelConfig::WeightRule::kAuto);
  EXPECT_EQ(r0.channels[0].line, 11);
  EXPECT_EQ(r0.channels[1].quantity, "pitch");
  EXPECT_EQ(r0.channels[1].weight_rule, FitChannelConfig::WeightRule::kGiven);
  EXPECT_EQ(r0.channels[1].weight, 2.5);
  EXPECT_EQ(r0.channels[2].column, "tension_1");
  EXPECT_EQ(r0.channels[2].quantity, "tendon_t1_tension");
  EXPECT_EQ(r0.channels[2].weight_rule, FitChannelConfig::WeightRule::kAuto);

  const FitRecordConfig& r1 = c.records[1];
  EXPECT_EQ(r1.file, kRecord);  // ./tiny_record.csv, normalized
  EXPECT_EQ(r1.time_column, "time");
  EXPECT_FALSE(r1.window_start.has_value());
  EXPECT_FALSE(r1.window_end.has_value());
  EXPECT_EQ(r1.residual, ResidualKind::kSpectrum);
  ASSERT_EQ(r1.bands.size(), 2u);
  EXPECT_EQ(r1.bands[0], std::make_pair(0.2, 0.5));
  EXPECT_EQ(r1.bands[1], std::make_pair(0.5, 1.2));
  EXPECT_FALSE(r1.log_spectrum);

  const FitRecordConfig& r2 = c.records[2];
  EXPECT_EQ(r2.residual, ResidualKind::kStatistics);
  EXPECT_EQ(r2.statistics, (std::vector<std::string>{"std", "max"}));
  EXPECT_EQ(r2.channels[0].column, "heave_measured");
  EXPECT_EQ(r2.channels[0].quantity, "heave");

  ASSERT_EQ(c.parameters.size(), 13u);
  const std::vector<FitParameterConfig>& p = c.parameters;
  // drag, columns: both directions, natural lower bound 0, prior.
  EXPECT_EQ(p[0].name, "cd.columns");
  EXPECT_EQ(p[0].kind, "drag");
  EXPECT_EQ(p[0].group, "columns");
  EXPECT_EQ(p[0].direction, -1);
  EXPECT_EQ(p[0].start, 0.6);
  EXPECT_EQ(p[0].lower, 0.0);
  EXPECT_EQ(p[0].upper, 2.0);
  EXPECT_EQ(p[0].prior_mean, 0.7);
  EXPECT_EQ(p[0].prior_std, 0.2);
  EXPECT_FALSE(p[0].scale.has_value());
  EXPECT_TRUE(p[0].records.empty());
  EXPECT_EQ(p[0].line, 34);
  // drag, pontoons, z.
  EXPECT_EQ(p[1].name, "cd.pontoons.z");
  EXPECT_EQ(p[1].direction, 1);
  EXPECT_EQ(p[1].lower, 0.1);
  EXPECT_EQ(p[1].upper, 3.0);
  EXPECT_EQ(p[1].scale, 0.5);
  EXPECT_FALSE(p[1].prior_mean.has_value());
  // added mass, y.
  EXPECT_EQ(p[2].name, "ca.columns.y");
  EXPECT_EQ(p[2].direction, 0);
  EXPECT_EQ(p[2].lower, 0.0);
  EXPECT_FALSE(p[2].upper.has_value());
  // damping entries: DOF names to indices, no default bound.
  EXPECT_EQ(p[3].name, "linear_damping.heave.pitch");
  EXPECT_EQ(p[3].row, 2);
  EXPECT_EQ(p[3].col, 4);
  EXPECT_EQ(p[3].start, -1.0e5);
  EXPECT_FALSE(p[3].lower.has_value());
  EXPECT_FALSE(p[3].upper.has_value());
  EXPECT_EQ(p[4].name, "bq_surge");
  EXPECT_EQ(p[4].kind, "quadratic_damping");
  EXPECT_EQ(p[4].row, 0);
  EXPECT_EQ(p[4].col, 0);
  EXPECT_EQ(p[4].lower, 0.0);
  // current speed for two records.
  EXPECT_EQ(p[5].name, "current_speed");
  EXPECT_EQ(p[5].lower, 0.0);
  EXPECT_EQ(p[5].records, (std::vector<std::string>{"regular", "stats"}));
  // current direction: degrees in the file, radians here.
  EXPECT_EQ(p[6].name, "current_direction");
  EXPECT_EQ(p[6].kind, "current_direction_deg");
  EXPECT_DOUBLE_EQ(p[6].start, Rad(10));
  EXPECT_DOUBLE_EQ(*p[6].lower, Rad(-30));
  EXPECT_DOUBLE_EQ(*p[6].upper, Rad(30));
  EXPECT_DOUBLE_EQ(*p[6].prior_mean, 0.0);
  EXPECT_DOUBLE_EQ(*p[6].prior_std, Rad(5));
  EXPECT_DOUBLE_EQ(*p[6].scale, Rad(15));
  // tau_max.
  EXPECT_EQ(p[7].name, "tau_max");
  EXPECT_EQ(p[7].start, 30.0);
  EXPECT_EQ(p[7].lower, 0.0);
  // added-mass scale of all modes and of heave.
  EXPECT_EQ(p[8].name, "added_mass_scale.all");
  EXPECT_EQ(p[8].row, -1);
  EXPECT_EQ(p[8].lower, 0.0);
  EXPECT_EQ(p[9].name, "added_mass_scale.heave");
  EXPECT_EQ(p[9].row, 2);
  // initial displacement: pitch in degrees -> radians; surge in metres.
  EXPECT_EQ(p[10].name, "initial.pitch");
  EXPECT_EQ(p[10].row, 4);
  EXPECT_DOUBLE_EQ(p[10].start, Rad(0.5));
  EXPECT_DOUBLE_EQ(*p[10].lower, Rad(-2));
  EXPECT_DOUBLE_EQ(*p[10].upper, Rad(2));
  EXPECT_EQ(p[11].name, "initial.surge");
  EXPECT_EQ(p[11].row, 0);
  EXPECT_EQ(p[11].start, 3.0);
  EXPECT_FALSE(p[11].lower.has_value());
  // time shift of one record.
  EXPECT_EQ(p[12].name, "time_shift.decay");
  EXPECT_EQ(p[12].records, (std::vector<std::string>{"decay"}));
  EXPECT_EQ(p[12].lower, -1.0);
  EXPECT_EQ(p[12].upper, 1.0);

  EXPECT_EQ(c.solver.max_iterations, 20);
  EXPECT_TRUE(c.solver.numeric_derivatives);
  EXPECT_EQ(c.solver.loss, "huber");
  EXPECT_EQ(c.solver.loss_scale, 2.0);
}

TEST(FitReader, MinimalFileDefaults) {
  const FitConfig c = ReadFitConfig(SourcePath("tests/data/fit/minimal.yaml"));
  EXPECT_EQ(c.name, "");
  ASSERT_EQ(c.records.size(), 1u);
  const FitRecordConfig& r = c.records[0];
  EXPECT_EQ(r.time_column, "time");
  EXPECT_FALSE(r.window_start.has_value());
  EXPECT_EQ(r.residual, ResidualKind::kTimeSeries);
  EXPECT_TRUE(r.log_spectrum);
  ASSERT_EQ(r.channels.size(), 1u);
  EXPECT_EQ(r.channels[0].quantity, "surge");
  EXPECT_EQ(r.channels[0].weight_rule, FitChannelConfig::WeightRule::kAuto);
  ASSERT_EQ(c.parameters.size(), 1u);
  EXPECT_EQ(c.parameters[0].name, "cd.columns");
  EXPECT_EQ(c.parameters[0].lower, 0.0);
  EXPECT_FALSE(c.parameters[0].upper.has_value());
  const FitSolverConfig defaults;
  EXPECT_EQ(c.solver.max_iterations, defaults.max_iterations);
  EXPECT_EQ(c.solver.numeric_derivatives, defaults.numeric_derivatives);
  EXPECT_EQ(c.solver.loss, defaults.loss);
  EXPECT_EQ(c.solver.loss_scale, defaults.loss_scale);
}

// Paths resolve against the fit file's directory, not the working directory,
// and are stored absolute.
TEST(FitReader, PathsResolvedFromAnotherWorkingDirectory) {
  {
    WorkingDirectory cwd(ScratchDir());
    const FitConfig c = ReadFitConfig(SourcePath("tests/data/fit/full.yaml"));
    EXPECT_EQ(c.records[0].case_file, kCase);
    EXPECT_EQ(c.records[0].file, kRecord);
  }
  {
    // The fit file itself named relative to the working directory.
    WorkingDirectory cwd(SourcePath("tests"));
    const FitConfig c = ReadFitConfig("data/fit/minimal.yaml");
    EXPECT_EQ(c.source_file, "data/fit/minimal.yaml");
    EXPECT_TRUE(fs::path(c.records[0].case_file).is_absolute());
    EXPECT_TRUE(fs::equivalent(c.records[0].case_file, kCase));
    EXPECT_TRUE(fs::equivalent(c.records[0].file, kRecord));
  }
}

TEST(FitReader, TendonTensionPatternAndWeightNumber) {
  const std::string text = "records:\n  - name: run\n    case: " + kCase +
                           "\n    file: " + kRecord +
                           "\n    channels:\n"
                           "      - column: tendon_t12_tension\n"
                           "        weight: 1e-6\n"
                           "parameters:\n  - kind: tau_max\n    start: 20\n";
  const FitConfig c = ReadFitConfig(WriteFit(text));
  EXPECT_EQ(c.records[0].case_file, kCase);  // absolute paths as they are
  EXPECT_EQ(c.records[0].channels[0].quantity, "tendon_t12_tension");
  EXPECT_EQ(c.records[0].channels[0].weight_rule, FitChannelConfig::WeightRule::kGiven);
  EXPECT_EQ(c.records[0].channels[0].weight, 1e-6);
}

TEST(FitReader, ChannelMapScaleOffsetAndLowPass) {
  auto read = [&](const std::string& extra) {
    const std::string text = "records:\n  - name: run\n    case: " + kCase +
                             "\n    file: " + kRecord +
                             "\n    channels:\n"
                             "      - column: surge\n" + extra +
                             "parameters:\n  - kind: tau_max\n    start: 20\n";
    return ReadFitConfig(WriteFit(text)).records[0].channels[0];
  };
  const FitChannelConfig plain = read("");
  EXPECT_EQ(plain.map.scale, 1.0);
  EXPECT_EQ(plain.map.offset, 0.0);
  EXPECT_FALSE(plain.map.offset_calm.has_value());
  EXPECT_FALSE(plain.map.lowpass_hz.has_value());
  const FitChannelConfig a =
      read("        scale: -1\n        offset: 0.02\n        lowpass_hz: 5\n");
  EXPECT_EQ(a.map.scale, -1.0);
  EXPECT_EQ(a.map.offset, 0.02);
  EXPECT_EQ(*a.map.lowpass_hz, 5.0);
  const FitChannelConfig b = read("        offset: {calm: [0, 4.5]}\n");
  ASSERT_TRUE(b.map.offset_calm.has_value());
  EXPECT_EQ(b.map.offset_calm->second, 4.5);
  auto fails = [&](const std::string& extra, const std::string& part) {
    try {
      read(extra);
    } catch (const InputError& e) {
      return std::string(e.what()).find(part) != std::string::npos
                 ? std::string()
                 : std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(fails("        scale: 0\n", "channels[0].scale: zero would compare "
                  "nothing; got 0"), "");
  EXPECT_EQ(fails("        lowpass_hz: -2\n", "channels[0].lowpass_hz"), "");
  EXPECT_EQ(fails("        offset: {calme: [0, 1]}\n", "channels[0].offset"), "");
}

// ---------------------------------------------------------------------------
// Mistakes.

// A small valid fit file, part by part; tests replace one part.
struct FitText {
  std::string head = "name: test\n";
  std::string records =
      "records:\n"
      "  - name: run\n"
      "    case: " +
      kCase +
      "\n"
      "    file: " +
      kRecord +
      "\n"
      "    channels:\n"
      "      - column: surge\n";
  std::string parameters =
      "parameters:\n"
      "  - kind: drag\n"
      "    group: columns\n"
      "    start: 1.0\n";
  std::string solver;

  std::string Text() const { return head + records + parameters + solver; }
};

// A record with `extra` lines (indented by 4) after its paths.
FitText WithRecord(const std::string& extra,
                   const std::string& channels = "      - column: surge\n") {
  FitText f;
  f.records =
      "records:\n"
      "  - name: run\n"
      "    case: " +
      kCase +
      "\n"
      "    file: " +
      kRecord + "\n" + extra + "    channels:\n" + channels;
  return f;
}

FitText WithParameters(const std::string& parameters) {
  FitText f;
  f.parameters = "parameters:\n" + parameters;
  return f;
}

FitText WithSolver(const std::string& solver) {
  FitText f;
  f.solver = "solver:\n" + solver;
  return f;
}

int LineOf(const std::string& text, const std::string& fragment) {
  const size_t pos = text.find(fragment);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "fragment '" << fragment << "' not in the fit file";
    return -1;
  }
  int line = 1;
  for (size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

// Reading `text` (written to a file) throws InputError whose message starts
// with "<file>:<line of line_fragment>: " and contains every part.
::testing::AssertionResult FailsWith(const std::string& text,
                                     const std::string& line_fragment,
                                     std::initializer_list<std::string> parts) {
  const std::string file = WriteFit(text);
  std::string message;
  try {
    ReadFitConfig(file);
    return ::testing::AssertionFailure() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::string prefix =
      file + ":" + std::to_string(LineOf(text, line_fragment)) + ": ";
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

TEST(FitReaderErrors, ValidBaseTextReads) {
  EXPECT_NO_THROW(ReadFitConfig(WriteFit(FitText().Text())));
}

// --- the document

TEST(FitReaderErrors, CannotOpen) {
  const std::string missing = (ScratchDir() / "no_such_fit.yaml").string();
  try {
    ReadFitConfig(missing);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open fit file '" + missing +
                                         "': No such file or directory");
  }
}

TEST(FitReaderErrors, YamlSyntax) {
  FitText f;
  f.head = "name: [unclosed\n";
  EXPECT_TRUE(FailsWith(f.Text(), "records:", {"YAML syntax error"}));
}

TEST(FitReaderErrors, EmptyFile) {
  EXPECT_TRUE(FailsWith("# nothing\n", "# nothing",
                        {"the fit file is empty",
                         "expected a map of fit keys (name, records, "
                         "parameters, solver, design)"}));
}

TEST(FitReaderErrors, SecondDocument) {
  const std::string text = FitText().Text() + "---\nname: other\n";
  EXPECT_TRUE(FailsWith(text, "name: other",
                        {"a second YAML document (after '---'); expected a "
                         "fit file with one document"}));
}

// the yaml-cpp 0.7 loop on a ',' line (fuzz/fit_reader_fuzz.cc found it in
// the flume's fit file with one comment line edited)
TEST(FitReaderErrors, CommaLineDoesNotHangTheReader) {
  EXPECT_TRUE(FailsWith("    name: x\n   ,# (the wavemaker)\n", ",#",
                        {"YAML syntax error: this line cannot be read as a "
                         "key, a value or a list item"}));
}

TEST(FitReaderErrors, TopLevelNotAMap) {
  EXPECT_TRUE(FailsWith("- records\n- parameters\n", "- records",
                        {"wrong type at the top level; got ['records', "
                         "'parameters'], expected a map of fit keys"}));
}

TEST(FitReaderErrors, UnknownTopLevelKey) {
  FitText f;
  f.head = "name: test\nsolvr: {}\n";
  EXPECT_TRUE(
      FailsWith(f.Text(), "solvr",
                {"unknown top-level key 'solvr'; allowed keys: name, records, "
                 "parameters, solver, design; did you mean 'solver'?"}));
}

TEST(FitReaderErrors, DuplicateKey) {
  FitText f;
  f.head = "name: a\nname: b\n";
  EXPECT_TRUE(FailsWith(f.Text(), "name: b",
                        {"duplicate key 'name'", "first given on line 1"}));
}

TEST(FitReaderErrors, NameNotAString) {
  FitText f;
  f.head = "name: [a, b]\n";
  EXPECT_TRUE(FailsWith(
      f.Text(),
      "name:", {"name: wrong type; got ['a', 'b'], expected a fit name"}));
}

TEST(FitReaderErrors, MissingRecords) {
  FitText f;
  f.records = "";
  EXPECT_TRUE(FailsWith(f.Text(), "name: test",
                        {"missing required top-level key 'records'; expected "
                         "a list of records"}));
}

TEST(FitReaderErrors, EmptyRecords) {
  FitText f;
  f.records = "records: []\n";
  EXPECT_TRUE(FailsWith(f.Text(), "records:",
                        {"records: needs at least 1 item; got an empty list, "
                         "expected a list of records"}));
}

TEST(FitReaderErrors, MissingParameters) {
  FitText f;
  f.parameters = "";
  EXPECT_TRUE(FailsWith(f.Text(), "name: test",
                        {"missing required top-level key 'parameters'"}));
}

TEST(FitReaderErrors, ParametersNotAList) {
  FitText f;
  f.parameters = "parameters: drag\n";
  EXPECT_TRUE(FailsWith(f.Text(), "parameters:",
                        {"parameters: wrong type; got 'drag', expected a list "
                         "of parameters"}));
}

// --- records

TEST(FitReaderErrors, RecordNotAMap) {
  FitText f;
  f.records = "records:\n  - run\n";
  EXPECT_TRUE(FailsWith(f.Text(), "- run",
                        {"records[0]: wrong type; got 'run', expected a map "
                         "with keys name, case, file"}));
}

TEST(FitReaderErrors, RecordMissingName) {
  FitText f;
  f.records = "records:\n  - case: " + kCase + "\n    file: " + kRecord +
              "\n    channels:\n      - column: surge\n";
  EXPECT_TRUE(FailsWith(f.Text(), "- case:",
                        {"records[0]: missing required key 'name'; expected a "
                         "record name"}));
}

TEST(FitReaderErrors, RecordUnknownKey) {
  const FitText f = WithRecord("    windw: [0, 10]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "windw",
                        {"records[0]: unknown key 'windw'; allowed keys: name, "
                         "case, file, time_column, window",
                         "did you mean 'window'?"}));
}

TEST(FitReaderErrors, DuplicateRecordName) {
  FitText f = WithRecord("");
  f.records += "  - name: run\n    case: " + kCase + "\n    file: " + kRecord +
               "\n    channels:\n      - column: heave\n";
  const std::string text = f.Text();
  // the second "- name: run" line
  const int second = LineOf(text, "column: surge") + 1;
  const std::string file = WriteFit(text);
  try {
    ReadFitConfig(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ":" + std::to_string(second) +
                  ": records[1].name: duplicate record name; got 'run', "
                  "expected a name not used before (records[0] on line 3 "
                  "has it)");
  }
}

TEST(FitReaderErrors, CaseNotFound) {
  FitText f;
  f.records =
      "records:\n  - name: run\n    case: no_such_case.yaml\n    file: " +
      kRecord + "\n    channels:\n      - column: surge\n";
  const std::string looked_for =
      (ScratchDir() / "no_such_case.yaml").lexically_normal().string();
  EXPECT_TRUE(FailsWith(f.Text(), "case:",
                        {"records[0].case: file not found (looked for " +
                             looked_for + "); got 'no_such_case.yaml'",
                         "expected the path of an existing case file "
                         "(relative to the directory of the fit file"}));
}

TEST(FitReaderErrors, RecordFileIsADirectory) {
  FitText f;
  f.records = "records:\n  - name: run\n    case: " + kCase +
              "\n    file: .\n    channels:\n      - column: surge\n";
  EXPECT_TRUE(FailsWith(f.Text(), "file: .",
                        {"records[0].file: a directory, not a file", "got .,",
                         "expected the path of an existing record file"}));
}

TEST(FitReaderErrors, MissingCase) {
  FitText f;
  f.records = "records:\n  - name: run\n    file: " + kRecord +
              "\n    channels:\n      - column: surge\n";
  EXPECT_TRUE(FailsWith(f.Text(), "- name: run",
                        {"records[0]: missing required key 'case'; expected "
                         "the path of the case file"}));
}

TEST(FitReaderErrors, EmptyTimeColumn) {
  const FitText f = WithRecord("    time_column: ''\n");
  EXPECT_TRUE(
      FailsWith(f.Text(), "time_column",
                {"records[0].time_column: must not be empty; got an "
                 "empty string, expected the name of the time column"}));
}

TEST(FitReaderErrors, WindowShape) {
  const FitText f = WithRecord("    window: [0, 10, 20]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "window",
                        {"records[0].window: wrong type; got [0, 10, 20], "
                         "expected a list of 2 numbers [start, end] with a "
                         "time >= 0 [s]"}));
}

TEST(FitReaderErrors, WindowNegative) {
  const FitText f = WithRecord("    window: [-1, 10]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "window",
                        {"records[0].window[0]: must not be negative; got -1, "
                         "expected a time >= 0 [s]"}));
}

TEST(FitReaderErrors, WindowEndBeforeStart) {
  const FitText f = WithRecord("    window: [20, 10]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "window",
                        {"records[0].window[1]: the end must exceed the start; "
                         "got [20, 10]",
                         "the second > the first"}));
}

TEST(FitReaderErrors, UnknownResidual) {
  const FitText f = WithRecord("    residual: spectra\n");
  EXPECT_TRUE(FailsWith(f.Text(), "residual",
                        {"records[0].residual: unknown residual; got "
                         "'spectra', expected one of time_series, spectrum, "
                         "statistics; did you mean 'spectrum'?"}));
}

TEST(FitReaderErrors, BandsWithTimeSeries) {
  const FitText f = WithRecord("    bands: [[0.1, 0.2]]\n");
  EXPECT_TRUE(FailsWith(
      f.Text(), "bands",
      {"records[0].bands: does not apply to residual time_series (it is a key "
       "of residual spectrum); got [[0.1, 0.2]], expected only the keys of "
       "residual time_series: name, case, file, time_column, window, "
       "residual, channels"}));
}

TEST(FitReaderErrors, StatisticsWithSpectrum) {
  const FitText f = WithRecord(
      "    residual: spectrum\n    bands: [[0.1, 0.2]]\n"
      "    statistics: [mean]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "statistics:",
                        {"records[0].statistics: does not apply to residual "
                         "spectrum (it is a key of residual statistics); got "
                         "['mean']"}));
}

TEST(FitReaderErrors, LogWithStatistics) {
  const FitText f = WithRecord("    residual: statistics\n    log: true\n");
  EXPECT_TRUE(FailsWith(f.Text(), "log:",
                        {"records[0].log: does not apply to residual "
                         "statistics (it is a key of residual spectrum)"}));
}

TEST(FitReaderErrors, SpectrumWithoutBands) {
  const FitText f = WithRecord("    residual: spectrum\n");
  EXPECT_TRUE(FailsWith(f.Text(), "- name: run",
                        {"records[0]: missing required key 'bands'; expected "
                         "a list of frequency bands [w_lo, w_hi] [rad/s]"}));
}

TEST(FitReaderErrors, BandsEmpty) {
  const FitText f = WithRecord("    residual: spectrum\n    bands: []\n");
  EXPECT_TRUE(FailsWith(f.Text(), "bands",
                        {"records[0].bands: needs at least 1 item; got an "
                         "empty list, expected a list of bands"}));
}

TEST(FitReaderErrors, BandNotAPair) {
  const FitText f =
      WithRecord("    residual: spectrum\n    bands: [[0.1, 0.2], 0.3]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "bands",
                        {"records[0].bands[1]: wrong type; got 0.3, expected a "
                         "list of 2 numbers [w_lo, w_hi] with a frequency > 0 "
                         "[rad/s]"}));
}

TEST(FitReaderErrors, BandReversed) {
  const FitText f = WithRecord(
      "    residual: spectrum\n    bands:\n      - [0.1, 0.2]\n"
      "      - [0.8, 0.5]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "[0.8, 0.5]",
                        {"records[0].bands[1][1]: the end must exceed the "
                         "start; got [0.8, 0.5]"}));
}

TEST(FitReaderErrors, BandZeroFrequency) {
  const FitText f =
      WithRecord("    residual: spectrum\n    bands: [[0, 0.2]]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "bands",
                        {"records[0].bands[0][0]: must be positive; got 0, "
                         "expected a frequency > 0 [rad/s]"}));
}

TEST(FitReaderErrors, LogNotABool) {
  const FitText f = WithRecord(
      "    residual: spectrum\n    bands: [[0.1, 0.2]]\n    log: 'true'\n");
  EXPECT_TRUE(FailsWith(f.Text(), "log:",
                        {"records[0].log: wrong type; got 'true', expected "
                         "true or false (unquoted)"}));
}

TEST(FitReaderErrors, UnknownStatistic) {
  const FitText f =
      WithRecord("    residual: statistics\n    statistics: [mean, stdev]\n");
  EXPECT_TRUE(
      FailsWith(f.Text(), "statistics: [",
                {"records[0].statistics[1]: unknown statistic; got "
                 "'stdev', expected one of mean, std, min, max; did you "
                 "mean 'std'?"}));
}

TEST(FitReaderErrors, DuplicateStatistic) {
  const FitText f = WithRecord(
      "    residual: statistics\n    statistics: [max, mean, max]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "statistics: [",
                        {"records[0].statistics[2]: duplicate statistic; got "
                         "'max', expected each statistic once "
                         "(records[0].statistics[0] has it)"}));
}

TEST(FitReaderErrors, EmptyStatistics) {
  const FitText f =
      WithRecord("    residual: statistics\n    statistics: []\n");
  EXPECT_TRUE(FailsWith(f.Text(), "statistics: [",
                        {"records[0].statistics: needs at least 1 item"}));
}

TEST(FitReaderErrors, MissingChannels) {
  FitText f;
  f.records = "records:\n  - name: run\n    case: " + kCase +
              "\n    file: " + kRecord + "\n";
  EXPECT_TRUE(FailsWith(f.Text(), "- name: run",
                        {"records[0]: missing required key 'channels'; "
                         "expected a list of channels {column, quantity, "
                         "weight}"}));
}

TEST(FitReaderErrors, EmptyChannels) {
  FitText f;
  f.records = "records:\n  - name: run\n    case: " + kCase +
              "\n    file: " + kRecord + "\n    channels: []\n";
  EXPECT_TRUE(FailsWith(f.Text(), "channels:",
                        {"records[0].channels: needs at least 1 item; got an "
                         "empty list"}));
}

TEST(FitReaderErrors, ChannelMissingColumn) {
  const FitText f = WithRecord("", "      - quantity: surge\n");
  EXPECT_TRUE(FailsWith(f.Text(), "- quantity",
                        {"records[0].channels[0]: missing required key "
                         "'column'; expected the name of a column"}));
}

TEST(FitReaderErrors, ChannelUnknownKey) {
  const FitText f =
      WithRecord("", "      - column: surge\n        wieght: 2\n");
  EXPECT_TRUE(FailsWith(f.Text(), "wieght",
                        {"records[0].channels[0]: unknown key 'wieght'; "
                         "allowed keys: column, quantity, weight, noise, scale, offset, "
                         "lowpass_hz, position, axis, gravity; did you mean "
                         "'weight'?"}));
}

TEST(FitReaderErrors, UnknownQuantity) {
  const FitText f =
      WithRecord("", "      - column: x\n        quantity: heav\n");
  EXPECT_TRUE(FailsWith(f.Text(), "quantity:",
                        {"records[0].channels[0].quantity: unknown quantity; "
                         "got 'heav', expected a model quantity: surge, sway, "
                         "heave, roll, pitch, yaw, surge_vel, sway_vel, "
                         "heave_vel, surge_acc, sway_acc, heave_acc, "
                         "accelerometer, tendon_<name>_tension, or a load "
                         "KIND_fx ... KIND_mz; did you mean 'heave'?"}));
  // an accelerometer: its position, axis and gravity, only for it
  {
    const FitConfig a = ReadFitConfig(WriteFit(
        WithRecord("", "      - column: x\n        quantity: accelerometer\n"
                       "        position: [0, 0.13, -0.09]\n"
                       "        axis: [0, 0, -2]\n        gravity: false\n")
            .Text()));
    const FitChannelConfig& ch = a.records[0].channels[0];
    ASSERT_TRUE(ch.position.has_value());
    EXPECT_EQ((*ch.position)(1), 0.13);
    EXPECT_EQ(ch.axis, Eigen::Vector3d(0, 0, -1));  // normalised
    EXPECT_FALSE(ch.gravity);
  }
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: x\n        quantity: accelerometer\n").Text(),
      "- column: x",
      {"records[0].channels[0]: missing required key 'position'"}));
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: x\n        quantity: accelerometer\n"
                     "        position: [0, 0, 0]\n        axis: [0, 0, 0]\n")
          .Text(),
      "axis: [0, 0, 0]",
      {"records[0].channels[0].axis: a zero vector has no direction"}));
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: x\n        quantity: heave\n"
                     "        position: [0, 0, 0]\n").Text(),
      "position: [0, 0, 0]",
      {"records[0].channels[0].position: applies only to quantity "
       "accelerometer"}));
  // a load column: the kind and the component must both exist
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: x\n        quantity: drag_fw\n").Text(),
      "quantity:", {"unknown quantity; got 'drag_fw'"}));
  EXPECT_NO_THROW(ReadFitConfig(WriteFit(
      WithRecord("", "      - column: x\n        quantity: restraint_fx\n")
          .Text())));
}

TEST(FitReaderErrors, TendonTensionWithoutName) {
  const FitText f =
      WithRecord("", "      - column: x\n        quantity: tendon_tension\n");
  EXPECT_TRUE(FailsWith(f.Text(), "quantity:",
                        {"records[0].channels[0].quantity: unknown quantity; "
                         "got 'tendon_tension'",
                         "tendon_<name>_tension"}));
}

TEST(FitReaderErrors, ColumnNotAQuantityWithoutQuantity) {
  const FitText f = WithRecord("", "      - column: heave_measured\n");
  EXPECT_TRUE(FailsWith(f.Text(), "column: heave_measured",
                        {"records[0].channels[0].column: not the name of a "
                         "model quantity, and no quantity key names one; got "
                         "'heave_measured', expected a quantity: key"}));
}

TEST(FitReaderErrors, WeightNotPositive) {
  const FitText f =
      WithRecord("", "      - column: surge\n        weight: 0\n");
  EXPECT_TRUE(FailsWith(f.Text(), "weight",
                        {"records[0].channels[0].weight: must be positive; got "
                         "0, expected a weight > 0 [1/SI unit of the "
                         "quantity]"}));
}

TEST(FitReaderErrors, WeightMisspeltAuto) {
  const FitText f =
      WithRecord("", "      - column: surge\n        weight: aut\n");
  EXPECT_TRUE(FailsWith(f.Text(), "weight",
                        {"records[0].channels[0].weight: wrong type; got "
                         "'aut', expected a weight > 0",
                         ", auto (1/the channel's noise std", "or signal",
                         "did you mean 'auto'?"}));
}

TEST(FitReader, WeightSignalAndNoiseKeys) {
  const FitText f = WithRecord(
      "",
      "      - column: surge\n        weight: signal\n"
      "      - column: heave\n        noise: {std: 0.002}\n"
      "      - column: pitch\n        noise: {calm: [0, 5]}\n"
      "      - column: sway\n        noise: {highpass_hz: 0.8}\n");
  const FitConfig c = ReadFitConfig(WriteFit(f.Text()));
  const std::vector<FitChannelConfig>& ch = c.records[0].channels;
  ASSERT_EQ(ch.size(), 4u);
  using Rule = FitChannelConfig::WeightRule;
  EXPECT_EQ(ch[0].weight_rule, Rule::kSignal);
  EXPECT_EQ(ch[1].weight_rule, Rule::kNoise);
  EXPECT_EQ(*ch[1].noise_std, 0.002);
  EXPECT_EQ(ch[2].weight_rule, Rule::kNoise);
  EXPECT_EQ(ch[2].noise_calm->second, 5.0);
  EXPECT_EQ(*ch[3].noise_highpass_hz, 0.8);
}

TEST(FitReaderErrors, NoiseKeyMistakes) {
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: surge\n        weight: 2\n"
                     "        noise: {std: 0.1}\n").Text(),
      "noise", {"records[0].channels[0].noise: both weight and noise given",
                "expected one of them"}));
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: surge\n        noise: 0.1\n").Text(),
      "noise", {"records[0].channels[0].noise: wrong type; got 0.1, expected "
                "{std: V}, {calm: [t0, t1]} or {highpass_hz: f}"}));
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: surge\n"
                     "        noise: {std: 0.1, highpass_hz: 2}\n").Text(),
      "noise", {"records[0].channels[0].noise:", "expected exactly one of "
                "std, calm, highpass_hz"}));
  EXPECT_TRUE(FailsWith(
      WithRecord("", "      - column: surge\n        noise: {std: -1}\n").Text(),
      "std", {"records[0].channels[0].noise.std: must be positive"}));
}

TEST(FitReaderErrors, DuplicateChannelColumn) {
  const FitText f = WithRecord(
      "",
      "      - column: surge\n      - column: heave\n      - column: surge\n"
      "        weight: 2\n");
  const std::string text = f.Text();
  const int line = LineOf(text, "column: heave") + 1;
  const std::string file = WriteFit(text);
  try {
    ReadFitConfig(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find(file + ":" + std::to_string(line) +
                           ": records[0].channels[2].column: duplicate column; "
                           "got 'surge', expected each column once per record "
                           "(records[0].channels[0] on line " +
                           std::to_string(line - 2) + " has it"),
              0u)
        << message;
  }
}

// --- parameters

TEST(FitReaderErrors, ParameterMissingKind) {
  const FitText f = WithParameters("  - group: columns\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "- group",
                        {"parameters[0]: missing required key 'kind'; "
                         "expected one of drag, added_mass, linear_damping"}));
}

TEST(FitReaderErrors, UnknownKind) {
  const FitText f = WithParameters("  - kind: darg\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "kind:",
                        {"parameters[0].kind: unknown parameter kind; got "
                         "'darg', expected one of drag, added_mass",
                         "time_shift; did you mean 'drag'?"}));
}

TEST(FitReaderErrors, ParameterUnknownKey) {
  const FitText f =
      WithParameters("  - kind: drag\n    group: columns\n    strat: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "strat",
                        {"parameters[0]: unknown key 'strat'; allowed keys: "
                         "kind, name, start, lower, upper, prior, scale, "
                         "records, group, direction, dofs, dof; did you mean "
                         "'start'?"}));
}

TEST(FitReaderErrors, KeyOfAnotherKind) {
  const FitText f = WithParameters(
      "  - kind: drag\n    group: columns\n    dofs: [heave, heave]\n"
      "    start: 1\n");
  EXPECT_TRUE(FailsWith(
      f.Text(), "dofs",
      {"parameters[0].dofs: does not apply to kind drag (it is a key of kind "
       "linear_damping or quadratic_damping); got ['heave', 'heave'], expected "
       "only the keys of kind drag: kind, name, start, lower, upper, prior, "
       "scale, records, group, direction"}));
}

TEST(FitReaderErrors, GroupWithCurrentSpeed) {
  const FitText f = WithParameters(
      "  - kind: current_speed\n    group: columns\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "group",
                        {"parameters[0].group: does not apply to kind "
                         "current_speed (it is a key of kind drag or "
                         "added_mass); got 'columns'"}));
}

TEST(FitReaderErrors, DragMissingGroup) {
  const FitText f = WithParameters("  - kind: drag\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "kind: drag",
                        {"parameters[0]: missing required key 'group'; "
                         "expected the member group"}));
}

TEST(FitReaderErrors, UnknownDirection) {
  const FitText f = WithParameters(
      "  - kind: added_mass\n    group: pontoons\n    direction: x\n"
      "    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "direction",
                        {"parameters[0].direction: unknown direction; got "
                         "'x', expected one of both, y, z"}));
}

TEST(FitReaderErrors, DampingMissingDofs) {
  const FitText f = WithParameters("  - kind: linear_damping\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "kind:",
                        {"parameters[0]: missing required key 'dofs'; expected "
                         "[row, col] of the damping matrix"}));
}

TEST(FitReaderErrors, DampingDofsShape) {
  const FitText f = WithParameters(
      "  - kind: quadratic_damping\n    dofs: heave\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "dofs",
                        {"parameters[0].dofs: wrong type; got 'heave', "
                         "expected [row, col], two of surge, sway, heave, "
                         "roll, pitch, yaw"}));
}

TEST(FitReaderErrors, DampingUnknownDof) {
  const FitText f = WithParameters(
      "  - kind: linear_damping\n    dofs: [heave, 2]\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "dofs",
                        {"parameters[0].dofs[1]: unknown degree of freedom; "
                         "got 2, expected one of surge, sway, heave, roll, "
                         "pitch, yaw"}));
}

TEST(FitReaderErrors, InitialDisplacementMissingDof) {
  const FitText f =
      WithParameters("  - kind: initial_displacement\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "kind:",
                        {"parameters[0]: missing required key 'dof'; expected "
                         "a degree of freedom (surge, sway, heave, roll, "
                         "pitch, yaw)"}));
}

TEST(FitReaderErrors, InitialDisplacementAllNotAllowed) {
  const FitText f = WithParameters(
      "  - kind: initial_displacement\n    dof: all\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "dof:",
                        {"parameters[0].dof: unknown degree of freedom; got "
                         "'all', expected one of surge, sway, heave, roll, "
                         "pitch, yaw"}));
}

TEST(FitReaderErrors, AddedMassScaleUnknownDof) {
  const FitText f = WithParameters(
      "  - kind: added_mass_scale\n    dof: rol\n    start: 1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "dof:",
                        {"parameters[0].dof: unknown degree of freedom; got "
                         "'rol', expected one of surge, sway, heave, roll, "
                         "pitch, yaw, all; did you mean 'roll'?"}));
}

TEST(FitReaderErrors, MissingStart) {
  const FitText f = WithParameters("  - kind: tau_max\n    upper: 60\n");
  EXPECT_TRUE(FailsWith(f.Text(), "kind:",
                        {"parameters[0]: missing required key 'start'; "
                         "expected a start value [s]"}));
}

TEST(FitReaderErrors, StartNotANumber) {
  const FitText f =
      WithParameters("  - kind: current_speed\n    start: fast\n");
  EXPECT_TRUE(FailsWith(f.Text(), "start",
                        {"parameters[0].start: not a number; got 'fast', "
                         "expected a number (a start value [m/s])"}));
}

TEST(FitReaderErrors, StartNotFinite) {
  const FitText f = WithParameters(
      "  - kind: time_shift\n    records: [run]\n"
      "    start: .nan\n");
  EXPECT_TRUE(FailsWith(f.Text(), "start",
                        {"parameters[0].start: must be a finite number; got "
                         ".nan, expected a start value [s]"}));
}

TEST(FitReaderErrors, LowerNotBelowUpper) {
  const FitText f = WithParameters(
      "  - kind: current_direction_deg\n    start: 0\n    lower: 10\n"
      "    upper: -10\n");
  EXPECT_TRUE(FailsWith(f.Text(), "upper",
                        {"parameters[0].upper: must exceed the lower bound; "
                         "got -10, expected upper > lower = 10 [deg]"}));
}

TEST(FitReaderErrors, StartOutsideBounds) {
  const FitText f = WithParameters(
      "  - kind: initial_displacement\n    dof: roll\n    start: 5\n"
      "    lower: -2\n    upper: 2\n");
  EXPECT_TRUE(FailsWith(f.Text(), "start",
                        {"parameters[0].start: outside the bounds; got 5, "
                         "expected -2 <= start <= 2 [deg]"}));
}

TEST(FitReaderErrors, StartBelowNaturalBound) {
  const FitText f =
      WithParameters("  - kind: drag\n    group: columns\n    start: -0.5\n");
  EXPECT_TRUE(FailsWith(f.Text(), "start",
                        {"parameters[0].start: outside the bounds; got -0.5, "
                         "expected 0 <= start [-] (lower defaults to 0 for "
                         "kind drag; give lower: to allow negative values)"}));
}

TEST(FitReaderErrors, UpperBelowNaturalBound) {
  const FitText f = WithParameters(
      "  - kind: added_mass_scale\n    start: 0\n    upper: -1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "upper",
                        {"parameters[0].upper: must exceed the lower bound; "
                         "got -1, expected upper > lower = 0 [-] (lower "
                         "defaults to 0 for kind added_mass_scale"}));
}

TEST(FitReaderErrors, PriorStdNotPositive) {
  const FitText f = WithParameters(
      "  - kind: drag\n    group: columns\n    start: 1\n"
      "    prior: {mean: 1, std: 0}\n");
  EXPECT_TRUE(FailsWith(f.Text(), "prior",
                        {"parameters[0].prior.std: must be positive; got 0, "
                         "expected a prior standard deviation > 0 [-]"}));
}

TEST(FitReaderErrors, PriorMissingMean) {
  const FitText f = WithParameters(
      "  - kind: drag\n    group: columns\n    start: 1\n"
      "    prior: {std: 0.1}\n");
  EXPECT_TRUE(FailsWith(f.Text(), "prior",
                        {"parameters[0].prior: missing required key 'mean'; "
                         "expected the prior mean [-]"}));
}

TEST(FitReaderErrors, PriorUnknownKey) {
  const FitText f = WithParameters(
      "  - kind: drag\n    group: columns\n    start: 1\n"
      "    prior:\n      mean: 1\n      sigma: 0.1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "sigma",
                        {"parameters[0].prior: unknown key 'sigma'; allowed "
                         "keys: mean, std"}));
}

TEST(FitReaderErrors, PriorNotAMap) {
  const FitText f = WithParameters(
      "  - kind: drag\n    group: columns\n    start: 1\n    prior: [1, "
      "0.1]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "prior",
                        {"parameters[0].prior: wrong type; got [1, 0.1], "
                         "expected a map with keys mean, std"}));
}

TEST(FitReaderErrors, ScaleNotPositive) {
  const FitText f =
      WithParameters("  - kind: current_speed\n    start: 1\n    scale: -1\n");
  EXPECT_TRUE(FailsWith(f.Text(), "scale",
                        {"parameters[0].scale: must be positive; got -1, "
                         "expected a typical magnitude > 0 [m/s]"}));
}

TEST(FitReaderErrors, UnknownRecordName) {
  const FitText f = WithParameters(
      "  - kind: current_speed\n    start: 1\n    records: [rn]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "records: [rn]",
                        {"parameters[0].records[0]: unknown record; got 'rn', "
                         "expected one of run; did you mean 'run'?"}));
}

TEST(FitReaderErrors, DuplicateRecordInParameter) {
  const FitText f = WithParameters(
      "  - kind: current_speed\n    start: 1\n    records: [run, run]\n");
  EXPECT_TRUE(FailsWith(f.Text(), "records: [run",
                        {"parameters[0].records[1]: duplicate record; got "
                         "'run', expected each record once"}));
}

TEST(FitReaderErrors, EmptyRecordList) {
  const FitText f = WithParameters(
      "  - kind: current_speed\n    start: 1\n    records: []\n");
  EXPECT_TRUE(FailsWith(f.Text(), "records: []",
                        {"parameters[0].records: needs at least 1 item; got "
                         "an empty list, expected a list of record names "
                         "(run)"}));
}

TEST(FitReaderErrors, TimeShiftWithoutRecords) {
  const FitText f = WithParameters("  - kind: time_shift\n    start: 0\n");
  EXPECT_TRUE(FailsWith(f.Text(), "kind: time_shift",
                        {"parameters[0]: missing required key 'records'; "
                         "expected a list of the one record"}));
}

TEST(FitReaderErrors, TimeShiftOfTwoRecords) {
  FitText f = WithParameters(
      "  - kind: time_shift\n    start: 0\n    records: [run, run2]\n");
  f.records += "  - name: run2\n    case: " + kCase + "\n    file: " + kRecord +
               "\n    channels:\n      - column: heave\n";
  EXPECT_TRUE(FailsWith(f.Text(), "records: [run, run2]",
                        {"parameters[0].records: a time shift applies to "
                         "exactly one record; got ['run', 'run2'], expected a "
                         "list of one record name"}));
}

TEST(FitReaderErrors, DuplicateParameterName) {
  const FitText f = WithParameters(
      "  - kind: tau_max\n    name: a\n    start: 20\n"
      "  - kind: current_speed\n    name: a\n    start: 1\n");
  const std::string text = f.Text();
  const int line = LineOf(text, "kind: current_speed") + 1;
  const std::string file = WriteFit(text);
  try {
    ReadFitConfig(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ":" + std::to_string(line) +
                  ": parameters[1].name: duplicate parameter name; got 'a', "
                  "expected a name not used before (parameters[0] on line " +
                  std::to_string(line - 4) + " has it)");
  }
}

TEST(FitReaderErrors, DuplicateDerivedName) {
  const FitText f = WithParameters(
      "  - kind: drag\n    group: columns\n    start: 1\n"
      "  - kind: drag\n    group: columns\n    start: 2\n");
  const std::string text = f.Text();
  const int line = LineOf(text, "start: 1") + 1;
  const std::string file = WriteFit(text);
  try {
    ReadFitConfig(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ":" + std::to_string(line) +
                  ": parameters[1]: duplicate parameter name; got "
                  "'cd.columns' (derived from its kind), expected a name not "
                  "used before (parameters[0] on line " +
                  std::to_string(line - 3) +
                  " has it; give a name: to tell them apart)");
  }
}

TEST(FitReaderErrors, EmptyParameterName) {
  const FitText f =
      WithParameters("  - kind: tau_max\n    name: ''\n    start: 20\n");
  EXPECT_TRUE(FailsWith(f.Text(), "name: ''",
                        {"parameters[0].name: must not be empty; got an empty "
                         "string, expected a parameter name"}));
}

TEST(FitReaderErrors, EmptyValue) {
  const FitText f = WithParameters("  - kind: tau_max\n    start:\n");
  EXPECT_TRUE(FailsWith(f.Text(), "start:",
                        {"parameters[0].start: wrong type; got an empty "
                         "value, expected a number (a start value [s])"}));
}

// --- solver

TEST(FitReaderErrors, SolverNotAMap) {
  FitText f;
  f.solver = "solver: fast\n";
  EXPECT_TRUE(FailsWith(f.Text(), "solver:",
                        {"solver: wrong type; got 'fast', expected a map with "
                         "keys max_iterations, derivatives, loss, "
                         "loss_scale"}));
}

TEST(FitReaderErrors, SolverUnknownKey) {
  const FitText f = WithSolver("  iterations: 10\n");
  EXPECT_TRUE(FailsWith(f.Text(), "iterations",
                        {"solver: unknown key 'iterations'; allowed keys: "
                         "max_iterations, derivatives, loss, loss_scale"}));
}

TEST(FitReaderErrors, MaxIterationsZero) {
  const FitText f = WithSolver("  max_iterations: 0\n");
  EXPECT_TRUE(FailsWith(f.Text(), "max_iterations",
                        {"solver.max_iterations: too small; got 0, expected a "
                         "number of iterations, an integer >= 1"}));
}

TEST(FitReaderErrors, MaxIterationsNotInteger) {
  const FitText f = WithSolver("  max_iterations: 2.5\n");
  EXPECT_TRUE(FailsWith(f.Text(), "max_iterations",
                        {"solver.max_iterations: must be an integer; got 2.5, "
                         "expected a number of iterations, an integer >= 1"}));
}

TEST(FitReaderErrors, MaxIterationsTooLarge) {
  const FitText f = WithSolver("  max_iterations: 1e12\n");
  EXPECT_TRUE(FailsWith(f.Text(), "max_iterations",
                        {"solver.max_iterations: too large; got 1e12"}));
}

TEST(FitReaderErrors, UnknownDerivatives) {
  const FitText f = WithSolver("  derivatives: auto\n");
  EXPECT_TRUE(FailsWith(f.Text(), "derivatives",
                        {"solver.derivatives: unknown derivatives; got 'auto', "
                         "expected one of automatic, numeric; did you mean "
                         "'automatic'?"}));
}

TEST(FitReaderErrors, UnknownLoss) {
  const FitText f = WithSolver("  loss: hubber\n");
  EXPECT_TRUE(FailsWith(f.Text(), "loss:",
                        {"solver.loss: unknown loss; got 'hubber', expected "
                         "one of none, huber, cauchy; did you mean 'huber'?"}));
}

TEST(FitReader, SolverTolerancesTrustRegionAndStarts) {
  const FitText f = WithSolver(
      "  function_tolerance: 1e-6\n  gradient_tolerance: 1e-12\n"
      "  parameter_tolerance: 1e-7\n  trust_region: dogleg\n"
      "  initial_trust_region_radius: 10\n  starts: 8\n  start_seed: 3\n");
  const FitConfig c = ReadFitConfig(WriteFit(f.Text()));
  EXPECT_EQ(c.solver.function_tolerance, 1e-6);
  EXPECT_EQ(c.solver.gradient_tolerance, 1e-12);
  EXPECT_EQ(c.solver.parameter_tolerance, 1e-7);
  EXPECT_TRUE(c.solver.dogleg);
  EXPECT_EQ(c.solver.initial_trust_region_radius, 10.0);
  EXPECT_EQ(c.solver.starts, 8);
  EXPECT_EQ(c.solver.start_seed, 3);
  const FitSolverConfig defaults;
  const FitConfig d = ReadFitConfig(WriteFit(WithSolver("  loss: none\n").Text()));
  EXPECT_FALSE(d.solver.dogleg);
  EXPECT_EQ(d.solver.starts, 1);
  EXPECT_EQ(d.solver.function_tolerance, defaults.function_tolerance);
}

TEST(FitReaderErrors, SolverOptionMistakes) {
  EXPECT_TRUE(FailsWith(
      WithSolver("  trust_region: lm\n").Text(), "trust_region",
      {"solver.trust_region: unknown trust_region; got 'lm', expected one of "
       "levenberg_marquardt, dogleg"}));
  EXPECT_TRUE(FailsWith(
      WithSolver("  starts: 0\n").Text(), "starts",
      {"solver.starts: too small; got 0, expected a number of starts, an "
       "integer >= 1"}));
  EXPECT_TRUE(FailsWith(WithSolver("  starts: 5000\n").Text(), "starts",
                        {"solver.starts: too large; got 5000"}));
  EXPECT_TRUE(FailsWith(WithSolver("  function_tolerance: 0\n").Text(),
                        "function_tolerance",
                        {"solver.function_tolerance: must be positive"}));
}

TEST(FitReaderErrors, LossScaleWithoutLoss) {
  const FitText f = WithSolver("  loss_scale: 2\n");
  EXPECT_TRUE(FailsWith(f.Text(), "loss_scale",
                        {"solver.loss_scale: applies only to loss huber or "
                         "cauchy; got 2, expected no loss_scale with loss "
                         "none"}));
}

TEST(FitReaderErrors, LossScaleNotPositive) {
  const FitText f = WithSolver("  loss: cauchy\n  loss_scale: 0\n");
  EXPECT_TRUE(FailsWith(f.Text(), "loss_scale",
                        {"solver.loss_scale: must be positive; got 0, expected "
                         "a loss scale (in weighted residual units) > 0"}));
}

}  // namespace
}  // namespace hydrofit
