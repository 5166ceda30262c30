// Tests of src/io/output.cc: atomic result files, output directories and
// channel statistics (its JSON parts: json_test.cc).

#include "hydrofit/output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydrofit/errors.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system's temporary directory, removed at the
// end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (fs::temp_directory_path() / "hydrofit_output_test_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      ADD_FAILURE() << "mkdtemp failed";
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const {
    return (path_ / name).string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string Contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, CommitRenamesIntoPlace) {
  TempDir dir;
  const std::string path = dir.File("out.csv");
  {
    AtomicFile f(path);
    EXPECT_EQ(f.path(), path);
    EXPECT_EQ(f.partial_path(), path + ".partial");
    f.stream() << "t,x\n0,1\n";
    // Nothing under the final name while writing: the rows go to a
    // temporary name of this process, PATH.partial.PID.N
    EXPECT_FALSE(fs::exists(path));
    EXPECT_EQ(f.temporary_path().rfind(
                  path + ".partial." + std::to_string(::getpid()) + ".", 0),
              0u)
        << f.temporary_path();
    EXPECT_TRUE(fs::exists(f.temporary_path()));
    f.Commit();
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(fs::exists(f.temporary_path()));
  }
  EXPECT_EQ(Contents(path), "t,x\n0,1\n");
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(AtomicFile, CommitReplacesAnOldFile) {
  TempDir dir;
  const std::string path = dir.File("summary.json");
  { std::ofstream(path) << "old"; }
  WriteFileAtomically(path, "new");
  EXPECT_EQ(Contents(path), "new");
}

TEST(AtomicFile, WithoutCommitNothingIsLeft) {
  TempDir dir;
  const std::string path = dir.File("out.csv");
  { std::ofstream(path) << "previous run"; }
  {
    AtomicFile f(path);
    f.stream() << "half a file";
  }
  EXPECT_FALSE(fs::exists(path + ".partial"));
  // A previous complete file is untouched.
  EXPECT_EQ(Contents(path), "previous run");
}

TEST(AtomicFile, WithoutCommitOnException) {
  TempDir dir;
  const std::string path = dir.File("out.csv");
  try {
    AtomicFile f(path);
    f.stream() << "0,1\n";
    throw std::runtime_error("simulation failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(AtomicFile, KeepLeavesThePartialFile) {
  TempDir dir;
  const std::string path = dir.File("out.csv");
  {
    AtomicFile f(path);
    f.stream() << "t,x\n0,1\n";
    f.Keep();
  }
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(path + ".partial"));
  EXPECT_EQ(Contents(path + ".partial"), "t,x\n0,1\n");
}

// Two writers of one path (issue 17: two runs on one --out shared the
// fixed name timeseries.csv.partial and one exited 0 with interleaved rows)
// each write their own temporary file, and the path holds one writer's
// whole file, the last committed.
TEST(AtomicFile, TwoWritersOfOnePathDoNotMix) {
  TempDir dir;
  const std::string path = dir.File("timeseries.csv");
  AtomicFile a(path), b(path);
  EXPECT_NE(a.temporary_path(), b.temporary_path());
  for (int i = 0; i < 1000; ++i) {
    a.stream() << "a," << i << "\n";
    b.stream() << "b," << i << "\n";
  }
  a.Commit();
  b.Commit();
  const std::string text = Contents(path);
  EXPECT_EQ(text.find("a,"), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1000);
}

// One run at a time per output directory: a second lock on it is refused
// with a message naming the directory, and the directory is free again
// once the first is released.
TEST(DirectoryLock, ASecondRunOnOneDirectoryIsRefused) {
  TempDir dir;
  const std::string out = dir.File("run");
  MakeDirectories(out);
  {
    const DirectoryLock first(out);
    try {
      const DirectoryLock second(out);
      ADD_FAILURE() << "a second lock on " << out << " was granted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--out: the directory '" + out +
                       "' is in use by another hydrofit run"),
                std::string::npos)
          << m;
    }
  }
  EXPECT_NO_THROW(DirectoryLock again(out));
}

// A run's files are published as one set (issue 17: a full disk while
// writing summary.json left a new time series beside the old summary, and
// nothing told them apart): DIR/complete.json of an earlier run goes when
// the run starts, the files it commits are listed by Publish, and a run
// that stops before Publish leaves no complete.json.
TEST(DirectoryLock, PublishesTheRunsFilesAsOneSet) {
  TempDir dir;
  const std::string out = dir.File("run");
  MakeDirectories(out);
  WriteFileAtomically(out + "/complete.json", "{\"command\": \"earlier\"}");
  {
    DirectoryLock set(out, "simulate");
    EXPECT_FALSE(fs::exists(out + "/complete.json"));
    WriteFileAtomically(out + "/timeseries.csv", "t\n0\n");
    WriteFileAtomically(out + "/summary.json", "{}");
    WriteFileAtomically(dir.File("elsewhere.txt"), "x");  // not in DIR
    set.Publish();
  }
  const std::string js = Contents(out + "/complete.json");
  EXPECT_NE(js.find("\"command\": \"simulate\""), std::string::npos) << js;
  EXPECT_NE(js.find("{\"name\": \"timeseries.csv\", \"bytes\": 4}"),
            std::string::npos) << js;
  EXPECT_NE(js.find("{\"name\": \"summary.json\", \"bytes\": 2}"),
            std::string::npos) << js;
  EXPECT_EQ(js.find("elsewhere"), std::string::npos) << js;
  EXPECT_EQ(js.find("\"complete.json\""), std::string::npos) << js;
  {
    // a run that fails after writing one file: no complete.json
    DirectoryLock set(out, "simulate");
    WriteFileAtomically(out + "/timeseries.csv", "t\n0\n1\n");
  }
  EXPECT_FALSE(fs::exists(out + "/complete.json"));
}

