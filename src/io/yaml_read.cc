#include "io/yaml_read.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>
#include <utility>

#include "io/case_format.h"
#include "io/text_util.h"

namespace hydrofit {
namespace io_internal {

using Kind = YamlNode::Kind;

std::string UnitSuffix(const std::string& unit) {
  return unit.empty() ? "" : " [" + unit + "]";
}

std::string Expectation(const Quantity& q) {
  std::string s = q.noun;
  if (q.bound == Bound::kPositive) s += " > 0";
  if (q.bound == Bound::kNonNegative) s += " >= 0";
  return s + UnitSuffix(q.unit);
}

double ReadNumber(const YamlNode& n, const std::string& path,
                  const Quantity& q) {
  const std::string expected = Expectation(q);
  const std::string a_number =
      q.noun == "a number" ? expected : "a number (" + expected + ")";
  if (n.kind != Kind::kScalar) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + a_number);
  }
  double x = 0.0;
  switch (ParseNumber(n.text, &x)) {
    case NumberStatus::kOk:
      break;
    case NumberStatus::kNotNumber:
      Fail(n, path,
           "not a number; got " + Describe(n) + ", expected " + a_number);
    case NumberStatus::kNotFinite:
      Fail(n, path,
           "must be a finite number; got " + Describe(n) + ", expected " +
               expected);
    case NumberStatus::kOutOfRange:
      Fail(n, path,
           "out of the range of a double; got " + Describe(n) + ", expected " +
               expected);
  }
  if (q.bound == Bound::kPositive && !(x > 0.0)) {
    Fail(n, path,
         "must be positive; got " + Describe(n) + ", expected " + expected);
  }
  if (q.bound == Bound::kNonNegative && x < 0.0) {
    Fail(n, path,
         "must not be negative; got " + Describe(n) + ", expected " + expected);
  }
  return x;
}

long long ReadInteger(const YamlNode& n, const std::string& path,
                      const std::string& noun, long long min, long long max) {
  const std::string expected = noun + ", an integer >= " + std::to_string(min);
  const std::string too_large = "too large; got " + Describe(n) +
                                ", expected " + expected + " and <= " +
                                std::to_string(max);
  if (n.kind != Kind::kScalar) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + expected);
  }
  const char* begin = n.text.data();
  const char* end = begin + n.text.size();
  if (begin != end && *begin == '+') ++begin;
  long long value = 0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc::result_out_of_range) Fail(n, path, too_large);
  if (result.ec != std::errc() || result.ptr != end || begin == end ||
      *begin == '+') {
    double x;
    switch (ParseNumber(n.text, &x)) {
      case NumberStatus::kOk:
        break;
      case NumberStatus::kNotNumber:
      case NumberStatus::kNotFinite:
        Fail(n, path,
             "wrong type; got " + Describe(n) + ", expected " + expected);
      case NumberStatus::kOutOfRange:
        Fail(n, path, too_large);
    }
    if (x != std::floor(x)) {
      Fail(n, path,
           "must be an integer; got " + Describe(n) + ", expected " + expected);
    }
    // an integral number written as such (1e3, 200.0)
    if (std::abs(x) > 9.0e15) Fail(n, path, too_large);
    value = static_cast<long long>(x);
  }
  if (value < min) {
    Fail(n, path, "too small; got " + Describe(n) + ", expected " + expected);
  }
  if (value > max) Fail(n, path, too_large);
  return value;
}

bool ParseBool(const YamlNode& n, bool* b) {
  if (n.kind != Kind::kScalar || !n.plain) return false;
  const std::string l = Lower(n.text);
  if (l == "true" || l == "yes" || l == "on") {
    *b = true;
    return true;
  }
  if (l == "false" || l == "no" || l == "off") {
    *b = false;
    return true;
  }
  return false;
}

bool ReadBool(const YamlNode& n, const std::string& path) {
  bool b = false;
  if (!ParseBool(n, &b)) {
    Fail(n, path,
         "wrong type; got " + Describe(n) +
             ", expected true or false (unquoted)");
  }
  return b;
}

std::string ReadString(const YamlNode& n, const std::string& path,
                       const std::string& noun, bool allow_empty) {
  if (n.kind != Kind::kScalar) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + noun);
  }
  if (!allow_empty && n.text.empty()) {
    Fail(n, path, "must not be empty; got an empty string, expected " + noun);
  }
  return n.text;
}

const std::vector<YamlNodePtr>& ReadList(const YamlNode& n,
                                         const std::string& path,
                                         const std::string& of_what,
                                         size_t min_items) {
  if (n.kind != Kind::kList) {
    Fail(n, path,
         "wrong type; got " + Describe(n) + ", expected a list of " + of_what);
  }
  if (n.items.size() < min_items) {
    Fail(n, path,
         "needs at least " + std::to_string(min_items) + " item" +
             (min_items == 1 ? "" : "s") + "; got " + Describe(n) +
             ", expected a list of " + of_what);
  }
  return n.items;
}

