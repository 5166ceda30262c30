// The `hydrofit fit` job: read a fit file, its cases and records, solve, and
// write DIR/fit.json, DIR/fitted_case_<record>.yaml (and fitted_case.yaml
// for a single record), DIR/comparison_<record>.csv. And the `hydrofit
// record` job: a synthetic record (a simulation's channels plus noise) in
// the record file format.

#ifndef HYDROFIT_FIT_JOB_H_
#define HYDROFIT_FIT_JOB_H_

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "hydrofit/fit.h"

namespace hydrofit {

struct FitJobOptions {
  bool progress = true;
  const std::atomic<bool>* stop = nullptr;  ///< Ctrl-C
  int threads = 0;  ///< records simulated in parallel; 0: all cores
};

struct FitJobResult {
  FitResult fit;
  std::string fit_json;
  std::vector<std::string> fitted_cases;
  std::vector<std::string> comparisons;
  double wall_time = 0.0;
};

/// Runs the fit file into out_dir. Throws InputError for bad input.
FitJobResult RunFitJob(const std::string& fit_path, const std::string& out_dir,
                       const FitJobOptions& options);

struct RecordJobOptions {
  std::vector<std::string> channels;  ///< quantity names (see QuantitySpec)
  double noise = 0.0;      ///< Gaussian noise, times each channel's std
  std::uint64_t seed = 1;  ///< same seed, same noise
};

/// Simulates the case and writes its channels (time [s] first; angles in
/// deg) with noise to out_file. Returns the number of rows.
long RunRecordJob(const std::string& case_path, const std::string& out_file,
                  const RecordJobOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_FIT_JOB_H_
