// How the root of an MPI job (rank 0) tells the other ranks that it failed,
// and what kind of failure, so that every rank exits with the root's status
// (1 bad input, 2 divergence, 128 + N a signal, 3 anything else) and not
// with a status of its own: a batch scheduler reads mpirun's status, which
// is one of the ranks'. Internal to src/app (the fit and batch jobs).

#ifndef HYDROFIT_APP_ROOT_FAILURE_H_
#define HYDROFIT_APP_ROOT_FAILURE_H_

#include <exception>

#include "io/json.h"

namespace hydrofit {
namespace app_internal {

/// {"error": "input" | "divergence" | "interrupted" | "other", "message":
/// what(), and "time" (a divergence's) or "signal" (an interruption's)}.
json::Json RootFailure(const std::exception& e);

/// On the other ranks, with the root's outcome: returns when it holds no
/// "error"; otherwise throws the root's kind of error (InputError,
/// DivergenceError, InterruptedError, std::runtime_error) with "rank 0
/// stopped: " and the root's message, since mpirun may drop the root's last
/// line of stderr as it ends the job.
void ThrowRootFailure(const json::Json& outcome);

}  // namespace app_internal
}  // namespace hydrofit

#endif  // HYDROFIT_APP_ROOT_FAILURE_H_
