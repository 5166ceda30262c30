// The `hydrofit compare` job (docs/compare.md): a fit file's records
// against one simulation each of their cases, without fitting. Every
// parameter takes its start value, or the value of the parameter of the same
// name in a fit.json; writes DIR/comparison_<record>.csv, DIR/case_<record>.yaml
// (the case with the values, runnable by hydrofit simulate) and
// DIR/compare.json (per channel RMSE, NRMSE, R^2, correlation, std ratio,
// mean error; with a lag search, the lag of best R^2 and the errors there).

#ifndef HYDROFIT_COMPARE_JOB_H_
#define HYDROFIT_COMPARE_JOB_H_

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "hydrofit/overrides.h"

namespace hydrofit {

struct CompareJobOptions {
  /// --values: a fit.json written by hydrofit fit ("" none). Each parameter
  /// of the fit file takes the "value" of the entry of its "name" there.
  std::string values_path;
  /// --max-lag [s], >= 0: search the lag in [-max_lag, max_lag] that
  /// maximises the record's mean R^2 over its channels (0: no search).
  double max_lag = 0.0;
  bool progress = true;  ///< progress lines on stderr
  /// When set, each progress line (no newline) goes here instead of stderr,
  /// whatever `progress` says.
  std::function<void(const std::string& line)> on_progress;
  /// When set and non-zero (a signal's number), the record's run stops
  /// within 100 steps; nothing is written and InterruptedError is thrown.
  const std::atomic<int>* stop = nullptr;
  /// The command line's --set KEY.PATH=VALUE on the fit file's keys, in order
  /// (overrides.h).
  std::vector<KeyOverride> overrides;
};

/// The errors of one channel (display units: m, deg, m/s, N, N m).
struct CompareChannelResult {
  std::string column, quantity, unit;
  int samples = 0;
  double rmse = 0.0;        ///< [unit]
  double nrmse = 0.0;       ///< rmse / (max - min of the measured)
  double r2 = 0.0;          ///< 1 - SS_res / SS_tot
  double correlation = 0.0;  ///< Pearson's r (NaN for a constant channel)
  double std_ratio = 0.0;   ///< std simulated / std measured
  double mean_error = 0.0;  ///< mean (simulated - measured) [unit]
  /// At the best lag (CompareRecordResult::lag_searched):
  double rmse_at_lag = 0.0, nrmse_at_lag = 0.0, r2_at_lag = 0.0;
};

struct CompareRecordResult {
  std::string name;
  double window_start = 0.0, window_end = 0.0;  ///< [s] first, last sample
  double time_shift = 0.0;  ///< [s] the record's time_shift parameter(s)
  std::vector<CompareChannelResult> channels;
  bool lag_searched = false;  ///< max_lag > 0
  double lag_step = 0.0;      ///< [s] the grid of the search
  double best_lag = 0.0;      ///< [s] sim at t + time_shift + best_lag
  double r2_mean = 0.0;       ///< mean of the channels' R^2 at lag 0
  double r2_mean_at_lag = 0.0;  ///< ... at best_lag
  bool lag_at_bound = false;  ///< |best_lag| = max_lag: may lie beyond
};

/// A parameter value used.
struct CompareParameter {
  std::string name, unit;
  double value = 0.0;  ///< SI (rad for angles)
  double start = 0.0;  ///< the fit file's start, SI
  bool from_values = false;  ///< taken from --values (else the start)
};

struct CompareJobResult {
  std::vector<CompareParameter> parameters;
  /// Parameters of the fit file that --values does not hold (at their
  /// start), and parameters of --values that the fit file does not have.
  std::vector<std::string> not_in_values, not_in_fit_file;
  std::vector<CompareRecordResult> records;
  std::vector<std::string> warnings;
  std::string compare_json;
  std::vector<std::string> cases, comparisons;  ///< files written
  double wall_time = 0.0;  ///< [s]
};

/// Runs the comparison of the fit file into out_dir. Throws InputError for
/// bad input (nothing is written), DivergenceError when a simulation
/// diverges.
CompareJobResult RunCompareJob(const std::string& fit_path,
                               const std::string& out_dir,
                               const CompareJobOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_COMPARE_JOB_H_
