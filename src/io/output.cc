// Result files written atomically, output directories, channel statistics
// and the JSON parts more than one job writes (io/output_json.h).

#include "hydrofit/output.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <sstream>
#include <string>
#include <system_error>

#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "io/json.h"
#include "io/output_json.h"

namespace hydrofit {

namespace {

// A unique suffix per temporary file of this process.
std::string TemporarySuffix() {
  static std::atomic<long> counter{0};
  return ".partial." + std::to_string(static_cast<long>(::getpid())) + "." +
         std::to_string(++counter);
}

// fsync of a file or folder by name; false on failure (errno set).
bool SyncPath(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY)
                                                : O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  errno = error;
  return ok;
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path)
    : path_(path), temporary_(path + TemporarySuffix()) {
  errno = 0;
  stream_.open(temporary_, std::ios::out | std::ios::binary | std::ios::trunc);
  if (!stream_.is_open()) {
    const int error = errno;
    throw std::runtime_error(
        "cannot create output file '" + partial_path() +
        "': " + (error != 0 ? std::strerror(error) : "open failed"));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (stream_.is_open()) stream_.close();
  if (keep_) {
    std::rename(temporary_.c_str(), partial_path().c_str());
  } else {
    std::remove(temporary_.c_str());
  }
}

void AtomicFile::ReleaseStream() {
  if (stream_.is_open()) stream_.close();
  released_ = true;
}

void AtomicFile::Commit() {
  if (committed_) return;
  if (!released_) {
    stream_.flush();
    if (!stream_) {
      throw std::runtime_error("error writing output file '" +
                               partial_path() + "' (disk full?); '" + path_ +
                               "' was not written");
    }
    stream_.close();
    if (stream_.fail()) {
      throw std::runtime_error("error closing output file '" +
                               partial_path() + "'; '" + path_ +
                               "' was not written");
    }
  }
  // the data on the disk before the name points at it
  errno = 0;
  if (!SyncPath(temporary_, false)) {
    const int error = errno;
    throw std::runtime_error(
        "cannot sync output file '" + partial_path() + "': " +
        (error != 0 ? std::strerror(error) : "fsync failed") + "; '" + path_ +
        "' was not written");
  }
  errno = 0;
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    throw std::runtime_error(
        "cannot rename '" + partial_path() + "' to '" + path_ +
        "': " + (error != 0 ? std::strerror(error) : "rename failed"));
  }
  committed_ = true;
  DirectoryLock::NoteCommitted(path_);
  // and the rename itself (best effort: some file systems refuse a
  // directory fsync, and the file is in place either way)
  std::string folder = std::filesystem::path(path_).parent_path().string();
  SyncPath(folder.empty() ? "." : folder, true);
}

namespace {
// the locks of the runs that publish a set, for NoteCommitted
std::mutex g_sets_mutex;
std::vector<DirectoryLock*>* Sets() {
  static std::vector<DirectoryLock*> sets;
  return &sets;
}
std::string Canonical(const std::string& dir) {
  std::error_code ec;
  const std::filesystem::path p =
      std::filesystem::weakly_canonical(dir.empty() ? "." : dir, ec);
  return ec ? dir : p.string();
}
}  // namespace

void DirectoryLock::NoteCommitted(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string folder = Canonical(p.parent_path().string());
  std::lock_guard<std::mutex> lock(g_sets_mutex);
  for (DirectoryLock* d : *Sets()) {
    if (d->dir_ != folder) continue;
    const std::string name = p.filename().string();
    if (std::find(d->files_.begin(), d->files_.end(), name) == d->files_.end()) {
      d->files_.push_back(name);
    }
  }
}

void DirectoryLock::Publish() {
  if (command_.empty()) return;
  char finished[32];
  {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    std::strftime(finished, sizeof(finished), "%Y-%m-%dT%H:%M:%SZ", &utc);
  }
  std::vector<std::string> files;
  {
    std::lock_guard<std::mutex> lock(g_sets_mutex);
    files = files_;
  }
  json::Json listed = json::Json::array();
  for (const std::string& file : files) {
    std::error_code ec;
    const auto bytes =
        std::filesystem::file_size(std::filesystem::path(dir_) / file, ec);
    listed.push_back(
        {{"name", file}, {"bytes", ec ? json::Json() : json::Json(bytes)}});
  }
  const json::Json js = {{"command", command_},
                         {"hydrofit_version", HYDROFIT_VERSION},
                         {"finished_utc", finished},
                         {"files", std::move(listed)}};
  const std::string marker =
      (std::filesystem::path(dir_) / "complete.json").string();
  // (complete.json itself is not listed: the set is noted before it)
  const std::string name = "complete.json";
  WriteFileAtomically(marker, json::Dump(js));
  std::lock_guard<std::mutex> lock(g_sets_mutex);
  files_.erase(std::remove(files_.begin(), files_.end(), name), files_.end());
}

DirectoryLock::DirectoryLock(const std::string& dir, const std::string& command)
    : dir_(Canonical(dir)), command_(command) {
  const std::string path =
      (std::filesystem::path(dir.empty() ? "." : dir) / ".hydrofit.lock")
          .string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int error = errno;
    throw InputError("--out: cannot create the lock file '" + path +
                     "': " + std::strerror(error));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(
        "--out: the directory '" + (dir.empty() ? std::string(".") : dir) +
        "' is in use by another hydrofit run (" + path + " is locked" +
        (error == EWOULDBLOCK ? std::string("") :
                                std::string(": ") + std::strerror(error)) +
        "); expected a directory no other run is writing: wait for that run, "
        "or give another --out");
  }
  if (!command_.empty()) {
    // the earlier run's set is being replaced: not complete any more
    std::remove((std::filesystem::path(dir_) / "complete.json").c_str());
    std::lock_guard<std::mutex> lock(g_sets_mutex);
    Sets()->push_back(this);
  }
}

