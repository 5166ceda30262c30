// Private to src/io: small text helpers shared by the readers of case files,
// fit files and record files (key paths for messages, word lists, the edit
// distance behind "did you mean", whole-file reading with the OS's reason on
// failure).

#ifndef HYDROFIT_IO_TEXT_UTIL_H_
#define HYDROFIT_IO_TEXT_UTIL_H_

#include <cstddef>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace hydrofit {
namespace io_internal {

/// "a.b" from ("a", "b"); "b" from ("", "b").
std::string Child(const std::string& path, const std::string& key);
/// "a[3]" from ("a", 3).
std::string Index(const std::string& path, size_t i);
/// "x, y, z".
std::string Join(const std::vector<std::string>& words);
/// Levenshtein distance.
size_t EditDistance(const std::string& a, const std::string& b);
/// At most n characters, with "..." when cut.
std::string Truncate(const std::string& s, size_t n);
/// Reads a whole file; false with the OS's reason in *error (a directory
/// reads as "Is a directory"), or, past max_bytes, "larger than N MiB ..."
/// (a device such as /dev/zero, or the wrong file, would be read forever).
/// YAML inputs are bounded by kMaxYamlBytes, records by kMaxRecordBytes.
constexpr size_t kMaxYamlBytes = size_t{64} << 20;
/// Values (scalars, lists, maps) a YAML input may expand to, aliases
/// expanded: far above any real case or fit file (the peer's 210-component
/// JONSWAP case holds about 1100; the largest shipped file a few hundred),
/// and low enough that an alias bomb is refused in a fraction of a second
/// (1e6 took 1.7 s and 190 MB, over 10 s under the fuzzer's sanitizers).
constexpr size_t kMaxYamlValues = 100000;
constexpr size_t kMaxRecordBytes = size_t{2} << 30;
bool ReadTextFile(const std::string& path, std::string* text,
                  std::string* error, size_t max_bytes = kMaxYamlBytes);

/// The first YAML document of a text, and where a second one starts.
struct YamlDocument {
  YAML::Node node;      ///< the first document (null for an empty text)
  /// 1-based line of a second document's first node (of its start when
  /// it has none, or when it is not a document); 0: no second document
  int second_line = 0;
  /// That second "document" is not one ('---' does not start its line):
  /// yaml-cpp 0.7 (Debian 12) reads some malformed text, such as a ',' at
  /// the start of a line under a block map, as an endless series of empty
  /// documents (github.com/jbeder/yaml-cpp/issues/1040), so YAML::LoadAll
  /// never returns; the text there is not YAML.
  bool second_not_a_document = false;
};
/// What the readers say at YamlDocument::second_line when
/// second_not_a_document.
inline constexpr char kLineNotYaml[] =
    "YAML syntax error: this line cannot be read as a key, a value or a "
    "list item (a ',' or another flow indicator outside [ ] or { }?); "
    "expected 'key: value' at the indentation of its map";
/// YAML::LoadAll, bounded: the first document, and at most two more
/// counted. Throws YAML::Exception as YAML::LoadAll does.
YamlDocument LoadFirstYamlDocument(const std::string& text);

}  // namespace io_internal
}  // namespace hydrofit

#endif  // HYDROFIT_IO_TEXT_UTIL_H_
