#include "io/json.h"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "hydrofit/errors.h"

namespace hydrofit {
namespace json {

namespace {

// %.10g, independent of the C locale's decimal point; "null" when not
// finite, never "-0"
std::string FormatNumber(double x) {
  if (!std::isfinite(x)) return "null";
  x += 0.0;
  char buf[64];
  const auto written =
      std::to_chars(buf, buf + sizeof(buf), x, std::chars_format::general, 10);
  return std::string(buf, written.ptr);
}

}  // namespace

Json Number(double x) {
  if (!std::isfinite(x)) return nullptr;
  // the value of the text Dump writes, so that a value read back equals the
  // one written
  const std::string text = FormatNumber(x);
  double rounded = x;
  std::from_chars(text.data(), text.data() + text.size(), rounded);
  return rounded;
}

std::string NumberText(double x) { return FormatNumber(x); }

Json Numbers(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(Number(x));
  return a;
}

Json Numbers(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(Number(v(i)));
  return a;
}

Json Matrix(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < a.cols(); ++j) row.push_back(Number(a(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json NamedNumbers(const std::vector<std::string>& names,
                  const std::vector<double>& values) {
  Json o = Json::object();
  for (size_t i = 0; i < names.size() && i < values.size(); ++i) {
    o[names[i]] = Number(values[i]);
  }
  return o;
}

Json Overrides(const std::vector<KeyOverride>& overrides) {
  Json a = Json::array();
  for (const KeyOverride& o : overrides) a.push_back(o.text);
  return a;
}

namespace {

constexpr size_t kLineWidth = 100;

// nlohmann's own printer (Grisu2) may give 17 digits for a value of 10
// (0.7029802255 as 0.7029802255000001), so floats are printed here
std::string Scalar(const Json& j) {
  if (j.is_number_float()) return FormatNumber(j.get<double>());
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// the one-line form, with ", " and ": " as separators
void Flat(const Json& j, std::string* out) {
  if (j.is_array()) {
    *out += '[';
    bool first = true;
    for (const Json& item : j) {
      if (!first) *out += ", ";
      first = false;
      Flat(item, out);
    }
    *out += ']';
  } else if (j.is_object()) {
    *out += '{';
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) *out += ", ";
      first = false;
      *out += Scalar(Json(it.key()));
      *out += ": ";
      Flat(it.value(), out);
    }
    *out += '}';
  } else {
    *out += Scalar(j);
  }
}

bool OnlyScalars(const Json& j) {
  for (const Json& item : j) {
    if (item.is_structured()) return false;
  }
  return true;
}

// a row: a list of scalars, or an object whose members are scalars or lists
// of scalars (a channel's statistics, a parameter, an iteration)
bool Row(const Json& j) {
  if (j.is_array()) return OnlyScalars(j);
  for (const Json& member : j) {
    if (member.is_object() || (member.is_array() && !OnlyScalars(member))) {
      return false;
    }
  }
  return true;
}

void Write(const Json& j, size_t indent, std::string* out) {
  if (!j.is_structured() || j.empty()) {
    Flat(j, out);
    return;
  }
  if (indent > 0) {
    if (Row(j)) {
      Flat(j, out);
      return;
    }
    std::string flat;
    Flat(j, &flat);
    if (indent + flat.size() <= kLineWidth) {
      *out += flat;
      return;
    }
  }
  const std::string pad(indent + 2, ' ');
  *out += j.is_array() ? "[\n" : "{\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) *out += ",\n";
    first = false;
    *out += pad;
    if (j.is_object()) {
      *out += Scalar(Json(it.key()));
      *out += ": ";
    }
    Write(it.value(), indent + 2, out);
  }
  *out += '\n';
  *out += std::string(indent, ' ');
  *out += j.is_array() ? ']' : '}';
}

constexpr int kMaxDepth = 200;

// "line L, column C" of the byte before `byte` (nlohmann counts from 1)
std::string Position(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  const size_t end = byte > 0 ? std::min(byte - 1, text.size()) : 0;
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's message without its "[json.exception.parse_error.101] parse
// error at line L, column C: " prefix (the position is given our way), and
// what was expected where it says only "invalid literal"
std::string Reason(const std::string& what) {
  std::string reason = what;
  const size_t column = what.find("column ");
  const size_t colon =
      column != std::string::npos ? what.find(": ", column) : std::string::npos;
  if (colon != std::string::npos) {
    reason = what.substr(colon + 2);
  } else if (what.find("] ") != std::string::npos) {
    reason = what.substr(what.find("] ") + 2);
  }
  if (reason.find("invalid literal") != std::string::npos &&
      reason.find("expected") == std::string::npos) {
    reason +=
        "; expected a value: an object, array, string, number, true, false "
        "or null (JSON has no NaN or Infinity)";
  }
  return reason;
}

}  // namespace

std::string Dump(const Json& j) {
  std::string out;
  Write(j, 0, &out);
  out += '\n';
  return out;
}

Json Parse(const std::string& text, const std::string& source) {
  const Json::parser_callback_t depth_check =
      [&source](int depth, Json::parse_event_t, Json&) {
        if (depth >= kMaxDepth) {  // depth counts from 0
          throw InputError(source + ": nesting deeper than " +
                           std::to_string(kMaxDepth) + " levels");
        }
        return true;
      };
  try {
    return Json::parse(text, depth_check);
  } catch (const Json::parse_error& e) {
    throw InputError(source + ": " + Position(text, e.byte) + ": " +
                     Reason(e.what()));
  } catch (const Json::exception& e) {
    // out_of_range.406: a number that does not fit a double
    throw InputError(source + ": " + Reason(e.what()));
  }
}

Json ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot be read (" + std::strerror(errno) + ")");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return Parse(ss.str(), path);
}

}  // namespace json
}  // namespace hydrofit
