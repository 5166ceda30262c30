// Text helpers shared by the readers (text_util.h).

#include "io/text_util.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace hydrofit {
namespace io_internal {

namespace fs = std::filesystem;

std::string Child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Index(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string Join(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i) out += ", ";
    out += words[i];
  }
  return out;
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                         diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string Truncate(const std::string& s, size_t n) {
  return s.size() <= n ? s : s.substr(0, n) + "...";
}

bool ReadTextFile(const std::string& path, std::string* text,
                  std::string* error, size_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    *error = std::strerror(EISDIR);
    return false;
  }
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = std::strerror(errno != 0 ? errno : ENOENT);
    return false;
  }
  text->clear();
  char buffer[65536];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) {
    text->append(buffer, n);
    if (text->size() > max_bytes) {
      std::fclose(f);
      text->clear();
      *error = "larger than " + std::to_string(max_bytes >> 20) +
               " MiB; expected a text file of at most that size (a device "
               "or the wrong file?)";
      return false;
    }
  }
  const bool failed = std::ferror(f) != 0;
  const int read_errno = errno;
  std::fclose(f);
  if (failed) {
    *error = std::strerror(read_errno != 0 ? read_errno : EIO);
    return false;
  }
  return true;
}

namespace {

// Counts documents; keeps the line where the second starts and the line of
// its first node (what a message points at); ignores the rest.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  int second_start = -1;  // 0-based, as yaml-cpp's marks
  int second_node = -1;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second_start = mark.line;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { Node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { Node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&,
                       YAML::anchor_t, YAML::EmitterStyle::value) override {
    Node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Node(m);
  }
  void OnMapEnd() override {}

 private:
  void Node(const YAML::Mark& m) {
    if (documents == 2 && second_node < 0) second_node = m.line;
  }
};

}  // namespace

YamlDocument LoadFirstYamlDocument(const std::string& text) {
  YamlDocument out;
  out.node = YAML::Load(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  for (int i = 0; i < 3 && parser.HandleNextDocument(counter); ++i) {
  }
  if (counter.documents >= 2) {
    // a real document starts with '---' on the line where it starts
    const int start = std::max(counter.second_start, 0);
    size_t pos = 0;
    for (int l = 0; l < start && pos != std::string::npos; ++l) {
      pos = text.find('\n', pos);
      if (pos != std::string::npos) ++pos;
    }
    out.second_not_a_document =
        pos == std::string::npos || text.compare(pos, 3, "---") != 0;
    out.second_line =
        (out.second_not_a_document || counter.second_node < 0
             ? start
             : counter.second_node) +
        1;
  }
  return out;
}

}  // namespace io_internal
}  // namespace hydrofit
