#!/usr/bin/env bash
# Side-by-side speed, memory and load comparison with OpenFAST HydroDyn v5.0.0
# (its standalone driver, a peer kept outside the repository): the strip-theory
# cases C4 (regular wave) and JS (JONSWAP, 210 components) of the peer folder,
# same platform and prescribed motion, run by both tools under /usr/bin/time -v.
#
#   scripts/peer_bench.sh [--cases C4,JS] [--duration S] [--out DIR] [--no-direct]
#
# --duration S  simulate S s instead of the cases' own 600 s (a quick check):
#               HydroDyn's NSteps (its .dvr has no TMax) becomes S/dt + 1, and
#               hydrofit's simulation.duration S. SeaState's WaveTMax is left as
#               it is (it fixes the JONSWAP sea), so HydroDyn still builds its
#               wave grid over the whole WaveTMax.
# --no-direct   skip the hydrofit run with simulation.kinematics: direct (the
#               default run is the case as generated).
# --no-conventions  skip the hydrofit run with `conventions: hydrodyn`
#               (HydroDyn's still-water hydrostatics and undisplaced member
#               axes, docs/physics.md), whose loads should match HydroDyn's.
# --out DIR     default out/peer_bench; writes DIR/peer_bench.md (the tables
#               printed), DIR/peer_bench.json, and per case DIR/CASE/: the runs'
#               outputs and logs, time_*.txt (GNU time), loads_*.txt.
#
# The peer: $HYDRODYN_PEER_DIR if set, else ../shared/peers/hydrodyn beside the
# repository; skipped (exit 0) when absent. The driver is called where it is,
# never copied. It needs Debian's liblapack3 libblas3 libgfortran5
# libatlas3-base; the timing needs Debian's time. Runs one process at a time.
# Exit status 1 if any run failed (the others still run and are reported).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
CASES=C4,JS DURATION="" OUT=out/peer_bench DIRECT=1 CONVENTIONS=1
while [ $# -gt 0 ]; do
  case $1 in
    --cases) CASES=$2; shift 2 ;;
    --duration) DURATION=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --no-direct) DIRECT=0; shift ;;
    --no-conventions) CONVENTIONS=0; shift ;;
    -h|--help) sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "peer_bench: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

HF=$REPO/build/hydrofit
[ -x "$HF" ] || { echo "peer_bench: $HF missing; run: bash scripts/setup.sh" >&2; exit 1; }
PEER=${HYDRODYN_PEER_DIR:-$REPO/../shared/peers/hydrodyn}
if [ ! -x "$PEER/hydrodyn_driver" ]; then
  echo "peer_bench: no HydroDyn peer at $PEER (hydrodyn_driver); set HYDRODYN_PEER_DIR. Skipped."
  exit 0
fi
PEER=$(cd "$PEER" && pwd)
[ -x /usr/bin/time ] || { echo "peer_bench: /usr/bin/time missing; apt-get install -y time" >&2; exit 1; }
if ldd "$PEER/hydrodyn_driver" | grep -q 'not found'; then
  echo "peer_bench: the driver's libraries are missing; apt-get install -y liblapack3 libblas3 libgfortran5 libatlas3-base" >&2
  exit 1
fi
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# machine facts (load average: 1, 5, 15 min)
{
  echo "date=$(date -Is)"
  echo "nproc=$(nproc)"
  echo "cpu=$(grep -m1 '^model name' /proc/cpuinfo | sed 's/.*: //')"
  echo "commit=$(git -C "$REPO" rev-parse --short HEAD)$( [ -z "$(git -C "$REPO" status --porcelain -uno)" ] || echo ' (working tree modified)')"
  echo "load_start=$(cut -d' ' -f1-3 /proc/loadavg)"
} > "$OUT/machine.txt"

# inputs: make_inputs.py writes everything but hydrofit's JS.yaml (HydroDyn's
# own sea, made once by js_components.py from a HydroDyn run), stored beside it
python3 "$PEER/cases/make_inputs.py" "$TMP" >/dev/null
cp "$PEER/cases/hydrofit/JS.yaml" "$TMP/hydrofit/"

FAILED=0
# timed CASE NAME DIR COMMAND...: run COMMAND in DIR under GNU time; stdout,
# stderr and the timing go to $OUT/CASE/NAME.{stdout,stderr} and time_NAME.txt
timed() {
  local c=$1 name=$2 dir=$3; shift 3
  local log=$OUT/$c/$name
  echo "   $name: $*"
  if ! (cd "$dir" && /usr/bin/time -v -o "$OUT/$c/time_$name.txt" "$@" >"$log.stdout" 2>"$log.stderr"); then
    echo "   $name FAILED; the last lines of its output:" >&2
    for f in "$log.stdout" "$log.stderr"; do
      [ -s "$f" ] && { echo "     --- $(basename "$f")"; tail -n 8 "$f" | sed 's/^/     /'; } >&2
    done
    FAILED=1
    return 1
  fi
}

