// Reading a measured record: a delimited text file with a header of
// `name [unit]` cells, values converted to SI.
//
// Lines whose first non-blank character is # are comments; blank lines are
// skipped. The header is the first other line; its delimiter decides the
// file's: a comma if it has one, else tabs if it has one (names may then
// contain spaces), else runs of blanks (a `[unit]` after a blank belongs to
// the name before it). Data rows of a tab- or blank-separated file are split
// at any run of blanks. Every mistake throws InputError
//   <file>:<line>: column <k> '<name>': <what>; got '<text>', expected <...>
// The normal path allocates nothing per field (std::from_chars on views into
// the file's text): 100k rows of 7 columns read in under 0.1 s.

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "io/text_util.h"
#include "hydrofit/fit_config.h"
#include "io/case_format.h"

namespace hydrofit {
namespace {

using io_internal::ReadTextFile;

namespace fs = std::filesystem;

struct Unit {
  const char* name;
  double si_factor;
};

// The units of a record's columns and their factors to SI. Spellings are
// exact (mm and Mm, mN and MN differ).
constexpr double kDegree = io_internal::kPi / 180.0;
constexpr Unit kUnits[] = {
    {"m", 1.0},     {"mm", 1e-3},   {"cm", 1e-2},     {"km", 1e3},
    {"s", 1.0},     {"ms", 1e-3},   {"deg", kDegree}, {"rad", 1.0},
    {"N", 1.0},     {"kN", 1e3},    {"MN", 1e6},      {"N m", 1.0},
    {"kN m", 1e3},  {"MN m", 1e6},  {"Nm", 1.0},      {"kNm", 1e3},
    {"MNm", 1e6},   {"m/s", 1.0},   {"mm/s", 1e-3},   {"deg/s", kDegree},
    {"rad/s", 1.0}, {"m/s^2", 1.0}, {"m/s2", 1.0},    {"kg", 1.0},
    {"t", 1e3},     {"-", 1.0},     {"", 1.0},        {"Pa", 1.0},
    {"kPa", 1e3},
};

std::string KnownUnits() {
  std::string s;
  for (const Unit& u : kUnits) {
    if (*u.name == '\0') continue;
    if (!s.empty()) s += ", ";
    s += u.name;
  }
  return s + " (or none: SI)";
}

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsBlank(s.back())) s.remove_suffix(1);
  return s;
}

// A cell in double quotes, as spreadsheets write text cells: the quotes go.
std::string_view Unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') {
    return Trim(s.substr(1, s.size() - 2));
  }
  return s;
}

std::string Shown(std::string_view s) {
  constexpr size_t kMax = 60;
  return "'" +
         (s.size() <= kMax ? std::string(s)
                           : std::string(s.substr(0, kMax)) + "...") +
         "'";
}

enum class Delimiter { kComma, kTab, kBlanks };

// Splits a data row into fields (views into `line`).
void SplitRow(std::string_view line, Delimiter d,
              std::vector<std::string_view>* fields) {
  fields->clear();
  if (d == Delimiter::kComma) {
    size_t begin = 0;
    while (true) {
      const size_t comma = line.find(',', begin);
      const size_t end = comma == std::string_view::npos ? line.size() : comma;
      fields->push_back(Unquote(Trim(line.substr(begin, end - begin))));
      if (comma == std::string_view::npos) break;
      begin = comma + 1;
    }
    return;
  }
  size_t i = 0;
  while (true) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    if (i == line.size()) break;
    const size_t begin = i;
    while (i < line.size() && !IsBlank(line[i])) ++i;
    fields->push_back(line.substr(begin, i - begin));
  }
}

