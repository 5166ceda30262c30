// Tests of the one command-line grammar (src/cli/command_line.h): that
// docs/cli.md shows every command's arguments as the binary defines them,
// that every command takes the common forms (--flag=value, -o, -q, -h),
// and what --set, a repeated option and each kind of usage error do.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::ReadFile;
using testing::RunCli;
using testing::SourcePath;

fs::path Scratch() { return testing::ScratchDir("cli_grammar"); }

// The command names of `hydrofit --help`, in its order.
std::vector<std::string> Commands() {
  const CliResult r = RunCli("--help");
  EXPECT_EQ(r.status, 0);
  std::vector<std::string> names;
  std::istringstream lines(r.output.substr(r.output.find("commands:\n")));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && !line.empty()) {
    // "  name ARGS" (the summary lines are indented further)
    if (line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
  }
  return names;
}

const std::string kCase = SourcePath("data/issc_tlp/regular_current.yaml");

TEST(CliGrammar, TheDocsShowEveryCommandAsDefined) {
  const std::vector<std::string> commands = Commands();
  ASSERT_EQ(commands.size(), 12u);  // batch, simulate ... spectrum
  const std::string doc = ReadFile(SourcePath("docs/cli.md"));
  std::set<std::string> documented;
  const std::regex begin("<!-- generated: hydrofit help --markdown ([a-z]+) -->\n");
  const std::string end = "<!-- end of generated text -->";
  for (std::sregex_iterator it(doc.begin(), doc.end(), begin), last;
       it != last; ++it) {
    const std::string name = (*it)[1];
    EXPECT_TRUE(documented.insert(name).second) << name << " twice";
    const size_t from = it->position() + it->length();
    const size_t to = doc.find(end, from);
    ASSERT_NE(to, std::string::npos) << name << ": block not closed";
    const CliResult r = RunCli("help --markdown " + name);
    EXPECT_EQ(r.status, 0) << r.output;
    // on failure: bash scripts/update_cli_docs.sh rewrites the blocks
    EXPECT_EQ(doc.substr(from, to - from), r.output)
        << "docs/cli.md's block of '" << name
        << "' is not what the binary defines; run scripts/update_cli_docs.sh";
  }
  for (const std::string& c : commands) {
    EXPECT_EQ(documented.count(c), 1u) << c << " has no block in docs/cli.md";
  }
  EXPECT_EQ(documented.size(), commands.size());
}

TEST(CliGrammar, EveryCommandTakesTheCommonForms) {
  for (const std::string& c : Commands()) {
    SCOPED_TRACE(c);
    const CliResult help = RunCli(c + " --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_EQ(help.output.rfind("usage: hydrofit " + c + " ", 0), 0u)
        << help.output;
    for (const char* o : {"-o, --out", "-q, --quiet", "-h, --help"}) {
      EXPECT_NE(help.output.find(o), std::string::npos) << o;
    }
    EXPECT_EQ(RunCli("help " + c).output, help.output);
    EXPECT_EQ(RunCli(c + " -h").output, help.output);
    // -q and -o=, --out=: accepted by every command; what is then missing
    // is the input (a usage error that names it, not an unknown option)
    for (const std::string& args :
         {std::string("-q -o=") + Scratch().string() + "/x",
          std::string("--quiet --out=") + Scratch().string() + "/x"}) {
      const CliResult r = RunCli(c + " " + args);
      EXPECT_EQ(r.status, 1) << r.output;
      EXPECT_EQ(r.output.rfind("hydrofit " + c + ": expected a", 0), 0u)
          << r.output;
      EXPECT_EQ(r.output.find("unknown option"), std::string::npos)
          << r.output;
    }
  }
}

TEST(CliGrammar, VersionAndHelp) {
  for (const char* v : {"--version", "-V"}) {
    const CliResult r = RunCli(v);
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.output, "hydrofit " HYDROFIT_VERSION "\n");
  }
  CliResult r = RunCli("help");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, RunCli("--help").output);
  r = RunCli("help frobnicate");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("hydrofit help: unknown command 'frobnicate'; "
                          "expected one of: simulate, irf, fit, record"),
            std::string::npos)
      << r.output;
  r = RunCli("");
  EXPECT_EQ(r.status, 1);  // the overview, on stderr
  EXPECT_NE(r.output.find("commands:"), std::string::npos);
}

TEST(CliGrammar, UsageErrorsSayWhatIsWrong) {
  const std::string out = (Scratch() / "usage").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"simulate", "hydrofit simulate: expected a case file and --out "
                        "DIR; see 'hydrofit simulate --help'"},
           {"simulate " + kCase, "hydrofit simulate: expected --out DIR; see"},
           {"simulate " + kCase + " --otu " + out,
            "hydrofit simulate: unknown option '--otu' (did you mean "
            "'--out'?); see 'hydrofit simulate --help'"},
           {"simulate " + kCase + " --out", "hydrofit simulate: --out needs "
                                            "a value (DIR); see"},
           // another option is not a value ('--out --help' made a folder
           // named --help)
           {"simulate " + kCase + " --out --help",
            "hydrofit simulate: --out needs a value (DIR); got the option "
            "'--help' instead; see"},
           {"simulate " + kCase + " --out " + out + " --stats-from --quiet",
            "hydrofit simulate: --stats-from needs a value (T|ramp); got the "
            "option '--quiet' instead"},
           {"simulate " + kCase + " other.yaml --out " + out,
            "hydrofit simulate: unexpected argument 'other.yaml' (the case "
            "file is '" + kCase + "')"},
           {"simulate " + kCase + " --out " + out + " --set waves.height",
            "hydrofit simulate: --set: got 'waves.height', expected "
            "KEY.PATH=VALUE"},
           {"record " + kCase + " --out " + out + "/r.csv",
            "hydrofit record: expected --channels A,B,...; see"},
           {"scale " + kCase + " --out " + out + "/s.yaml",
            "hydrofit scale: expected --factor LAMBDA and --to full|model"},
           {"irf x --out " + out + " --dt=abc",
            "hydrofit irf: --dt: got 'abc', expected a number"},
       }) {
    SCOPED_TRACE(c.args);
    const CliResult r = RunCli(c.args);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a usage error wrote " << out;
  }
}

