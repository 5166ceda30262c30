// Private to src/bem: what the readers of the dimensional formats
// (Capytaine, NEMOH, BEMIO) share once their numbers are in a HydroDatabase.

#ifndef HYDROFIT_BEM_BEM_COMMON_H_
#define HYDROFIT_BEM_BEM_COMMON_H_

#include <Eigen/Core>
#include <string>

#include "hydrofit/hydro_database.h"

namespace hydrofit {
namespace bem_internal {

/// "1.5", "0.02", "1e+09": the shortest text that reads back the same.
std::string Num(double v);

/// Throws InputError("<where>: option ...") when options.rho or options.g
/// is not a finite positive number.
void CheckDensityAndGravity(const WamitOptions& options,
                            const std::string& where);

/// Orders the finite frequencies ascending (with their matrices and
/// excitation), and throws naming `where` when one is repeated.
void SortFrequencies(HydroDatabase* db, const std::string& where);

/// Sets mode_present, pair_present and excitation_modes from the entries
/// that are non-zero at some frequency (or limit, or heading).
void MarkPresentEntries(HydroDatabase* db);

/// Rescales the coefficients from the BEM run's db->bem_rho and db->bem_g to
/// options.rho and options.g (A and B by the ratio of densities; the
/// excitation and the hydrostatic matrix by the ratio of rho g), with a
/// note when they differ, and sets db->rho and db->g.
void RescaleToCase(HydroDatabase* db, const WamitOptions& options);

/// Moves the excitation's phase origin horizontally by d = (dx, dy) [m]
/// (from the point the file's phases refer to, to the reference point):
/// X <- X e^{i k (dx cos beta + dy sin beta)}, k by the dispersion relation
/// in db->water_depth (infinite: deep water) and g. With a note; nothing
/// when d is zero.
void MovePhaseOrigin(HydroDatabase* db, const Eigen::Vector2d& d, double g);

/// A mode 0..5 from a DOF name (surge ... yaw, any case); -1 when not one.
int ModeOfDofName(const std::string& name);

}  // namespace bem_internal
}  // namespace hydrofit

#endif  // HYDROFIT_BEM_BEM_COMMON_H_
