#!/usr/bin/env bash
# Regenerates the pictures of docs/report.md (docs/figures/*.png) from the
# shipped examples: runs hydrofit simulate, irf, fit, spectrum, decay,
# sensitivity and batch on them into a temporary folder, then
# `hydrofit report --width 800` on each output, and copies eleven of the
# figures into docs/figures/.
#
#   bash scripts/make_doc_figures.sh            # all; binary: build/hydrofit
#   bash scripts/make_doc_figures.sh sensitivity decay   # only these
#   HYDROFIT=/path/to/hydrofit bash scripts/make_doc_figures.sh
#
# Needs gnuplot (Debian package gnuplot-nox). The fit (fit_joint.yaml, three
# parameters) takes a few minutes; the rest a few seconds.

set -euo pipefail

all=(simulate irf spectrum decay sensitivity batch fit)
if (($# == 0)); then
  parts=("${all[@]}")
else
  parts=("$@")
  for p in "${parts[@]}"; do
    if [[ " ${all[*]} " != *" $p "* ]]; then
      echo "make_doc_figures.sh: unknown part '$p'; expected some of" \
           "${all[*]}" >&2
      exit 1
    fi
  done
fi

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

mkdir -p docs/figures
for part in "${parts[@]}"; do
  case "$part" in
    simulate)
      run simulate data/issc_tlp/regular_current.yaml --out "$work/simulate" \
          --quiet
      figures=(motions.png tendons.png) ;;
    irf)
      run irf data/issc_tlp/issc_tlp_h450 --out "$work/irf" 2> "$work/irf.log"
      figures=(irf_kernels.png irf_added_mass.png) ;;
    spectrum)
      run spectrum data/issc_tlp/fit_example/record.csv \
          --channels heave,pitch,tendon_t1_tension --rao-input heave \
          --segment 40 --quiet --out "$work/spectrum"
      figures=(spectrum_rao.png) ;;
    decay)
      run decay data/decay_example/record.csv --channel heave \
          --mass 402516.56 --out "$work/decay"
      figures=(decay_damping.png) ;;
    sensitivity)
      run sensitivity data/issc_tlp/sensitivity_example/case.yaml \
          --params data/issc_tlp/sensitivity_example/params.yaml \
          --out "$work/sensitivity" > /dev/null
      figures=(sensitivity_tornado.png) ;;
    batch)
      # the seed study of docs/batch.md, 200 s a run
      run batch data/issc_tlp/batch_seeds.yaml --out "$work/batch" \
          --set simulation.duration=200 --quiet > /dev/null 2> "$work/batch.log"
      figures=(batch_statistics.png batch_gumbel.png) ;;
    fit)
      run fit data/issc_tlp/fit_example/fit_joint.yaml --out "$work/fit" \
          2> "$work/fit.log"
      figures=(fit_comparison_regular.png fit_correlation.png) ;;
  esac
  run report "$work/$part" --width 800 > /dev/null
  for f in "${figures[@]}"; do
    cp "$work/$part/plots/$f" "docs/figures/$f"
    echo "docs/figures/$f"
  done
done