for c in ${CASES//,/ }; do
  [ -f "$TMP/hydrodyn/$c/$c.dvr" ] || { echo "peer_bench: unknown case $c (C4, JS)" >&2; FAILED=1; continue; }
  echo "== $c"
  rm -rf "${OUT:?}/$c" && mkdir -p "$OUT/$c"
  hdd=$TMP/hydrodyn/$c hfd=$TMP/hydrofit
  printf 'base: %s.yaml\n' "$c" > "$hfd/${c}_run.yaml"   # the case as generated
  if [ -n "$DURATION" ]; then
    # NSteps counts output rows, t = 0 .. (NSteps - 1) dt
    dt=$(awk '$2 == "TimeInterval" {print $1}' "$hdd/$c.dvr")
    n=$(python3 -c "print(int(round($DURATION / $dt)) + 1)")
    sed -i -E "s/^( *)[0-9]+( +NSteps )/\1$n\2/" "$hdd/$c.dvr"
    grep -q "^ *$n  *NSteps " "$hdd/$c.dvr" || { echo "peer_bench: could not set NSteps in $c.dvr" >&2; exit 1; }
    printf 'simulation:\n  duration: %s\n' "$DURATION" >> "$hfd/${c}_run.yaml"
  fi
  # the direct-kinematics variant: the run's case plus one key (maps merge key by key)
  printf 'base: %s_run.yaml\nsimulation: {kinematics: direct}\n' "$c" > "$hfd/${c}_direct.yaml"
  # HydroDyn's conventions
  printf 'base: %s_run.yaml\nconventions: hydrodyn\n' "$c" > "$hfd/${c}_conventions.yaml"

  if timed "$c" hydrodyn "$hdd" "$PEER/hydrodyn_driver" "$c.dvr"; then
    if [ -f "$hdd/$c.out" ]; then cp "$hdd/$c.out" "$OUT/$c/hydrodyn.out"
    else echo "   hydrodyn: no $c.out written" >&2; FAILED=1; fi
  fi
  variants=precomputed
  [ "$DIRECT" = 1 ] && variants="$variants direct"
  [ "$CONVENTIONS" = 1 ] && variants="$variants conventions"
  for v in $variants; do
    yaml=${c}_run.yaml
    [ "$v" = direct ] && yaml=${c}_direct.yaml
    [ "$v" = conventions ] && yaml=${c}_conventions.yaml
    timed "$c" "hydrofit_$v" "$hfd" "$HF" simulate "$yaml" --out "$OUT/$c/hydrofit_$v" --quiet || continue
    if [ -f "$OUT/$c/hydrodyn.out" ]; then
      python3 "$PEER/cases/compare_loads.py" "$OUT/$c/hydrodyn.out" \
        "$OUT/$c/hydrofit_$v/timeseries.csv" > "$OUT/$c/loads_hydrodyn_vs_$v.txt" ||
        { echo "   compare_loads.py failed on $v" >&2; rm -f "$OUT/$c/loads_hydrodyn_vs_$v.txt"; FAILED=1; }
    fi
  done
done
echo "load_end=$(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/machine.txt"

# the tables (markdown) and the JSON, from the files above
python3 - "$OUT" "${CASES//,/ }" "${DURATION:-600 (as generated)}" <<'EOF'
import csv, json, math, os, re, sys
out, cases, duration = sys.argv[1], sys.argv[2].split(), sys.argv[3]
mach = dict(l.rstrip("\n").split("=", 1) for l in open(os.path.join(out, "machine.txt")))

def gnu_time(path):
    """wall s, CPU s (user + sys), peak RSS MB and exit status from time -v."""
    if not os.path.exists(path):
        return None
    t = {}
    for l in open(path):
        k, _, v = l.strip().rpartition(": ")
        t[k] = v
    h = [float(x) for x in t["Elapsed (wall clock) time (h:mm:ss or m:ss)"].split(":")]
    wall = sum(x * 60 ** i for i, x in enumerate(reversed(h)))
    return {"wall_s": wall, "cpu_s": float(t["User time (seconds)"]) + float(t["System time (seconds)"]),
            "peak_mb": float(t["Maximum resident set size (kbytes)"]) / 1024, "exit": int(t["Exit status"])}

def read_hf(path):
    """columns of timeseries.csv by name, units stripped from the header."""
    with open(path) as f:
        r = csv.reader(f)
        head = [h.split(" [")[0] for h in next(r)]
        cols = list(zip(*[[float(x) for x in row] for row in r]))
    return dict(zip(head, cols))

def nrms(a, b):
    """RMS(a - b) / RMS(b)."""
    rb = math.sqrt(sum(y * y for y in b) / len(b))
    d = math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)) / len(b))
    return d / rb if rb else None

