// The NetCDF time series of `hydrofit simulate --netcdf`.

#include "io/netcdf_series.h"

#include <netcdf.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace hydrofit {
namespace io_internal {

namespace {
constexpr size_t kBlockRows = 4096;
}  // namespace

void NetCdfSeries::Fail(int status, const std::string& what) const {
  throw std::runtime_error("cannot write the NetCDF file '" + path_ + "' (" +
                           what + ": " + nc_strerror(status) + ")");
}

NetCdfSeries::NetCdfSeries(
    const std::string& path, const std::vector<std::string>& names,
    const std::vector<std::string>& units,
    const std::vector<std::pair<std::string, std::string>>& attributes)
    : path_(path) {
  int s = nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &id_);
  if (s != NC_NOERR) {
    id_ = -1;
    Fail(s, "create");
  }
  int dim = -1;
  if ((s = nc_def_dim(id_, "time", NC_UNLIMITED, &dim)) != NC_NOERR) {
    Fail(s, "the time dimension");
  }
  auto text = [&](int var, const char* name, const std::string& value) {
    const int st = nc_put_att_text(id_, var, name, value.size(), value.c_str());
    if (st != NC_NOERR) Fail(st, std::string("attribute ") + name);
  };
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string name = k == 0 ? "time" : names[k];
    int var = -1;
    if ((s = nc_def_var(id_, name.c_str(), NC_DOUBLE, 1, &dim, &var)) !=
        NC_NOERR) {
      Fail(s, "variable " + name);
    }
    text(var, "units", units[k]);
    text(var, "long_name", names[k]);
    if (k == 0) {
      text(var, "standard_name", "time");
      text(var, "axis", "T");
    }
    vars_.push_back(var);
  }
  text(NC_GLOBAL, "Conventions", "CF-1.8");
  for (const auto& a : attributes) text(NC_GLOBAL, a.first.c_str(), a.second);
  if ((s = nc_enddef(id_)) != NC_NOERR) Fail(s, "the header");
  buffer_.assign(names.size(), {});
}

NetCdfSeries::~NetCdfSeries() {
  if (id_ >= 0) nc_close(id_);
}

void NetCdfSeries::AddRow(const std::vector<double>& values) {
  for (size_t k = 0; k < buffer_.size(); ++k) buffer_[k].push_back(values[k]);
  if (buffer_[0].size() >= kBlockRows) Flush();
}

void NetCdfSeries::Flush() {
  const size_t n = buffer_.empty() ? 0 : buffer_[0].size();
  if (n == 0) return;
  const size_t start = written_, count = n;
  for (size_t k = 0; k < buffer_.size(); ++k) {
    const int s =
        nc_put_vara_double(id_, vars_[k], &start, &count, buffer_[k].data());
    if (s != NC_NOERR) Fail(s, "rows " + std::to_string(start));
    buffer_[k].clear();
  }
  written_ += n;
}

void NetCdfSeries::Close() {
  Flush();
  const int s = nc_close(id_);
  id_ = -1;
  if (s != NC_NOERR) Fail(s, "close");
}

}  // namespace io_internal
}  // namespace hydrofit