// Splits the header into cells, `name [unit]` kept together.
std::vector<std::string_view> SplitHeader(std::string_view line, Delimiter d) {
  std::vector<std::string_view> cells;
  if (d == Delimiter::kComma) {
    SplitRow(line, d, &cells);
    return cells;
  }
  if (d == Delimiter::kTab) {
    size_t i = 0;
    line = Trim(line);
    while (i < line.size()) {
      const size_t tab = line.find('\t', i);
      const size_t end = tab == std::string_view::npos ? line.size() : tab;
      cells.push_back(Unquote(Trim(line.substr(i, end - i))));
      if (tab == std::string_view::npos) break;
      i = tab;
      while (i < line.size() && IsBlank(line[i])) ++i;  // a run of tabs
    }
    return cells;
  }
  // Blanks: a token runs to the next blank outside brackets; a token that
  // starts with [ is the unit of the name before it.
  size_t i = 0;
  bool previous_has_unit = true;
  while (true) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    if (i == line.size()) break;
    const size_t begin = i;
    bool in_brackets = false;
    while (i < line.size() && (in_brackets || !IsBlank(line[i]))) {
      if (line[i] == '[') in_brackets = true;
      if (line[i] == ']') in_brackets = false;
      ++i;
    }
    const std::string_view token = line.substr(begin, i - begin);
    if (token.front() == '[' && !previous_has_unit) {
      const char* start = cells.back().data();
      cells.back() = std::string_view(start, line.data() + i - start);
      previous_has_unit = true;
    } else {
      cells.push_back(token);
      previous_has_unit = token.find('[') != std::string_view::npos;
    }
  }
  return cells;
}


enum class FieldStatus { kOk, kEmpty, kNotNumber, kNotFinite, kOutOfRange };

FieldStatus ParseField(std::string_view s, double* x) {
  if (s.empty()) return FieldStatus::kEmpty;
  const char* begin = s.data();
  const char* end = begin + s.size();
  // from_chars takes no '+'; one is allowed, not followed by another sign.
  if (*begin == '+') {
    ++begin;
    if (begin == end || *begin == '+' || *begin == '-') {
      return FieldStatus::kNotNumber;
    }
  }
  const auto result = std::from_chars(begin, end, *x);
  if (result.ec == std::errc::result_out_of_range) {
    return FieldStatus::kOutOfRange;
  }
  if (result.ec != std::errc() || result.ptr != end) {
    return FieldStatus::kNotNumber;
  }
  return std::isfinite(*x) ? FieldStatus::kOk : FieldStatus::kNotFinite;
}

// The lines of a text, one at a time, with their 1-based numbers; a final
// \r (CRLF files) is dropped.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {
    // A UTF-8 byte order mark, as some spreadsheets write.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  }
  bool Next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    const size_t newline = text_.find('\n', pos_);
    const size_t end =
        newline == std::string_view::npos ? text_.size() : newline;
    *line = text_.substr(pos_, end - pos_);
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int number_ = 0;
};

// Comments and blank lines carry no data.
bool Skipped(std::string_view line) {
  const std::string_view t = Trim(line);
  return t.empty() || t.front() == '#';
}

