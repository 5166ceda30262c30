// From (A_inf, L) back to the frequency domain, and the comparison with the
// database the kernel came from.

#include <glog/logging.h>

#include <cmath>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/radiation.h"
#include "radiation/filon.h"

namespace hydrofit {

FrequencyCoefficients Reconstruct(const Matrix6d& added_mass_infinite,
                                  const RadiationKernel& kernel,
                                  const std::vector<double>& omega) {
  if (kernel.kernel.size() < 2 || !(kernel.dt > 0.0)) {
    throw InputError(
        "Reconstruct: the kernel has " + std::to_string(kernel.kernel.size()) +
        " samples at dt = " + std::to_string(kernel.dt) +
        " s; expected a kernel from ComputeRadiationKernel (>= 2 samples, "
        "dt > 0)");
  }
  FrequencyCoefficients out;
  out.omega = omega;
  out.added_mass.reserve(omega.size());
  out.damping.reserve(omega.size());
  for (size_t f = 0; f < omega.size(); ++f) {
    if (!(omega[f] >= 0.0) || !std::isfinite(omega[f])) {
      throw InputError("Reconstruct: omega[" + std::to_string(f) +
                       "] = " + std::to_string(omega[f]) +
                       "; expected finite frequencies >= 0 [rad/s]");
    }
    Matrix6d cos_part, sin_over_s;
    radiation_internal::KernelTransforms(kernel.kernel, kernel.dt, omega[f],
                                         &cos_part, &sin_over_s);
    out.added_mass.push_back(added_mass_infinite - sin_over_s);
    out.damping.push_back(cos_part);
  }
  return out;
}

FrequencyCoefficients Reconstruct(const RadiationKernel& kernel,
                                  const std::vector<double>& omega) {
  return Reconstruct(kernel.added_mass_infinite, kernel, omega);
}

ReconstructionCheck CheckReconstruction(const HydroDatabase& db,
                                        const RadiationKernel& kernel) {
  if (db.added_mass.size() != db.omega.size() ||
      db.damping.size() != db.omega.size()) {
    throw InputError("CheckReconstruction(" + db.source +
                     "): the database's coefficient lists do not match its " +
                     std::to_string(db.omega.size()) +
                     " frequencies; expected one matrix of each per frequency");
  }
  ReconstructionCheck c;
  c.database.omega = db.omega;
  c.database.added_mass = db.added_mass;
  c.database.damping = db.damping;
  c.reconstructed = Reconstruct(kernel, db.omega);
  for (size_t f = 0; f < db.omega.size(); ++f) {
    c.added_mass_scale =
        c.added_mass_scale.cwiseMax(db.added_mass[f].cwiseAbs());
    c.damping_scale = c.damping_scale.cwiseMax(db.damping[f].cwiseAbs());
  }
  auto relative = [](const Matrix6d& d, const Matrix6d& scale) {
    Matrix6d r = Matrix6d::Zero();
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (scale(i, j) > 0.0) r(i, j) = d(i, j) / scale(i, j);
      }
    }
    return r;
  };
  for (size_t f = 0; f < db.omega.size(); ++f) {
    c.added_mass_error.push_back(relative(
        c.reconstructed.added_mass[f] - db.added_mass[f], c.added_mass_scale));
    c.damping_error.push_back(
        relative(c.reconstructed.damping[f] - db.damping[f], c.damping_scale));
    c.added_mass_max_error =
        c.added_mass_max_error.cwiseMax(c.added_mass_error.back().cwiseAbs());
    c.damping_max_error =
        c.damping_max_error.cwiseMax(c.damping_error.back().cwiseAbs());
  }
  return c;
}

}  // namespace hydrofit
