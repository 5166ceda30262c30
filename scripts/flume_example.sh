#!/usr/bin/env bash
# The NTNU flume worked example (docs/flume.md): the 2D section of
# data/ntnu_2d_section/ free in sway, heave and roll; its heave and roll
# added mass and damping fitted to run 3061_1 (sea from probe WP_1), then
# run 3101_3 predicted with the fitted values and compared channel by channel
# (hydrofit compare). The fitted channels are the heave accelerometers.
# Run from anywhere; writes under out/flume/. HYDROFIT=... overrides the binary
# (default build/hydrofit). Needs awk, xz and python3 (standard library only,
# to print summary.json and fit.json).
set -euo pipefail
cd "$(dirname "$0")/.."
HF=${HYDROFIT:-build/hydrofit}
D=data/ntnu_2d_section
OUT=out/flume
mkdir -p "$OUT"

echo "== 1. the BEM database's radiation kernels about the CG (z = -0.094 m)"
"$HF" irf $D/upstream/bem/ntnu_section --out $OUT/irf --rho 1000 \
  --point 0,0,-0.094 --dt 0.01 --extent 20 2>$OUT/irf_warnings.txt >/dev/null || true
sed 's/^/  /' $OUT/irf_warnings.txt
awk -F, 'NR == 1 {next} $1 == 0 {l2 = $2; l3 = $6; l4 = $10}
  $1 == 5 || $1 == 8 || $1 == 10 {printf "  kernel at %2d s, share of L(0): L22 %.4f  L33 %.4f  L44 %.4f\n", $1, $2 / l2, $6 / l3, $10 / l4}' \
  $OUT/irf/kernel.csv

echo "== 2. camera lag: lag of the camera's Heave behind the heave accelerometers"
# Heave(t) against -(ACC_Heave_SB + ACC_HEAVE_PS)/2 (t - d) (a displacement
# is in antiphase with its acceleration) over the onset of the motion,
# 18-27 s, where the growing amplitude tells the cycles apart, for lags d
# within +-2.5 s (more than two wave periods either way).
for f in 3061_1 3101_3; do
  xz -dc $D/upstream/data/$f.csv.xz | awk -F, -v f=$f '
    NR > 1 {i = NR - 2; t[i] = $1; h[i] = $9; a[i] = -($14 + $15) / 2; n = i}
    END {best = -2
      for (L = -500; L <= 500; L += 2) {s = 0; sh = 0; sa = 0
        for (i = 0; i <= n; i++) {if (t[i] < 18 || t[i] > 27) continue; j = i + L
          if (j < 0 || j > n) continue; s += h[i] * a[j]; sh += h[i]^2; sa += a[j]^2}
        r = s / sqrt(sh * sa); if (r > best) {best = r; bl = L}}
      printf "  %s: the camera lags the accelerometers by %.2f s (correlation %.3f)\n", f, -bl * 0.005, best}'
done

echo "== 3. run 3061_1 with the start values"
"$HF" simulate $D/section_3061_1.yaml --out $OUT/start_3061_1 --quiet 2>/dev/null
python3 - $OUT/start_3061_1/summary.json <<'EOF'
import json, sys
s = json.load(open(sys.argv[1])); w = s["waves"]; n = s["natural_periods_s"]
print("  static imbalance at rest [N, N m]:", ["%.3g" % v for v in s["static_imbalance_at_rest"]])
print("  natural periods (A_inf) sway %.2f s, heave %.3f s, roll %.3f s; coupled %s" % (
    n["uncoupled"]["sway"], n["uncoupled"]["heave"], n["uncoupled"]["roll"],
    ", ".join("%.3f" % v for v in n["coupled"])))
print("  sea: %d components to %.2f rad/s; RMS error at WP_1 %.1f %%, at the check probe WP_2 %.1f %%" % (
    w["components"], w["omega_max_rad_s"], 100 * w["probe_rms_error"], 100 * w["check_probe_rms_error"]))
EOF

echo "== 4. the fit to run 3061_1 (about 25 s on 2 cores)"
"$HF" fit $D/fit_3061_1.yaml --out $OUT/fit 2>$OUT/fit_stderr.txt | sed 's/^/  /'
python3 - $OUT/fit/fit.json <<'EOF'
import json, sys
f = json.load(open(sys.argv[1]))
print("  %s; %d iterations; residual variance %.4g; Jacobian rank %d of %d" % (
    f["termination"].split(":")[0], f["iterations"], f["residual_variance"],
    f["jacobian_rank"], f["parameters_count"]))
for p in f["parameters"]:
    print("  %-28s %12.5g +- %-10.3g %s" % (p["name"], p["value"], p["std_error"], p["unit"]))
names = [p["name"] for p in f["parameters"]]
c = f["correlation"]
for i in range(len(names)):
    for j in range(i + 1, len(names)):
        if abs(c[i][j]) > 0.7:
            print("  correlation %s / %s: %.3f" % (names[i], names[j], c[i][j]))
for r in f["records"]:
    for ch in r["channels"]:
        print("  fit %-6s RMSE %.4g %-3s NRMSE %.3f  R2 %.3f" % (
            ch["column"], ch["rmse"], ch["unit"], ch["nrmse"], ch["r2"]))
EOF

echo "== 5. prediction of run 3101_3 with the values fitted to 3061_1, against its record"
# hydrofit compare: one simulation of predict_3101_3.yaml's case with the
# parameters of fit.json by name, errors per channel over 22-29 s for its
# two records (the accelerometers; the camera's Heave, Roll, Sway), and per
# record the lag of best R^2 within +-0.6 s (more than half the wave period
# 0.897 s, so every clock offset is seen modulo the period), reported, not
# applied.
"$HF" compare $D/predict_3101_3.yaml --values $OUT/fit/fit.json --max-lag 0.6 \
  --out $OUT/predict_3101_3 2>$OUT/compare_stderr.txt | sed 's/^/  /'
grep -v '^compare:' $OUT/compare_stderr.txt | sed 's/^/  /' || true

echo "== 6. the same prediction with the unfitted start values (BEM, rig damping)"
"$HF" compare $D/predict_3101_3.yaml --max-lag 0.6 \
  --out $OUT/predict_3101_3_start 2>/dev/null | sed 's/^/  /'
echo "done: $OUT (fit/, predict_3101_3/, predict_3101_3_start/)"
