// The `hydrofit irf` job: radiation kernels of a hydrodynamic database, the
// infinite-frequency added mass (Ogilvie and the database's own limit), and
// the frequency-domain reconstruction beside the database.

#ifndef HYDROFIT_IRF_H_
#define HYDROFIT_IRF_H_

#include <string>

#include <Eigen/Core>

#include "hydrofit/hydro_database.h"
#include "hydrofit/radiation.h"

namespace hydrofit {

struct IrfOptions {
  std::string database;   ///< base path, no extension
  std::string out_dir;
  WamitOptions wamit;
  KernelOptions kernel;
  /// Point to move the coefficients to, from the database reference point,
  /// in the BEM frame [m] (e.g. the CG); zero keeps the reference point.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

struct IrfResult {
  std::string kernel_path;          ///< DIR/kernel.csv
  std::string reconstruction_path;  ///< DIR/reconstruction.csv
  std::string summary_path;         ///< DIR/irf.json
  RadiationKernel kernel;
  ReconstructionCheck check;
};

/// Reads the database, builds the kernel and the reconstruction, writes the
/// three files atomically. Throws InputError for bad input.
IrfResult RunIrf(const IrfOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_IRF_H_
