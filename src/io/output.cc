// Result files written atomically, output directories, channel statistics
// and the small JSON helpers of the run summary.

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
  std::ostringstream js;
  js << "{\n  \"command\": \"" << JsonEscape(command_)
     << "\",\n  \"hydrofit_version\": \"" << HYDROFIT_VERSION << "\",\n"
     << "  \"finished_utc\": \"";
  {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buf[32];
    std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &utc);
    js << buf;
  }
  js << "\",\n  \"files\": [";
  std::vector<std::string> files;
  {
    std::lock_guard<std::mutex> lock(g_sets_mutex);
    files = files_;
  }
  for (size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(
        std::filesystem::path(dir_) / files[i], ec);
    js << (i ? "," : "") << "\n    {\"name\": \"" << JsonEscape(files[i])
       << "\", \"bytes\": " << (ec ? std::string("null") : std::to_string(bytes))
       << "}";
  }
  js << (files.empty() ? "" : "\n  ") << "]\n}\n";
  const std::string marker =
      (std::filesystem::path(dir_) / "complete.json").string();
  // (complete.json itself is not listed: the set is noted before it)
  const std::string name = "complete.json";
  WriteFileAtomically(marker, js.str());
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

std::string JsonStrings(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    s += (i ? ", " : "") + ("\"" + JsonEscape(v[i]) + "\"");
  }
  return s + "]";
}

std::string OverridesJson(const std::vector<KeyOverride>& overrides) {
  std::vector<std::string> texts;
  for (const KeyOverride& o : overrides) texts.push_back(o.text);
  return JsonStrings(texts);
}

std::string JsonEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += ch;  // UTF-8 passes through
        }
    }
  }
  return out;
}

std::string JsonNumber(double x) {
  if (!std::isfinite(x)) return "null";
  x += 0.0;  // no "-0"
  // %.10g, but independent of the C locale's decimal point.
  char buf[64];
  const auto result =
      std::to_chars(buf, buf + sizeof(buf), x, std::chars_format::general, 10);
  return std::string(buf, result.ptr);
}

std::string JsonObjectOf(const std::vector<std::string>& names,
                         const std::vector<double>& values) {
  std::string s = "{";
  for (size_t i = 0; i < names.size() && i < values.size(); ++i) {
    s += (i ? ", \"" : "\"") + JsonEscape(names[i]) + "\": " + JsonNumber(values[i]);
  }
  return s + "}";
}

std::string KinematicsJson(const Model& model) {
  const auto* pre =
      dynamic_cast<const PrecomputedWaveField*>(model.waves.get());
  if (pre == nullptr) return "{\"method\": \"direct\"}";
  const PrecomputedSeaGrid& g = pre->grid();
  const PrecomputedSeaStats s = pre->stats();
  std::string js = "{\"method\": \"precomputed\"";
  js += ", \"resolution_rad\": " + JsonNumber(g.resolution);
  js += ", \"dt_s\": " + JsonNumber(g.dt);
  js += ", \"dx_m\": " + JsonNumber(g.dx);
  js += ", \"dz_m\": " + JsonNumber(g.dz);
  js += ", \"z_min_m\": " + JsonNumber(g.z_min);
  js += ", \"headings\": " + std::to_string(s.headings);
  js += ", \"xi_points\": " + std::to_string(s.xi_points);
  js += ", \"z_levels\": " + std::to_string(s.z_levels);
  js += ", \"time_samples\": " + std::to_string(s.time_samples);
  js += ", \"tiles_filled\": " + std::to_string(s.tiles_filled);
  js += ", \"tiles_total\": " + std::to_string(s.tiles_total);
  js += ", \"memory_mb\": " + JsonNumber(s.memory_mb);
  js += ", \"fill_s\": " + JsonNumber(s.fill_seconds);
  js += ", \"fallback_points\": " + std::to_string(s.fallback_points);
  js += std::string(", \"fill_method\": \"") +
        (s.fft_fill ? "fft" : "recurrence") + "\"";
  if (s.fft_fill) {
    js += ", \"fft_samples\": " + std::to_string(s.fft_samples);
    js += ", \"fft_period_s\": " + JsonNumber(s.fft_period);
  }
  return js + "}";
}

std::string PassivityJson(const KernelPassivity& p) {
  std::ostringstream js;
  auto vec = [&js](const Vector6d& v) {
    js << "[";
    for (int i = 0; i < 6; ++i) js << (i ? ", " : "") << JsonNumber(v(i));
    js << "]";
  };
  const bool passive =
      !p.coupled_active &&
      std::none_of(p.active.begin(), p.active.end(), [](bool a) { return a; });
  js << "{\"checked\": " << (p.checked ? "true" : "false")
     << ", \"passive\": " << (p.checked ? (passive ? "true" : "false") : "null")
     << ", \"tau_max_s\": " << JsonNumber(p.tau_max)
     << ", \"taper_fraction\": " << JsonNumber(p.taper_fraction)
     << ", \"band_rad_s\": [0, " << JsonNumber(p.omega_max) << "]"
     << ", \"frequencies\": " << p.frequencies << ", \"min_damping\": ";
  vec(p.min_damping);
  js << ", \"min_damping_omega_rad_s\": ";
  vec(p.min_damping_omega);
  js << ", \"max_damping\": ";
  vec(p.max_damping);
  js << ", \"active\": [";
  for (int i = 0; i < 6; ++i) js << (i ? ", " : "") << (p.active[i] ? "true" : "false");
  js << "], \"min_eigenvalue\": " << JsonNumber(p.min_eigenvalue)
     << ", \"min_eigenvalue_omega_rad_s\": "
     << JsonNumber(p.min_eigenvalue_omega)
     << ", \"coupled_active\": " << (p.coupled_active ? "true" : "false")
     << ", \"passive_tau_max_s\": " << JsonNumber(p.passive_tau_max_above)
     << ", \"passive_taper_fraction\": "
     << JsonNumber(p.passive_taper_fraction) << ", \"search_extent_s\": "
     << (p.search_extent > 0.0 ? JsonNumber(p.search_extent) : "null") << "}";
  return js.str();
}

}  // namespace hydrofit
