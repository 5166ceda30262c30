// Sensitivity of response statistics to the model's parameters (THEORY.md
// sect. 9): local derivatives dS/dp of every statistic S with respect to
// every parameter p by automatic differentiation through the whole
// simulation (the identification layer's ApplyFitParameters and
// SimulateChannels run with Jets, kJetSize parameters per pass), normalised
// elasticities (p / S) dS/dp, a ranking of the parameters per statistic,
// and one-at-a-time sweeps (double runs) that show where the response is
// nonlinear. No finite-difference copy of the simulator: the sweeps are
// plain runs at other parameter values.
//
// The statistics are templated on the scalar (double, Jet) so that their
// derivatives come from the Jet time series:
//  - mean, std (population, / n), range (max - min): smooth in the samples.
//  - max, min: the sample at the first arg-extremum (chosen on the values);
//    the derivative is that of the SAMPLED extreme: it jumps where another
//    sample becomes the extreme, and it ignores that the true extreme lies
//    between samples.
//  - sda (significant double amplitude): the mean height of the highest
//    third (at least one) of the waves between successive up-crossings of
//    the mean (x_{i-1} < mean <= x_i, as signal::ComputeStatistics); the
//    crossings and the order of the heights come from the values, each
//    height (max - min of the samples of its wave) carries the Jets.
//  - peak_period, peak_value: the one-sided PSD per rad/s of the window as
//    ONE Hann-tapered Welch segment (mean removed, scaling of
//    signal::WelchPsd). The peak bin k >= 1 is found on the values (FFT);
//    S_{k-1}, S_k, S_{k+1} are then evaluated by a direct DFT of the
//    (Jet) samples and the peak refined by the vertex of the parabola
//    through them, d = (S_{k-1} - S_{k+1}) / (2 (S_{k-1} - 2 S_k +
//    S_{k+1})) clamped to [-1/2, 1/2] (as signal::ComputeSpectralMoments):
//    omega_p = (k + d) delta_omega, peak_period = 2 pi / omega_p, peak_value
//    = S_k - (S_{k-1} - S_{k+1}) d / 4. Smooth while the peak bin does not
//    jump (and d is not clamped); the derivative is that of the refined
//    estimate, not of a true spectral peak.
// Samples are the simulation's output samples (every
// simulation.output_step) inside each statistic's window.

#ifndef HYDROFIT_SENSITIVITY_H_
#define HYDROFIT_SENSITIVITY_H_

#include <Eigen/Core>
#include <limits>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "hydrofit/fit.h"
#include "hydrofit/model.h"
#include "hydrofit/scalar.h"

namespace hydrofit {

/// A response statistic of one channel.
enum class StatisticKind {
  kMean,        ///< "mean" [u]
  kStd,         ///< "std", population standard deviation [u]
  kMax,         ///< "max", largest sample [u]
  kMin,         ///< "min", smallest sample [u]
  kRange,       ///< "range", max - min [u] (e.g. a tendon tension range)
  kSda,         ///< "sda", significant double amplitude [u]
  kPeakPeriod,  ///< "peak_period", 2 pi / omega_p of the PSD [s]
  kPeakValue,   ///< "peak_value", the PSD at its refined peak [u^2 s/rad]
};

/// The file name of a kind ("peak_period").
const char* StatisticKindName(StatisticKind kind);
/// Parses a file name; false when unknown.
bool ParseStatisticKind(const std::string& name, StatisticKind* kind);
/// The unit of a statistic of a channel in unit `channel_unit`: the channel's
/// unit, "s" for peak_period, "<u>^2 s/rad" for peak_value.
std::string StatisticUnit(StatisticKind kind, const std::string& channel_unit);

/// The statistic of n >= 3 uniform samples x of step dt [s] (peak_period and
/// peak_value need n >= 8). With no wave (no two up-crossings), sda is NaN;
/// with a flat PSD (all zero), the peak statistics are NaN. Throws
/// InputError for too few samples.
template <typename T>
T ComputeStatistic(StatisticKind kind, const std::vector<T>& x, double dt);

extern template double ComputeStatistic(StatisticKind,
                                        const std::vector<double>&, double);
#define HYDROFIT_EXTERN_STATISTIC(N)                                 \
  extern template JetN<N> ComputeStatistic(                          \
      StatisticKind, const std::vector<JetN<N>>&, double);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_EXTERN_STATISTIC)
