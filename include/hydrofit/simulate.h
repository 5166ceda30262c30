// The `hydrofit simulate` job: read a case, run the forward simulation, write
// DIR/timeseries.csv, DIR/summary.json and DIR/case.resolved.yaml.

#ifndef HYDROFIT_SIMULATE_H_
#define HYDROFIT_SIMULATE_H_

#include <atomic>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"

#include "hydrofit/overrides.h"

namespace hydrofit {

/// One output column: "name [unit]" in the CSV header.
struct Channel {
  std::string name;
  std::string unit;
  std::string header() const { return name + " [" + unit + "]"; }
};

/// The time-series channels of a model, in CSV column order (time first).
std::vector<Channel> TimeSeriesChannels(const Model& model);

/// The values of TimeSeriesChannels for one record.
void ChannelValues(const Model& model, const StepRecord<double>& record,
                   std::vector<double>* values);


struct SimulateOptions {
  bool progress = true;  ///< progress lines on stderr for runs over ~2 s
  /// Threads for a run with no free DOF (Simulator::SetThreads); 0: all
  /// cores.
  int threads = 0;
  /// When set and non-zero (a signal's number, set by its handler), the run
  /// stops at its next output step and throws InterruptedError; nothing is
  /// written (the temporary files are removed).
  const std::atomic<int>* stop = nullptr;
  /// --channels: the columns of timeseries.csv, as names or shell globs
  /// (`*`, `?`, `[...]`) matched against the channel names (time is always
  /// written, first); empty: every channel. A pattern that matches nothing
  /// is an InputError. summary.json keeps every channel's statistics.
  std::vector<std::string> channel_patterns;
  /// --openfast: also write DIR/timeseries.out, the same columns in
  /// OpenFAST's text output format (header lines, tab-separated channel
  /// names from Time, units in parentheses, rows), for OpenFAST's
  /// post-processing tools.
  bool openfast = false;
  /// --netcdf: also write DIR/timeseries.nc, the same columns as a NetCDF
  /// file (an unlimited time dimension and coordinate, one variable per
  /// channel with its units) that xarray.open_dataset reads.
  bool netcdf = false;
  /// --stats-from: summary.json's channel statistics over the rows at
  /// t >= this [s] (0: the whole record; a negative value, set by
  /// `--stats-from ramp`, means the case's simulation.ramp_time). Past the
  /// last row is an InputError.
  double stats_from = 0.0;
  /// The command line's --set KEY.PATH=VALUE on the case file's keys, in order
  /// (overrides.h).
  std::vector<KeyOverride> overrides;
};

/// A unit in OpenFAST's spelling: blanks become '-' ("N m" -> "N-m",
/// "kg m^2" -> "kg-m^2").
std::string OpenFastUnit(const std::string& unit);

/// The indices into `channels` that `patterns` select, in column order,
/// time (index 0) always first; every index when patterns is empty. Throws
/// InputError("<where>: ...") naming a pattern that matches no channel,
/// with the channels there are and the closest name.
std::vector<size_t> SelectChannels(const std::vector<Channel>& channels,
                                   const std::vector<std::string>& patterns,
                                   const std::string& where);

struct SimulateResult {
  std::string timeseries_path;
  std::string openfast_path;  ///< DIR/timeseries.out with --openfast, else ""
  std::string netcdf_path;    ///< DIR/timeseries.nc with --netcdf, else ""

  std::string summary_path;
  std::string resolved_path;
  double wall_time = 0.0;  ///< [s]
  long samples = 0;
};

/// Runs the case file into out_dir (created if missing). Outputs are written
/// under temporary names and renamed only on success; on divergence the
/// partial time series is kept as timeseries.csv.partial and the
/// DivergenceError is rethrown. Throws InputError for bad input.
SimulateResult RunSimulate(const std::string& case_path,
                           const std::string& out_dir,
                           const SimulateOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_SIMULATE_H_
