#!/usr/bin/env bash
# Makes record.csv, the decay example's record: the heave free decay of
# heave_decay.yaml (60 s, every 0.05 s) with Gaussian noise of 1 % of the
# channel's standard deviation (seed 1). Needs build/hydrofit.
set -euo pipefail
cd "$(dirname "$0")"
../../build/hydrofit record heave_decay.yaml --channels heave \
  --noise 0.01 --seed 1 --out record.csv
