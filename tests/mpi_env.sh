# Sourced by the tests that run hydrofit under mpirun (mpi_batch_test.sh,
# mpi_fit_test.sh) with their arguments: HYDROFIT MPIEXEC SOURCE_DIR PYTHON,
# a work folder removed at exit, and Open MPI's environment for a job on
# this machine.
hydrofit=$1 mpiexec=$2 src=$3 python=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/hydrofit_mpi.XXXXXX")
trap 'rm -rf "$work"' EXIT
# Open MPI refuses to start as root unless told (containers, CI machines)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# the ranks of one machine talk through shared memory (vader), without
# probing the network, and without the single-copy mechanism (a container
# may forbid the cross-process memory access it needs)
export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