md = ["# hydrofit vs OpenFAST HydroDyn v5.0.0 (strip theory, prescribed motion)", "",
      "machine: %s, nproc %s; load average (1/5/15 min) at start %s, at end %s; %s; hydrofit %s; simulated %s s" % (
          mach["cpu"], mach["nproc"], mach["load_start"], mach["load_end"], mach["date"], mach["commit"], duration), ""]
js = {"machine": mach, "duration_s": duration, "cases": {}}
for c in cases:
    d = os.path.join(out, c)
    if not os.path.isdir(d):
        continue
    runs = {n: gnu_time(os.path.join(d, "time_%s.txt" % n))
            for n in ("hydrodyn", "hydrofit_precomputed", "hydrofit_direct",
                      "hydrofit_conventions")}
    runs = {n: r for n, r in runs.items() if r}
    hd = runs.get("hydrodyn")
    md += ["## %s" % c, "",
           "| tool | wall s | CPU s | peak MB | wall HD/this | CPU HD/this | memory HD/this |",
           "|---|---:|---:|---:|---:|---:|---:|"]
    for n, r in runs.items():
        if hd and r["exit"] == 0 and hd["exit"] == 0 and n != "hydrodyn":
            r["hydrodyn_over_this"] = {k: hd[k] / r[k] if r[k] else None for k in ("wall_s", "cpu_s", "peak_mb")}
        q = r.get("hydrodyn_over_this", {})
        f = lambda k: "%.1f" % q[k] if q.get(k) else "-"
        md.append("| %s%s | %.2f | %.2f | %.1f | %s | %s | %s |" % (
            n.replace("_", " "), "" if r["exit"] == 0 else " (FAILED, exit %d)" % r["exit"],
            r["wall_s"], r["cpu_s"], r["peak_mb"], f("wall_s"), f("cpu_s"), f("peak_mb")))
    loads = {}
    for v in ("precomputed", "direct", "conventions"):
        p = os.path.join(d, "loads_hydrodyn_vs_%s.txt" % v)
        if not os.path.exists(p):
            continue
        text = open(p).read().rstrip("\n").splitlines()
        md += ["", "Loads, HydroDyn vs hydrofit %s (compare_loads.py: totals fk + inertia + drag; "
               "ratios hydrofit/HydroDyn; nRMSdiff = RMS(hf - HD) / std(HD)):" % (
                   "with conventions: hydrodyn" if v == "conventions" else v), "", "```"] + text + ["```"]
        rows = {}
        for l in text:
            w = l.split()
            if len(w) == 8 and w[0] in ("Fx", "Fz", "My", "eta"):
                rows[w[0]] = dict(zip(("mean_hd", "mean_hf", "mean_ratio", "std_hd", "std_hf",
                                       "std_ratio", "nrms_diff_over_std_hd"), map(float, w[1:])))
        loads["hydrodyn_vs_" + v] = {"window": text[0], "channels": rows}
    pa, pb = (os.path.join(d, "hydrofit_%s" % v, "timeseries.csv") for v in ("direct", "precomputed"))
    if os.path.exists(pa) and os.path.exists(pb):
        a, b = read_hf(pa), read_hf(pb)
        kinds = [k for k in ("fk", "inertia", "drag", "radiation", "diffraction") if k + "_fx" in b]
        cmp = {}
        for comp in ("fx", "fz", "my"):
            for k in kinds:
                cmp["%s_%s" % (k, comp)] = nrms(a[k + "_" + comp], b[k + "_" + comp])
            tot = lambda s: [sum(r) for r in zip(*[s[k + "_" + comp] for k in kinds])]
            cmp["total_" + comp] = nrms(tot(a), tot(b))
        md += ["", "Loads, hydrofit direct (a) vs precomputed (b) kinematics, RMS(a - b) / RMS(b) over "
               "all %d rows, means included (total = %s):" % (len(b["time"]), " + ".join(kinds)), "",
               "| channel | " + " | ".join(cmp) + " |", "|---" * (len(cmp) + 1) + "|",
               "| nRMS | " + " | ".join("-" if x is None else "%.2e" % x for x in cmp.values()) + " |"]
        loads["direct_vs_precomputed_nrms"] = cmp
    md.append("")
    js["cases"][c] = {"runs": runs, "loads": loads}
open(os.path.join(out, "peer_bench.md"), "w").write("\n".join(md) + "\n")
clean = lambda o: ({k: clean(v) for k, v in o.items()} if isinstance(o, dict) else
                  None if isinstance(o, float) and not math.isfinite(o) else o)  # JSON has no nan
json.dump(clean(js), open(os.path.join(out, "peer_bench.json"), "w"), indent=1)
print("\n".join(md))
EOF
echo "written: $OUT/peer_bench.md, $OUT/peer_bench.json"
[ "$FAILED" = 0 ] || { echo "peer_bench: some runs failed (above)" >&2; exit 1; }
