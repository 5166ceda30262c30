#include "io/yaml_tree.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "hydrofit/errors.h"
#include "io/text_util.h"

namespace hydrofit {

bool ParseKeyOverride(const std::string& text, KeyOverride* out,
                      std::string* error) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) {
    *error = "got '" + text +
             "', expected KEY.PATH=VALUE (e.g. waves.height=4.5)";
    return false;
  }
  KeyOverride o;
  o.path = text.substr(0, eq);
  o.value = text.substr(eq + 1);
  o.text = text;
  // every part a name or an index: "a.b", "a.0.b", "a[0].b"
  bool ok = !o.path.empty();
  size_t start = 0;
  while (ok && start <= o.path.size()) {
    size_t dot = o.path.find('.', start);
    if (dot == std::string::npos) dot = o.path.size();
    std::string part = o.path.substr(start, dot - start);
    const size_t bracket = part.find('[');
    if (bracket != std::string::npos) {
      const std::string index = part.substr(bracket);
      ok = bracket > 0 && index.size() > 2 && index.back() == ']' &&
           std::all_of(index.begin() + 1, index.end() - 1,
                       [](unsigned char c) { return std::isdigit(c); });
      part = part.substr(0, bracket);
    }
    ok = ok && !part.empty() &&
         part.find_first_of(" \t[]") == std::string::npos;
    start = dot + 1;
  }
  if (!ok) {
    *error = "got '" + text +
             "', expected KEY.PATH=VALUE with a key path of names and list "
             "indices separated by '.' (waves.height, members.0.cd or "
             "members[0].cd)";
    return false;
  }
  *out = std::move(o);
  return true;
}

