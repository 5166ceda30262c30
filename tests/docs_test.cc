// The documentation's examples run as written (docs/README.md states the
// convention):
//  - every ```yaml block of docs/*.md whose first line is `# case` is a
//    complete case: it parses (ParseCase) and builds (BuildModel) without
//    error. `# case PATH` also says the block is the file PATH (relative to
//    the repository root): the file must exist, hold exactly the block's
//    lines after the first, and the block is read as that file (so `base:`
//    resolves from PATH's folder). A plain `# case` block is read as if saved
//    in the repository root;
//  - every docs/examples/*.yaml reads and builds;
//  - every line of a ```sh block that starts with `hydrofit ` runs from the
//    repository root, with `hydrofit` replaced by the built CLI, every
//    argument under `out/` mapped into one temporary directory per page
//    (each page is a test of its own; a line may read what an earlier line
//    of its page wrote there), any other `--out DIR` (or `--out=DIR`)
//    redirected into a temporary directory of its own, and exits with
//    status 0;
//  - every ```cpp block whose first line is `// file PATH` (```cmake: `#
//    file PATH`) holds exactly the file PATH's lines after the first;
//  - every relative link of docs/*.md points to an existing file.
// The docs are read when the tests run, not when they are built.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_io.h"
#include "hydrofit/model.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = HYDROFIT_SOURCE_DIR;

struct Block {
  std::string page;  // docs/NAME.md
  int line = 0;      // 1-based line of the opening fence
  std::string lang;  // the fence's info string ("yaml", "sh", ...)
  std::vector<std::string> lines;
  std::vector<int> line_numbers;  // 1-based page line of each entry of lines
};

using testing::ReadFile;

std::vector<fs::path> Pages() {
  std::vector<fs::path> pages;
  for (const auto& e : fs::directory_iterator(kRoot / "docs")) {
    if (e.is_regular_file() && e.path().extension() == ".md") {
      pages.push_back(e.path());
    }
  }
  std::sort(pages.begin(), pages.end());
  return pages;
}

std::string PageName(const fs::path& page) {
  return "docs/" + page.filename().string();
}

// The fenced code blocks of a Markdown page. A fence is ``` (optionally
// indented) with an info string on the opening line; content lines lose the
// opening fence's indentation.
std::vector<Block> FencedBlocks(const fs::path& page) {
  static const std::regex kOpen(R"(^( *)```\s*([A-Za-z0-9_+-]*)\s*$)");
  static const std::regex kClose(R"(^ *```\s*$)");
  std::vector<Block> blocks;
  std::istringstream in(ReadFile(page));
  std::string line;
  int number = 0;
  bool inside = false;
  size_t indent = 0;
  Block current;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    if (!inside) {
      if (std::regex_match(line, m, kOpen)) {
        inside = true;
        indent = m[1].length();
        current = Block();
        current.page = PageName(page);
        current.line = number;
        current.lang = m[2].str();
      }
      continue;
    }
    if (std::regex_match(line, kClose)) {
      inside = false;
      blocks.push_back(current);
      continue;
    }
    size_t strip = 0;
    while (strip < indent && strip < line.size() && line[strip] == ' ') {
      ++strip;
    }
    current.lines.push_back(line.substr(strip));
    current.line_numbers.push_back(number);
  }
  EXPECT_FALSE(inside) << PageName(page) << ":" << current.line
                       << ": a code fence is not closed";
  return blocks;
}

std::vector<Block> AllBlocks() {
  std::vector<Block> all;
  for (const fs::path& page : Pages()) {
    for (Block& b : FencedBlocks(page)) all.push_back(std::move(b));
  }
  return all;
}

