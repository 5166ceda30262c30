// A sensitivity study as read from its YAML file (`hydrofit sensitivity
// CASE.yaml --params PARAMS.yaml`): the parameters, named as in a fit file,
// the response statistics and the one-at-a-time sweeps. Plain structs; the
// keys of each field are in its comment; docs/sensitivity.md documents them
// for users. Parsed and checked in src/io/fit_reader.cc with the fit file's
// reader (same parameter syntax, same messages).

#ifndef HYDROFIT_SENSITIVITY_CONFIG_H_
#define HYDROFIT_SENSITIVITY_CONFIG_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hydrofit/fit_config.h"

namespace hydrofit {

/// How a parameter is swept, one at a time with the others nominal.
struct SweepConfig {
  /// range: [low, high] factors on the nominal value (default [0.5, 1.5]),
  /// low < high.
  double low_factor = 0.5, high_factor = 1.5;
  /// values: [low, high] in the kind's unit (stored SI/rad): an absolute
  /// range instead of factors (needed when the nominal value is 0).
  std::optional<std::pair<double, double>> values;
  int points = 9;  ///< points: >= 3, evenly spaced, the ends included
};

/// parameters[i]: a fit file's parameter (kind, name, group, direction,
/// dofs, dof; start optional, default the case's value) without the keys
/// that only a fit uses (lower, upper, prior, scale, records) and without
/// kind time_shift; plus range, values, points of its sweep.
struct SensitivityParameterConfig {
  /// The parameter; `start` is the nominal value when start_given.
  FitParameterConfig parameter;
  bool start_given = false;
  /// The sweep: the file's sweep: map, overridden by the parameter's own
  /// range, values, points.
  SweepConfig sweep;
  int line = 0;
};

/// statistics[i]:
struct SensitivityStatisticConfig {
  /// channel: a model quantity (surge ... yaw, surge_vel ... heave_vel,
  /// tendon_<name>_tension, KIND_fx ... KIND_mz), as a fit file's quantity.
  std::string channel;
  /// statistic: mean, std, max, min, range, sda, peak_period, peak_value.
  std::string statistic;
  /// window: [t0, t1] [s] of the simulation's output samples (default: the
  /// whole run).
  std::optional<std::pair<double, double>> window;
  /// name: for the outputs (default channel.statistic, with @t0-t1 when a
  /// window is given); unique.
  std::string name;
  int line = 0;
};

struct SensitivityConfig {
  std::string source_file;
  std::string name;                                    ///< name (optional)
  std::vector<SensitivityParameterConfig> parameters;  ///< at least one
  std::vector<SensitivityStatisticConfig> statistics;  ///< at least one
  /// sweep: {enabled (default true), range, values, points}: the defaults
  /// for every parameter's sweep; enabled: false skips the sweeps.
  SweepConfig sweep;
  bool sweep_enabled = true;
};

/// The statistic names the file accepts, in the documentation's order.
const std::vector<std::string>& SensitivityStatisticNames();

/// Reads and checks a sensitivity file. Throws InputError naming the file,
/// line, key path, value and expectation (the fit file's format). Channel
/// names are checked for their form here; whether the case has that tendon
/// or load kind, and windows against the case's duration, are checked when
/// the study is set up.
SensitivityConfig ReadSensitivityConfig(const std::string& path);

}  // namespace hydrofit

#endif  // HYDROFIT_SENSITIVITY_CONFIG_H_
