#!/usr/bin/env bash
# The NTNU flume worked example (docs/flume.md): the 2D section of
# data/ntnu_2d_section/ free in sway, heave and roll; its heave and roll
# added mass and damping fitted to run 3061_1 (sea from probe WP_1), then
# run 3101_3 predicted with the fitted values and compared channel by channel.
# Run from anywhere; writes under out/flume/. HYDROFIT=... overrides the binary
# (default build/hydrofit). Needs awk, xz and python3 (standard library only,
# to read fit.json).
set -euo pipefail
cd "$(dirname "$0")/.."
HF=${HYDROFIT:-build/hydrofit}
D=data/ntnu_2d_section
OUT=out/flume
mkdir -p "$OUT"

echo "== 1. the BEM database's radiation kernels about the CG (z = -0.094 m)"
"$HF" irf $D/upstream/bem/ntnu_section --out $OUT/irf --rho 1000 \
  --point 0,0,-0.094 --dt 0.01 --extent 20 2>$OUT/irf/../irf_warnings.txt >/dev/null || true
sed 's/^/  /' $OUT/irf_warnings.txt
awk -F, 'NR == 1 {next} $1 == 0 {l2 = $2; l3 = $6; l4 = $10}
  $1 == 5 || $1 == 8 || $1 == 10 {printf "  kernel at %2d s, share of L(0): L22 %.4f  L33 %.4f  L44 %.4f\n", $1, $2 / l2, $6 / l3, $10 / l4}' \
  $OUT/irf/kernel.csv

echo "== 2. camera lag: lag of the camera's Heave behind the heave accelerometers"
# Heave(t) against -(ACC_Heave_SB + ACC_HEAVE_PS)/2 (t - d) over 26-40 s; for a
# regular wave d is only known modulo the wave period.
for run in 3061_1:1.158 3101_3:0.897; do
  f=${run%%:*}; T=${run##*:}
  xz -dc $D/upstream/data/$f.csv.xz | awk -F, -v f=$f -v T=$T '
    NR > 1 {i = NR - 2; t[i] = $1; h[i] = $9; a[i] = -($14 + $15) / 2; n = i}
    END {best = -2
      for (L = -200; L <= 200; L += 1) {s = 0; sh = 0; sa = 0
        for (i = 0; i <= n; i++) {if (t[i] < 26 || t[i] > 40) continue; j = i + L
          if (j < 0 || j > n) continue; s += h[i] * a[j]; sh += h[i]^2; sa += a[j]^2}
        r = s / sqrt(sh * sa); if (r > best) {best = r; bl = L}}
      d = -bl * 0.005; while (d < 0) d += T
      printf "  %s: camera lag d = %.3f s (or %.3f s; modulo T = %.3f s), correlation %.3f\n", f, d, d - T, T, best}'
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

echo "== 4. the fit to run 3061_1 (a few minutes)"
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

echo "== 5. the prediction case for run 3101_3 with the fitted values"
python3 - $OUT/fit/fit.json "$(pwd)/$D/section_3101_3.yaml" $OUT/predict_3101_3.yaml <<'EOF'
import json, sys
f = json.load(open(sys.argv[1])); v = {p["name"]: p["value"] for p in f["parameters"]}
lin = [[0.0] * 6 for _ in range(6)]; quad = [[0.0] * 6 for _ in range(6)]
lin[1][1] = 8.7                      # the base's sway rig damping (section.yaml), not fitted
lin[2][2] = v["linear_damping.heave.heave"]; lin[3][3] = v["linear_damping.roll.roll"]
quad[3][3] = v["quadratic_damping.roll.roll"]
scale = [1.0, 1.0, v["added_mass_scale.heave"], v["added_mass_scale.roll"], 1.0, 1.0]
m = lambda a: "\n".join("    - [" + ", ".join("%.10g" % x for x in row) + "]" for row in a)
open(sys.argv[3], "w").write(
    "# written by scripts/flume_example.sh: run 3101_3 with the values fitted to 3061_1\n"
    "base: %s\nname: NTNU 2D section, run 3101_3, predicted with the 3061_1 fit\n"
    "restoring:\n  linear_damping:\n%s\n  quadratic_damping:\n%s\n"
    "potential:\n  added_mass_scale: [%s]\n" % (sys.argv[2], m(lin), m(quad),
    ", ".join("%.10g" % x for x in scale)))
EOF
sed 's/^/  /' $OUT/predict_3101_3.yaml
"$HF" simulate $OUT/predict_3101_3.yaml --out $OUT/predict_3101_3 --quiet 2>/dev/null
echo "  time series: $OUT/predict_3101_3/timeseries.csv"

echo "== 6. prediction error, run 3101_3, 22-29 s"
# The comparison is made by hydrofit fit with one free parameter only, the
# record's time_shift (a re-alignment of the camera clock, started at 0):
# its _before columns are the prediction as simulated (no shift), its _after
# columns the prediction re-aligned in time. Nothing of the model is refitted.
sed "s|CASE|$(pwd)/$OUT/predict_3101_3.yaml|; s|RECORD|$(pwd)/$D/upstream/data/3101_3.csv.xz|" \
  > $OUT/realign_3101_3.yaml <<'EOF'
# written by scripts/flume_example.sh: the prediction of run 3101_3 against its
# record; only the camera clock (time_shift) is free
name: NTNU 2D section, run 3101_3, prediction vs record (camera clock re-aligned)
records:
  - name: r3101_3
    case: CASE
    file: RECORD
    time_column: Time
    window: [22.0, 29.0]
    channels:
      - {column: Heave, quantity: heave}
      - {column: Roll, quantity: roll}
      - {column: Sway, quantity: sway}
parameters:
  - kind: time_shift
    records: [r3101_3]
    start: 0.0
    lower: -0.45
    upper: 0.45
EOF
"$HF" fit $OUT/realign_3101_3.yaml --out $OUT/realign_3101_3 2>/dev/null | sed 's/^/  /'
# per channel, from the comparison: NRMSE = RMSE / (max - min of the measured)
# and R2, as fit.json defines them
awk -F, 'NR == 1 {for (i = 2; i <= NF; i++) {split($i, a, " "); name[i] = a[1]}; next}
  {n++; for (c = 2; c + 2 <= NF; c += 3) {m = $c; if (n == 1 || m > mx[c]) mx[c] = m
     if (n == 1 || m < mn[c]) mn[c] = m; s[c] += m; q[c] += m * m
     eb[c] += ($(c + 1) - m)^2; ea[c] += ($(c + 2) - m)^2}}
  END {for (c = 2; c + 2 <= NF; c += 3) {v = q[c] - s[c]^2 / n; sub(/_measured/, "", name[c])
     printf "  prediction %-6s as simulated: NRMSE %.3f R2 %.3f | camera clock re-aligned: NRMSE %.3f R2 %.3f\n",
       name[c], sqrt(eb[c] / n) / (mx[c] - mn[c]), 1 - eb[c] / v, sqrt(ea[c] / n) / (mx[c] - mn[c]), 1 - ea[c] / v}}' \
  $OUT/realign_3101_3/comparison_r3101_3.csv
echo "done: $OUT (fit/, predict_3101_3/, realign_3101_3/)"
