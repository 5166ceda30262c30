// Free-decay analysis: the extrema of a decaying oscillation, its period and
// logarithmic decrement cycle by cycle, and the p-q fit of the damping ratio
// against amplitude that gives the linear and quadratic damping of
//
//   (M + A) x'' + B1 x' + B2 x' |x'| + C x = 0.
//
// Equivalent linearisation (energy balance over one cycle of x = X cos wt):
// the quadratic term dissipates (8/3) B2 w^2 X^3 per cycle, a linear damper
// B pi w X^2, so B_eq = B1 + (8 / (3 pi)) w X B2. With m = M + A, the natural
// frequency w_n and the damped w_d = w_n sqrt(1 - zeta^2) at which the decay
// oscillates (w = w_d):
//
//   zeta_eq(X) = B_eq / (2 m w_n) = p + q X,
//   p = B1 / (2 m w_n),   q = 4 w_d B2 / (3 pi m w_n),
//
// hence B1 = 2 m w_n p and B2 = 3 pi m w_n q / (4 w_d). The measured damping
// ratio of a cycle is zeta = delta / sqrt(4 pi^2 + delta^2) with delta the
// logarithmic decrement per full cycle, exact for linear damping; the p-q
// relation is first order in the damping (light damping). docs/decay.md has
// the method, the options and the outputs.

#ifndef HYDROFIT_DECAY_H_
#define HYDROFIT_DECAY_H_

#include <optional>
#include <string>
#include <vector>

namespace hydrofit {

/// Which extrema a logarithmic decrement is taken between.
enum class DecrementBasis {
  /// Successive extrema (peak, then trough, then peak, ...), using |trough|:
  /// delta = 2 ln(|x_k| / |x_k+1|), one row per half cycle. Twice the data;
  /// an error e in the equilibrium makes successive rows alternate by about
  /// +-4 e / X, which largely cancels in the fit.
  kHalfCycle,
  /// Extrema of the same sign one period apart (peak to peak and trough to
  /// trough): delta = ln(|x_k| / |x_k+2|). Insensitive to the equilibrium to
  /// first order.
  kFullCycle,
};

/// Settings of a decay analysis. Values are in the signal's SI unit (m or
/// rad for a displacement; the analysis itself is unit-agnostic).
struct DecayOptions {
  /// Window [t_start, t_end] [s] analysed (default: the whole signal).
  std::optional<double> t_start, t_end;
  /// The equilibrium the signal oscillates about [signal unit]. Default: the
  /// mean of the last tail_fraction of the window; when that tail holds at
  /// least one whole cycle (two up-crossings of the first estimate) the mean
  /// over the whole cycles in it, which removes the bias of a part cycle.
  std::optional<double> equilibrium;
  double tail_fraction = 0.2;  ///< (0, 1]: share of the window for the mean
  /// Extrema smaller than this (|x - equilibrium|) end the analysis: the
  /// cycles used run from the first complete half cycle to the last extremum
  /// before the first one below it [signal unit]. 0: automatic, 10 x the
  /// estimated noise standard deviation (noise_std).
  double min_amplitude = 0.0;
  DecrementBasis basis = DecrementBasis::kHalfCycle;
  /// Half-width of the least-squares parabola refining each extremum, as a
  /// share of its half cycle (at least one sample each side: three samples).
  double peak_fit_fraction = 0.25;
  /// Weights of the p-q fit: X^2 (true), since noise of std s on the
  /// extrema errs a row's zeta by about s / (pi X); or all 1 (false).
  bool weighted_fit = true;
  /// m = M + A [kg, or kg m^2 for a rotation]: enables B1, B2.
  std::optional<double> mass;
  /// C [N/m, or N m/rad]: with the mass, checked against the measured
  /// period; without it, gives m = C / w_n^2 from the measured period.
  std::optional<double> stiffness;
  /// Names the signal in messages, e.g. "rec.csv column 'heave'".
  std::string source = "signal";
};

/// One extremum of the signal, between two crossings of the equilibrium.
struct DecayExtremum {
  double time = 0.0;       ///< [s], refined by the parabola
  double value = 0.0;      ///< x - equilibrium at the extremum [signal unit]
  double amplitude = 0.0;  ///< |value| [signal unit]
  double crossing_before = 0.0;  ///< crossing of the equilibrium before [s]
  double crossing_after = 0.0;   ///< crossing after [s]
  bool used = false;             ///< above the amplitude threshold, in the run
};

/// One row of the decrement table: from extremum `first` to `second`
/// (successive extrema for kHalfCycle, one period apart for kFullCycle).
struct DecayCycle {
  int first = 0, second = 0;  ///< indices into DecayResult::extrema
  double time = 0.0;        ///< mean time of the two extrema [s]
  double amplitude = 0.0;   ///< mean amplitude of the two, X [signal unit]
  double amplitude_first = 0.0, amplitude_second = 0.0;  ///< [signal unit]
  /// Damped period [s] from the extrema: 2 x (t_second - t_first) for
  /// kHalfCycle, t_second - t_first for kFullCycle.
  double period_extrema = 0.0;
  /// Damped period [s] from the crossings of the equilibrium around the
  /// cycle: the mean of the two full-period crossing intervals it spans
  /// (kHalfCycle: crossing after `second` minus crossing before `first`).
  double period_crossings = 0.0;
  double log_decrement = 0.0;  ///< delta per full cycle [-]
  double damping_ratio = 0.0;  ///< delta / sqrt(4 pi^2 + delta^2) [-]
  /// Undamped natural period of the cycle [s]: period_crossings x
  /// sqrt(1 - zeta^2).
  double natural_period = 0.0;
  double pq_residual = 0.0;  ///< zeta - (p + q X) [-]
};

/// Everything a decay analysis finds.
struct DecayResult {
  double window_start = 0.0, window_end = 0.0;  ///< [s], as analysed
  long samples = 0;                             ///< samples in the window
  double equilibrium = 0.0;  ///< [signal unit]
  /// "given", "tail mean" or "tail whole cycles".
  std::string equilibrium_method;
  /// Noise std estimated from the 4th differences (median absolute
  /// deviation; a sinusoid's 4th difference is (w dt)^4 smaller) [unit].
  double noise_std = 0.0;
  double amplitude_threshold = 0.0;  ///< min_amplitude used [signal unit]
  double hysteresis = 0.0;  ///< crossing band +-3 noise_std [signal unit]
  /// Extrema of every complete half cycle in the window (the part before the
  /// first and after the last crossing is not used).
  std::vector<DecayExtremum> extrema;
  int extrema_used = 0;
  int extrema_below_threshold = 0;  ///< complete half cycles not used
  std::vector<DecayCycle> cycles;   ///< the decrement table (>= 3 rows)
  DecrementBasis basis = DecrementBasis::kHalfCycle;