// --set changes the run, is recorded, and a repeated option keeps its last
// value: a 2 s run of the paper's regular wave at another height.
TEST(CliGrammar, SetOverridesTheCaseAndTheLastValueWins) {
  const fs::path out = Scratch() / "set";
  const CliResult r = RunCli(
      "simulate " + kCase + " -o " + out.string() +
      " --set waves.height=4 --set simulation.duration=3 "
      "--set simulation.duration=2 --stats-from 5 --stats-from=1 -q");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"overrides\": [\"waves.height=4\", "
                         "\"simulation.duration=3\", "
                         "\"simulation.duration=2\"]"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("\"statistics_from_s\": 1,"), std::string::npos);
  const std::string resolved = ReadFile(out / "case.resolved.yaml");
  EXPECT_NE(resolved.find("height: 4\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("duration: 2\n"), std::string::npos) << resolved;
  // 2 s at output_step 0.1: 21 rows and the header
  const std::string ts = ReadFile(out / "timeseries.csv");
  EXPECT_EQ(std::count(ts.begin(), ts.end(), '\n'), 22) << ts.substr(0, 200);

  // -o=DIR is -o DIR (it wrote into a folder named '=DIR')
  const fs::path joined = Scratch() / "short_equals";
  const CliResult j = RunCli("simulate " + kCase + " -o=" + joined.string() +
                             " --set simulation.duration=0.5 -q");
  ASSERT_EQ(j.status, 0) << j.output;
  EXPECT_TRUE(fs::exists(joined / "summary.json")) << j.output;

  // a bad override: exit 1, named, nothing written
  const fs::path bad = Scratch() / "set_bad";
  const CliResult e = RunCli("simulate " + kCase + " --out " + bad.string() +
                             " --set waves.height=-4");
  EXPECT_EQ(e.status, 1);
  EXPECT_NE(e.output.find("hydrofit simulate: error: --set waves.height=-4: "
                          "waves.height: "),
            std::string::npos)
      << e.output;
  EXPECT_FALSE(fs::exists(bad / "summary.json"));
}

// A word after an option's value is the positional argument, not a second
// value of the option (it was taken as one: `compare --out DIR FIT.yaml`
// said "expected a fit file", and `FIT --out A B` wrote into B).
TEST(CliGrammar, PositionalAfterAnOptionIsThePositional) {
  const fs::path out = Scratch() / "positional_last";
  const CliResult r =
      RunCli("simulate -q --out " + out.string() +
             " --set simulation.duration=1 " + kCase);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  const CliResult two =
      RunCli("simulate " + kCase + " --out " + out.string() + " extra.yaml");
  EXPECT_EQ(two.status, 1);
  EXPECT_NE(two.output.find("unexpected argument 'extra.yaml'"),
            std::string::npos)
      << two.output;
}

// Two options that set one thing, given together, are refused rather than
// one silently winning by its place in the code.
TEST(CliGrammar, SegmentInSecondsAndSamplesTogetherIsRefused) {
  const CliResult r =
      RunCli("spectrum r.csv --out " + (Scratch() / "sp").string() +
             " --segment-samples 8 --segment 3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("hydrofit spectrum: --segment and --segment-samples "
                          "both given; expected one of them"),
            std::string::npos)
      << r.output;
}

// record writes into a folder it creates, and takes --set like simulate
TEST(CliGrammar, RecordCreatesItsFolder) {
  const fs::path file = Scratch() / "new" / "deeper" / "r.csv";
  const CliResult r =
      RunCli("record " + kCase + " --channels surge,heave --out " +
             file.string() + " --set simulation.duration=1");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string text = ReadFile(file);
  // a comment line, the header, 0 to 1 s by 0.1
  EXPECT_EQ(text.rfind("# synthetic record: hydrofit record ", 0), 0u)
      << text.substr(0, 80);
  EXPECT_NE(text.find("\ntime [s],surge [m],heave [m]\n"), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 13);
}

// record's --channels takes globs as simulate's does: tendon_*_tension is
// every tendon's, in the case's order, and a glob that matches nothing is
// refused with the case's quantities.
TEST(CliGrammar, RecordChannelsTakeGlobs) {
  const fs::path file = Scratch() / "globs.csv";
  const CliResult r =
      RunCli("record " + kCase + " --channels 'heave,tendon_*_tension,hea*' "
             "--out " + file.string() + " --set simulation.duration=0.5");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string text = ReadFile(file);
  // heave once (named, then matched again by hea*), then heave_vel and
  // heave_acc from hea*, after the tendons
  EXPECT_NE(text.find("\ntime [s],heave [m],tendon_t1_tension [N],"),
            std::string::npos)
      << text.substr(0, 300);
  EXPECT_NE(text.find(",tendon_t4_tension [N],heave_vel [m/s],heave_acc "
                      "[m/s^2]\n"),
            std::string::npos)
      << text.substr(0, 400);
  const CliResult none = RunCli("record " + kCase + " --channels 'mooring_*' "
                                "--out " + file.string());
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.output.find("--channels: 'mooring_*' matches no quantity of "
                             "this case; expected a name or a glob"),
            std::string::npos)
      << none.output;
}

}  // namespace
}  // namespace hydrofit