#undef HYDROFIT_EXTERN_STATISTIC

/// A statistic of a simulated channel over a time window.
struct ResponseStatistic {
  std::string name;       ///< for reports, e.g. "surge.mean"
  QuantitySpec quantity;  ///< the channel (fit.h)
  StatisticKind kind = StatisticKind::kMean;
  double window_start = 0.0;                                    ///< [s]
  double window_end = std::numeric_limits<double>::infinity();  ///< [s]
};

/// The output times of the model's run: i output_every time_step [s] up to
/// the duration, t = 0 included.
std::vector<double> OutputTimes(const Model& model);

/// The indices into OutputTimes of a statistic's window (t0 <= t <= t1, to
/// 1e-9 s).
std::vector<int> WindowSamples(const Model& model,
                               const ResponseStatistic& statistic);

/// Runs the model with the parameters at `values` (double, or Jets whose
/// derivative parts say what is differentiated) and returns every
/// statistic. `magnitude`, if given (double only), gets max |x| of each
/// statistic's samples. Throws DivergenceError when the run diverges, and
/// InterruptedError within 100 steps of `stop` (if given) becoming
/// non-zero.
template <typename T>
std::vector<T> EvaluateStatistics(const Model& model,
                                  const std::vector<FitParameter>& parameters,
                                  const std::vector<T>& values,
                                  const std::vector<ResponseStatistic>& stats,
                                  std::vector<double>* magnitude = nullptr,
                                  const std::atomic<int>* stop = nullptr);

extern template std::vector<double> EvaluateStatistics(
    const Model&, const std::vector<FitParameter>&, const std::vector<double>&,
    const std::vector<ResponseStatistic>&, std::vector<double>*,
    const std::atomic<int>*);
#define HYDROFIT_EXTERN_STATISTICS(N)                                     \
  extern template std::vector<JetN<N>> EvaluateStatistics(                \
      const Model&, const std::vector<FitParameter>&,                     \
      const std::vector<JetN<N>>&, const std::vector<ResponseStatistic>&, \
      std::vector<double>*, const std::atomic<int>*);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_EXTERN_STATISTICS)
#undef HYDROFIT_EXTERN_STATISTICS

/// The Jet runs StatisticDerivatives makes for n parameters: one with the
/// narrowest compiled width >= n, ceil(n / 8) beyond 8.
int JetPasses(int n_parameters);

/// dS/dp of every statistic (rows) with respect to every parameter
/// (columns) at `values`, by Jets of the narrowest width >= n (JetPasses runs);
/// `nominal_from_jets` (optional) gets the statistics' values of the first
/// pass. Throws DivergenceError, and InterruptedError on `stop` (as
/// EvaluateStatistics).
Eigen::MatrixXd StatisticDerivatives(
    const Model& model, const std::vector<FitParameter>& parameters,
    const std::vector<double>& values,
    const std::vector<ResponseStatistic>& stats,
    std::vector<double>* nominal_from_jets = nullptr, bool progress = false,
    const std::atomic<int>* stop = nullptr,
    const std::function<void(const std::string&)>& on_progress = {});

/// One parameter's sweep: the others at their nominal values.
struct ParameterSweep {
  std::vector<double> values;   ///< the parameter's values, ascending (SI)
  std::vector<double> factors;  ///< values / nominal (NaN if nominal is 0)
  /// statistic[s][i] at values[i]; NaN where the run diverged.
  std::vector<std::vector<double>> statistic;
  std::vector<bool> diverged;  ///< per point
  int nominal_index = -1;      ///< the point at the nominal value, -1 if none
};

