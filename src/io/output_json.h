// Private to src/: parts of hydrofit's JSON outputs that more than one job
// writes (docs/outputs.md).

#ifndef HYDROFIT_IO_OUTPUT_JSON_H_
#define HYDROFIT_IO_OUTPUT_JSON_H_

#include "io/json.h"

namespace hydrofit {

struct KernelPassivity;
struct Model;

/// A KernelPassivity as a JSON object (docs/outputs.md, potential.passivity):
/// checked, passive (no DOF and no coupling active; null when not checked),
/// tau_max_s, taper_fraction, band_rad_s, frequencies, per DOF min_damping,
/// min_damping_omega_rad_s, max_damping and active, min_eigenvalue,
/// min_eigenvalue_omega_rad_s, coupled_active, and passive_tau_max_s,
/// passive_taper_fraction, search_extent_s (null when not searched or none).
json::Json PassivityJson(const KernelPassivity& p);

/// How a model's wave kinematics are evaluated, as a JSON object: method
/// (precomputed, direct), and for precomputed the lattice (dt_s, dx_m, dz_m,
/// z_min_m, headings, xi_points, z_levels, time_samples), tiles filled of
/// tiles total, memory_mb, fill_s and fallback_points so far.
json::Json KinematicsJson(const Model& model);

}  // namespace hydrofit

#endif  // HYDROFIT_IO_OUTPUT_JSON_H_
