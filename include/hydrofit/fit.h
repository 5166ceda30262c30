// Identification (THEORY.md sect. 8): the forward simulator as the residual
// model of a Ceres least-squares problem. Derivatives by automatic
// differentiation through the whole simulation (Jet, stride kJetSize, in as
// many passes as there are parameters / kJetSize), or by central differences
// as an option; uncertainty from the data Jacobian at the solution,
// Cov = s^2 (J^T J)^+ (pseudo-inverse: singular values below 1e-8 of the
// largest dropped and reported as undetermined combinations) with
// s^2 = 2 cost / (m - n), the data residuals alone (priors excluded).
//
// This is the library layer (issue 4, first part): parameters, records in SI
// and time-series residuals. The fit file and the `hydrofit fit` command come
// on top of it.

#ifndef HYDROFIT_FIT_H_
#define HYDROFIT_FIT_H_

#include <algorithm>
#include <atomic>
#include <functional>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"

namespace hydrofit {

/// What a fitted parameter is.
enum class FitParameterKind {
  kDrag,               ///< C_d of a member group (both section directions, or one)
  kAddedMass,          ///< C_a of a member group
  kLinearDamping,      ///< entry (row, col) of the additional linear damping
  kQuadraticDamping,   ///< entry (row, col) of the additional quadratic damping
  kCurrentSpeed,       ///< current speed at the SWL [m/s]
  kCurrentDirection,   ///< current direction [rad]
  kTauMax,             ///< memory truncation [s] (potential method)
  kAddedMassScale,     ///< scale of A_inf for mode `row` (-1: all modes)
  kInitialDisplacement,  ///< initial displacement of DOF `row` [m or rad]
  kTimeShift,          ///< record time shift [s]: sim compared at t + shift
};

struct FitParameter {
  std::string name;  ///< for reports, e.g. "cd.columns"
  FitParameterKind kind = FitParameterKind::kDrag;
  std::string group;   ///< member group (kDrag, kAddedMass)
  int direction = -1;  ///< section direction 0 (y) or 1 (z); -1 both
  int row = 0, col = 0;
  double start = 0.0;
  double lower = -1e300, upper = 1e300;
  std::optional<double> prior_mean, prior_std;
  /// Typical magnitude: the solver sees value / scale. 0: |start| (or 1).
  double scale = 0.0;
  /// Indices of the records it applies to; empty: all.
  std::vector<int> records;
};

/// A response channel of the simulation.
struct QuantitySpec {
  /// surge, sway, heave [m]; roll, pitch, yaw [rad]; surge_vel ... heave_vel
  /// [m/s]; tendon_tension [N] (with `tendon`); load [N, N m] (with
  /// `load_kind` and `component`: the output column KIND_fx ... KIND_mz).
  /// surge_acc, sway_acc, heave_acc [m/s^2]: the CG's acceleration in g.
  /// accelerometer [m/s^2]: what a sensor fixed on the body reads along its
  /// axis: axis_b . (R^T a_p + gravity (R^T - I) (0, 0, g)), a_p the point's
  /// acceleration in g (R^T a_p = R^T a_CG + domega_b x r_b + omega_b x
  /// (omega_b x r_b)); with `gravity` the specific force less its value at
  /// rest (a sensor zeroed before the test sees the tilted gravity too).
  std::string name;
  int tendon = -1;
  int load_kind = -1;  ///< a LoadKind (dynamics.h), for name "load"
  int component = -1;  ///< 0..5: fx, fy, fz (g) [N], mx, my, mz (g, CG) [N m]
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();  ///< from the CG, b [m]
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitZ();  ///< unit, b
  bool gravity = true;
};

/// One measured channel, SI, with its weight.
struct RecordChannel {
  QuantitySpec quantity;
  std::vector<double> time;   ///< [s], ascending, inside the simulation
  std::vector<double> value;  ///< SI
  double weight = 1.0;        ///< residual = weight (sim - meas)
  /// In a time-series record: weight by the channel's noise, estimated from
  /// the fit's residuals (see Fit). `weight` is then the first pass's.
  bool estimate_noise = false;
};

/// How a record is compared.
enum class FitResidualKind {
  kTimeSeries,  ///< weight (sim(t_i) - meas(t_i)) at every record time
  kSpectrum,    ///< per band: weight_b (log) band power difference
  kStatistics,  ///< weight (stat_sim - stat_meas) for each statistic
};

/// One record with the model that reproduces its conditions.
struct FitRecord {
  std::string name;
  const Model* model = nullptr;  ///< not owned; outlives the fit
  std::vector<RecordChannel> channels;
  FitResidualKind kind = FitResidualKind::kTimeSeries;
  /// kSpectrum: bands [rad/s]; residual log(P_sim / P_meas) (log) or
  /// (P_sim - P_meas) / P_meas per band, times the channel weight... see
  /// RecordResiduals. Periodograms with a Hann taper over the record times
  /// (uniformly sampled).
  std::vector<std::pair<double, double>> bands;
  bool log_spectrum = true;
  /// kStatistics: any of "mean", "std", "min", "max".
  std::vector<std::string> statistics = {"mean", "std", "min", "max"};
};

/// The residuals of one record for simulated channels `sim` (at the record
/// times) against the measurements: what the solver sees.
template <typename T>
void RecordResiduals(const FitRecord& record,
                     const std::vector<std::vector<T>>& sim,
                     std::vector<T>* residuals);
/// Their number for a record.
int NumRecordResiduals(const FitRecord& record);

/// The processes of a job that share a fit's records (an MPI job: src/cli/
/// mpi_ranks.cc; docs/fit_reference.md). The root runs the solver; before
/// each of its evaluations it sends the point to the other ranks, each
/// simulates its share of the records (record r on rank r mod size) and
/// returns their residuals and Jacobians, and the root puts them where the
/// solver reads them, in the records' order: the fit is a serial fit's to
/// the last bit. The messages are opaque: this is a transport.
class FitRanks {
 public:
  virtual ~FitRanks() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Every rank, once after reading the fit: its error ("" if none) in;
  /// the errors of all ranks joined ("" when none) out, on every rank.
  virtual std::string Agree(const std::string& error) = 0;
  /// Every rank: the root's `text` on every rank (the others wait for it
  /// without spinning a core).
  virtual std::string Broadcast(const std::string& text) = 0;
  /// Not the root, from any of its threads (one at a time): a result to
  /// the root.
  virtual void SendToRoot(const std::string& bytes) = 0;
  /// The root: the next result from any rank, in whatever order they come.
  virtual std::string ReceiveAny() = 0;
};

struct FitOptions {
  /// When set and true, the solver stops after the current iteration and the
  /// best estimate so far is returned (interrupted = true).
  const std::atomic<bool>* stop = nullptr;
  int max_iterations = 50;
  bool numeric_derivatives = false;  ///< central differences instead of Jets
  /// none, huber, cauchy: applied residual by residual (each weighted
  /// residual r enters as sign(r) sqrt(rho(r^2))); the uncertainty is
  /// computed from the plain (unrobustified) data residuals.
  std::string loss = "none";
  double loss_scale = 1.0;
  /// Per-iteration lines on stderr, and within an iteration a line at
  /// least every 5 s saying which record is being simulated and how far.
  bool progress = false;
  /// Called after each iteration (the start included) with its number,
  /// numbered across the solver's rounds, and the cost then; on the
  /// solver's thread (the Python module's fit(progress=callable)).
  std::function<void(int iteration, double cost)> on_iteration;
  double function_tolerance = 1e-8;
  double gradient_tolerance = 1e-10;   ///< Ceres' gradient_tolerance
  double parameter_tolerance = 1e-8;   ///< Ceres' parameter_tolerance
  bool dogleg = false;  ///< Powell's dogleg instead of Levenberg-Marquardt
  double initial_trust_region_radius = 1e4;  ///< in the scaled variables
  /// Multi-start: solves from `starts` points, the parameters' own start
  /// values first and the rest a Latin hypercube over each parameter's
  /// range (its bounds; a missing bound is taken as start -+ 2 scale,
  /// scale |start| unless given), from a generator seeded by start_seed.
  int starts = 1;
  std::uint64_t start_seed = 1;
  /// Threads over which the records are simulated, and the starts after
  /// the first run side by side (threads / starts each); 0: the machine's
  /// cores. The results are a serial fit's to the last bit: the records are
  /// simulated before the solver reads them and summed in their order.
  /// Starts side by side report no iterations to on_iteration.
  int threads = 0;
  /// When set (the root's), the records are shared among the ranks of a
  /// job (FitRanks); the starts of a multi-start then run one at a time,
  /// each on every rank. The other ranks run ServeFitRanks meanwhile.
  FitRanks* ranks = nullptr;
};

struct FitResult {
  std::vector<std::string> names;
  std::vector<double> start, value, std_error;
  Eigen::MatrixXd correlation;
  std::string termination;
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  int residuals = 0;  ///< m (data residuals, priors excluded)
  int rank = 0;       ///< numerical rank of the data Jacobian
  /// Per parameter: 0 inside its bounds at the solution, -1 on its lower,
  /// +1 on its upper bound (where the solver held it; see Fit).
  std::vector<int> at_bound;
  std::vector<std::string> warnings;  ///< in words
  bool interrupted = false;           ///< stopped by FitOptions::stop
  /// With FitOptions::ranks: the record evaluations the final solve took
  /// from the other ranks (0 without ranks).
  long results_from_other_ranks = 0;
  double residual_variance = 0.0;     ///< s^2 = 2 cost / (m - n)
  /// Per parameter, the standard error robust to serially correlated
  /// residuals (HacCovariance over each time-series channel's residuals;
  /// heteroskedasticity-robust only for spectrum and statistics residuals).
  std::vector<double> std_error_robust;
  /// The largest Bartlett bandwidth (lags) HacCovariance used on the
  /// prewhitened residuals.
  int robust_lags = 0;
  /// With a rank-deficient Jacobian: the combinations the records do
  /// determine, sum_i coefficients[i] value_i (SI), one per determined
  /// direction of the scaled Jacobian (its right singular vectors above the
  /// rank cut, mapped to SI and normalised to a largest coefficient of 1),
  /// with their value and (classical) standard error. Empty at full rank.
  struct Combination {
    std::vector<double> coefficients;
    double value = 0.0, std_error = 0.0;
  };
  std::vector<Combination> determined;