  /// Mean and standard deviation over the rows of period_crossings [s].
  double damped_period = 0.0, damped_period_std = 0.0;
  /// Mean and standard deviation over the rows of period_extrema [s].
  double damped_period_extrema = 0.0, damped_period_extrema_std = 0.0;
  double damping_ratio_mean = 0.0;  ///< mean zeta over the rows [-]
  /// Mean over the rows of natural_period [s]; w_n = 2 pi / natural_period.
  double natural_period = 0.0;

  /// zeta = p + q X by ordinary least squares over the rows, with standard
  /// errors from the residual variance (rows share extrema, so the errors
  /// are indicative). p [-], q [1/signal unit].
  double p = 0.0, q = 0.0, p_std_error = 0.0, q_std_error = 0.0;
  double pq_rms_residual = 0.0;  ///< [-]

  /// Dimensional damping, when a mass or a stiffness was given.
  bool has_dimensional = false;
  double mass = 0.0;  ///< m = M + A used [kg or kg m^2]
  bool mass_from_stiffness = false;  ///< m = C / w_n^2 (no mass given)
  /// sqrt(C / m) as a period [s] when both were given (0 otherwise).
  double model_natural_period = 0.0;
  double b1 = 0.0, b1_std_error = 0.0;  ///< B1 = 2 m w_n p [N s/m, N m s/rad]
  /// B2 = 3 pi m w_n q / (4 w_d) [N s^2/m^2, N m s^2/rad^2]
  double b2 = 0.0, b2_std_error = 0.0;

  std::vector<std::string> warnings;  ///< in words
};

/// Analyses a free decay: time [s] (strictly increasing) and signal [SI],
/// the same size. Throws InputError naming options.source for: sizes that
/// differ, fewer than 10 samples, a non-finite value, a time that does not
/// increase, a window that is reversed or outside the signal, option values
/// out of range, fewer than 3 decrement rows above the amplitude threshold.
DecayResult AnalyseDecay(const std::vector<double>& time,
                         const std::vector<double>& signal,
                         const DecayOptions& options);

/// "half_cycle" or "full_cycle".
const char* DecrementBasisName(DecrementBasis basis);

}  // namespace hydrofit

#endif  // HYDROFIT_DECAY_H_
