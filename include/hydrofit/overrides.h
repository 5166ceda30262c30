// Overrides of input-file keys from the command line
// (`hydrofit simulate CASE.yaml --set waves.height=4.5 ...`).

#ifndef HYDROFIT_OVERRIDES_H_
#define HYDROFIT_OVERRIDES_H_

#include <string>
#include <vector>

namespace hydrofit {

/// One `--set KEY.PATH=VALUE`: the value at a key path of an input file,
/// replaced after the file (and its bases) are read and before they are
/// checked, so that the override is checked like the file's own keys.
struct KeyOverride {
  std::string path;   ///< "waves.height", "members.0.cd" or "members[0].cd"
  std::string value;  ///< YAML: 4.5, regular, [1, 2], {cd: 0.6}; "" removes the key
  std::string text;   ///< as given, "waves.height=4.5": named in messages
};

/// Splits "KEY.PATH=VALUE" at its first '='. False, with *error saying
/// what was expected, for text without '=' or with an empty or malformed
/// key path (an empty part, "a..b", "a[x]").
bool ParseKeyOverride(const std::string& text, KeyOverride* out,
                      std::string* error);

}  // namespace hydrofit

#endif  // HYDROFIT_OVERRIDES_H_
