// The `hydrofit batch` job: one case run over a set of variations (seeds,
// sea states, currents, any key path), each run in its own folder, the
// batch's statistics in DIR/batch.csv and DIR/batch.json (docs/batch.md).

#ifndef HYDROFIT_BATCH_H_
#define HYDROFIT_BATCH_H_

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hydrofit/overrides.h"

namespace hydrofit {

/// One varied key: its path in the case and its values, as the YAML texts
/// an override takes ("3", "0.5", "jonswap").
struct BatchVariation {
  std::string key;
  std::vector<std::string> values;
};

/// A batch file (docs/batch.md).
struct BatchConfig {
  std::string source;     ///< the batch file
  std::string name;       ///< name (default: the file's stem)
  std::string case_file;  ///< case: relative to the batch file, resolved
  /// fit: a fit file instead of a case (relative, resolved; "" for a case
  /// batch): every run is a fit of it with the run's values as --set on
  /// the fit file's keys.
  std::string fit_file;
  std::vector<BatchVariation> vary;  ///< vary: in the file's order
  /// table: a CSV file of runs (relative to the batch file, resolved; ""
  /// without), its header the key paths, a run per row; with `vary` too,
  /// every row runs for each of vary's combinations.
  std::string table_file;
  std::vector<std::string> table_keys;
  std::vector<std::vector<std::string>> table_rows;
  /// combine: product (every combination, the last key varying fastest) or
  /// zip (the i-th values together; the lists of one length).
  bool zip = false;
  /// statistics: "channel.stat", stat one of mean, std, min, max (over the
  /// run's rows from statistics_from on, as summary.json); of a fit batch
  /// "parameter.value" or "parameter.std_error" (fit.json), or fit.cost
  /// (cost_after) or fit.iterations.
  std::vector<std::string> statistics;
  /// timeseries_channels: the columns of each run's timeseries.csv (names
  /// or globs; default: the statistics' channels).
  std::vector<std::string> timeseries_channels;
  /// statistics_from: as simulate --stats-from [s] (negative: the case's
  /// ramp_time, "ramp" in the file).
  double statistics_from = 0.0;
};

/// Reads and checks a batch file; InputError in the house format (file,
/// line, key path, value, expectation) and a bound on the number of runs.
BatchConfig ReadBatchConfig(const std::string& path);

/// The varied keys of a batch: the table's, then vary's.
std::vector<std::string> BatchKeys(const BatchConfig& config);

/// The runs of a batch: per run the value of each key of BatchKeys. The
/// table's rows in order, each with every combination of vary's values
/// (by `product` or `zip`).
std::vector<std::vector<std::string>> BatchRuns(const BatchConfig& config);

/// The processes of a job that share one batch (an MPI job: src/cli/
/// mpi_ranks.cc; docs/batch.md). Rank 0, the root, hands the runs out one
/// at a time to whichever thread of any rank asks next, so that a long run
/// holds up no others (dynamic load balancing); it gathers their results
/// and writes the batch's files. Every rank writes the folders of the runs
/// it ran, so DIR is a path all of them see. The messages are opaque text:
/// this is a transport, the batch's logic is RunBatch's.
class BatchRanks {
 public:
  virtual ~BatchRanks() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// The ranks on this machine (their share of its cores).
  virtual int local_size() const = 0;
  /// Every rank, once: its error in setting the batch up ("" if none) and
  /// its worker threads. Returns the errors of all ranks joined ("" when
  /// there were none) on every rank; *remote_threads (root): the other
  /// ranks' threads together.
  virtual std::string Start(const std::string& error, int threads,
                            int* remote_threads) = 0;
  /// Not the root, from any of its threads (one at a time): sends the
  /// result of the thread's last run (when last >= 0) and, when `more`,
  /// returns the next run for the thread (-1: none is left).
  virtual long Exchange(long last, const std::string& result, bool more) = 0;
  /// The root, on its own thread while its workers run: answers the other
  /// ranks' exchanges with next->fetch_add(1) (-1 from `runs` on, or once
  /// *stop is set), passes each result to store(rank, run, text), and
  /// returns when all remote_threads have had -1 or left.
  virtual void Serve(
      std::atomic<size_t>* next, size_t runs, int remote_threads,
      const std::function<void(int rank, long run, const std::string& text)>&
          store,
      const std::atomic<int>* stop) = 0;
  /// Every rank, once at the end: the root's outcome (in `outcome` as the
  /// root passes it) on every rank.
  virtual std::string Finish(const std::string& outcome) = 0;
};

struct BatchOptions {
  /// Runs at a time (0: all cores, or under MPI the cores of the machine
  /// shared among its ranks); the results are a serial batch's.
  int threads = 0;
  /// Skip the runs whose folder holds a complete run of the same
  /// overrides (complete.json and summary.json); rerun the others.
  bool resume = false;
  bool progress = true;  ///< a line on stderr per finished run
  /// Overrides of the case applied to every run, before its variation.
  std::vector<KeyOverride> overrides;
  /// When set and non-zero, no new run starts, the running ones stop at
  /// their next output step, and RunBatch writes what finished and throws
  /// InterruptedError.
  const std::atomic<int>* stop = nullptr;
  /// When set, the batch is shared among the ranks of a job (BatchRanks);
  /// otherwise this process runs all of it.
  BatchRanks* ranks = nullptr;
};

struct BatchRunResult {
  std::vector<std::string> values;  ///< of the varied keys
  std::string folder;               ///< DIR/runs/NNNN
  /// ok, resumed (kept from an earlier run), failed (error says why),
  /// interrupted, not_run
  std::string status;
  std::string error;
  double wall_time = 0.0;          ///< [s]
  std::vector<double> statistics;  ///< BatchConfig::statistics (NaN unless ok)
};

struct BatchResult {
  BatchConfig config;
  std::vector<std::string> statistic_units;  ///< "" until a run gives them
  std::vector<BatchRunResult> runs;
  int failed = 0;
  std::string csv, json;   ///< DIR/batch.csv, DIR/batch.json
  double wall_time = 0.0;  ///< [s]
  int ranks = 1;           ///< processes that ran the batch
  int threads = 1;         ///< threads per process
};

/// A Gumbel (extreme value type I) distribution fitted to the maxima (or,
/// with minima, the minima) of a set of realisations by the method of
/// moments: scale beta = s sqrt(6) / pi, location mu = mean - gamma beta
/// (minima: mean + gamma beta), gamma Euler's constant. The location is the
/// distribution's mode: the most probable extreme of one realisation of the
/// same length. NaN below 2 values.
///
/// The location's standard error is the moment estimator's asymptotic one,
/// sqrt(1.1678 / n) beta (its variance from those of the mean and the
/// standard deviation of a Gumbel sample and their covariance: skewness
/// 1.1395, kurtosis 5.4), and its 95 % interval location -+ t(0.975, n - 1)
/// standard errors (Student's quantile for the few realisations a study
/// has; batch_test checks its coverage by Monte Carlo).
struct GumbelFit {
  double location = std::numeric_limits<double>::quiet_NaN();
  double scale = std::numeric_limits<double>::quiet_NaN();
  double location_std_error = std::numeric_limits<double>::quiet_NaN();
  double location_ci95_low = std::numeric_limits<double>::quiet_NaN();
  double location_ci95_high = std::numeric_limits<double>::quiet_NaN();
};
GumbelFit FitGumbel(const std::vector<double>& x, bool minima = false);

/// The 97.5 % quantile of Student's t with `dof` degrees of freedom (the
/// half-width of a 95 % interval of a mean over dof + 1 runs, in standard
/// errors): the table's value up to 10, within 1e-4 beyond; NaN below 1.
double StudentT975(int dof);

/// Runs the batch file into out_dir. A run that fails is recorded with its
/// error and the others go on; the batch's files are written at the end
/// (atomically, complete.json last). Throws InputError for a bad batch
/// file, InterruptedError after writing what finished when stopped. With
/// options.ranks, every rank of the job calls it: the root returns the
/// whole result and writes the files; another rank's result holds the runs
/// it ran (the others not_run), its `failed` the root's count, and it
/// throws as the root does.
BatchResult RunBatch(const std::string& batch_path, const std::string& out_dir,
                     const BatchOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_BATCH_H_
