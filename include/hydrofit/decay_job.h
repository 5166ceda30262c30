// The `hydrofit decay` job: read a record file (ReadRecordCsv: a measured
// record, `hydrofit record` output or the DIR/timeseries.csv of `hydrofit
// simulate`), analyse one channel's free decay (hydrofit/decay.h) and write
// DIR/decay_cycles.csv, DIR/decay.json and, when the dimensional damping and
// the degree of freedom are known, DIR/fit_seed.yaml (a `parameters:`
// fragment of a fit file with B1 and B2 as start values). docs/decay.md
// describes every option, column and key.

#ifndef HYDROFIT_DECAY_JOB_H_
#define HYDROFIT_DECAY_JOB_H_

#include <optional>
#include <string>

#include "hydrofit/decay.h"

namespace hydrofit {

struct DecayJobOptions {
  std::string channel;               ///< column name (without unit), required
  std::string time_column = "time";  ///< the record's time column
  std::optional<double> t_start, t_end;  ///< window [s]
  /// Equilibrium and minimum amplitude in the channel's unit as written in
  /// the record (e.g. deg); converted to SI with the column's factor.
  std::optional<double> equilibrium;
  std::optional<double> min_amplitude;
  /// M [kg or kg m^2] and A [same]: m = M + A. added_mass needs mass.
  std::optional<double> mass, added_mass;
  std::optional<double> stiffness;  ///< C [N/m or N m/rad]
  /// surge, sway, heave, roll, pitch or yaw; "" takes the channel's name
  /// when it is one of them. Names the fit_seed.yaml entries and checks the
  /// unit (m-like for surge, sway, heave; an angle for roll, pitch, yaw).
  std::string dof;
  DecrementBasis basis = DecrementBasis::kHalfCycle;
};

struct DecayJobResult {
  DecayResult decay;
  std::string dof;          ///< the degree of freedom used ("" if unknown)
  std::string unit;         ///< SI unit of the channel: m, rad or ""
  std::string cycles_csv;   ///< DIR/decay_cycles.csv
  std::string summary_json; ///< DIR/decay.json
  std::string fit_seed;     ///< DIR/fit_seed.yaml, "" if not written
};

/// Runs the analysis into out_dir (created if missing); files are written
/// under temporary names and renamed when complete. Throws InputError naming
/// the record file, the column or option, the value and what was expected
/// (no such channel, bad window, fewer than 3 cycles, a --dof that does not
/// match the channel's unit, added mass without mass, ...).
DecayJobResult RunDecayJob(const std::string& record_path,
                           const std::string& out_dir,
                           const DecayJobOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_DECAY_JOB_H_
