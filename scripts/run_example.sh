#!/usr/bin/env bash
# README command (1): set everything up and run the main job on the shipped
# example, the seed's TLP in the paper's regular wave with current.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/hydrofit simulate data/issc_tlp/regular_current.yaml --out out/regular_current
echo "results: $(pwd)/out/regular_current (timeseries.csv, summary.json, case.resolved.yaml)"