/// The sweep values: `points` evenly spaced from low to high (SI), with the
/// point nearest the nominal value set to it exactly when within 1e-9 of
/// the spacing, or the nominal value inserted when it lies inside the
/// range and is not a point.
std::vector<double> SweepValues(double low, double high, int points,
                                double nominal);

struct SensitivityOptions {
  bool sweep = true;      ///< run the sweeps
  bool progress = false;  ///< lines on stderr
  /// Threads the sweep points run on (results as a serial run's); 0: the
  /// machine's cores.
  int threads = 0;
  /// When set and non-zero (a signal's number), every run stops within 100
  /// steps and RunSensitivity throws InterruptedError.
  const std::atomic<int>* stop = nullptr;
  /// When set, each progress line (no newline) goes here instead of stderr,
  /// whatever `progress` says (from the sweep's threads one at a time).
  std::function<void(const std::string& line)> on_progress;
};

/// Everything a sensitivity study found. Matrices are [statistic][parameter].
struct SensitivityResult {
  std::vector<double> nominal;    ///< S at the nominal values (double run)
  std::vector<double> magnitude;  ///< max |x| of each statistic's samples
  Eigen::MatrixXd derivative;     ///< dS/dp (SI units of S per unit of p)
  /// (p / S) dS/dp [-]; NaN where undefined: S = 0, or for mean, max and min
  /// |S| <= 1e-9 magnitude (S is zero at the channel's scale).
  Eigen::MatrixXd elasticity;
  /// Per statistic, the parameters (indices) by |p dS/dp| descending (the
  /// order of |elasticity|, also where the elasticity is undefined); ties
  /// in file order.
  std::vector<std::vector<int>> ranking;
  Eigen::MatrixXi rank;  ///< 1 = the largest |p dS/dp| of the statistic
  /// The largest |Jet value - double value| / max(|S|, tiny) over the
  /// statistics: both runs are the same simulation, so round-off only.
  double jet_double_mismatch = 0.0;

  std::vector<ParameterSweep> sweeps;  ///< per parameter; empty: no sweep
  /// Per (statistic, parameter), from the sweep (NaN without one):
  Eigen::MatrixXd sweep_min, sweep_max;  ///< of S over the sweep
  /// The slope of the sweep at the nominal point: central difference of its
  /// neighbours (one-sided at an end of the range); NaN if the nominal
  /// value is not a point.
  Eigen::MatrixXd local_slope;
  /// max_i |S_i - (S_0 + dS/dp (p_i - p_0))| / max_i |S_i - S_0| [-]: the
  /// largest distance of the sweep from the tangent line, relative to how
  /// far the sweep moves S. 0 for a linear response; about 0.2 for S ~ p^2
  /// over +-50 %; 0 when S does not move (insensitive).
  Eigen::MatrixXd nonlinearity;
  /// In words: "linear over the range", "nearly linear", "mildly nonlinear",
  /// "nonlinear", "insensitive over the range", with notes on a
  /// non-monotonic sweep, a local slope that disagrees with the derivative
  /// and diverged points.
  std::vector<std::vector<std::string>> assessment;
  std::vector<std::string> warnings;  ///< in words
  int jet_passes = 0;                 ///< Jet runs
  int double_runs = 0;                ///< double runs (nominal + sweeps)
};

/// Runs the study: a double run at `nominal`, the derivatives by Jets, the
/// elasticities and rankings, and (options.sweep) one double run per sweep
/// value of each parameter (`sweep_values[p]`, from SweepValues; empty:
/// that parameter is not swept). Throws DivergenceError when the nominal
/// run diverges; a diverged sweep point is NaN with a warning.
SensitivityResult RunSensitivity(
    const Model& model, const std::vector<FitParameter>& parameters,
    const std::vector<double>& nominal,
    const std::vector<ResponseStatistic>& stats,
    const std::vector<std::vector<double>>& sweep_values,
    const SensitivityOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_SENSITIVITY_H_
