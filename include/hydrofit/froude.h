// Froude scaling between a model test and full scale (docs/scaling.md).
//
// With the geometric scale factor lambda = L_full / L_model, Froude
// similarity (same Froude number U / sqrt(g L), same g) fixes every other
// factor: a quantity whose SI unit is kg^a m^b s^c scales by
//   lambda^(3a + b + c/2) (rho_full / rho_model)^a
// going to full scale (mass ~ rho L^3, length ~ L, time ~ sqrt(L / g)), and
// by the inverse going to model scale. Angles are dimensionless (factor 1).
// Viscous (Reynolds-number) effects do not scale this way; drag
// coefficients are kept as they are.

#ifndef HYDROFIT_FROUDE_H_
#define HYDROFIT_FROUDE_H_

#include <string>
#include <vector>

#include "hydrofit/case_config.h"
#include "hydrofit/fit_config.h"

#include "hydrofit/overrides.h"

namespace hydrofit {

/// The dimension of a quantity: exponents of kg, m and s in its SI unit
/// (angles count as dimensionless, so rad/s is {0, 0, -1}).
struct Dimension {
  double mass = 0.0;
  double length = 0.0;
  double time = 0.0;
};

/// The dimensions of the quantities of a case or record, each with its
/// factor to full scale (f = rho_full / rho_model). Each factor follows from
/// mass ~ lambda^3 f, length ~ lambda, time ~ lambda^(1/2):
namespace froude {
/// m: lambda.
constexpr Dimension kLength{0, 1, 0};
/// s: lambda^(1/2) (T ~ sqrt(L / g), g the same at both scales).
constexpr Dimension kTime{0, 0, 1};
/// m/s: lambda / lambda^(1/2) = lambda^(1/2).
constexpr Dimension kVelocity{0, 1, -1};
/// m/s^2: lambda / lambda = 1 (gravity is not scaled).
constexpr Dimension kAcceleration{0, 1, -2};
/// rad, deg, and every dimensionless coefficient: 1.
constexpr Dimension kAngle{0, 0, 0};
/// rad/s (and Euler-angle rates): 1 / lambda^(1/2).
constexpr Dimension kAngularVelocity{0, 0, -1};
/// rad/s as a frequency (omega), Hz: lambda^(-1/2).
constexpr Dimension kFrequency{0, 0, -1};
/// kg: lambda^3 f (rho L^3).
constexpr Dimension kMass{1, 0, 0};
/// N = kg m/s^2: lambda^(3 + 1 - 1) f = lambda^3 f.
constexpr Dimension kForce{1, 1, -2};
/// N m: lambda^3 f lambda = lambda^4 f.
constexpr Dimension kMoment{1, 2, -2};
/// N/m = kg/s^2: lambda^(3 - 1) f = lambda^2 f.
constexpr Dimension kLinearStiffness{1, 0, -2};
/// N m/rad = kg m^2/s^2: lambda^(3 + 2 - 1) f = lambda^4 f.
constexpr Dimension kRotationalStiffness{1, 2, -2};
/// N s/m = kg/s: lambda^(3 - 1/2) f = lambda^2.5 f.
constexpr Dimension kLinearDamping{1, 0, -1};
/// N s^2/m^2 = kg/m: lambda^(3 - 1) f = lambda^2 f.
constexpr Dimension kQuadraticDamping{1, -1, 0};
/// kg m^2: lambda^(3 + 2) f = lambda^5 f.
constexpr Dimension kInertia{1, 2, 0};
/// kg/m^3: lambda^(3 - 3) f = f (the density itself).
constexpr Dimension kDensity{1, -3, 0};
/// Pa = kg/(m s^2): lambda^(3 - 1 - 1) f = lambda f.
constexpr Dimension kPressure{1, -1, -2};
/// W = kg m^2/s^3: lambda^(3 + 2 - 3/2) f = lambda^3.5 f.
constexpr Dimension kPower{1, 2, -3};
/// m^2 s (a wave-elevation spectral density S(omega) [m^2 s/rad]):
/// lambda^(2 + 1/2) = lambda^2.5.
constexpr Dimension kElevationSpectrum{0, 2, 1};
}  // namespace froude

/// Which way to scale.
enum class ScaleDirection {
  kToFull,   ///< model -> full: lengths times lambda
  kToModel,  ///< full -> model: lengths divided by lambda
};

/// The scale and the two water densities.
struct FroudeScale {
  double factor = 1.0;        ///< lambda = L_full / L_model [-], > 0
  double rho_model = 1000.0;  ///< water density at model scale [kg/m^3]
  double rho_full = 1025.0;   ///< water density at full scale [kg/m^3]
  ScaleDirection direction = ScaleDirection::kToFull;
  /// The density of the scale scaled from, and of the one scaled to.
  double rho_from() const {
    return direction == ScaleDirection::kToFull ? rho_model : rho_full;
  }
  double rho_to() const {
    return direction == ScaleDirection::kToFull ? rho_full : rho_model;
  }
};

/// Throws InputError naming the option (--factor, --rho-model, --rho-full)
/// unless factor, rho_model and rho_full are finite and > 0.
void CheckFroudeScale(const FroudeScale& scale);

/// The factor a quantity of dimension d is multiplied by:
/// lambda^(3 mass + length + time / 2) (rho_full / rho_model)^mass going to
/// full scale, its inverse going to model scale.
double FroudeFactor(const Dimension& d, const FroudeScale& scale);

/// The case at the other scale: every dimensional field multiplied by its
/// factor (docs/scaling.md lists each field and its dimension), the water
/// density set to rho_to(). Dimensionless fields (coefficients, angles,
/// counts, seed, flags, names) are kept. Fields whose 0 means "the default"
/// (omega_min, omega_max, output_step, kernel_extent, max_translation) stay 0,
/// their defaults then scale with what they derive from. A potential case's
/// database holds dimensional periods (or frequencies) in its first column:
/// ScaleCase keeps the path, and WriteScaledDatabase writes the scaled copy
/// the scaled case must point to. Throws InputError (naming the case file
/// and environment.water_density) when the case's water density differs
/// from rho_from() by more than 1e-9 relative.
CaseConfig ScaleCase(const CaseConfig& config, const FroudeScale& scale);

/// Writes the database of a potential case at the other scale: the
/// WAMIT-format files `base`.1, .3, .3sc (those that exist) with every
/// finite period multiplied (frequency divided) by the time factor
/// lambda^(1/2) (the limit rows PER = -1 and 0 kept), .hst copied; the other
/// columns are nondimensional (WAMIT's ULEN, scaled in the case, carries the
/// length). Returns the new base path `out_base`. Throws InputError naming
/// the file and line of a row whose first field is not a number.
std::string WriteScaledDatabase(const PotentialConfig& potential,
                                const std::string& out_base,
                                const FroudeScale& scale);

/// The record at the other scale: each column (SI values) multiplied by the
/// factor of its unit's dimension (FindRecordUnit), the time column by
/// lambda^(1/2) like any column in s. Names, units and factors kept. Throws
/// InputError naming the file and column of a column without a unit (its
/// dimension is unknown; `[-]` marks a dimensionless one).
RecordTable ScaleRecord(const RecordTable& record, const FroudeScale& scale);

/// Writes a record as a comma-separated file that ReadRecord reads back:
/// the `comment` lines (each prefixed `# `), a header of `name [unit]`
/// cells in the record's units, then one row per sample with the values
/// converted back to those units (shortest decimals that read back
/// exactly). Written to a temporary name and renamed.
void WriteRecordCsv(const RecordTable& record, const std::string& path,
                    const std::vector<std::string>& comment);

/// What RunScale did.
struct ScaleResult {
  std::string kind;      ///< "case" or "record"
  std::string output;    ///< the file written
  std::string database;  ///< the scaled database base path (potential cases)
  double length_factor = 1.0;  ///< the factor applied to lengths
  /// What a user should know (a non-WAMIT database written as WAMIT's).
  std::vector<std::string> notes;
};

/// `hydrofit scale INPUT --out OUTPUT`: a case (INPUT ending .yaml or .yml)
/// is read with ReadCase, scaled and written with WriteCaseYaml (a potential
/// case's database scaled next to it as OUTPUT's stem + ".bem.*", WAMIT-
/// format files whatever the input's format); anything
/// else is read as a record (ReadRecord: CSV, OpenFAST .out, .xz) and written
/// with WriteRecordCsv. OUTPUT's directory is created if missing.
/// `overrides` (the command line's --set) apply to a case input's keys
/// before it is scaled; with a record input they are refused.
ScaleResult RunScale(const std::string& input, const std::string& output,
                     const FroudeScale& scale,
                     const std::vector<KeyOverride>& overrides = {});

}  // namespace hydrofit

#endif  // HYDROFIT_FROUDE_H_