  /// Per record and channel: the noise std [SI] the residuals at the
  /// solution imply, sqrt(RSS_c / (n_c (m - n) / m)) (the channel's share
  /// of the degrees of freedom); NaN outside time-series records.
  std::vector<std::vector<double>> noise_std;
  /// Per record and channel: the weight of the final solve.
  std::vector<std::vector<double>> weights;
  /// Solves with re-estimated noise weights (1 when no channel estimates
  /// its noise), and whether the weights settled within
  /// kNoiseWeightTolerance before the pass limit.
  int noise_passes = 1;
  bool noise_converged = true;

  /// With FitOptions::starts > 1: every start, where it ended and at what
  /// cost (all with the weights of the first start's solution, so that
  /// their costs compare), and the distinct minima they found, lowest cost
  /// first. Two ends are one minimum when every parameter agrees within
  /// max(2 standard errors, 1e-3 of its scale). The result above is the
  /// lowest minimum's (solved again with its own noise passes if it is not
  /// the first start's).
  struct StartRun {
    std::vector<double> start, value;  ///< SI
    double cost = 0.0;
    std::string termination;
    int minimum = 0;  ///< index into minima
  };
  struct Minimum {
    std::vector<double> value;  ///< SI, of its lowest-cost run
    double cost = 0.0;
    int runs = 0;  ///< starts that ended in it
  };
  std::vector<StartRun> start_runs;
  std::vector<Minimum> minima;

