// The `hydrofit irf` job: radiation kernels of a hydrodynamic database, the
// infinite-frequency added mass (Ogilvie and the database's own limit), and
// the frequency-domain reconstruction beside the database.

#ifndef HYDROFIT_IRF_H_
#define HYDROFIT_IRF_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/hydro_database.h"
#include "hydrofit/radiation.h"

namespace hydrofit {

struct IrfOptions {
  std::string database;   ///< WAMIT base path (no extension), .nc, .h5, folder
  /// its format (--format; kAuto: from the path)
  DatabaseFormat format = DatabaseFormat::kAuto;
  std::string out_dir;
  WamitOptions wamit;
  KernelOptions kernel;
  /// Point to move the coefficients to, from the database reference point,
  /// in the BEM frame [m] (e.g. the CG); zero keeps the reference point.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// --state-space: also realise the kernel tapered at tau_max (as
  /// potential.memory state_space does, at the kernel's dt) and report it.
  bool state_space = false;
  double tau_max = 30.0;        ///< [s], <= the kernel extent
  double taper_fraction = 0.2;  ///< [-], 0 < f <= 1
  RealizationOptions realization;
};

struct IrfResult {
  std::string database_format;              ///< the format read
  std::vector<std::string> database_notes;  ///< the reader's notes
  std::string kernel_path;          ///< DIR/kernel.csv
  std::string reconstruction_path;  ///< DIR/reconstruction.csv
  std::string summary_path;         ///< DIR/irf.json
  /// With state_space: DIR/state_space.csv (tau, the tapered kernel and its
  /// approximation per realised entry) and the realization.
  std::string state_space_path;
  std::optional<KernelRealization> realization;
  RadiationKernel kernel;
  ReconstructionCheck check;
  /// KernelDecayAtTauMax at --tau-max and --taper-fraction (NaN past the
  /// kernel's extent), and a warning per DOF above 2 %.
  Eigen::Matrix<double, 6, 1> kernel_decay =
      Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<std::string> kernel_decay_notes;
  /// CheckKernelPassivity at --tau-max and --taper-fraction over the
  /// database's band and below it, and its warning when active.
  KernelPassivity passivity;
  std::vector<std::string> passivity_warnings;
};

/// Reads the database, builds the kernel and the reconstruction, writes the
/// three files atomically. Throws InputError for bad input.
IrfResult RunIrf(const IrfOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_IRF_H_