[[noreturn]] void Fail(const std::string& path, int line,
                       const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

RecordTable ReadRecordCsv(const std::string& path) {
  std::string text, error;
  if (!ReadTextFile(path, &text, &error)) {
    throw InputError("cannot open record file '" + path + "': " + error);
  }
  RecordTable table;
  table.source = path;

  LineCursor lines(text);
  std::string_view line;
  bool have_header = false;
  while (lines.Next(&line)) {
    if (!Skipped(line)) {
      have_header = true;
      break;
    }
  }
  if (!have_header) {
    Fail(path, 1,
         "no header line; got " +
             std::string(text.empty() ? "an empty file"
                                      : "only comments and blank lines") +
             ", expected a header of `name [unit]` cells, then rows of "
             "numbers");
  }
  const int header_line = lines.number();
  const Delimiter delimiter =
      line.find(',') != std::string_view::npos    ? Delimiter::kComma
      : line.find('\t') != std::string_view::npos ? Delimiter::kTab
                                                  : Delimiter::kBlanks;
  const std::vector<std::string_view> cells = SplitHeader(line, delimiter);
  const char* kCellForm = "a header cell `name [unit]` or `name`";
  for (size_t k = 0; k < cells.size(); ++k) {
    const std::string column = "column " + std::to_string(k + 1);
    const std::string_view cell = cells[k];
    std::string_view name = cell, unit;
    const size_t open = cell.find('[');
    if (open != std::string_view::npos) {
      const size_t close = cell.find(']', open);
      if (close == std::string_view::npos || close + 1 != cell.size() ||
          cell.find('[', open + 1) < close) {
        Fail(path, header_line,
             column + ": malformed header cell; got " + Shown(cell) +
                 ", expected " + kCellForm);
      }
      name = Trim(cell.substr(0, open));
      unit = Trim(cell.substr(open + 1, close - open - 1));
    } else if (cell.find(']') != std::string_view::npos) {
      Fail(path, header_line,
           column + ": malformed header cell; got " + Shown(cell) +
               ", expected " + kCellForm);
    }
    if (name.empty()) {
      Fail(path, header_line,
           column + ": empty column name; got " + Shown(cell) + ", expected " +
               kCellForm);
    }
    const std::string named = column + " '" + std::string(name) + "'";
    for (size_t j = 0; j < table.names.size(); ++j) {
      if (table.names[j] == name) {
        Fail(path, header_line,
             named + ": duplicate column name; got " + Shown(name) +
                 " again, expected each name once "
                 "(column " +
                 std::to_string(j + 1) + " has it)");
      }
    }
    const Unit* found = nullptr;
    for (const Unit& u : kUnits) {
      if (unit == u.name) found = &u;
    }
    if (found == nullptr) {
      Fail(path, header_line,
           named + ": unknown unit; got " + Shown(unit) + ", expected one of " +
               KnownUnits());
    }
    table.names.emplace_back(name);
    table.units.emplace_back(unit);
    table.si_factor.push_back(found->si_factor);
  }

  const size_t n = table.names.size();
  table.columns.resize(n);
  const size_t rows_guess =
      static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (std::vector<double>& c : table.columns) c.reserve(rows_guess);
  std::vector<std::string_view> fields;
  fields.reserve(n + 1);
  while (lines.Next(&line)) {
    if (Skipped(line)) continue;
    SplitRow(line, delimiter, &fields);
    if (fields.size() != n) {
      Fail(path, lines.number(),
           "wrong number of fields; got " + std::to_string(fields.size()) +
               " in " + Shown(Trim(line)) + ", expected " + std::to_string(n) +
               " as in the header (line " + std::to_string(header_line) + ")");
    }
    for (size_t k = 0; k < n; ++k) {
      double x = 0.0;
      const FieldStatus status = ParseField(fields[k], &x);
      if (status == FieldStatus::kOk) {
        table.columns[k].push_back(x * table.si_factor[k]);
        continue;
      }
      const std::string where =
          "column " + std::to_string(k + 1) + " '" + table.names[k] + "': ";
      const std::string expected =
          "a finite number" + (table.units[k].empty()
                                   ? std::string()
                                   : " [" + table.units[k] + "]");
      switch (status) {
        case FieldStatus::kEmpty:
          Fail(path, lines.number(),
               where + "empty field; got '', expected " + expected);
        case FieldStatus::kNotFinite:
          Fail(path, lines.number(),
               where + "not finite; got " + Shown(fields[k]) + ", expected " +
                   expected);
        case FieldStatus::kOutOfRange:
          Fail(path, lines.number(),
               where + "out of the range of a double; got " + Shown(fields[k]) +
                   ", expected " + expected);
        default:
          Fail(path, lines.number(),
               where + "not a number; got " + Shown(fields[k]) + ", expected " +
                   expected);
      }
    }
  }
  if (table.columns.empty() || table.columns[0].empty()) {
    Fail(path, header_line,
         "no data rows after the header; got none, expected rows of " +
             std::to_string(n) + " numbers");
  }
  return table;
}

}  // namespace hydrofit
