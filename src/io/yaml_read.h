// Private to src/io: typed reads of the line-tracked YAML tree (yaml_tree.h),
// shared by every reader of YAML input files (case files and their bases,
// fit files, sensitivity files). Every mistake throws InputError in the one
// house format,
//   <file>:<line>: <key.path>: <what is wrong>; got <value>, expected <...>
// where the expectation names the quantity, its bound and its unit: "a
// diameter > 0 [m]".

#ifndef HYDROFIT_IO_YAML_READ_H_
#define HYDROFIT_IO_YAML_READ_H_

#include <cstddef>
#include <string>
#include <vector>

#include "io/yaml_tree.h"

namespace hydrofit {
namespace io_internal {

enum class Bound { kAny, kPositive, kNonNegative };

/// What a number stands for, as messages show it: {"a diameter", "m",
/// Bound::kPositive} reads "a diameter > 0 [m]".
struct Quantity {
  std::string noun;
  std::string unit;
  Bound bound = Bound::kAny;
};

/// " [unit]", or "" without a unit.
std::string UnitSuffix(const std::string& unit);
/// The noun, its bound and its unit: "a diameter > 0 [m]".
std::string Expectation(const Quantity& q);

/// A finite number within q's bound (numbers parsed locale-free,
/// ParseNumber); "not a number", "must be a finite number", "out of the
/// range of a double", "must be positive", "must not be negative".
double ReadNumber(const YamlNode& n, const std::string& path,
                  const Quantity& q);

/// An integer in [min, max], also one written as 1e3 or 50.0; `noun` as in
/// Quantity ("a number of elements").
long long ReadInteger(const YamlNode& n, const std::string& path,
                      const std::string& noun, long long min, long long max);

/// An unquoted true/yes/on or false/no/off (any case) into *b; false for
/// anything else (the caller says what was expected).
bool ParseBool(const YamlNode& n, bool* b);
/// ParseBool, or "wrong type; ... expected true or false (unquoted)".
bool ReadBool(const YamlNode& n, const std::string& path);

/// A scalar's text; empty only with allow_empty.
std::string ReadString(const YamlNode& n, const std::string& path,
                       const std::string& noun, bool allow_empty = false);

/// The items of a list of `of_what`, at least `min_items` of them.
const std::vector<YamlNodePtr>& ReadList(const YamlNode& n,
                                         const std::string& path,
                                         const std::string& of_what,
                                         size_t min_items = 0);

/// " (inherited from the base; ...)" when the entry came from a base file
/// of `map`'s file, else "".
std::string InheritedHint(const YamlEntry& e, const YamlNode& map);

/// Fails at the first key of `map` that is not in `allowed` ("unknown key
/// 'x'; allowed keys: ...; did you mean ...").
void CheckKeys(const YamlNode& map, const std::string& path,
               const std::vector<std::string>& allowed);

/// One map of a file with its key path; its keys checked against those
/// allowed, and typed accessors for them.
class MapReader {
 public:
  /// Fails unless `node` is a map (and, with check_keys, unless every key
  /// is in `allowed`).
  MapReader(const YamlNode& node, std::string path,
            const std::vector<std::string>& allowed, bool check_keys = true);

  const YamlNode& node() const { return node_; }
  const std::string& path() const { return path_; }
  /// The key path of `key` in this map.
  std::string Sub(const std::string& key) const;

  const YamlEntry* FindEntry(const std::string& key) const {
    return node_.Find(key);
  }
  const YamlNode* Find(const std::string& key) const {
    return node_.FindValue(key);
  }
  bool Has(const std::string& key) const { return Find(key) != nullptr; }

  /// The value at `key`, or "missing required key 'key' [unit]".
  const YamlNode& Need(const std::string& key,
                       const std::string& unit = "") const;
  /// The value at `key`, or "missing required key 'key'; expected <what>".
  const YamlNode& NeedExpecting(const std::string& key,
                                const std::string& what) const;

  /// Fails at `key`'s line (a key that is there but must not be), saying
  /// when it was inherited from a base.
  [[noreturn]] void FailAtKey(const std::string& key,
                              const std::string& what) const;

  /// Keys that belong to one variant of the map (a residual spectrum, a
  /// kind drag): a key of another variant is reported as not applying to
  /// the chosen one. `variants` maps each variant to its own keys; `common`
  /// apply to all.
  void CheckVariantKeys(
      const std::string& what, const std::string& chosen,
      const std::vector<std::string>& common,
      const std::vector<std::pair<std::string, std::vector<std::string>>>&
          variants) const;

  /// ReadNumber of `key` into *out; false when the key is absent.
  bool Number(const std::string& key, const Quantity& q, double* out) const;
  /// ReadNumber of a required key.
  double NeedNumber(const std::string& key, const Quantity& q) const;
  /// A key ending in _deg (q's unit, "deg" by default), stored in radians.
  bool Angle(const std::string& key, const std::string& noun, double* out_rad,
             const std::string& unit = "deg") const;
  /// ReadString of `key` into *out; false when the key is absent.
  bool String(const std::string& key, const std::string& noun,
              bool allow_empty, std::string* out) const;
  /// Of two keys given together that exclude each other, the one to blame:
  /// one inherited from a base, else the later one.
  std::string Later(const std::string& a, const std::string& b) const;

 private:
  const YamlNode& node_;
  std::string path_;
};

}  // namespace io_internal
}  // namespace hydrofit

#endif  // HYDROFIT_IO_YAML_READ_H_
