// A tolerant CSV reader for the report: the numeric tables hydrofit writes
// (header `name [unit]`, any unit, `#` comment lines before the header).

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/report.h"

namespace hydrofit {
namespace report {
namespace {

std::string Trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) {
    --b;
  }
  return s.substr(a, b - a);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(
        Trim(line.substr(start, comma == std::string::npos ? std::string::npos
                                                           : comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

bool ParseCell(const std::string& cell, double* x) {
  if (cell.empty() || cell == "nan" || cell == "NaN" || cell == "null" ||
      cell == "-nan") {
    *x = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  char* end = nullptr;
  errno = 0;
  *x = std::strtod(cell.c_str(), &end);
  // overflow to +-inf (ERANGE) is kept; gnuplot and the tables show it
  return end == cell.c_str() + cell.size();
}

}  // namespace

int CsvTable::Find(const std::string& name) const {
  for (size_t j = 0; j < names.size(); ++j) {
    if (names[j] == name) return static_cast<int>(j);
  }
  return -1;
}

const std::vector<double>& CsvTable::Column(const std::string& name) const {
  const int j = Find(name);
  if (j < 0) {
    std::string list;
    for (size_t k = 0; k < names.size(); ++k) {
      list += (k ? ", " : "") + names[k];
    }
    throw InputError(path + ": no column '" + name + "'; expected one of " +
                     list);
  }
  return columns[j];
}

CsvTable ReadCsvTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path + ": cannot be read (" + std::strerror(errno) + ")");
  }
  CsvTable t;
  t.path = path;
  std::string line;
  size_t number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (!header) {
      if (trimmed[0] == '#') {
        t.comments.push_back(Trim(trimmed.substr(1)));
        continue;
      }
      for (const std::string& cell : Split(trimmed)) {
        std::string name = cell, unit;
        const size_t open = cell.find('[');
        if (open != std::string::npos) {
          const size_t close = cell.rfind(']');
          if (close == std::string::npos || close < open) {
            throw InputError(path + ": line " + std::to_string(number) +
                             ": header cell '" + cell +
                             "': '[' without ']'; expected 'name [unit]'");
          }
          name = Trim(cell.substr(0, open));
          unit = Trim(cell.substr(open + 1, close - open - 1));
        }
        if (name.empty()) {
          throw InputError(path + ": line " + std::to_string(number) +
                           ": header cell " +
                           std::to_string(t.names.size() + 1) +
                           " has no name; expected 'name [unit]'");
        }
        t.names.push_back(name);
        t.units.push_back(unit);
      }
      t.columns.resize(t.names.size());
      header = true;
      continue;
    }
    const std::vector<std::string> cells = Split(trimmed);
    if (cells.size() != t.names.size()) {
      throw InputError(path + ": line " + std::to_string(number) + ": " +
                       std::to_string(cells.size()) + " cells; expected " +
                       std::to_string(t.names.size()) + " as in the header");
    }
    for (size_t j = 0; j < cells.size(); ++j) {
      double x;
      if (!ParseCell(cells[j], &x)) {
        throw InputError(path + ": line " + std::to_string(number) +
                         ", column " + std::to_string(j + 1) + " ('" +
                         t.names[j] + "'): got '" + cells[j] +
                         "', expected a number");
      }
      t.columns[j].push_back(x);
    }
  }
  if (in.bad()) throw InputError(path + ": read error");
  if (!header) {
    throw InputError(path + ": no header row; expected 'name [unit]' cells");
  }
  return t;
}

}  // namespace report
}  // namespace hydrofit
