#!/usr/bin/env bash
# Runs the shipped ISSC TLP cases by both methods (the paper's regular wave
# with current and its Bretschneider sea with current) and prints their
# surge and pitch statistics side by side as a Markdown table
# (docs/methods.md quotes its output). Needs build/hydrofit
# (bash scripts/setup.sh). Takes about a minute.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/compare_methods}
mkdir -p "$out"
cases="regular_current regular_current_potential bretschneider_current bretschneider_current_potential"
for c in $cases; do
  ./build/hydrofit simulate "data/issc_tlp/$c.yaml" --out "$out/$c" --quiet > /dev/null
done
# one channel's statistic from summary.json (one channel per line there)
stat() {  # file channel field
  grep "^    \"$2\": " "$1" | sed -E "s/.*\"$3\": ([^,}]+).*/\1/"
}
echo "| case | method | surge mean [m] | surge std [m] | surge max [m] | pitch std [deg] | pitch max [deg] | tendon_t1 std [N] |"
echo "|---|---|---|---|---|---|---|---|"
for c in $cases; do
  s="$out/$c/summary.json"
  method=$(grep -m1 '"method"' "$s" | sed -E 's/.*: "([a-z]+)".*/\1/')
  printf '| %s | %s | %.3f | %.3f | %.3f | %.4f | %.4f | %.3e |\n' \
    "${c%_potential}" "$method" "$(stat "$s" surge mean)" "$(stat "$s" surge std)" \
    "$(stat "$s" surge max)" "$(stat "$s" pitch std)" "$(stat "$s" pitch max)" \
    "$(stat "$s" tendon_t1_tension std)"
done
