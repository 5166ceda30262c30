#!/usr/bin/env bash
# Regenerates the pictures of docs/report.md (docs/figures/*.png) from the
# shipped examples: runs hydrofit simulate, irf, fit, spectrum and decay on
# them into a temporary folder, then `hydrofit report --width 800` on each
# output, and copies eight of the figures into docs/figures/.
#
#   bash scripts/make_doc_figures.sh            # binary: build/hydrofit
#   HYDROFIT=/path/to/hydrofit bash scripts/make_doc_figures.sh
#
# Needs gnuplot (Debian package gnuplot-nox). The fit (fit_joint.yaml, three
# parameters) takes a few minutes; the rest a few seconds.

set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
hydrofit="${HYDROFIT:-$root/build/hydrofit}"
if [[ ! -x "$hydrofit" ]]; then
  echo "make_doc_figures.sh: $hydrofit is not an executable; build first" \
       "(bash scripts/setup.sh) or set HYDROFIT" >&2
  exit 1
fi
if ! command -v "${HYDROFIT_GNUPLOT:-gnuplot}" > /dev/null; then
  echo "make_doc_figures.sh: gnuplot not found; install gnuplot-nox" >&2
  exit 1
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/hydrofit_doc_figures.XXXXXX")"
trap 'rm -rf "$work"' EXIT
cd "$root"

run() {
  echo "+ hydrofit $*" >&2
  "$hydrofit" "$@"
}

run simulate data/issc_tlp/regular_current.yaml --out "$work/simulate" --quiet
run irf data/issc_tlp/issc_tlp_h450 --out "$work/irf" 2> "$work/irf.log"
run spectrum data/issc_tlp/fit_example/record.csv \
    --channels heave,pitch,tendon_t1_tension --rao-input heave --segment 40 \
    --quiet --out "$work/spectrum"
run decay data/decay_example/record.csv --channel heave --mass 402516.56 \
    --out "$work/decay"
run fit data/issc_tlp/fit_example/fit_joint.yaml --out "$work/fit" \
    2> "$work/fit.log"

for d in simulate irf spectrum decay fit; do
  run report "$work/$d" --width 800 > /dev/null
done

mkdir -p docs/figures
for f in simulate/plots/motions.png simulate/plots/tendons.png \
         irf/plots/irf_kernels.png irf/plots/irf_added_mass.png \
         fit/plots/fit_comparison_regular.png fit/plots/fit_correlation.png \
         spectrum/plots/spectrum_rao.png decay/plots/decay_damping.png; do
  cp "$work/$f" "docs/figures/$(basename "$f")"
  echo "docs/figures/$(basename "$f")"
done
