// Private to src/io: the line-tracked YAML tree every input file is read
// through (case files and their bases, fit files, sensitivity files).
//
// A file is loaded with yaml-cpp into a small tree that remembers for every
// value the file and the line it came from, so that a reader's message can
// say where a mistake is:
//   <file>:<line>: <key.path>: <what is wrong>; got <value>, expected <...>
// Values set on the command line (`--set key.path=value`) enter the same
// tree with the option as their "file" and no line:
//   --set waves.height=abc: waves.height: not a number; got 'abc', ...

#ifndef HYDROFIT_IO_YAML_TREE_H_
#define HYDROFIT_IO_YAML_TREE_H_

#include <memory>
#include <string>
#include <vector>

#include "hydrofit/overrides.h"

namespace hydrofit {
namespace io_internal {

struct YamlNode;
using YamlNodePtr = std::shared_ptr<const YamlNode>;

struct YamlEntry {
  std::string key;
  int key_line = 0;  ///< 1-based, in value->file; 0: not from a file line
  YamlNodePtr value;
};

struct YamlNode {
  enum class Kind { kNull, kScalar, kList, kMap };
  Kind kind = Kind::kNull;
  std::string text;                ///< kScalar
  bool plain = true;               ///< kScalar written without quotes or tag
  std::vector<YamlNodePtr> items;  ///< kList
  std::vector<YamlEntry> entries;  ///< kMap, in file order
  std::string file;                ///< where this value was written
  int line = 1;                    ///< 1-based, where the value starts (0: none)
  /// The line of the key that holds the value (its own line for list items
  /// and the top level): where messages about a whole map or list point.
  int key_line = 1;

  const YamlEntry* Find(const std::string& key) const;
  /// The value at `key`, or null.
  const YamlNode* FindValue(const std::string& key) const;
};

/// Throws InputError "FILE:LINE: PATH: WHAT" ("FILE: PATH: WHAT" when line
/// is 0, for values given on the command line; no "PATH: " when empty).
[[noreturn]] void Fail(const std::string& file, int line,
                       const std::string& path, const std::string& what);
/// At the value: a scalar's own line, a map's or list's key line.
[[noreturn]] void Fail(const YamlNode& node, const std::string& path,
                       const std::string& what);

std::string Lower(std::string s);
bool Contains(const std::vector<std::string>& words, const std::string& w);

/// The candidate the user most likely meant, or "": an angle key without
/// its _deg suffix or with _rad, a key cut short at a '_' (ramp for
/// ramp_time) or anywhere (aut for auto), else one within two edits (and
/// at most half the word).
std::string Suggest(const std::string& word,
                    const std::vector<std::string>& candidates);
/// "; did you mean 'x'?" (with a note that angles are in degrees for a
/// _deg key), or "" when no candidate is close.
std::string DidYouMean(const std::string& word,
                       const std::vector<std::string>& candidates);

/// YAML-like inline text of a value; scalars cut at 40 characters, numbers
/// and booleans bare, other text in quotes.
std::string Inline(const YamlNode& n);
/// How a value is shown after "got": "an empty value", "'text'", "[1, 2]",
/// "a list of 12 items", "a map with keys a, b".
std::string Describe(const YamlNode& n);

/// What kind of file is read, for the loader's messages.
struct YamlFileKind {
  std::string noun;            ///< "case": "the case file is empty", ...
  std::string top_level_keys;  ///< listed when the top level is wrong
  std::string key_example;     ///< "a name such as 'diameter'"
};

/// The first YAML document of `text` (from `file`) as a tree whose top
/// level is a map; throws InputError at the line of a syntax error, an
/// empty file, a second document, a non-map top level, a duplicate key, a
/// key that is not a name, more than kMaxYamlValues values (an alias bomb)
/// or nesting deeper than 32 levels.
YamlNodePtr LoadYamlTree(const std::string& text, const std::string& file,
                         const YamlFileKind& kind);

/// `over` on top of `base`: maps merged key by key, everything else
/// replaced; an empty value in `over` removes the base's key.
YamlNodePtr MergeYaml(const YamlNodePtr& base, const YamlNodePtr& over);

/// The tree with every override applied in order: the value at its key
/// path (maps by key, lists by index, "a.b", "a.0.b" or "a[0].b") is
/// replaced by the override's value read as YAML (a number, a word, a flow
/// list or map); missing map keys are added (the reader then checks them
/// like any key), an empty value removes the key. Throws InputError naming
/// the override for a path through a scalar, an index past a list's end,
/// or a value that is not YAML.
YamlNodePtr ApplyOverrides(const YamlNodePtr& root,
                           const std::vector<KeyOverride>& overrides,
                           const YamlFileKind& kind);

enum class NumberStatus { kOk, kNotNumber, kNotFinite, kOutOfRange };
/// A number as a YAML file writes it, independent of the locale: the whole
/// text (one leading '+' allowed), decimal or exponent form; nan and inf in
/// any YAML spelling are kNotFinite, a value beyond double kOutOfRange.
NumberStatus ParseNumber(const std::string& s, double* x);

}  // namespace io_internal
}  // namespace hydrofit

#endif  // HYDROFIT_IO_YAML_TREE_H_
