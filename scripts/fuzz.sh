#!/usr/bin/env bash
# The input readers under libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer (float-cast-overflow included; every report
# fatal): the case reader, the fit reader, the record readers (delimited
# text, OpenFAST .out, either xz-compressed), the WAMIT reader, the NEMOH
# reader and the batch reader with its CSV table of runs (fuzz/).
#
#   scripts/fuzz.sh [--seconds S] [--runs N] [--timeout S] [--targets a,b]
#                   [--build DIR] [--out DIR]
#
# --seconds S  run each target S seconds (default 60); --runs N: N inputs
#              each instead (the first limit reached ends a target's run).
# --timeout S  an input running longer than S wall seconds is a finding, a
#              hang (default 10; a long run beside other work may need
#              more, since a starved fuzzer's inputs take longer on the clock).
# --targets    some of case_reader, fit_reader, record_reader, wamit_reader,
#              nemoh_reader, batch_reader (default all six, one after the
#              other).
# --build DIR  where the targets are built with clang (default build/fuzz;
#              scripts/setup.sh builds them there when clang is present).
# --out DIR    default out/fuzz: per target its corpus (the seeds from data/,
#              docs/examples/ and tests/data/, and what libFuzzer adds),
#              its log, and any crash-*, leak-*, timeout-* or oom-* input.
#
# Prints per target the inputs run and the result, and writes
# DIR/fuzz.json. Exit 0: no finding; 1: a finding (the input is in DIR/
# TARGET/, rerun it with build/fuzz/TARGET_fuzz FILE); 2: usage; 77: clang
# or its libFuzzer runtime is missing (Debian: clang libclang-rt-14-dev),
# so nothing ran. A long run: scripts/fuzz.sh --seconds 3600 (or --runs
# 1000000); docs/errors.md has the counts reached.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
SECONDS_EACH=60 RUNS="" TIMEOUT=10 TARGETS=case_reader,fit_reader,record_reader,wamit_reader,nemoh_reader,batch_reader
BUILD=$REPO/build/fuzz OUT=$REPO/out/fuzz
while [ $# -gt 0 ]; do
  case $1 in
    --seconds) SECONDS_EACH=$2; shift 2 ;;
    --runs) RUNS=$2; shift 2 ;;
    --timeout) TIMEOUT=$2; shift 2 ;;
    --targets) TARGETS=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    -h|--help) sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ $SECONDS_EACH =~ ^[0-9]+$ ]] || { echo "fuzz: --seconds '$SECONDS_EACH': expected a whole number" >&2; exit 2; }
[[ $TIMEOUT =~ ^[0-9]+$ ]] && [ "$TIMEOUT" -gt 0 ] || { echo "fuzz: --timeout '$TIMEOUT': expected a whole number of seconds above 0" >&2; exit 2; }
[ -z "$RUNS" ] || [[ $RUNS =~ ^[0-9]+$ ]] || { echo "fuzz: --runs '$RUNS': expected a whole number" >&2; exit 2; }

if ! command -v clang++ >/dev/null ||
   ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
     clang++ -x c++ -fsanitize=fuzzer -o /dev/null - 2>/dev/null; then
  echo "fuzz: clang++ with libFuzzer not found (apt-get install clang libclang-rt-14-dev); skipped" >&2
  exit 77
fi
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S "$REPO/fuzz" -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >&2
fi
cmake --build "$BUILD" -j2 >&2

mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
# seeds per target, copied into its corpus (the repository is not written)
seed() {  # seed TARGET FILE...
  local dir=$OUT/$1/corpus; shift
  mkdir -p "$dir"
  local f
  for f in "$@"; do
    [ -f "$f" ] && cp "$f" "$dir/$(echo "$f" | sed "s|^$REPO/||; s|/|_|g")"
  done
  return 0
}
shopt -s nullglob globstar
seed case_reader "$REPO"/docs/examples/*.yaml "$REPO"/data/**/*.yaml \
  "$REPO"/tests/data/*.yaml "$REPO"/tests/data/bad_inputs/*.yaml
seed fit_reader "$REPO"/data/**/fit*.yaml "$REPO"/tests/data/fit/*.yaml \
  "$REPO"/tests/data/bad_inputs/fit_*.yaml
seed record_reader "$REPO"/tests/data/records/* "$REPO"/tests/data/fit/*.csv \
  "$REPO"/tests/data/fit/*.tsv "$REPO"/tests/data/fit/*.txt \
  "$REPO"/tests/data/bad_inputs/*.csv
mkdir -p "$OUT/wamit_reader/corpus"
# the WAMIT target's input: .1, then "=3=" and the .3, then "=hst=" and the .hst
{ cat "$REPO/tests/data/bem/tiny.1"; printf '=3=\n'; cat "$REPO/tests/data/bem/tiny.3"
  printf '=hst=\n'; cat "$REPO/tests/data/bem/tiny.hst"; } > "$OUT/wamit_reader/corpus/tiny_all"
cp "$REPO/tests/data/bem/tiny.1" "$OUT/wamit_reader/corpus/tiny_1"
{ cat "$REPO/tests/data/bad_inputs/broken.1"; printf '=3=\n'
  cat "$REPO/tests/data/bad_inputs/broken.3"; } > "$OUT/wamit_reader/corpus/broken"
# the NEMOH target's input: Nemoh.cal, "=rad=" and RadiationCoefficients.tec,
# "=exc=" and ExcitationForce.tec, "=kh=" and KH.dat; the sphere's NEMOH runs
# cut to their first three frequencies (each zone's first three rows)
mkdir -p "$OUT/nemoh_reader/corpus"
first_rows() { awk '/^ *Zone/ {n = 0; print; next} /^ *[-0-9.]/ {if (n++ < 3) print; next} {print}' "$1"; }
for v in nemoh_v2.3 nemoh_v3.0.2; do
  d=$REPO/data/bem_formats/wecsim_sphere/$v
  { cat "$d/Nemoh.cal"; printf '\n=rad=\n'; first_rows "$d/Results/RadiationCoefficients.tec"
    printf '\n=exc=\n'; first_rows "$d/Results/ExcitationForce.tec"
    printf '\n=kh=\n'; cat "$d/Mesh/KH.dat"; } > "$OUT/nemoh_reader/corpus/sphere_$v"
done
# the batch target's input: the batch file, then "=table=" and its CSV table
# (the table: key renamed to the file the target writes, fuzz_runs.csv)
# (not the catalogue's batch_too_many_values: its variants just inside the
# bound plan 2 million values, 1 to 2 s each under the sanitizers, which
# would take most of a short run)
batch_seeds=()
for f in "$REPO"/tests/data/bad_inputs/batch_*.yaml; do
  [ "$(basename "$f")" = batch_too_many_values.yaml ] || batch_seeds+=("$f")
done
seed batch_reader "$REPO"/data/**/batch*.yaml "${batch_seeds[@]}"
{ sed 's/^table: .*/table: fuzz_runs.csv/' "$REPO/data/issc_tlp/batch_table.yaml"
  printf '=table=\n'; cat "$REPO/data/issc_tlp/batch_table.csv"; } \
  > "$OUT/batch_reader/corpus/batch_table_with_rows"

FOUND=0
json="{\"seconds_each\": $SECONDS_EACH, \"timeout_s\": $TIMEOUT, \"runs_limit\": ${RUNS:-null}, \"targets\": {"
first=1
for t in ${TARGETS//,/ }; do
  bin=$BUILD/${t}_fuzz
  [ -x "$bin" ] || { echo "fuzz: unknown target '$t' (case_reader, fit_reader, record_reader, wamit_reader, nemoh_reader, batch_reader)" >&2; exit 2; }
  rm -f "$OUT/$t"/crash-* "$OUT/$t"/leak-* "$OUT/$t"/timeout-* "$OUT/$t"/oom-*
  args=(-max_total_time="$SECONDS_EACH" -timeout="$TIMEOUT" -rss_limit_mb=2048
        -max_len=65536 -print_final_stats=1 -artifact_prefix="$OUT/$t/")
  [ -n "$RUNS" ] && args+=(-runs="$RUNS")
  echo "fuzz: $t (${SECONDS_EACH} s${RUNS:+ or $RUNS inputs})" >&2
  status=0
  (cd "$OUT/$t" && "$bin" "${args[@]}" "$OUT/$t/corpus" > "$OUT/$t/log.txt" 2>&1) || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$OUT/$t/log.txt" | tail -n 1)
  findings=("$OUT/$t"/crash-* "$OUT/$t"/leak-* "$OUT/$t"/timeout-* "$OUT/$t"/oom-*)
  if [ "$status" -ne 0 ] || ((${#findings[@]})); then
    FOUND=1
    result="FINDING (exit $status): ${findings[*]:-see $OUT/$t/log.txt}"
    tail -n 30 "$OUT/$t/log.txt" >&2
  else
    result="no finding"
  fi
  printf '%-14s %12s inputs  %s\n' "$t" "${runs:-?}" "$result"
  [ $first = 1 ] || json+=", "
  first=0
  json+="\"$t\": {\"inputs\": ${runs:-null}, \"exit\": $status, \"finding\": $([ "$result" = "no finding" ] && echo false || echo true)}"
done
echo "$json}}" > "$OUT/fuzz.json"
exit $FOUND