namespace io_internal {

using Kind = YamlNode::Kind;

const YamlEntry* YamlNode::Find(const std::string& key) const {
  for (const YamlEntry& e : entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

const YamlNode* YamlNode::FindValue(const std::string& key) const {
  const YamlEntry* e = Find(key);
  return e == nullptr ? nullptr : e->value.get();
}

void Fail(const std::string& file, int line, const std::string& path,
          const std::string& what) {
  std::string message =
      line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
  if (!path.empty()) message += path + ": ";
  throw InputError(message + what);
}

void Fail(const YamlNode& node, const std::string& path,
          const std::string& what) {
  const bool container = node.kind == Kind::kMap || node.kind == Kind::kList;
  Fail(node.file, container ? node.key_line : node.line, path, what);
}

std::string Lower(std::string s) {
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

bool Contains(const std::vector<std::string>& words, const std::string& w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

std::string Suggest(const std::string& word,
                    const std::vector<std::string>& candidates) {
  const std::string w = Lower(word);
  // An angle given without its unit suffix, or in radians.
  for (const std::string& c : candidates) {
    if (c == w + "_deg") return c;
    if (w.size() > 4 && w.compare(w.size() - 4, 4, "_rad") == 0 &&
        c == w.substr(0, w.size() - 4) + "_deg") {
      return c;
    }
  }
  // A word cut short: ramp for ramp_time, then aut for auto.
  if (w.size() >= 3) {
    for (const bool at_underscore : {true, false}) {
      for (const std::string& c : candidates) {
        if (c.size() > w.size() && c.compare(0, w.size(), w) == 0 &&
            (!at_underscore || c[w.size()] == '_')) {
          return c;
        }
      }
    }
  }
  std::string best;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const std::string& c : candidates) {
    const size_t d = EditDistance(w, Lower(c));
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  if (best_distance <= 2 && 2 * best_distance <= w.size()) return best;
  return "";
}

std::string DidYouMean(const std::string& word,
                       const std::vector<std::string>& candidates) {
  const std::string s = Suggest(word, candidates);
  if (s.empty()) return "";
  std::string hint = "; did you mean '" + s + "'?";
  if (s.size() > 4 && s.compare(s.size() - 4, 4, "_deg") == 0) {
    hint += " (angles are given in degrees)";
  }
  return hint;
}

namespace {

// A plain scalar shown without quotes: numbers (also malformed ones) and
// booleans. Everything else is shown in quotes so that it reads as a string.
bool ShowsBare(const YamlNode& n) {
  if (!n.plain || n.text.empty()) return false;
  if (n.text.find_first_of(" \t") != std::string::npos) return false;
  const char c = n.text[0];
  if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' ||
      c == '.') {
    return true;
  }
  const std::string l = Lower(n.text);
  return l == "true" || l == "false" || l == "nan" || l == "inf" ||
         l == "infinity";
}

using MutableNode = std::shared_ptr<YamlNode>;

// `key_line`: the line of the key holding `y`, or 0 for list items and the
// top level; `fallback_line` for values without a mark (yaml-cpp marks an
// empty value at the token after it; the key's line is the useful one).
// `with_lines` false: a value from the command line, no line anywhere.
MutableNode Convert(const YAML::Node& y, const std::string& file,
                    int fallback_line, int key_line, const std::string& path,
                    const YamlFileKind& kind, bool with_lines, size_t* count,
                    int depth) {
  auto n = std::make_shared<YamlNode>();
  const int mark_line = !with_lines          ? 0
                        : y.Mark().line >= 0 ? y.Mark().line + 1
                                             : fallback_line;
  // aliases are expanded as the tree is built: a dozen lines that alias
  // each other can stand for billions of values (took seconds and GBs)
  if (++*count > kMaxYamlValues) {
    Fail(file, mark_line, path,
         "more than " + std::to_string(kMaxYamlValues) +
             " values (aliases expanded over and over?); expected a " +
             kind.noun + " file");
  }
  n->file = file;
  n->key_line = key_line > 0 ? key_line : mark_line;
  // No input nests deeper than a few levels; this also stops an alias that
  // refers to itself (&a [*a]).
  constexpr int kMaxDepth = 32;
  if (depth > kMaxDepth) {
    Fail(file, mark_line, path,
         "nested too deeply; got more than " + std::to_string(kMaxDepth) +
             " levels of lists and maps (a recursive alias?), expected a " +
             kind.noun + " file");
  }
  switch (y.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      n->kind = Kind::kNull;
      n->line = with_lines ? fallback_line : 0;
      break;
    case YAML::NodeType::Scalar:
      n->kind = Kind::kScalar;
      n->text = y.Scalar();
      n->plain = y.Tag() == "?";
      n->line = mark_line;
      break;
    case YAML::NodeType::Sequence: {
      n->kind = Kind::kList;
      n->line = mark_line;
      size_t i = 0;
      for (const YAML::Node& item : y) {
        n->items.push_back(Convert(item, file, mark_line, 0, Index(path, i++),
                                   kind, with_lines, count, depth + 1));
      }
      break;
    }
    case YAML::NodeType::Map: {
      n->kind = Kind::kMap;
      n->line = mark_line;
      // the keys so far, to their entries: a linear search per key made a
      // map of 80,000 keys take 12 s
      std::unordered_map<std::string, size_t> seen;
      for (auto it = y.begin(); it != y.end(); ++it) {
        // Copies: it-> yields a proxy that dies with the expression.
        const YAML::Node key = it->first;
        const YAML::Node value = it->second;
        const int entry_line = !with_lines            ? 0
                               : key.Mark().line >= 0 ? key.Mark().line + 1
                                                      : mark_line;
        if (!key.IsScalar()) {
          Fail(file, entry_line, path,
               "a key must be a plain name; got a " +
                   std::string(key.IsSequence() ? "list" : "map") +
                   " as a key, expected " + kind.key_example);
        }
        const std::string name = key.Scalar();
        if (const auto at = seen.find(name); at != seen.end()) {
          const YamlEntry* first = &n->entries[at->second];
          Fail(file, entry_line, path,
               "duplicate key '" + name +
                   "'; got it again here, expected each key once" +
                   (first->key_line > 0
                        ? " (first given on line " +
                              std::to_string(first->key_line) + ")"
                        : ""));
        }
        YamlEntry entry;
        entry.key = name;
        entry.key_line = entry_line;
        entry.value = Convert(value, file, entry_line, entry_line,
                              Child(path, name), kind, with_lines, count,
                              depth + 1);
        seen.emplace(name, n->entries.size());
        n->entries.push_back(std::move(entry));
      }
      break;
    }
  }
  return n;
}

}  // namespace

std::string Inline(const YamlNode& n) {
  switch (n.kind) {
    case Kind::kNull:
      return "~";
    case Kind::kScalar:
      return ShowsBare(n) ? Truncate(n.text, 40)
                          : "'" + Truncate(n.text, 40) + "'";
    case Kind::kList: {
      std::string s = "[";
      for (size_t i = 0; i < n.items.size(); ++i) {
        if (i) s += ", ";
        s += Inline(*n.items[i]);
      }
      return s + "]";
    }
    case Kind::kMap: {
      std::string s = "{";
      for (size_t i = 0; i < n.entries.size(); ++i) {
        if (i) s += ", ";
        s += n.entries[i].key + ": " + Inline(*n.entries[i].value);
      }
      return s + "}";
    }
  }
  return "";
}

std::string Describe(const YamlNode& n) {
  switch (n.kind) {
    case Kind::kNull:
      return "an empty value";
    case Kind::kScalar:
      if (n.text.empty()) return "an empty string";
      return Inline(n);
    case Kind::kList: {
      if (n.items.empty()) return "an empty list";
      const std::string s = Inline(n);
      if (s.size() <= 80) return s;
      return "a list of " + std::to_string(n.items.size()) + " items";
    }
    case Kind::kMap: {
      std::vector<std::string> keys;
      for (const YamlEntry& e : n.entries) keys.push_back(e.key);
      if (keys.empty()) return "an empty map";
      return "a map with keys " + Truncate(Join(keys), 80);
    }
  }
  return "";
}

YamlNodePtr LoadYamlTree(const std::string& text, const std::string& file,
                         const YamlFileKind& kind) {
  const std::string noun = kind.noun + " file";
  YamlDocument doc;
  try {
    doc = LoadFirstYamlDocument(text);
  } catch (const YAML::Exception& e) {
    std::string what = "YAML syntax error: " + e.msg;
    if (e.mark.column >= 0) {
      what += " (column " + std::to_string(e.mark.column + 1) + ")";
    }
    Fail(file, e.mark.line >= 0 ? e.mark.line + 1 : 1, "", what);
  }
  if (doc.second_not_a_document) Fail(file, doc.second_line, "", kLineNotYaml);
  if (doc.node.IsNull()) {
    Fail(file, 1, "",
         "the " + noun + " is empty; expected a map of " + kind.noun +
             " keys (" + kind.top_level_keys + ")");
  }
  if (doc.second_line > 0) {
    Fail(file, doc.second_line, "",
         "a second YAML document (after '---'); expected a " + noun +
             " with one document");
  }
  size_t count = 0;
  YamlNodePtr root = Convert(doc.node, file, 1, 0, "", kind, true, &count, 0);
  if (root->kind != Kind::kMap) {
    Fail(*root, "",
         "wrong type at the top level; got " + Describe(*root) +
             ", expected a map of " + kind.noun + " keys (" +
             kind.top_level_keys + ")");
  }
  return root;
}

YamlNodePtr MergeYaml(const YamlNodePtr& base, const YamlNodePtr& over) {
  if (base->kind != Kind::kMap || over->kind != Kind::kMap) return over;
  auto out = std::make_shared<YamlNode>();
  out->kind = Kind::kMap;
  out->file = over->file;
  out->line = over->line;
  out->key_line = over->key_line;
  // the entries by key (a search per key was quadratic in the map's size)
  auto index = [](const YamlNode& n) {
    std::unordered_map<std::string, const YamlEntry*> keys;
    for (const YamlEntry& e : n.entries) keys.emplace(e.key, &e);
    return keys;
  };
  const auto over_keys = index(*over);
  const auto base_keys = index(*base);
  for (const YamlEntry& b : base->entries) {
    const auto found = over_keys.find(b.key);
    const YamlEntry* o = found == over_keys.end() ? nullptr : found->second;
    if (o == nullptr) {
      out->entries.push_back(b);
    } else if (o->value->kind != Kind::kNull) {
      YamlEntry merged = *o;
      merged.value = MergeYaml(b.value, o->value);
      out->entries.push_back(std::move(merged));
    }
  }
  for (const YamlEntry& o : over->entries) {
    if (base_keys.count(o.key) == 0) out->entries.push_back(o);
  }
  return out;
}

namespace {

// "a[0].b" -> {"a", "0", "b"} (ParseKeyOverride has checked the form).
std::vector<std::string> PathParts(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : path) {
    if (c == '.' || c == '[') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else if (c != ']') {
      part += c;
    }
  }
  if (!part.empty()) parts.push_back(part);
  return parts;
}

bool IsIndex(const std::string& s, size_t* i) {
  if (s.empty() || s.size() > 9 ||
      !std::all_of(s.begin(), s.end(),
                   [](unsigned char c) { return std::isdigit(c); })) {
    return false;
  }
  *i = static_cast<size_t>(std::stoul(s));
  return true;
}

std::string Where(const YamlNode& n) {
  const int line = n.kind == Kind::kScalar ? n.line : n.key_line;
  return line > 0 ? n.file + ":" + std::to_string(line) : n.file;
}

// The copy of `node` with parts[i..] set to `value` (null: removed).
YamlNodePtr SetAt(const YamlNodePtr& node,
                  const std::vector<std::string>& parts, size_t i,
                  const std::string& path, const YamlNodePtr& value,
                  const std::string& source) {
  const std::string& part = parts[i];
  const bool last = i + 1 == parts.size();
  auto copy = std::make_shared<YamlNode>(*node);
  size_t index = 0;
  if (node->kind == Kind::kNull) {
    // an empty value below which a key is set becomes a map
    copy->kind = Kind::kMap;
  }
  if (copy->kind == Kind::kMap) {
    const std::string sub = Child(path, part);
    auto it = std::find_if(copy->entries.begin(), copy->entries.end(),
                           [&](const YamlEntry& e) { return e.key == part; });
    if (last) {
      if (value == nullptr) {
        if (it != copy->entries.end()) copy->entries.erase(it);
      } else if (it != copy->entries.end()) {
        it->value = value;
      } else {
        copy->entries.push_back({part, 0, value});
      }
    } else if (it != copy->entries.end()) {
      it->value = SetAt(it->value, parts, i + 1, sub, value, source);
    } else {
      auto empty = std::make_shared<YamlNode>();  // a map, once set below
      empty->file = source;
      empty->line = 0;
      empty->key_line = 0;
      copy->entries.push_back(
          {part, 0, SetAt(empty, parts, i + 1, sub, value, source)});
    }
  } else if (copy->kind == Kind::kList) {
    if (!IsIndex(part, &index) || index >= copy->items.size()) {
      Fail(source, 0, path,
           "is a list of " + std::to_string(copy->items.size()) + " item" +
               (copy->items.size() == 1 ? "" : "s") + " (" + Where(*node) +
               "); got '" + part + "', expected " +
               (copy->items.empty()
                    ? std::string("none: the list is empty")
                    : "an index from 0 to " +
                          std::to_string(copy->items.size() - 1)));
    }
    const std::string item_path = Index(path, index);
    if (last) {
      if (value == nullptr) {
        copy->items.erase(copy->items.begin() + static_cast<long>(index));
      } else {
        copy->items[index] = value;
      }
    } else {
      copy->items[index] =
          SetAt(copy->items[index], parts, i + 1, item_path, value, source);
    }
  } else {
    Fail(source, 0, path,
         "is " + Describe(*node) + " (" + Where(*node) +
             "), not a map or list; got the key '" + part +
             "' below it, expected a key path that ends at a value");
  }
  return copy;
}

}  // namespace

YamlNodePtr ApplyOverrides(const YamlNodePtr& root,
                           const std::vector<KeyOverride>& overrides,
                           const YamlFileKind& kind) {
  YamlNodePtr out = root;
  for (const KeyOverride& o : overrides) {
    const std::string source = "--set " + o.text;
    const std::vector<std::string> parts = PathParts(o.path);
    if (parts.empty()) Fail(source, 0, "", "expected KEY.PATH=VALUE");
    YamlNodePtr value;
    if (!o.value.empty()) {
      YamlDocument doc;
      try {
        doc = LoadFirstYamlDocument(o.value);
      } catch (const YAML::Exception& e) {
        Fail(source, 0, o.path,
             "the value is not YAML (" + e.msg +
                 "); expected a number, a word, a flow list [a, b] or a "
                 "flow map {k: v}, quoted for the shell");
      }
      if (doc.second_line > 0 || doc.second_not_a_document) {
        Fail(source, 0, o.path,
             "the value holds more than one YAML document; expected one "
             "value");
      }
      size_t count = 0;
      value = Convert(doc.node, source, 0, 0, o.path, kind, false, &count, 0);
    }
    out = SetAt(out, parts, 0, "", value, source);
  }
  return out;
}

NumberStatus ParseNumber(const std::string& s, double* x) {
  const std::string l = Lower(s);
  for (const char* special :
       {".nan", ".inf", "+.inf", "-.inf", "+nan", "-nan", "nan", "inf", "+inf",
        "-inf", "infinity", "+infinity", "-infinity"}) {
    if (l == special) return NumberStatus::kNotFinite;
  }
  const char* begin = s.data();
  const char* end = begin + s.size();
  // from_chars takes no '+'; one is allowed, not followed by another sign.
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-')) {
      return NumberStatus::kNotNumber;
    }
  }
  if (begin == end) return NumberStatus::kNotNumber;
  const auto [ptr, ec] = std::from_chars(begin, end, *x);
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc() || ptr != end) return NumberStatus::kNotNumber;
  return std::isfinite(*x) ? NumberStatus::kOk : NumberStatus::kNotFinite;
}

}  // namespace io_internal
}  // namespace hydrofit
