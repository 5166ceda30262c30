// Private to src/io and src/app: a time series written as a NetCDF file
// (classic, 64-bit offset) that xarray.open_dataset reads: an unlimited
// dimension `time`, the coordinate variable time(time) [s], one double
// variable per channel over it with its `units` and `long_name`, CF global
// attributes. Rows are buffered and written in blocks.

#ifndef HYDROFIT_IO_NETCDF_SERIES_H_
#define HYDROFIT_IO_NETCDF_SERIES_H_

#include <string>
#include <utility>
#include <vector>

namespace hydrofit {
namespace io_internal {

class NetCdfSeries {
 public:
  /// Creates `path` (replacing it) with the channels `names` (the first is
  /// the time, written as the coordinate `time`) and their `units`;
  /// `attributes` are global text attributes (title, source, ...). Throws
  /// std::runtime_error naming the path on a NetCDF error.
  NetCdfSeries(
      const std::string& path, const std::vector<std::string>& names,
      const std::vector<std::string>& units,
      const std::vector<std::pair<std::string, std::string>>& attributes);
  ~NetCdfSeries();
  NetCdfSeries(const NetCdfSeries&) = delete;
  NetCdfSeries& operator=(const NetCdfSeries&) = delete;

  /// One row: a value per channel, in the order of `names`.
  void AddRow(const std::vector<double>& values);
  /// Writes what is buffered and closes the file; throws on an error.
  void Close();

 private:
  void Flush();
  [[noreturn]] void Fail(int status, const std::string& what) const;

  std::string path_;
  int id_ = -1;
  std::vector<int> vars_;
  std::vector<std::vector<double>> buffer_;  // per channel
  size_t written_ = 0;                       // rows in the file
};

}  // namespace io_internal
}  // namespace hydrofit

#endif  // HYDROFIT_IO_NETCDF_SERIES_H_
