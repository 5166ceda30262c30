#!/usr/bin/env bash
# README command (1): set everything up and run the main job on the shipped
# example: fit the seed's TLP columns' drag coefficient to a reference record
# (data/issc_tlp/fit_example), then run the fitted case forward.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/hydrofit fit data/issc_tlp/fit_example/fit_cd.yaml --out out/fit_cd
./build/hydrofit simulate out/fit_cd/fitted_case.yaml --out out/fit_cd/forward --quiet
echo "fit:     $(pwd)/out/fit_cd (fit.json, fitted_case.yaml, comparison_regular.csv)"
echo "forward: $(pwd)/out/fit_cd/forward (timeseries.csv, summary.json, case.resolved.yaml)"
