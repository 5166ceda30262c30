// Reading a measured record, values converted to SI: a delimited text file
// with a header of `name [unit]` cells, or an OpenFAST text output (free
// text, a line of channel names, a line of units in parentheses, rows), either
// of them possibly xz-compressed (decompressed in memory with liblzma).
//
// Delimited files: lines whose first non-blank character is # are comments;
// blank lines are skipped. The header is the first other line; its delimiter
// decides the file's: a comma if it has one, else tabs if it has one (names
// may then contain spaces), else runs of blanks (a `[unit]` after a blank
// belongs to the name before it). Data rows of a tab- or blank-separated file
// are split at any run of blanks. A leading index column (empty first header
// cell in a comma file, or a first column named index / Unnamed: 0) is
// dropped. Every mistake throws InputError
//   <file>:<line>: column <k> '<name>': <what>; got '<text>', expected <...>
// The normal path allocates nothing per field (std::from_chars on views into
// the file's text): 100k rows of 7 columns read in under 0.1 s.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include <lzma.h>

#include "hydrofit/errors.h"
#include "io/text_util.h"
#include "hydrofit/fit_config.h"
#include "io/case_format.h"
#include "io/delimited_table.h"

namespace hydrofit {
namespace {

using io_internal::ReadTextFile;

namespace fs = std::filesystem;

using Unit = RecordUnit;

// The units of a record's columns, their factors to SI and their dimensions
// (exponents of kg, m, s). Spellings are exact (mm and Mm, mN and MN
// differ). The -spelled moments and the ^2 angular accelerations are
// OpenFAST's.
constexpr double kDegree = io_internal::kPi / 180.0;
constexpr double kRpm = 2.0 * io_internal::kPi / 60.0;
const std::vector<Unit>& UnitTable() {
  static const std::vector<Unit> units = {
      {"m", 1.0, 0, 1, 0, true},        {"mm", 1e-3, 0, 1, 0, true},
      {"cm", 1e-2, 0, 1, 0, true},      {"km", 1e3, 0, 1, 0, true},
      {"s", 1.0, 0, 0, 1, true},        {"ms", 1e-3, 0, 0, 1, true},
      {"deg", kDegree, 0, 0, 0, true},  {"rad", 1.0, 0, 0, 0, true},
      {"N", 1.0, 1, 1, -2, true},       {"kN", 1e3, 1, 1, -2, true},
      {"MN", 1e6, 1, 1, -2, true},      {"N m", 1.0, 1, 2, -2, true},
      {"kN m", 1e3, 1, 2, -2, true},    {"MN m", 1e6, 1, 2, -2, true},
      {"Nm", 1.0, 1, 2, -2, true},      {"kNm", 1e3, 1, 2, -2, true},
      {"MNm", 1e6, 1, 2, -2, true},     {"N-m", 1.0, 1, 2, -2, true},
      {"kN-m", 1e3, 1, 2, -2, true},    {"MN-m", 1e6, 1, 2, -2, true},
      {"m/s", 1.0, 0, 1, -1, true},     {"mm/s", 1e-3, 0, 1, -1, true},
      {"deg/s", kDegree, 0, 0, -1, true}, {"rad/s", 1.0, 0, 0, -1, true},
      {"rpm", kRpm, 0, 0, -1, true},    {"Hz", 1.0, 0, 0, -1, true},
      {"m/s^2", 1.0, 0, 1, -2, true},   {"m/s2", 1.0, 0, 1, -2, true},
      {"deg/s^2", kDegree, 0, 0, -2, true}, {"rad/s^2", 1.0, 0, 0, -2, true},
      {"kg", 1.0, 1, 0, 0, true},       {"t", 1e3, 1, 0, 0, true},
      {"kg m", 1.0, 1, 1, 0, true},     {"kg m^2", 1.0, 1, 2, 0, true},
      {"kg-m", 1.0, 1, 1, 0, true},     {"kg-m^2", 1.0, 1, 2, 0, true},
      {"m^2", 1.0, 0, 2, 0, true},      {"m^3", 1.0, 0, 3, 0, true},
      {"-", 1.0, 0, 0, 0, true},        {"", 1.0, 0, 0, 0, false},
      {"W", 1.0, 1, 2, -3, true},       {"kW", 1e3, 1, 2, -3, true},
      {"Pa", 1.0, 1, -1, -2, true},     {"kPa", 1e3, 1, -1, -2, true},
  };
  return units;
}

const Unit* FindUnit(std::string_view name) {
  for (const Unit& u : UnitTable()) {
    if (name == u.name) return &u;
  }
  return nullptr;
}

std::string KnownUnits() {
  std::string s;
  for (const Unit& u : UnitTable()) {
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

// How a delimited file is read: a record (units converted to SI, every
// field a finite number, at least one row), or one of hydrofit's own tables
// for the report (io_internal::ReadDelimitedTable: units as written, an
// empty, nan or null field NaN, inf kept, no row needed).
struct DelimitedMode {
  bool as_written = false;
  std::vector<std::string>* comments = nullptr;  // the lines before the header
};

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

bool EndsWith(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// xz's stream header magic bytes.
constexpr std::string_view kXzMagic("\xFD" "7zXZ\0", 6);

const char* LzmaReason(lzma_ret r) {
  switch (r) {
    case LZMA_FORMAT_ERROR:
      return "not in the xz format (no xz stream header)";
    case LZMA_DATA_ERROR:
      return "the compressed data are corrupt";
    case LZMA_BUF_ERROR:
      return "the compressed data are truncated";
    case LZMA_OPTIONS_ERROR:
      return "unsupported compression options";
    case LZMA_MEM_ERROR:
      return "out of memory";
    case LZMA_UNSUPPORTED_CHECK:
      return "unsupported integrity check";
    default:
      return "liblzma error";
  }
}

// Decompresses a whole .xz file (all concatenated streams) from memory.
std::string DecompressXz(const std::string& path, const std::string& data) {
  auto fail = [&](lzma_ret ret, uint64_t at) {
    throw InputError(path + ": not a valid xz file: " + LzmaReason(ret) +
                     " (at byte " + std::to_string(at) + " of " +
                     std::to_string(data.size()) +
                     "); expected an xz-compressed record (as `xz FILE` "
                     "writes), or a name without .xz for a plain one");
  };
  // liblzma would ask for more input before judging a short file.
  if (data.compare(0, kXzMagic.size(), kXzMagic) != 0) fail(LZMA_FORMAT_ERROR, 0);
  lzma_stream strm = LZMA_STREAM_INIT;
  lzma_ret ret = lzma_stream_decoder(&strm, UINT64_MAX, LZMA_CONCATENATED);
  if (ret != LZMA_OK) {
    throw InputError("cannot decompress record file '" + path +
                     "': liblzma could not start (" + LzmaReason(ret) + ")");
  }
  std::string out;
  out.reserve(data.size() * 4);
  strm.next_in = reinterpret_cast<const uint8_t*>(data.data());
  strm.avail_in = data.size();
  char buffer[1 << 16];
  lzma_action action = LZMA_RUN;
  while (true) {
    if (strm.avail_in == 0) action = LZMA_FINISH;
    strm.next_out = reinterpret_cast<uint8_t*>(buffer);
    strm.avail_out = sizeof(buffer);
    ret = lzma_code(&strm, action);
    out.append(buffer, sizeof(buffer) - strm.avail_out);
    if (ret == LZMA_STREAM_END) break;
    if (ret != LZMA_OK) {
      const uint64_t at = strm.total_in;
      lzma_end(&strm);
      fail(ret, at);
    }
  }
  lzma_end(&strm);
  return out;
}

// The column name as typed in messages.
std::string Named(size_t k, std::string_view name) {
  return "column " + std::to_string(k + 1) + " '" + std::string(name) + "'";
}

// Whether the first header cell names an index column (dropped).
bool IsIndexName(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(c));
  return lower == "index" || lower == "unnamed: 0";
}

// Appends one column (name and unit already split) to the table, checking the
// name and the unit.
// `seen`: the names so far to their columns (a search per column made a
// header of 100,000 columns take 19 s).
void AddColumn(const std::string& path, int line, size_t k,
               std::string_view name, std::string_view unit,
               const DelimitedMode& mode, RecordTable* table,
               std::unordered_map<std::string, size_t>* seen) {
  const std::string named = Named(k, name);
  if (const auto at = seen->find(std::string(name)); at != seen->end()) {
    Fail(path, line,
         named + ": duplicate column name; got " + Shown(name) +
             " again, expected each name once "
             "(column " +
             std::to_string(at->second + 1) + " has it)");
  }
  seen->emplace(std::string(name), table->names.size());
  const Unit* found = mode.as_written ? nullptr : FindUnit(unit);
  if (found == nullptr && !mode.as_written) {
    Fail(path, line,
         named + ": unknown unit; got " + Shown(unit) + ", expected one of " +
             KnownUnits());
  }
  table->names.emplace_back(name);
  table->units.emplace_back(unit);
  table->si_factor.push_back(found == nullptr ? 1.0 : found->si_factor);
}

// Reads the data rows after the header. `skip` leading fields of each row
// (an index column) are counted but not read; `header_line` is the line the
// messages refer to for the expected field count.
void ReadRows(const std::string& path, const std::string& text,
              LineCursor* lines, Delimiter delimiter, size_t skip,
              int header_line, const DelimitedMode& mode,
              RecordTable* table) {
  const size_t n = table->names.size();
  const size_t n_fields = n + skip;
  table->columns.assign(n, {});
  const size_t rows_guess =
      static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (std::vector<double>& c : table->columns) c.reserve(rows_guess);
  std::vector<std::string_view> fields;
  fields.reserve(n_fields + 1);
  std::string_view line;
  while (lines->Next(&line)) {
    if (Skipped(line)) continue;
    SplitRow(line, delimiter, &fields);
    if (fields.size() != n_fields) {
      Fail(path, lines->number(),
           "wrong number of fields; got " + std::to_string(fields.size()) +
               " in " + Shown(Trim(line)) + ", expected " +
               std::to_string(n_fields) + " as in the header (line " +
               std::to_string(header_line) + ")");
    }
    for (size_t k = 0; k < n; ++k) {
      double x = 0.0;
      const std::string_view field = fields[k + skip];
      const FieldStatus status = ParseField(field, &x);
      if (status == FieldStatus::kOk) {
        table->columns[k].push_back(x * table->si_factor[k]);
        continue;
      }
      if (mode.as_written) {
        // what hydrofit writes for a value it does not have
        if (status == FieldStatus::kEmpty || status == FieldStatus::kNotFinite ||
            field == "null" || field == "NaN" || field == "-nan") {
          table->columns[k].push_back(
              status == FieldStatus::kNotFinite
                  ? x
                  : std::numeric_limits<double>::quiet_NaN());
          continue;
        }
        if (status == FieldStatus::kOutOfRange) {
          table->columns[k].push_back(
              field.front() == '-' ? -std::numeric_limits<double>::infinity()
                                   : std::numeric_limits<double>::infinity());
          continue;
        }
      }
      const std::string where = Named(k + skip, table->names[k]) + ": ";
      const std::string expected =
          (mode.as_written ? "a number" : "a finite number") +
          (table->units[k].empty()
                                   ? std::string()
                                   : " [" + table->units[k] + "]");
      switch (status) {
        case FieldStatus::kEmpty:
          Fail(path, lines->number(),
               where + "empty field; got '', expected " + expected);
        case FieldStatus::kNotFinite:
          Fail(path, lines->number(),
               where + "not finite; got " + Shown(field) + ", expected " +
                   expected);
        case FieldStatus::kOutOfRange:
          Fail(path, lines->number(),
               where + "out of the range of a double; got " + Shown(field) +
                   ", expected " + expected);
        default:
          Fail(path, lines->number(),
               where + "not a number; got " + Shown(field) + ", expected " +
                   expected);
      }
    }
  }
  if ((table->columns.empty() || table->columns[0].empty()) &&
      !mode.as_written) {
    Fail(path, header_line,
         "no data rows after the header; got none, expected rows of " +
             std::to_string(n_fields) + " numbers");
  }
}

RecordTable ParseDelimited(const std::string& path, const std::string& text,
                           const DelimitedMode& mode = DelimitedMode()) {
  RecordTable table;
  table.source = path;
  table.format = "delimited";

  LineCursor lines(text);
  std::string_view line;
  bool have_header = false;
  while (lines.Next(&line)) {
    if (!Skipped(line)) {
      have_header = true;
      break;
    }
    const std::string_view t = Trim(line);
    if (mode.comments != nullptr && !t.empty()) {
      mode.comments->emplace_back(Trim(t.substr(1)));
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
  // An index column: an empty first cell of a comma file (as pandas writes),
  // or a first column named index / Unnamed: 0 (its unit, if any, ignored).
  size_t skip = 0;
  if (cells.size() > 1) {
    const std::string_view first = cells[0];
    const std::string_view first_name = Trim(first.substr(0, first.find('[')));
    if ((delimiter == Delimiter::kComma && first.empty()) ||
        IsIndexName(first_name)) {
      skip = 1;
    }
  }
  const char* kCellForm = "a header cell `name [unit]` or `name`";
  std::unordered_map<std::string, size_t> seen;
  for (size_t k = skip; k < cells.size(); ++k) {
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
    AddColumn(path, header_line, k, name, unit, mode, &table, &seen);
  }
  ReadRows(path, text, &lines, delimiter, skip, header_line, mode, &table);
  return table;
}

// The first blank-separated token of a line.
std::string_view FirstToken(std::string_view line) {
  line = Trim(line);
  size_t end = 0;
  while (end < line.size() && !IsBlank(line[end])) ++end;
  return line.substr(0, end);
}

// An OpenFAST channel-name line: its first token is Time.
bool IsOpenFastNameLine(std::string_view line) {
  return FirstToken(line) == "Time";
}

// Whether the text looks like an OpenFAST output: within its first 40 lines,
// a line starting Time followed by a line starting with (.
bool LooksLikeOpenFast(const std::string& text) {
  LineCursor lines(text);
  std::string_view line;
  bool previous_is_names = false;
  for (int i = 0; i < 40 && lines.Next(&line); ++i) {
    if (previous_is_names && !Trim(line).empty() && Trim(line).front() == '(') {
      return true;
    }
    previous_is_names = IsOpenFastNameLine(line);
  }
  return false;
}

// Splits an OpenFAST unit line into cells: a cell runs to the next blank,
// except inside parentheses.
std::vector<std::string_view> SplitUnitLine(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t i = 0;
  while (true) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    if (i == line.size()) break;
    const size_t begin = i;
    int depth = 0;
    while (i < line.size() && (depth > 0 || !IsBlank(line[i]))) {
      if (line[i] == '(') ++depth;
      if (line[i] == ')' && depth > 0) --depth;
      ++i;
    }
    cells.push_back(line.substr(begin, i - begin));
  }
  return cells;
}

RecordTable ParseOpenFast(const std::string& path, const std::string& text) {
  RecordTable table;
  table.source = path;
  table.format = "openfast";
  const char* kLayout =
      "an OpenFAST text output: free-text lines, a line of channel names "
      "starting with Time, a line of units in parentheses such as (s) (m) "
      "(kN-m), then rows of numbers";

  LineCursor lines(text);
  std::string_view line;
  bool found = false;
  while (lines.Next(&line)) {
    if (IsOpenFastNameLine(line)) {
      found = true;
      break;
    }
  }
  if (!found) {
    Fail(path, 1,
         "no line of channel names; got " +
             (text.empty() ? std::string("an empty file")
                           : std::to_string(lines.number()) +
                                 " lines none of which starts with 'Time'") +
             ", expected " + kLayout);
  }
  const int name_line = lines.number();
  std::vector<std::string_view> names;
  SplitRow(line, Delimiter::kBlanks, &names);

  std::string_view unit_text;
  if (!lines.Next(&unit_text) || Trim(unit_text).empty()) {
    Fail(path, name_line + 1,
         "no unit line after the channel names (line " +
             std::to_string(name_line) + "); got " +
             (lines.number() == name_line ? std::string("the end of the file")
                                          : std::string("a blank line")) +
             ", expected a line of " + std::to_string(names.size()) +
             " units in parentheses such as (s) (m) (deg)");
  }
  const int unit_line = lines.number();
  const std::vector<std::string_view> units = SplitUnitLine(unit_text);
  for (size_t k = 0; k < units.size() && k < names.size(); ++k) {
    const std::string_view cell = units[k];
    if (cell.size() < 2 || cell.front() != '(' || cell.back() != ')' ||
        cell.find_first_of("()", 1) != cell.size() - 1) {
      Fail(path, unit_line,
           Named(k, names[k]) + ": malformed unit cell; got " + Shown(cell) +
               ", expected a unit in parentheses such as (m), (kN-m) or (-)");
    }
  }
  if (units.size() != names.size()) {
    Fail(path, unit_line,
         "wrong number of units; got " + std::to_string(units.size()) +
             " in " + Shown(Trim(unit_text)) + ", expected " +
             std::to_string(names.size()) + " as there are channel names (line " +
             std::to_string(name_line) + ")");
  }
  std::unordered_map<std::string, size_t> seen;
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string_view cell = units[k];
    const std::string_view unit = Trim(cell.substr(1, cell.size() - 2));
    const std::string_view name = k == 0 ? std::string_view("time") : names[k];
    // Messages about the unit refer to the unit line.
    AddColumn(path, unit_line, k, name, unit, DelimitedMode(), &table,
              &seen);
  }
  ReadRows(path, text, &lines, Delimiter::kBlanks, 0, unit_line,
           DelimitedMode(), &table);
  return table;
}

}  // namespace

const RecordUnit* FindRecordUnit(const std::string& name) {
  return FindUnit(name);
}

const std::vector<RecordUnit>& RecordUnits() { return UnitTable(); }

RecordTable ReadRecord(const std::string& path) {
  std::string text, error;
  if (!ReadTextFile(path, &text, &error, io_internal::kMaxRecordBytes)) {
    throw InputError("cannot open record file '" + path + "': " + error);
  }
  std::string_view name(path);
  const bool xz_name = EndsWith(name, ".xz");
  bool compressed = false;
  if (xz_name || text.compare(0, kXzMagic.size(), kXzMagic) == 0) {
    text = DecompressXz(path, text);
    compressed = true;
    if (xz_name) name.remove_suffix(3);
  }
  RecordTable table = EndsWith(name, ".out") || LooksLikeOpenFast(text)
                          ? ParseOpenFast(path, text)
                          : ParseDelimited(path, text);
  table.compressed = compressed;
  return table;
}

RecordTable ReadRecordCsv(const std::string& path) { return ReadRecord(path); }

namespace io_internal {

DelimitedTable ReadDelimitedTable(const std::string& path) {
  std::string text, error;
  if (!ReadTextFile(path, &text, &error, kMaxRecordBytes)) {
    throw InputError("cannot open table '" + path + "': " + error);
  }
  DelimitedTable out;
  DelimitedMode mode;
  mode.as_written = true;
  mode.comments = &out.comments;
  RecordTable t = ParseDelimited(path, text, mode);
  out.names = std::move(t.names);
  out.units = std::move(t.units);
  out.columns = std::move(t.columns);
  return out;
}

}  // namespace io_internal

}  // namespace hydrofit
