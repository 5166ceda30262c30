#!/usr/bin/env bash
# Makes record.csv, the worked example's reference record: the TLP in the
# paper's regular wave with current (truth.yaml: C_d = 1.0, current
# 0.91 m/s), surge, heave, pitch and one tendon tension, plus Gaussian noise
# of 5 % of each channel's standard deviation over the whole 120 s (seed 1;
# each channel draws from its own generator, seeded by the seed and the
# channel's name, docs/outputs.md). Needs build/hydrofit.
set -euo pipefail
cd "$(dirname "$0")"
../../../build/hydrofit record truth.yaml \
  --channels surge,heave,pitch,tendon_t1_tension --noise 0.05 --seed 1 \
  --out record.csv