DirectoryLock::~DirectoryLock() {
  if (!command_.empty()) {
    std::lock_guard<std::mutex> lock(g_sets_mutex);
    std::vector<DirectoryLock*>& sets = *Sets();
    sets.erase(std::remove(sets.begin(), sets.end(), this), sets.end());
  }
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.stream() << text;
  file.Commit();
}

void MakeDirectories(const std::string& path) {
  if (path.empty()) return;  // the current directory
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) {
    throw InputError("cannot create directory '" + path + "': " + ec.message());
  }
  if (!std::filesystem::is_directory(path, ec)) {
    throw InputError("cannot create directory '" + path +
                     "': a file of that name exists and is not a directory");
  }
}

void ChannelStats::Add(double x) {
  ++count;
  sum += x;
  sum_sq += x * x;
  if (count == 1) {
    min = max = x;
  } else {
    if (x < min) min = x;
    if (x > max) max = x;
  }
  // Welford: mean and squared deviations updated with the deviation from the
  // running mean, never with the difference of two large sums.
  const double delta = x - running_mean;
  running_mean += delta / static_cast<double>(count);
  m2 += delta * (x - running_mean);
}

double ChannelStats::mean() const { return count > 0 ? running_mean : 0.0; }

double ChannelStats::std() const {
  if (count == 0) return 0.0;
  return std::sqrt(std::max(0.0, m2) / static_cast<double>(count));
}

json::Json KinematicsJson(const Model& model) {
  const auto* pre =
      dynamic_cast<const PrecomputedWaveField*>(model.waves.get());
  if (pre == nullptr) return {{"method", "direct"}};
  const PrecomputedSeaGrid& g = pre->grid();
  const PrecomputedSeaStats s = pre->stats();
  json::Json js = {{"method", "precomputed"},
                   {"resolution_rad", json::Number(g.resolution)},
                   {"dt_s", json::Number(g.dt)},
                   {"dx_m", json::Number(g.dx)},
                   {"dz_m", json::Number(g.dz)},
                   {"z_min_m", json::Number(g.z_min)},
                   {"headings", s.headings},
                   {"xi_points", s.xi_points},
                   {"z_levels", s.z_levels},
                   {"time_samples", s.time_samples},
                   {"tiles_filled", s.tiles_filled},
                   {"tiles_total", s.tiles_total},
                   {"memory_mb", json::Number(s.memory_mb)},
                   {"fill_s", json::Number(s.fill_seconds)},
                   {"fallback_points", s.fallback_points},
                   {"fill_method", s.fft_fill ? "fft" : "recurrence"}};
  if (s.fft_fill) {
    js["fft_samples"] = s.fft_samples;
    js["fft_period_s"] = json::Number(s.fft_period);
  }
  return js;
}

json::Json PassivityJson(const KernelPassivity& p) {
  const bool passive =
      !p.coupled_active &&
      std::none_of(p.active.begin(), p.active.end(), [](bool a) { return a; });
  return {{"checked", p.checked},
          {"passive", p.checked ? json::Json(passive) : json::Json()},
          {"tau_max_s", json::Number(p.tau_max)},
          {"taper_fraction", json::Number(p.taper_fraction)},
          {"band_rad_s", {0, json::Number(p.omega_max)}},
          {"frequencies", p.frequencies},
          {"min_damping", json::Numbers(p.min_damping)},
          {"min_damping_omega_rad_s", json::Numbers(p.min_damping_omega)},
          {"max_damping", json::Numbers(p.max_damping)},
          {"active", p.active},
          {"min_eigenvalue", json::Number(p.min_eigenvalue)},
          {"min_eigenvalue_omega_rad_s", json::Number(p.min_eigenvalue_omega)},
          {"coupled_active", p.coupled_active},
          {"passive_tau_max_s", json::Number(p.passive_tau_max_above)},
          {"passive_taper_fraction", json::Number(p.passive_taper_fraction)},
          {"search_extent_s", p.search_extent > 0.0
                                  ? json::Number(p.search_extent)
                                  : json::Json()}};
}

}  // namespace hydrofit
