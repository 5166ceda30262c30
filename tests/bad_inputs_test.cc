// The catalogue of bad inputs (issue 17): every row of
// tests/data/bad_inputs/catalogue.tsv is a command line run on a copy of
// that folder, with the exit status and a part of the message it must give;
// docs/errors.md lists the same rows, and this test keeps them equal.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string name, args, message, what;
  int status = 0;
};

std::vector<BadInput> Catalogue() {
  std::ifstream in(testing::SourcePath("tests/data/bad_inputs/catalogue.tsv"));
  std::vector<BadInput> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) cells.push_back(cell);
    if (cells.size() != 5) {
      ADD_FAILURE() << "catalogue line with " << cells.size()
                    << " cells, expected 5: " << line;
      continue;
    }
    rows.push_back({cells[0], cells[1], cells[3], cells[4], std::stoi(cells[2])});
  }
  return rows;
}

// The issue asks for at least 60 cases across all commands and file types.
TEST(BadInputs, TheCatalogueCoversEveryKindOfInput) {
  const std::vector<BadInput> rows = Catalogue();
  EXPECT_GE(rows.size(), 60u);
  int kinds[5] = {0, 0, 0, 0, 0};
  for (const BadInput& r : rows) {
    const std::string prefix = r.name.substr(0, r.name.find('_'));
    kinds[0] += prefix == "case";
    kinds[1] += prefix == "cli";
    kinds[2] += prefix == "record";
    kinds[3] += prefix == "fit";
    kinds[4] += prefix == "wamit" || prefix == "irf";
  }
  for (int k : kinds) EXPECT_GT(k, 0);
}

// docs/errors.md has every row with its message, as the catalogue has it
// (the page's cells escape '|').
TEST(BadInputs, TheDocsListEveryRow) {
  const std::string doc =
      testing::ReadFile(testing::SourcePath("docs/errors.md"));
  for (const BadInput& r : Catalogue()) {
    std::string message = r.message;
    for (size_t p = 0; (p = message.find('|', p)) != std::string::npos; p += 2) {
      message.replace(p, 1, "\\|");
    }
    EXPECT_NE(doc.find("(`" + r.name + "`)"), std::string::npos) << r.name;
    EXPECT_NE(doc.find("`" + message + "`"), std::string::npos)
        << r.name << ": " << r.message;
  }
}

// Each command line, run in a fresh copy of the folder (so that a case that
// should fail but writes does not touch the source tree), exits with its
// status and says its message; nothing is written under OUT but the
// (empty) directory a command may have made before finding the mistake.
TEST(BadInputs, EachGivesItsStatusAndMessage) {
  const fs::path work = fs::temp_directory_path() / ("hydrofit_bad_inputs_" + std::to_string(::getpid()));
  for (const BadInput& r : Catalogue()) {
    fs::remove_all(work);
    fs::create_directories(work);
    fs::copy(testing::SourcePath("tests/data/bad_inputs"), work / "d",
             fs::copy_options::recursive);
    std::string args = r.args;
    const std::string out = (work / "out").string();
    for (size_t p; (p = args.find("OUT")) != std::string::npos;) {
      args.replace(p, 3, out);
    }
    for (size_t p; (p = args.find("{src}")) != std::string::npos;) {
      args.replace(p, 5, std::string(HYDROFIT_SOURCE_DIR));
    }
    const testing::CliResult res =
        testing::RunCli(args, "cd '" + (work / "d").string() + "' && ");
    EXPECT_EQ(res.status, r.status) << r.name << ": " << res.output;
    EXPECT_NE(res.output.find(r.message), std::string::npos)
        << r.name << ": expected\n  " << r.message << "\ngot\n  " << res.output;
    if (fs::exists(out) && fs::is_directory(out)) {
      for (const auto& e : fs::directory_iterator(out)) {
        const std::string f = e.path().filename().string();
        EXPECT_TRUE(f == ".hydrofit.lock") << r.name << " wrote " << f;
      }
    }
  }
  fs::remove_all(work);
}

}  // namespace
}  // namespace hydrofit
