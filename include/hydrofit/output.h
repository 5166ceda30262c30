// Result files: written under a temporary name and renamed into place only
// when complete, so an interrupted or failed run never leaves a file that
// looks complete.

#ifndef HYDROFIT_OUTPUT_H_
#define HYDROFIT_OUTPUT_H_

#include <fstream>
#include <string>
#include <vector>

#include "hydrofit/overrides.h"

namespace hydrofit {

/// A file written under a temporary name unique to this process and file,
/// `path + ".partial." + pid + "." + n`, so that two runs writing the same
/// path never share one, and renamed to `path` by Commit() after its data
/// reached the disk (fsync of the file, then of its folder after the
/// rename). Destroyed without Commit(), it removes the temporary file, or
/// with Keep() renames it to `path + ".partial"` for diagnosis.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  /// Flushes, syncs, closes and renames into place; throws
  /// std::runtime_error naming the path on an I/O error.
  void Commit();
  /// Leave the rows written as `path + ".partial"` when destroyed without
  /// Commit().
  void Keep() { keep_ = true; }
  /// Closes the stream, so that a library (NetCDF) writes temporary_path()
  /// itself and closes it; Commit() then syncs and renames it.
  void ReleaseStream();
  const std::string& path() const { return path_; }
  /// The name a kept file gets (and the one error messages use).
  std::string partial_path() const { return path_ + ".partial"; }
  /// The temporary file actually written.
  const std::string& temporary_path() const { return temporary_; }

 private:
  std::string path_;
  std::string temporary_;
  std::ofstream stream_;
  bool committed_ = false;
  bool keep_ = false;
  bool released_ = false;
};

/// Holds an output directory for one run: an exclusive lock (flock) on
/// `DIR/.hydrofit.lock`, created if missing, released when destroyed (or
/// when the process ends, however it ends). A second run on the same
/// directory is refused with an InputError naming it, instead of the two
/// interleaving their files. Take it once per run, after MakeDirectories.
///
/// With a `command` (the runs that make a result set: simulate, fit, ...;
/// not report, which adds to one), the run's files are published as one
/// set: `DIR/complete.json` of an earlier run is removed at once, every
/// AtomicFile committed into DIR meanwhile is noted, and Publish() (called
/// last, on success) writes `DIR/complete.json` listing them. A run that
/// fails leaves no complete.json, so a mix of new and earlier files is never
/// marked complete.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir,
                         const std::string& command = "");
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  /// Writes DIR/complete.json (command, hydrofit_version, finished_utc,
  /// files: name and bytes of each file committed into DIR by this run).
  void Publish();
  /// Called by AtomicFile::Commit for each file put in place.
  static void NoteCommitted(const std::string& path);

 private:
  int fd_ = -1;
  std::string dir_, command_;
  std::vector<std::string> files_;  // names within dir_, in commit order
};

/// Writes `text` to `path` atomically.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// Creates a directory and its parents; throws InputError naming the path.
void MakeDirectories(const std::string& path);

/// Running statistics of one channel.
struct ChannelStats {
  double sum = 0.0, sum_sq = 0.0;
  double min = 0.0, max = 0.0;
  long count = 0;
  /// Welford's running mean and sum of squared deviations from it, from
  /// which mean() and std() are computed: sum_sq - sum^2 / count loses all
  /// digits when the mean is large against the spread.
  double running_mean = 0.0, m2 = 0.0;
  void Add(double x);
  double mean() const;
  double std() const;  ///< population standard deviation
};

}  // namespace hydrofit

#endif  // HYDROFIT_OUTPUT_H_
