// The `hydrofit sensitivity` job: read a case and a sensitivity file
// (sensitivity_config.h), set the parameters to their nominal values (the
// case's, or the file's start), run the study (sensitivity.h) and write
// DIR/sensitivity.json, DIR/sensitivity.csv and, with sweeps,
// DIR/sweeps.csv. docs/sensitivity.md documents every key, column and
// field. Values are SI (angles in rad) throughout.

#ifndef HYDROFIT_SENSITIVITY_JOB_H_
#define HYDROFIT_SENSITIVITY_JOB_H_

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "hydrofit/fit.h"
#include "hydrofit/sensitivity.h"

#include "hydrofit/overrides.h"

namespace hydrofit {

struct SensitivityJobOptions {
  bool sweep = true;  ///< false: no sweeps (--no-sweep), whatever the file says
  bool progress = true;  ///< lines on stderr
  int threads = 0;       ///< sweep points in parallel; 0: all cores
  /// When set and non-zero (a signal's number), the runs stop within 100
  /// steps; nothing is written and InterruptedError is thrown.
  const std::atomic<int>* stop = nullptr;
  /// SensitivityOptions::on_progress: the progress lines to a callback.
  std::function<void(const std::string& line)> on_progress;
  /// The command line's --set KEY.PATH=VALUE on the case file's keys, in order
  /// (overrides.h).
  std::vector<KeyOverride> overrides;
};

struct SensitivityJobResult {
  SensitivityResult result;
  std::vector<FitParameter> parameters;  ///< with start = the nominal value
  std::vector<std::string> parameter_units;
  std::vector<ResponseStatistic> statistics;
  std::vector<std::string> statistic_units;
  std::string json;        ///< DIR/sensitivity.json
  std::string csv;         ///< DIR/sensitivity.csv
  std::string sweeps_csv;  ///< DIR/sweeps.csv, or "" without sweeps
  double wall_time = 0.0;  ///< [s]
};

/// Runs the study of params_path on case_path into out_dir (created if
/// missing). Throws InputError for bad input (naming the sensitivity file,
/// line and key), DivergenceError when the nominal run diverges.
SensitivityJobResult RunSensitivityJob(const std::string& case_path,
                                       const std::string& params_path,
                                       const std::string& out_dir,
                                       const SensitivityJobOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_SENSITIVITY_JOB_H_