TEST(AtomicFile, KeepThenCommitStillCommits) {
  TempDir dir;
  const std::string path = dir.File("out.csv");
  {
    AtomicFile f(path);
    f.Keep();
    f.stream() << "x";
    f.Commit();
  }
  EXPECT_EQ(Contents(path), "x");
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(AtomicFile, UnwritableDirectoryThrowsNamingThePath) {
  const std::string path = "/nonexistent_hydrofit_dir/out.csv";
  try {
    AtomicFile f(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path + ".partial"), std::string::npos) << m;
    EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;
  }
}

TEST(AtomicFile, FailedRenameThrowsAndCleansUp) {
  TempDir dir;
  // The final name is a non-empty directory: rename() must fail.
  const std::string path = dir.File("taken");
  fs::create_directories(fs::path(path) / "inside");
  try {
    AtomicFile f(path);
    f.stream() << "data";
    f.Commit();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot rename"), std::string::npos) << m;
    EXPECT_NE(m.find(path), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(MakeDirectories, CreatesParents) {
  TempDir dir;
  const std::string path = (dir.path() / "a" / "b" / "c").string();
  MakeDirectories(path);
  EXPECT_TRUE(fs::is_directory(path));
  MakeDirectories(path);  // existing: fine
  EXPECT_TRUE(fs::is_directory(path));
}

TEST(MakeDirectories, FailureNamesPathAndReason) {
  TempDir dir;
  const std::string file = dir.File("plain_file");
  { std::ofstream(file) << "x"; }
  const std::string path = file + "/sub";
  try {
    MakeDirectories(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot create directory '" + path + "': "),
              std::string::npos)
        << m;
    EXPECT_GT(m.size(), ("cannot create directory '" + path + "': ").size());
  }
  try {
    MakeDirectories(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

// Two-pass mean and population standard deviation, in long double.
void TwoPass(const std::vector<double>& x, double* mean, double* std) {
  long double s = 0;
  for (double v : x) s += v;
  const long double m = s / x.size();
  long double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  *mean = static_cast<double>(m);
  *std = static_cast<double>(std::sqrt(ss / x.size()));
}

TEST(ChannelStats, MatchesTwoPass) {
  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal(3.0, 2.0);
  std::vector<double> x;
  ChannelStats s;
  for (int i = 0; i < 10000; ++i) {
    x.push_back(normal(gen));
    s.Add(x.back());
  }
  double mean, std;
  TwoPass(x, &mean, &std);
  EXPECT_EQ(s.count, 10000);
  EXPECT_NEAR(s.mean(), mean, 1e-14 * std::abs(mean));
  EXPECT_NEAR(s.std(), std, 1e-12 * std);
  EXPECT_EQ(s.min, *std::min_element(x.begin(), x.end()));
  EXPECT_EQ(s.max, *std::max_element(x.begin(), x.end()));
}

TEST(ChannelStats, StableForLargeOffset) {
  // A channel with a large mean and a small spread (a time channel, or a
  // heave about a deep draft): the naive sum_sq - sum^2/n loses every digit.
  std::vector<double> x;
  ChannelStats s;
  for (int i = 0; i < 100000; ++i) {
    x.push_back(1.0e9 + std::sin(0.01 * i));
    s.Add(x.back());
  }
  double mean, std;
  TwoPass(x, &mean, &std);
  EXPECT_NEAR(s.mean(), mean, 1e-15 * mean);
  EXPECT_NEAR(s.std(), std, 1e-6 * std);
}

TEST(ChannelStats, ConstantAndSmallCases) {
  ChannelStats empty;
  EXPECT_EQ(empty.count, 0);
  EXPECT_EQ(empty.mean(), 0.0);
  EXPECT_EQ(empty.std(), 0.0);

  ChannelStats one;
  one.Add(-4.5);
  EXPECT_EQ(one.mean(), -4.5);
  EXPECT_EQ(one.std(), 0.0);
  EXPECT_EQ(one.min, -4.5);
  EXPECT_EQ(one.max, -4.5);

  ChannelStats constant;
  for (int i = 0; i < 1000; ++i) constant.Add(0.1);
  EXPECT_NEAR(constant.mean(), 0.1, 1e-16);
  EXPECT_LT(constant.std(), 1e-16);
  EXPECT_GE(constant.std(), 0.0);

  // Negative values only: min and max start from the first sample, not 0.
  ChannelStats neg;
  neg.Add(-3);
  neg.Add(-1);
  neg.Add(-2);
  EXPECT_EQ(neg.min, -3);
  EXPECT_EQ(neg.max, -1);
  EXPECT_EQ(neg.mean(), -2);
  EXPECT_DOUBLE_EQ(neg.std(), std::sqrt(2.0 / 3.0));
  EXPECT_EQ(neg.sum, -6);
  EXPECT_EQ(neg.sum_sq, 14);
}

}  // namespace
}  // namespace hydrofit
