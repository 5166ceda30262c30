#!/usr/bin/env bash
# The NTNU flume worked example (docs/flume.md): the 2D section of
# data/ntnu_2d_section/ free in sway, heave and roll; its heave and roll
# added mass and damping fitted to run 3061_1 (sea from probe WP_1), then
# run 3101_3 predicted with the fitted values and compared channel by channel
# (hydrofit compare); then the same five coefficients fitted to run 3101_3
# alone and to both runs together (fit_joint.yaml), with the joint fit's
# diagnostics. The fitted channels are the heave accelerometers. About 2
# minutes on 2 cores (FLUME_PROFILE=1: about 14, with profile likelihoods).
# Run from anywhere; writes under out/flume/. HYDROFIT=... overrides the binary
# (default build/hydrofit). Needs awk, xz and python3 (standard library only:
# to print summary.json and fit.json, and to analyse the joint fit's residuals).
set -euo pipefail
cd "$(dirname "$0")/.."
HF=${HYDROFIT:-build/hydrofit}
D=data/ntnu_2d_section
OUT=out/flume
mkdir -p "$OUT"
# FLUME_PROFILE=1: the fits of steps 4, 7 and 8 also compute the
# profile-likelihood intervals of all their parameters (--profile all);
# the script then takes about 14 minutes instead of 2
PROFILE=""
if [ "${FLUME_PROFILE:-}" = 1 ]; then PROFILE="--profile all"; fi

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

echo "== 4. the fit to run 3061_1 (about 25 s on 2 cores${PROFILE:+; with the profiles 3-4 minutes})"
"$HF" fit $D/fit_3061_1.yaml --out $OUT/fit $PROFILE 2>$OUT/fit_stderr.txt | sed 's/^/  /'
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
echo "== 7. the fit to run 3101_3 alone (about 25 s on 2 cores${PROFILE:+; with the profiles 3-4 minutes})"
# the control for step 8: the five parameters of fit_3061_1.yaml and the
# accelerometers of predict_3101_3.yaml over 22-29 s, fitted to this run only
"$HF" fit $D/fit_3101_3.yaml --out $OUT/fit_3101_3 $PROFILE 2>$OUT/fit_3101_3_stderr.txt \
  | grep -v -e 'residuals not white' -E -e '^  (results|case|compared): ' | sed 's/^/  /'
echo "  run 3061_1 predicted with the values fitted to 3101_3 (hydrofit compare):"
"$HF" compare $D/fit_3061_1.yaml --values $OUT/fit_3101_3/fit.json \
  --out $OUT/predict_3061_1 2>/dev/null | grep ' R2 ' | sed 's/^/  /'

echo "== 8. the joint fit of both runs (about 40 s on 2 cores${PROFILE:+; with the profiles 6-7 minutes})"
# fit_joint.yaml: the records of fit_3061_1.yaml and fit_3101_3.yaml, the
# five parameters shared by both. Then, from the three fit.json: the values
# and standard errors (classical and robust) side by side; the joint fit's
# channels with their whiteness tests and residual spectra, beside the
# sensors' own noise (their std over the calm water, 0-10 s); and the
# amplitudes of the measured, fitted and residual signals at the wave
# frequency and its harmonics (least squares of cos and sin at k f0 over
# the window: averages over the growing response).
"$HF" fit $D/fit_joint.yaml --out $OUT/fit_joint $PROFILE 2>$OUT/fit_joint_stderr.txt \
  | grep -v -E '^  (results|case|compared): ' | sed 's/^/  /'
python3 - $OUT $D <<'EOF'
import csv, json, lzma, math, sys
out, data = sys.argv[1], sys.argv[2]
fits = [(n, json.load(open("%s/%s/fit.json" % (out, d))))
        for n, d in (("3061_1", "fit"), ("3101_3", "fit_3101_3"), ("joint", "fit_joint"))]
print("  value +- std error [robust std error]:")
print("  %-28s %s" % ("", "".join("%-30s" % n for n, _ in fits)))
for i, p in enumerate(fits[0][1]["parameters"]):
    print("  %-28s %s" % (p["name"], "".join("%-30s" % ("%.5g +- %.2g [%.2g]" % (
        q["value"], q["std_error"], q["std_error_robust"])) for q in (f["parameters"][i] for _, f in fits))))
