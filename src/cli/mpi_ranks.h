// `hydrofit batch` and `hydrofit fit` under mpirun (docs/batch.md,
// docs/fit_reference.md): the ranks of an MPI job as the batch's BatchRanks
// (include/hydrofit/batch.h) and the fit's FitRanks (fit.h). MPI is initialised only
// when the process was started by an MPI launcher (mpirun, mpiexec, srun),
// so that the command runs as before without one; a hydrofit built without
// MPI refuses to run as one of several ranks (each would run the whole
// command).

#ifndef HYDROFIT_CLI_MPI_RANKS_H_
#define HYDROFIT_CLI_MPI_RANKS_H_

#include <memory>

#include "hydrofit/batch.h"
#include "hydrofit/fit.h"

namespace hydrofit {
namespace cli {

/// The MPI job this process is a rank of, for the life of the object
/// (MPI_Init_thread on construction, MPI_Finalize on destruction).
class MpiJob {
 public:
  /// Throws InputError when started by a launcher with more than one rank
  /// but built without MPI.
  MpiJob();
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  /// The job's ranks, or nullptr when there is no job of two or more.
  BatchRanks* ranks() { return ranks_.get(); }
  FitRanks* fit_ranks() { return fit_ranks_; }
  bool root() const { return ranks_ == nullptr || ranks_->rank() == 0; }

 private:
  bool initialised_ = false;
  std::unique_ptr<BatchRanks> ranks_;
  FitRanks* fit_ranks_ = nullptr;  // the same object as ranks_
};

/// The number of ranks the launcher's environment announces (Open MPI's
/// OMPI_COMM_WORLD_SIZE, PMI_SIZE of MPICH and Slurm), 0 when none does.
int LauncherRanks();

}  // namespace cli
}  // namespace hydrofit

#endif  // HYDROFIT_CLI_MPI_RANKS_H_
