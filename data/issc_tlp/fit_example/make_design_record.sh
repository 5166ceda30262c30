#!/usr/bin/env bash
# Makes design_record.csv, the check of the design example (design.yaml):
# the planned run made as planned, surge and pitch of truth.yaml with
# Gaussian noise of 5 % of each channel's standard deviation over the
# window the design and the fit compare, 40-120 s (seed 1). design_check.yaml
# fits it. Needs build/hydrofit.
set -euo pipefail
cd "$(dirname "$0")"
../../../build/hydrofit record truth.yaml --channels surge,pitch \
  --noise 0.05 --noise-window 40,120 --seed 1 --out design_record.csv