for n, f in fits:
    names = [p["name"] for p in f["parameters"]]; c = f["correlation"]
    big = ["%s / %s %.3f" % (names[i], names[j], c[i][j]) for i in range(len(names))
           for j in range(i + 1, len(names)) if c[i][j] is not None and abs(c[i][j]) > 0.7]
    print("  %s: %d residuals, Jacobian rank %d of %d, %d noise passes, %.0f s; |correlation| > 0.7: %s" % (
        n, f["residuals"], f["jacobian_rank"], f["parameters_count"], f["noise_passes"],
        f["wall_time_s"], "; ".join(big) or "none"))
    print("    %s" % "; ".join("%s %s R2 %.4f NRMSE %.3f" % (r["name"][1:], ch["column"], ch["r2"], ch["nrmse"])
                               for r in f["records"] for ch in r["channels"]))
    prof = ["%s [%.5g, %.5g]" % (p["name"], p["profile"]["ci95"][0], p["profile"]["ci95"][1])
            for p in f["parameters"] if p.get("profile")]
    if prof:
        print("    profile 95 %% intervals: %s" % "; ".join(prof))
print("  joint fit per channel (sensor: the channel's std over the calm water, 0-10 s):")
for r in fits[2][1]["records"]:
    run = r["name"][1:]
    with lzma.open("%s/upstream/data/%s.csv.xz" % (data, run), "rt") as fh:
        rows = csv.reader(fh); head = [h.split(" [")[0] for h in next(rows)]
        calm = [[float(v) for v in row] for row in rows if float(row[0]) <= 10.0]
    for ch in r["channels"]:
        k = head.index(ch["column"]); x = [row[k] for row in calm]; m = sum(x) / len(x)
        sensor = math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))
        s = ch["residual_spectrum"]
        print("  %s %-12s RMSE %.4f NRMSE %.3f R2 %.4f; noise_std %.4f, sensor %.4f; lag-1 %.3f, Ljung-Box p %.2g; residual peak %.2f Hz, %.2g %% of the measured" % (
            run, ch["column"], ch["rmse"], ch["nrmse"], ch["r2"], ch["noise_std"], sensor,
            ch["residual_lag1_autocorrelation"], ch["ljung_box"]["p_value"], s["peak_hz"],
            100 * s["peak_share_of_measured"]))
def amplitudes(t, y, f0, harmonics=3):
    X = [[1.0] + [g(2 * math.pi * k * f0 * ti) for k in range(1, harmonics + 1)
                  for g in (math.cos, math.sin)] for ti in t]
    n = len(X[0])
    M = [[sum(x[i] * x[j] for x in X) for j in range(n)] + [sum(x[i] * v for x, v in zip(X, y))]
         for i in range(n)]
    for i in range(n):  # Gauss-Jordan on the normal equations
        for r in range(n):
            if r != i:
                q = M[r][i] / M[i][i]; M[r] = [a - q * b for a, b in zip(M[r], M[i])]
    c = [M[i][n] / M[i][i] for i in range(n)]
    return [math.hypot(c[2 * k - 1], c[2 * k]) for k in range(1, harmonics + 1)]
print("  joint fit, amplitudes [m/s^2] at f0, 2 f0, 3 f0 (f0 = 1 / the wave period):")
for run, period in (("3061_1", 1.158), ("3101_3", 0.897)):
    rows = list(csv.reader(open("%s/fit_joint/comparison_r%s.csv" % (out, run))))
    head = rows[0]; d = [[float(v) for v in row] for row in rows[1:]]; t = [row[0] for row in d]
    for ch in ("ACC_Heave_SB", "ACC_HEAVE_PS"):
        im = head.index(ch + "_measured [m/s^2]"); ia = head.index(ch + "_after [m/s^2]")
        a = [amplitudes(t, y, 1 / period) for y in ([row[im] for row in d], [row[ia] for row in d],
                                                     [row[ia] - row[im] for row in d])]
        print("  %s %-12s f0 %.3f Hz: %s" % (run, ch, 1 / period, "; ".join(
            "%s %s" % (w, " ".join("%.4f" % v for v in x)) for w, x in zip(("measured", "fitted", "residual"), a))))
EOF
echo "done: $OUT (fit/, predict_3101_3/, predict_3101_3_start/, fit_3101_3/, predict_3061_1/, fit_joint/)"