  /// One entry of Ceres' Solver::Summary::iterations, as the solver saw it.
  struct Iteration {
    int iteration = 0;  ///< 0 is the evaluation at the start values
    /// The solver's cost 0.5 sum r^2 at the accepted point of this
    /// iteration: weighted residuals after the robust loss (each entering as
    /// sign(r) sqrt(rho(r^2))), priors included.
    double cost = 0.0;
    double cost_change = 0.0;  ///< the decrease of the cost by this step
    /// Max norm of the gradient, and the norm of the step, in the solver's
    /// scaled variables (each parameter divided by its scale).
    double gradient_max_norm = 0.0;
    double step_norm = 0.0;
    double trust_region_radius = 0.0;  ///< in the scaled variables
    bool step_is_successful = false;   ///< false: the step was rejected
    /// The noise pass (0 first) whose solve made this iteration; costs of
    /// different passes use different weights.
    int pass = 0;
  };
  /// Per iteration, from the start (iterations + noise_passes entries: each
  /// pass begins with the point the last one ended at, costed with its new
  /// weights, under the same iteration number): history.back().cost is
  /// final_cost, and with one pass history[0].cost is initial_cost (with
  /// more, initial_cost is the start's cost with the final weights).
  std::vector<Iteration> history;
};

/// The magnitude each parameter is divided by for the solver: its scale,
/// else |start|, else 1.
std::vector<double> ParameterScales(const std::vector<FitParameter>& parameters);

/// Sets the parameters' values (SI) into p for record `record`.
template <typename T>
void ApplyFitParameters(const Model& model,
                        const std::vector<FitParameter>& parameters,
                        const std::vector<T>& values, int record,
                        Parameters<T>* p);

/// The simulated channel at the record's output samples, interpolated
/// linearly to each record time. Throws DivergenceError when the simulation
/// diverges. progress, if given, is called with the simulated time every
/// 100 steps.
template <typename T>
void SimulateChannels(const Model& model, const Parameters<T>& p,
                      const std::vector<RecordChannel>& channels,
                      std::vector<std::vector<T>>* simulated,
                      const T& time_shift = T(0.0),
                      const std::function<void(double)>* progress = nullptr);

/// Noise passes (see Fit) stop when no channel's weight moves by more than
/// this (relative), and after at most kMaxNoisePasses solves.
constexpr double kNoiseWeightTolerance = 0.02;
constexpr int kMaxNoisePasses = 6;

/// Solves the problem from the parameters' start values: Ceres'
/// Levenberg-Marquardt with the bounds, in rounds. A parameter resting on a
/// bound for a few successful iterations is held there while the others are
/// solved for (the projected steps would crawl towards the same point), and
/// freed when the cost falls back into the box; the result is the
/// bound-constrained minimum. A record evaluated twice at the same values is
/// simulated once.
///
/// Channels with estimate_noise are weighted by their noise: after a solve,
/// each such channel's weight becomes 1 / its noise_std at the solution and
/// the problem is solved again from there, until the weights settle (the
/// maximum-likelihood estimate with an unknown noise variance per channel,
/// by iterated reweighting). When every data channel estimates its noise,
/// there are no priors and no robust loss, weights that change only by a
/// common factor leave the minimum where it is and are applied without
/// another solve. The covariance is that of the final weights, so s^2 is
/// about 1 and each channel's own noise sets its share of the errors.
FitResult Fit(const std::vector<FitRecord>& records,
              const std::vector<FitParameter>& parameters,
              const FitOptions& options);

/// The profile-likelihood 95 % interval of one parameter: the values t for
/// which D(t) = 2 (C(t) - C_min) / s^2 <= 3.84 (chi^2 with one degree of
/// freedom), C(t) the least cost with the parameter held at t and the
/// others solved for (from where the last point solved on that side left
/// them), C_min and
/// s^2 the fit's, with the fit's final weights held. Each end is bracketed
/// from value -+ 1.96 std_error outward (doubling) and refined on sqrt(D),
/// which is linear in t where the cost is quadratic, to |D - 3.84| < 0.05;
/// an end that reaches a bound before D does stops there (at_bound); an
/// end that no doubling reaches is infinite (the records do not bound the
/// parameter on that side). Where
/// the cost is quadratic the interval is value +- 1.96 std_error; where it
/// is not, the two differ and the profile is the one to believe.
struct ProfileInterval {
  int parameter = 0;  ///< index
  double lower = 0.0, upper = 0.0;  ///< SI
  bool lower_at_bound = false, upper_at_bound = false;
  /// Every point solved, (t, D(t)), in the order solved.
  std::vector<std::pair<double, double>> points;
  /// The least D found: below 0 when a profile point found a lower cost
  /// than the fit (it had not converged, or another minimum lies near).
  double least = 0.0;
};
ProfileInterval ProfileParameter(const std::vector<FitRecord>& records,
                                 const std::vector<FitParameter>& parameters,
                                 const FitResult& fit, int index,
                                 const FitOptions& options);

/// A rank of a FitRanks job but the root: simulates its share of the
/// records (their definitions and the parameters' as the root's; the
/// weights, point and scales come with each request) on `threads` threads
/// whenever the root asks, until the root ends the job (EndFitRanks).
/// Returns the root's outcome text.
std::string ServeFitRanks(const std::vector<FitRecord>& records,
                          const std::vector<FitParameter>& parameters,
                          FitRanks* ranks, int threads);
/// The root: ends the other ranks' ServeFitRanks with `outcome`.
void EndFitRanks(FitRanks* ranks, const std::string& outcome);

/// Covariance of least-squares estimates robust to serial correlation (and
/// unequal variance) of the residuals e within each segment
/// [first, first + size) of the rows (a channel's samples; no lags across
/// segments): (J^T J)^+ S (J^T J)^+, S summed over segments. Per segment
/// the residuals are prewhitened by an AR(1), v_t = e_t - phi e_{t-1}
/// (v_1 = e_1; phi their lag-1 coefficient, held within +-0.97), so that
/// sum_t J_t e_t = sum_t Jf_t v_t exactly, with the filtered Jacobian
/// Jf_t = J_t + phi Jf_{t+1} (zero past the segment's end). S is the
/// Newey-West (Bartlett) long-run sum of the scores h_t = Jf_t v_t,
/// H_0 + sum_{l=1..L} (1 - l / (L + 1)) (H_l + H_l^T),
/// H_l = sum_t h_t h_{t-l}^T, L by Andrews' (1991) AR(1) plug-in on v,
/// L = floor(1.1447 (a n)^(1/3)), a = 4 rho^2 / ((1 - rho)^2 (1 + rho)^2),
/// at most n / 2. Segments shorter than 3 samples add sum g_t g_t^T,
/// g_t = J_t e_t. The prewhitening is what makes the intervals cover at the
/// correlations of oversampled records: plain Newey-West, with its
/// bandwidth from e, undercovers there (88-91 % for a nominal 95 % at
/// lag-1 correlation 0.8, 400 samples; 90-96 % with it). The
/// pseudo-inverse keeps the directions the Jacobian determines (singular
/// values above 1e-8 of the largest). *lags, if given, gets the largest L.
Eigen::MatrixXd HacCovariance(const Eigen::MatrixXd& jacobian,
                              const Eigen::VectorXd& residuals,
                              const std::vector<std::pair<int, int>>& segments,
                              int* lags = nullptr);

/// The data Jacobian d(residuals)/d(values) (SI) at the given values, by
/// automatic differentiation (numeric = false) or central differences.
Eigen::MatrixXd FitJacobian(const std::vector<FitRecord>& records,
                            const std::vector<FitParameter>& parameters,
                            const std::vector<double>& values, bool numeric);

extern template void ApplyFitParameters(const Model&,
                                        const std::vector<FitParameter>&,
                                        const std::vector<double>&, int,
                                        Parameters<double>*);
extern template void SimulateChannels(const Model&, const Parameters<double>&,
                                      const std::vector<RecordChannel>&,
                                      std::vector<std::vector<double>>*,
                                      const double&,
                                      const std::function<void(double)>*);
extern template void RecordResiduals(const FitRecord&,
                                     const std::vector<std::vector<double>>&,
                                     std::vector<double>*);
#define HYDROFIT_EXTERN_FIT(N)                                                \
  extern template void ApplyFitParameters(                                    \
      const Model&, const std::vector<FitParameter>&,                         \
      const std::vector<JetN<N>>&, int, Parameters<JetN<N>>*);                \
  extern template void SimulateChannels(                                      \
      const Model&, const Parameters<JetN<N>>&,                               \
      const std::vector<RecordChannel>&, std::vector<std::vector<JetN<N>>>*,  \
      const JetN<N>&, const std::function<void(double)>*);                    \
  extern template void RecordResiduals(const FitRecord&,                      \
                                       const std::vector<std::vector<JetN<N>>>&, \
                                       std::vector<JetN<N>>*);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_EXTERN_FIT)
#undef HYDROFIT_EXTERN_FIT

/// The time shift of record `record` among the parameter values.
template <typename T>
T RecordTimeShift(const std::vector<FitParameter>& parameters,
                  const std::vector<T>& values, int record) {
  T shift = T(0.0);
  for (size_t k = 0; k < parameters.size(); ++k) {
    if (parameters[k].kind != FitParameterKind::kTimeShift) continue;
    const auto& r = parameters[k].records;
    if (r.empty() || std::find(r.begin(), r.end(), record) != r.end()) {
      shift += values[k];
    }
  }
  return shift;
}

}  // namespace hydrofit

#endif  // HYDROFIT_FIT_H_
