#!/usr/bin/env bash
# `hydrofit fit` under mpirun (issue 16): the NTNU section's joint fit of
# two records (data/ntnu_2d_section/fit_joint.yaml, five parameters, held to
# three iterations so that the test stays short) run once on one process
# and once on 2 ranks of mpirun on localhost, where rank 1 simulates the
# second record at every evaluation. The two fit.json are equal in every
# number but the wall time (the records' results cross between ranks as
# exact binary values, summed on rank 0 in the records' order), and the
# MPI one says that rank 1's results were used.
#
#   tests/mpi_fit_test.sh HYDROFIT MPIEXEC SOURCE_DIR PYTHON
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/mpi_env.sh" "$@"
fit=$src/data/ntnu_2d_section/fit_joint.yaml
args=(--quiet --threads 1 --set solver.max_iterations=3)

"$hydrofit" fit "$fit" --out "$work/serial" "${args[@]}" > "$work/serial.out" ||
  { echo "serial fit failed" >&2; cat "$work/serial.out" >&2; exit 1; }
"$mpiexec" -np 2 --oversubscribe "$hydrofit" fit "$fit" --out "$work/mpi" \
  "${args[@]}" > "$work/mpi.out" 2> "$work/mpi.err" ||
  { echo "mpirun fit failed" >&2; cat "$work/mpi.out" "$work/mpi.err" >&2; exit 1; }
cmp "$work/serial.out" <(sed "s|$work/mpi|$work/serial|g" "$work/mpi.out") ||
  { echo "the printed summaries differ" >&2; exit 1; }

"$python" - "$work/serial/fit.json" "$work/mpi/fit.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
ranks = b.pop("ranks", None)
if ranks is None or ranks["size"] != 2 or ranks["results_from_other_ranks"] < 1:
    sys.exit("fit.json under mpirun: ranks %s; expected size 2 and results "
             "from rank 1" % ranks)
if "ranks" in a:
    sys.exit("a serial fit.json with ranks")
for j in (a, b):
    j.pop("wall_time_s")
if a != b:
    for k in a:
        if a[k] != b.get(k):
            print("fit.json differs at", k)
    sys.exit(1)
print("serial and mpirun fits equal; %d results from rank 1"
      % ranks["results_from_other_ranks"])
PY

# a fit that rank 0 stops after the ranks agreed on the input (its start
# values diverge: the bad-input catalogue's fit_start_diverges, exit 2)
# ends every rank with rank 0's status, so mpirun's status (one of the
# ranks') is the serial command's, and nothing is written
bad=$src/tests/data/bad_inputs/fit_start_diverges.yaml
status=0
(cd "$(dirname "$bad")" && "$hydrofit" fit "$bad" --out "$work/bad_serial" --quiet) \
  > /dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || { echo "serial fit_start_diverges: exit $status, expected 2" >&2; exit 1; }
status=0
(cd "$(dirname "$bad")" && "$mpiexec" -np 2 --oversubscribe "$hydrofit" fit "$bad" \
  --out "$work/bad_mpi" --quiet) > "$work/bad.out" 2>&1 || status=$?
[ "$status" -eq 2 ] ||
  { echo "mpirun fit_start_diverges: exit $status, expected 2 as serial" >&2; cat "$work/bad.out" >&2; exit 1; }
[ ! -e "$work/bad_mpi/fit.json" ] || { echo "a failed fit wrote fit.json" >&2; exit 1; }
echo "a fit that rank 0 stops ends mpirun with its status (2)"
