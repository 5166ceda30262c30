// The report's tables (the CSV files hydrofit writes), read by the one
// delimited-table reader of src/io (io/delimited_table.h): header
// `name [unit]`, any unit, `#` comment lines before the header.

#include <string>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/report.h"
#include "io/delimited_table.h"

namespace hydrofit {
namespace report {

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
  io_internal::DelimitedTable t = io_internal::ReadDelimitedTable(path);
  CsvTable out;
  out.path = path;
  out.comments = std::move(t.comments);
  out.names = std::move(t.names);
  out.units = std::move(t.units);
  out.columns = std::move(t.columns);
  return out;
}

}  // namespace report
}  // namespace hydrofit
