#!/usr/bin/env bash
# `hydrofit batch` under mpirun (issue 16): a small batch of the shipped TLP
# Bretschneider case (five seeds and a run that fails, 40 s each) run once
# serially and once on 2 ranks of mpirun on localhost (--oversubscribe, so
# that a machine of one core runs it too). The two batch.csv are equal cell
# for cell but the wall times, as are the two batch.json but for the wall
# times and the ranks; the failed run's error crossed from whichever rank
# ran it; rank 1 ran at least one run (the runs were shared out), and every
# run's folder holds its summary.
#
#   tests/mpi_batch_test.sh HYDROFIT MPIEXEC SOURCE_DIR PYTHON
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/mpi_env.sh" "$@"

cat > "$work/seeds.yaml" <<EOF
case: $src/data/issc_tlp/bretschneider_current.yaml
vary:
  waves.seed: [1, 2, 3]
  waves.hs: [11.4, -1]
statistics: [tendon_t1_tension.max, tendon_t1_tension.min, surge.std]
statistics_from: ramp
EOF
set_args=(--set simulation.duration=40)

status=0
"$hydrofit" batch "$work/seeds.yaml" --out "$work/serial" --threads 1 \
  "${set_args[@]}" > "$work/serial.out" 2> "$work/serial.err" || status=$?
[ "$status" -eq 4 ] ||
  { echo "serial batch: exit $status, expected 4 (a failed run)" >&2;
    cat "$work/serial.err" >&2; exit 1; }
status=0
"$mpiexec" -np 2 --oversubscribe "$hydrofit" batch "$work/seeds.yaml" \
  --out "$work/mpi" "${set_args[@]}" > "$work/mpi.out" 2> "$work/mpi.err" ||
  status=$?
[ "$status" -eq 4 ] ||
  { echo "mpirun batch: exit $status, expected 4 (a failed run)" >&2;
    cat "$work/mpi.out" "$work/mpi.err" >&2; exit 1; }
grep -q "on 2 ranks of 1 thread" "$work/mpi.out" ||
  { echo "mpirun batch: not on 2 ranks:" >&2; cat "$work/mpi.out" >&2; exit 1; }
grep -q " on rank 1 " "$work/mpi.err" ||
  { echo "mpirun batch: rank 1 ran no run:" >&2; cat "$work/mpi.err" >&2; exit 1; }

"$python" - "$work/serial" "$work/mpi" <<'EOF'
import csv, json, os, sys

serial, mpi = sys.argv[1], sys.argv[2]

def table(d):
    with open(os.path.join(d, "batch.csv"), newline="") as f:
        rows = list(csv.reader(f))
    wall = rows[0].index("wall_time [s]")
    return [r[:wall] + r[wall + 1:] for r in rows]

a, b = table(serial), table(mpi)
if a != b:
    for ra, rb in zip(a, b):
        if ra != rb:
            print("batch.csv differs:\n  serial %s\n  mpirun %s" % (ra, rb))
    sys.exit(1)
status = [r[1] for r in a[1:]]
if status.count("ok") != 3 or status.count("failed") != 3:
    sys.exit("statuses %s: expected three ok, three failed" % status)
if not all(r[-1] for r in a[1:] if r[1] == "failed"):
    sys.exit("a failed run without its error")

def summary(d):
    with open(os.path.join(d, "batch.json")) as f:
        j = json.load(f)
    for k in ("wall_time_s", "ranks", "threads_per_rank"):
        j.pop(k)
    for r in j["runs"]:
        r.pop("wall_time_s")
    return j

ja, jb = summary(serial), summary(mpi)
if ja != jb:
    sys.exit("batch.json differs beyond wall times and ranks")
with open(os.path.join(mpi, "batch.json")) as f:
    if json.load(f)["ranks"] != 2:
        sys.exit("batch.json: ranks is not 2")
for r in ja["runs"]:
    if r["status"] == "ok" and not os.path.exists(
            os.path.join(mpi, r["folder"], "summary.json")):
        sys.exit("no summary.json in " + r["folder"])
print("serial and mpirun batches equal: %d runs" % (len(a) - 1))
EOF
# every run finished (three failed): both batches are complete
[ -e "$work/serial/complete.json" ] && [ -e "$work/mpi/complete.json" ] ||
  { echo "a batch without complete.json" >&2; exit 1; }