std::string Join(const std::vector<std::string>& lines, size_t from) {
  std::string s;
  for (size_t i = from; i < lines.size(); ++i) s += lines[i] + "\n";
  return s;
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("hydrofit_docs_test_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ---------------------------------------------------------------------------

TEST(Docs, PagesHaveExamples) {
  // The extraction finds what the pages are known to hold: guards against a
  // convention silently matching nothing.
  const std::vector<fs::path> pages = Pages();
  ASSERT_FALSE(pages.empty()) << "no docs/*.md found under " << kRoot;
  int cases = 0, commands = 0;
  static const std::regex kCase(R"(^# case(\s+\S+)?\s*$)");
  for (const Block& b : AllBlocks()) {
    if (b.lang == "yaml" && !b.lines.empty() &&
        std::regex_match(b.lines[0], kCase)) {
      ++cases;
    }
    if (b.lang == "sh") {
      for (const std::string& l : b.lines) {
        if (l.rfind("hydrofit ", 0) == 0) ++commands;
      }
    }
  }
  EXPECT_GE(cases, 5);
  EXPECT_GE(commands, 5);
  for (const char* page : {"README.md", "tutorial.md", "case_reference.md",
                           "outputs.md", "cli.md", "conventions.md",
                           "physics.md", "benchmarks.md"}) {
    EXPECT_TRUE(fs::exists(kRoot / "docs" / page)) << "docs/" << page;
  }
}

TEST(Docs, CaseBlocksParseAndBuild) {
  static const std::regex kCase(R"(^# case(?:\s+(\S+))?\s*$)");
  int checked = 0;
  for (const Block& b : AllBlocks()) {
    if (b.lang != "yaml" || b.lines.empty()) continue;
    std::smatch m;
    if (!std::regex_match(b.lines[0], m, kCase)) continue;
    const std::string where = b.page + ":" + std::to_string(b.line);
    SCOPED_TRACE(where);
    std::string source;
    if (m[1].matched) {
      const fs::path file = kRoot / m[1].str();
      source = file.string();
      ASSERT_TRUE(fs::exists(file))
          << where << ": the block says it is " << m[1].str()
          << ", which does not exist";
      EXPECT_EQ(Join(b.lines, 1), ReadFile(file))
          << where << ": the block differs from " << m[1].str()
          << " (the block, without its '# case' line, must equal the file)";
    } else {
      // read as if saved in the repository root
      source = (kRoot / (fs::path(b.page).stem().string() + "_line" +
                         std::to_string(b.line) + ".yaml"))
                   .string();
    }
    try {
      const CaseConfig config = ParseCase(Join(b.lines, 0), source);
      const Model model = BuildModel(config);
      for (const std::string& w : model.warnings) {
        std::printf("%s: warning: %s\n", where.c_str(), w.c_str());
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << where << ": the case does not parse and build: "
                    << e.what();
    }
    ++checked;
  }
  std::printf("checked %d complete cases\n", checked);
  EXPECT_GT(checked, 0);
}

// A ```cpp block whose first line is `// file PATH`, or a ```cmake block
// whose first line is `# file PATH`, is the file PATH (relative to the
// repository root) as the tests build it (docs/api.md: examples/consumer,
// built and run against an installed prefix by InstallConsumer): the file
// must hold exactly the block's lines after the first.
TEST(Docs, ProgramBlocksAreTheTestedFiles) {
  static const std::regex kCpp(R"(^// file\s+(\S+)\s*$)");
  static const std::regex kCmake(R"(^# file\s+(\S+)\s*$)");
  int checked = 0;
  for (const Block& b : AllBlocks()) {
    if (b.lines.empty()) continue;
    std::smatch m;
    const bool cpp = b.lang == "cpp" && std::regex_match(b.lines[0], m, kCpp);
    const bool cmake =
        !cpp && b.lang == "cmake" && std::regex_match(b.lines[0], m, kCmake);
    if (!cpp && !cmake) continue;
    const std::string where = b.page + ":" + std::to_string(b.line);
    const fs::path file = kRoot / m[1].str();
    ASSERT_TRUE(fs::exists(file))
        << where << ": the block says it is " << m[1].str()
        << ", which does not exist";
    EXPECT_EQ(Join(b.lines, 1), ReadFile(file))
        << where << ": the block differs from " << m[1].str()
        << " (the block, without its 'file' line, must equal the file)";
    ++checked;
  }
  EXPECT_GE(checked, 2);  // docs/api.md's program and its CMakeLists.txt
}

TEST(Docs, ExampleCaseFilesReadAndBuild) {
  const fs::path dir = kRoot / "docs" / "examples";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    try {
      BuildModel(ReadCase(e.path().string()));
    } catch (const std::exception& ex) {
      ADD_FAILURE() << e.path() << ": " << ex.what();
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// The commands of one page: each page is a test of its own, so that ctest
// runs pages in parallel; paths under out/ are shared by the page's lines.
int CommandCount(const fs::path& page) {
  int n = 0;
  for (const Block& b : FencedBlocks(page)) {
    if (b.lang != "sh") continue;
    for (const std::string& line : b.lines) {
      if (line.rfind("hydrofit ", 0) == 0) ++n;
    }
  }
  return n;
}

std::vector<std::string> PagesWithCommands() {
  std::vector<std::string> names;
  for (const fs::path& page : Pages()) {
    if (CommandCount(page) > 0) names.push_back(page.filename().string());
  }
  return names;
}

TEST(Docs, SomePagesHaveCommands) { EXPECT_GT(PagesWithCommands().size(), 3u); }

class DocsCommands : public ::testing::TestWithParam<std::string> {};

TEST_P(DocsCommands, RunWithExitStatusZero) {
  static const std::regex kOut(R"(--out(=|\s+)(\S+))");
  static const std::regex kUnderOut(R"((^|[\s=])out/)");
  TempDir tmp;
  int n = 0;
  for (const Block& b : FencedBlocks(kRoot / "docs" / GetParam())) {
    if (b.lang != "sh") continue;
    for (size_t i = 0; i < b.lines.size(); ++i) {
      const std::string& line = b.lines[i];
      if (line.rfind("hydrofit ", 0) != 0) continue;
      const std::string where =
          b.page + ":" + std::to_string(b.line_numbers[i]);
      SCOPED_TRACE(where + ": " + line);
      ++n;
      std::string args = line.substr(std::string("hydrofit").size());
      // out/... -> TMP/out/... everywhere in the line (shared by all lines)
      args = std::regex_replace(args, kUnderOut,
                                "$1" + (tmp.path() / "out").string() + "/");
      std::smatch m;
      if (std::regex_search(args, m, kOut) &&
          m[2].str().rfind(tmp.path().string(), 0) != 0) {
        const fs::path out = tmp.path() / ("out" + std::to_string(n));
        args = m.prefix().str() + "--out " + Quote(out.string()) +
               m.suffix().str();
      }
      const fs::path log = tmp.path() / ("log" + std::to_string(n));
      // the line runs in a subshell, so that a line like
      // `hydrofit ... && echo ok` has all its output in the log
      const std::string cmd = "cd " + Quote(kRoot.string()) + " && (" +
                              Quote(HYDROFIT_CLI) + args + ") > " +
                              Quote(log.string()) + " 2>&1";
      const int status = std::system(cmd.c_str());
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      EXPECT_EQ(code, 0) << where << ": '" << line << "' exited with " << code
                         << "; its output:\n"
                         << ReadFile(log);
    }
  }
  std::printf("ran %d commands\n", n);
  EXPECT_GT(n, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Pages, DocsCommands, ::testing::ValuesIn(PagesWithCommands()),
    [](const ::testing::TestParamInfo<std::string>& info) {
      std::string name = info.param.substr(0, info.param.size() - 3);
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

TEST(Docs, RelativeLinksExist) {
  // [text](target) with a target that is not a URL or an anchor
  static const std::regex kLink(R"(\]\(([^)\s]+)\))");
  for (const fs::path& page : Pages()) {
    const std::string text = ReadFile(page);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kLink);
         it != std::sregex_iterator(); ++it) {
      std::string target = (*it)[1].str();
      if (target.find("://") != std::string::npos || target[0] == '#' ||
          target.rfind("mailto:", 0) == 0) {
        continue;
      }
      const size_t hash = target.find('#');
      if (hash != std::string::npos) target = target.substr(0, hash);
      EXPECT_TRUE(fs::exists(page.parent_path() / target))
          << PageName(page) << ": link to '" << target
          << "', which does not exist";
    }
  }
}

}  // namespace
}  // namespace hydrofit