std::string InheritedHint(const YamlEntry& e, const YamlNode& map) {
  // a value of the file itself, or of a --set (no line), is not inherited
  if (e.value->file == map.file || e.value->line == 0) return "";
  return " (inherited from the base; an empty value '" + e.key + ":' in " +
         map.file + " removes it)";
}

void CheckKeys(const YamlNode& map, const std::string& path,
               const std::vector<std::string>& allowed) {
  for (const YamlEntry& e : map.entries) {
    if (Contains(allowed, e.key)) continue;
    Fail(e.value->file, e.key_line, path,
         std::string(path.empty() ? "unknown top-level key '"
                                  : "unknown key '") +
             e.key + "'; allowed keys: " + Join(allowed) +
             DidYouMean(e.key, allowed));
  }
}

MapReader::MapReader(const YamlNode& node, std::string path,
                     const std::vector<std::string>& allowed, bool check_keys)
    : node_(node), path_(std::move(path)) {
  if (node.kind != Kind::kMap) {
    Fail(node, path_,
         "wrong type; got " + Describe(node) + ", expected a map with keys " +
             Join(allowed));
  }
  if (check_keys) CheckKeys(node, path_, allowed);
}

std::string MapReader::Sub(const std::string& key) const {
  return Child(path_, key);
}

namespace {

std::string Missing(const std::string& path, const std::string& key) {
  return std::string(path.empty() ? "missing required top-level key '"
                                  : "missing required key '") +
         key + "'";
}

}  // namespace

const YamlNode& MapReader::Need(const std::string& key,
                                const std::string& unit) const {
  const YamlNode* v = Find(key);
  if (v == nullptr) Fail(node_, path_, Missing(path_, key) + UnitSuffix(unit));
  return *v;
}

const YamlNode& MapReader::NeedExpecting(const std::string& key,
                                         const std::string& what) const {
  const YamlNode* v = Find(key);
  if (v == nullptr) {
    Fail(node_, path_, Missing(path_, key) + "; expected " + what);
  }
  return *v;
}

void MapReader::FailAtKey(const std::string& key,
                          const std::string& what) const {
  const YamlEntry* e = FindEntry(key);
  // a --set value has no line of its own in a file
  Fail(e->value->file, e->value->line == 0 ? 0 : e->key_line, Sub(key),
       what + InheritedHint(*e, node_));
}

void MapReader::CheckVariantKeys(
    const std::string& what, const std::string& chosen,
    const std::vector<std::string>& common,
    const std::vector<std::pair<std::string, std::vector<std::string>>>&
        variants) const {
  std::vector<std::string> allowed = common;
  for (const auto& [name, keys] : variants) {
    if (name == chosen) allowed.insert(allowed.end(), keys.begin(), keys.end());
  }
  for (const YamlEntry& m : node_.entries) {
    if (Contains(allowed, m.key)) continue;
    std::vector<std::string> owners;
    for (const auto& [name, keys] : variants) {
      if (Contains(keys, m.key)) owners.push_back(name);
    }
    std::string owner_text;
    for (size_t i = 0; i < owners.size(); ++i) {
      owner_text += (i == 0                   ? ""
                     : i + 1 == owners.size() ? " or "
                                              : ", ") +
                    owners[i];
    }
    FailAtKey(m.key, "does not apply to " + what + " " + chosen +
                         " (it is a key of " + what + " " + owner_text +
                         "); got " + Describe(*m.value) +
                         ", expected only the keys of " + what + " " + chosen +
                         ": " + Join(allowed));
  }
}

bool MapReader::Number(const std::string& key, const Quantity& q,
                       double* out) const {
  const YamlNode* v = Find(key);
  if (v == nullptr) return false;
  *out = ReadNumber(*v, Sub(key), q);
  return true;
}

double MapReader::NeedNumber(const std::string& key, const Quantity& q) const {
  return ReadNumber(Need(key, q.unit), Sub(key), q);
}

bool MapReader::Angle(const std::string& key, const std::string& noun,
                      double* out_rad, const std::string& unit) const {
  double deg;
  if (!Number(key, {noun, unit}, &deg)) return false;
  *out_rad = DegreesToRadians(deg);
  return true;
}

bool MapReader::String(const std::string& key, const std::string& noun,
                       bool allow_empty, std::string* out) const {
  const YamlNode* v = Find(key);
  if (v == nullptr) return false;
  *out = ReadString(*v, Sub(key), noun, allow_empty);
  return true;
}

std::string MapReader::Later(const std::string& a, const std::string& b) const {
  const YamlEntry* ea = FindEntry(a);
  const YamlEntry* eb = FindEntry(b);
  if (ea->value->file != node_.file) return a;
  if (eb->value->file != node_.file) return b;
  return eb->key_line >= ea->key_line ? b : a;
}

}  // namespace io_internal
}  // namespace hydrofit
