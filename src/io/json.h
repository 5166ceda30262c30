// Private to src/: hydrofit's JSON, read and written through nlohmann::json
// (Debian nlohmann-json3-dev). Every JSON file hydrofit writes is built as a
// Json value and laid out by Dump; every one it reads is parsed by Parse,
// whose errors name the source, line and column.

#ifndef HYDROFIT_IO_JSON_H_
#define HYDROFIT_IO_JSON_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hydrofit/overrides.h"

namespace hydrofit {
namespace json {

/// Members keep the order they were added (or read) in.
using Json = nlohmann::ordered_json;

/// x rounded to 10 significant digits, the precision of every number
/// hydrofit writes to JSON (Dump writes a float as printf's %.10g would,
/// locale-free: 3.0 as "3", 1e-7 as "1e-07"), and null when x is not
/// finite: a JSON file never holds nan or inf.
Json Number(double x);

/// x as Dump writes it: %.10g, locale-free, never "-0", and "null" when not
/// finite (for messages and tables that quote a value as the JSON files
/// give it).
std::string NumberText(double x);

/// A list of numbers (Number each).
Json Numbers(const std::vector<double>& v);
Json Numbers(const Eigen::Ref<const Eigen::VectorXd>& v);

/// A matrix as a list of its rows (Number each).
Json Matrix(const Eigen::Ref<const Eigen::MatrixXd>& a);

/// {"name": value, ...} for names and values of the same length (the
/// shorter decides).
Json NamedNumbers(const std::vector<std::string>& names,
                  const std::vector<double>& values);

/// The --set overrides as given, for the outputs' "overrides": ["k=v", ...].
Json Overrides(const std::vector<KeyOverride>& overrides);

/// The text of a JSON file, ending in a newline: objects one member to a
/// line, indented by two; on one line a row (a list of numbers or strings,
/// or an object whose members are scalars or such lists: a channel's
/// statistics, a parameter, an iteration), and any other object or list
/// whose one-line form fits in 100 characters (so a 6x6 matrix is six lines
/// of six numbers). Strings are UTF-8 as given, an invalid byte replaced by
/// U+FFFD.
std::string Dump(const Json& j);

/// The value of `text`; throws InputError "<source>: line L, column C:
/// <what was found; what was expected>" on any syntax error, a number out
/// of range or nesting deeper than 200 levels.
Json Parse(const std::string& text, const std::string& source);

/// Parse of a file's whole text; a file that cannot be read is an
/// InputError naming it and the reason.
Json ReadFile(const std::string& path);

}  // namespace json
}  // namespace hydrofit

#endif  // HYDROFIT_IO_JSON_H_
