// The `hydrofit fit` job: read a fit file, its cases and records, solve, and
// write DIR/fit.json, DIR/fitted_case_<record>.yaml (and fitted_case.yaml
// for a single record), DIR/comparison_<record>.csv. And the `hydrofit
// record` job: a synthetic record (a simulation's channels plus noise) in
// the record file format.

#ifndef HYDROFIT_FIT_JOB_H_
#define HYDROFIT_FIT_JOB_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hydrofit/fit.h"

#include "hydrofit/overrides.h"

namespace hydrofit {

struct FitJobOptions {
  bool progress = true;
  /// FitOptions::on_iteration: called with each iteration's number and cost.
  std::function<void(int iteration, double cost)> on_iteration;
  const std::atomic<bool>* stop = nullptr;  ///< Ctrl-C
  int threads = 0;  ///< records simulated in parallel; 0: all cores
  /// Parameters (by name, or "all") whose profile-likelihood interval is
  /// computed after the fit (--profile; fit.h, ProfileParameter).
  std::vector<std::string> profile;
  /// The command line's --set KEY.PATH=VALUE on the fit file's keys, in order
  /// (overrides.h).
  std::vector<KeyOverride> overrides;
  /// When set, the records are shared among the ranks of a job (FitRanks,
  /// fit.h): every rank calls RunFitJob; the root fits and writes DIR, the
  /// others simulate their share of the records until it is done.
  FitRanks* ranks = nullptr;
};

struct FitJobResult {
  FitResult fit;
  std::vector<ProfileInterval> profiles;  ///< in the order of the parameters
  std::string fit_json;
  std::vector<std::string> fitted_cases;
  std::vector<std::string> comparisons;
  double wall_time = 0.0;
};

/// Runs the fit file into out_dir. Throws InputError for bad input. With
/// options.ranks, a rank other than the root returns an empty result once
/// the root is done (and throws when the root failed: its message is the
/// root's to print).
FitJobResult RunFitJob(const std::string& fit_path, const std::string& out_dir,
                       const FitJobOptions& options);

struct RecordJobOptions {
  /// quantity names (see QuantitySpec) or shell globs of them (--channels)
  std::vector<std::string> channels;
  /// Gaussian noise of `noise` times each channel's std over the noise
  /// window (--noise)...
  double noise = 0.0;
  /// ...or of a given std in the file's unit of the channel (deg for
  /// angles): noise_std_all for every channel, noise_std by channel name
  /// (--noise-std V or NAME=V,...). Either these or `noise`, not both.
  std::optional<double> noise_std_all;
  std::map<std::string, double> noise_std;
  /// The window [s] over which `noise` takes each channel's std (the fit
  /// window, not the ramp); default the whole record (--noise-window).
  std::optional<std::pair<double, double>> noise_window;
  /// AR(1) correlation of neighbouring samples' noise, in [0, 1)
  /// (--noise-correlation); the std stays the one asked for.
  double noise_correlation = 0.0;
  /// Same seed, same noise: each channel draws from its own generator,
  /// seeded by the seed and the channel's name, so its noise does not
  /// depend on which other channels are recorded or in what order.
  std::uint64_t seed = 1;
  /// The command line's --set KEY.PATH=VALUE on the case file's keys, in order
  /// (overrides.h).
  std::vector<KeyOverride> overrides;
};

/// Simulates the case and writes its channels (time [s] first; angles in
/// deg) with noise to out_file. Returns the number of rows. Throws
/// InputError for an unknown or repeated channel, a noise std for a channel
/// not recorded, a noise window outside the record or one in which a
/// channel is constant.
long RunRecordJob(const std::string& case_path, const std::string& out_file,
                  const RecordJobOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_FIT_JOB_H_
