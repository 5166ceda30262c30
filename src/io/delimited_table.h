// Private to src/io and src/report: the one reader of delimited text tables
// (src/io/record_reader.cc), for hydrofit's own output tables as written.

#ifndef HYDROFIT_IO_DELIMITED_TABLE_H_
#define HYDROFIT_IO_DELIMITED_TABLE_H_

#include <string>
#include <vector>

namespace hydrofit {
namespace io_internal {

/// A delimited table with its units as written.
struct DelimitedTable {
  std::vector<std::string> comments;  ///< `#` lines before the header, without the `#`
  std::vector<std::string> names;     ///< header names, without the unit
  std::vector<std::string> units;     ///< the units in brackets ("" if none)
  std::vector<std::vector<double>> columns;  ///< columns[j][i], as written
};

/// Reads a table with the record reader's rules (ReadRecord: the delimiter
/// from the header, `#` comments, blank lines, CRLF, a byte order mark,
/// quoted cells, an index column dropped; numbers parsed locale-free) except
/// that any unit is accepted and not converted, an empty, nan or null field
/// reads as NaN and inf as inf, and a header without rows is a table of no
/// rows. Throws InputError "<file>:<line>: column <k> '<name>': ..." as the
/// record reader does.
DelimitedTable ReadDelimitedTable(const std::string& path);

}  // namespace io_internal
}  // namespace hydrofit

#endif  // HYDROFIT_IO_DELIMITED_TABLE_H_
