// A fit problem as read from its YAML file (`hydrofit fit FIT.yaml`), and
// measured records as read from delimited text files. Plain structs; the
// keys of each field are in its comment; docs/fit_reference.md documents
// them for users. Parsed and checked in src/io/fit_reader.cc and
// src/io/record_reader.cc.

#ifndef HYDROFIT_FIT_CONFIG_H_
#define HYDROFIT_FIT_CONFIG_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/overrides.h"
#include "hydrofit/signal.h"

namespace hydrofit {

/// A record file: a time column and named channels, values converted to SI.
struct RecordTable {
  std::string source;                ///< the file read (as given)
  /// "delimited" (comma, tab or blank separated with a `name [unit]` header)
  /// or "openfast" (an OpenFAST text output: names line, units line).
  std::string format = "delimited";
  bool compressed = false;           ///< the file was xz-compressed
  /// Column names without units, in order. An OpenFAST `Time` column is
  /// named `time`; an index column (see ReadRecord) is not among them.
  std::vector<std::string> names;
  /// The units as written, without brackets or parentheses ("" if none;
  /// OpenFAST's `(-)` is "-", its `(kN-m)` is "kN-m").
  std::vector<std::string> units;
  std::vector<double> si_factor;     ///< multiplier applied to reach SI
  std::vector<std::vector<double>> columns;  ///< SI values, one per column
};

/// A unit a record column may have: its factor to SI and the exponents of
/// mass, length and time in its SI unit (angles are dimensionless, so deg
/// and rad are 0, 0, 0 and deg/s is 0, 0, -1). The missing unit "" has
/// dimension_known false: it is read as SI but its dimension is unknown.
struct RecordUnit {
  const char* name;         ///< the spelling, exact ("kN m", "kN-m")
  double si_factor;         ///< value [SI] = value [unit] * si_factor
  int mass, length, time;   ///< exponents of kg, m, s
  bool dimension_known;     ///< false only for ""
};

/// The unit spelled exactly `name` (without brackets), or nullptr.
const RecordUnit* FindRecordUnit(const std::string& name);

/// Every known record unit, in the order of the documentation.
const std::vector<RecordUnit>& RecordUnits();

/// Reads a record file in any of the supported formats, decided by the name
/// and the content:
/// - `NAME.xz` (or any file starting with xz's magic bytes) is decompressed
///   with liblzma first; the rest is decided on NAME.
/// - `NAME.out`, or a file with a line starting `Time` followed by a line
///   starting `(` within its first 40 lines: an OpenFAST text output. Free
///   text lines up to the line of channel names (first `Time`, renamed
///   `time`), then a line of units in parentheses (`(s)`, `(kN-m)`, `(-)`),
///   then blank- or tab-separated rows of numbers.
/// - anything else: a delimited file whose first non-comment line is a
///   header of `name [unit]` cells (lines starting with # are comments). A
///   header without a comma makes the file tab- or blank-separated.
/// An index column (a first header cell that is empty in a comma file, or a
/// first column named `index` or `Unnamed: 0` in any case) is dropped
/// without reading its fields. Units converted to SI: m, mm, cm, km; s, ms;
/// deg, rad; N, kN, MN; N m, kN m, MN m (also Nm, kNm, MNm, N-m, kN-m,
/// MN-m); m/s, mm/s; deg/s, rad/s, rpm, Hz; m/s^2 (m/s2), deg/s^2, rad/s^2;
/// kg, t; Pa, kPa; W, kW; - (dimensionless); a missing unit is taken as SI.
/// Throws InputError naming the file, line and column for: unreadable file,
/// corrupt xz data (naming the file and that it is not valid xz), empty
/// header, missing or malformed OpenFAST unit line, duplicate column names,
/// unknown unit, a row with a different number of fields, a non-numeric or
/// non-finite field, no data rows. Lines are those of the decompressed text.
RecordTable ReadRecord(const std::string& path);

/// The same as ReadRecord (kept for existing callers; every format is read).
RecordTable ReadRecordCsv(const std::string& path);

/// records[i].channels[j]:
struct FitChannelConfig {
  std::string column;    ///< column: name in the record file (without unit)
  /// quantity: the model quantity it measures (default: the column name):
  /// surge, sway, heave [m]; roll, pitch, yaw [rad in SI, deg in files];
  /// surge_vel, sway_vel, heave_vel [m/s]; tendon_<name>_tension [N].
  std::string quantity;
  /// How the channel's residuals are weighted (residual = weight (sim -
  /// meas)), from the keys weight and noise:
  /// - kAuto (weight: auto, the default): 1 / the channel's noise std,
  ///   estimated from the fit's own residuals and iterated (fit.h,
  ///   RecordChannel::estimate_noise); in a statistics record, where a few
  ///   residuals per channel say nothing about noise, as kSignal; in a
  ///   spectrum record 1 (log band powers are dimensionless);
  /// - kSignal (weight: signal): 1 / std of the measured channel over the
  ///   window;
  /// - kGiven (weight: a number [1/SI unit of the quantity]);
  /// - kNoise (noise: ...): 1 / the noise std the record itself shows.
  enum class WeightRule { kAuto, kSignal, kGiven, kNoise };
  WeightRule weight_rule = WeightRule::kAuto;
  double weight = 1.0;  ///< kGiven
  /// kNoise, one of: noise: {std: V} [SI unit of the quantity]; noise:
  /// {calm: [t0, t1]} [s] (the std of the mapped channel over those record
  /// times, e.g. before the waves arrive); noise: {highpass_hz: f} [Hz] (the
  /// std over the window of what a zero-phase low-pass at f removes,
  /// divided by sqrt(1 - f / f_Nyquist): white noise's share above f).
  std::optional<double> noise_std;
  std::optional<std::pair<double, double>> noise_calm;
  std::optional<double> noise_highpass_hz;
  /// The channel map from the record's column x (SI, after its header unit)
  /// to the model quantity: quantity = scale (lowpass(x) - offset), from the
  /// keys scale, offset (a number or {calm: [t0, t1]}) and lowpass_hz
  /// (signal.h, ChannelMap). Default: the identity.
  signal::ChannelMap map;
  /// quantity accelerometer: a sensor fixed on the body. position [m]: where
  /// it is, in case coordinates at rest (required); axis [-]: its sensing
  /// direction in the body frame (= case axes at rest), normalised, default
  /// [0, 0, 1]; gravity: true (default) when it senses the tilted gravity
  /// (any accelerometer does; the reading is zeroed at rest), false for an
  /// IMU's gravity-compensated output (fit.h, QuantitySpec).
  std::optional<Eigen::Vector3d> position;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool gravity = true;
  int line = 0;
};

enum class ResidualKind {
  kTimeSeries,  ///< time_series: sample by sample at the record's times
  kSpectrum,    ///< spectrum: band powers of the PSD (phases need not match)
  kStatistics,  ///< statistics: mean, std, min, max over the window
};

/// records[i]:
struct FitRecordConfig {
  std::string name;   ///< name, required, unique
  std::string case_file;  ///< case: the case file (relative to the fit file)
  std::string file;       ///< file: the record CSV (relative to the fit file)
  std::string time_column = "time";  ///< time_column
  /// window: [start, end] [s] of the record compared (default: all of it,
  /// clipped to the simulation's duration).
  std::optional<double> window_start, window_end;
  ResidualKind residual = ResidualKind::kTimeSeries;  ///< residual
  /// spectrum: bands: [[w_lo, w_hi], ...] [rad/s]; log: bool (default
  /// true: residual = log(P_sim / P_meas)); taper: Hann window (always).
  std::vector<std::pair<double, double>> bands;
  bool log_spectrum = true;
  /// statistics: [mean, std, min, max] (any subset, default all four).
  std::vector<std::string> statistics;
  std::vector<FitChannelConfig> channels;  ///< channels, at least one
  int line = 0;
};

/// parameters[i]:
struct FitParameterConfig {
  std::string name;  ///< name (default: derived, e.g. "cd.columns")
  /// kind: drag, added_mass (with group, direction), linear_damping,
  /// quadratic_damping (with dofs: [row, col] as DOF names), current_speed,
  /// current_direction_deg, tau_max, added_mass_scale (with dof or "all"),
  /// initial_displacement (with dof), time_shift (with records: [one]).
  std::string kind;
  std::string group;          ///< group (drag, added_mass)
  int direction = -1;         ///< direction: both (-1), y (0), z (1)
  int row = 0, col = 0;       ///< dofs: [row, col], or dof: one (row)
  /// start, lower, upper: in the kind's unit (deg for angles and for
  /// rotational initial displacements; stored here already in SI/rad).
  double start = 0.0;
  std::optional<double> lower, upper;
  std::optional<double> prior_mean, prior_std;  ///< prior: {mean, std}
  std::optional<double> scale;                  ///< scale: typical magnitude
  std::vector<std::string> records;  ///< records: names (default: all)
  int line = 0;
};

/// solver:
struct FitSolverConfig {
  int max_iterations = 50;           ///< max_iterations
  bool numeric_derivatives = false;  ///< derivatives: automatic|numeric
  std::string loss = "none";         ///< loss: none|huber|cauchy
  double loss_scale = 1.0;           ///< loss_scale (in weighted residual units)
  /// Ceres' convergence tests: function_tolerance (relative cost change),
  /// gradient_tolerance (max norm of the projected gradient, Ceres' test
  /// as it stands), parameter_tolerance (relative step), in the solver's
  /// scaled variables.
  double function_tolerance = 1e-8;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  /// trust_region: levenberg_marquardt (default) or dogleg.
  bool dogleg = false;
  /// initial_trust_region_radius, in the scaled variables (Ceres' 1e4).
  double initial_trust_region_radius = 1e4;
  /// starts: solves from this many points (1: the parameters' start values
  /// only; more: a Latin hypercube over the ranges besides, fit.h
  /// FitOptions::starts), from a generator seeded by start_seed.
  int starts = 1;
  int start_seed = 1;
};

/// design: what `hydrofit design` assumes of the records before they are
/// made (the other commands ignore it).
struct FitDesignConfig {
  /// noise: the noise std of each channel as a fraction of the channel's
  /// std over its window, in the response simulated at the parameters'
  /// start values (a channel's own noise: {std: V} overrides it).
  double noise = 0.05;
  /// noise_correlation: AR(1) correlation of neighbouring samples' noise,
  /// in [0, 1).
  double noise_correlation = 0.0;
  /// candidates: records that might be added to the planned ones (the
  /// fit file's records), in the records' format; `file` optional.
  std::vector<FitRecordConfig> candidates;
  int line = 0;
};

struct FitConfig {
  std::string source_file;
  std::string name;
  std::vector<FitRecordConfig> records;       ///< records, at least one
  /// parameters: at least one (none allowed by FitReadOptions for compare)
  std::vector<FitParameterConfig> parameters;
  FitSolverConfig solver;
  std::optional<FitDesignConfig> design;  ///< design
};

/// What a fit file is read for.
struct FitReadOptions {
  /// `hydrofit design` (the records are planned, not yet made): a record's
  /// `file` may be missing (FitRecordConfig::file empty).
  bool allow_no_file = false;
  /// `hydrofit compare` (nothing is fitted): `parameters` may be missing or
  /// an empty list. `hydrofit fit` (false) needs at least one parameter.
  bool allow_no_parameters = false;
  /// The command line's `--set KEY.PATH=VALUE` on top of the fit file's
  /// keys, in order, before it is checked (overrides.h).
  std::vector<KeyOverride> overrides;
};

/// Reads and checks a fit file; record and case paths are resolved relative
/// to it (stored as given-resolved paths). Throws InputError naming the file,
/// line, key path, value and expectation.
FitConfig ReadFitConfig(const std::string& path,
                        const FitReadOptions& options = FitReadOptions());

}  // namespace hydrofit

#endif  // HYDROFIT_FIT_CONFIG_H_
