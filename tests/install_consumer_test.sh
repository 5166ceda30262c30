#!/usr/bin/env bash
# The installed package (issue 14): `cmake --install` of the build into a
# fresh prefix, examples/consumer configured against it with find_package
# and built, and its heave statistics of a shipped case (the installed copy
# of data/issc_tlp/regular_current.yaml, 60 s) checked against the
# installed command's timeseries.csv and summary.json of the same run.
#
# With PYTHON (the interpreter the module was built for), the installed
# Python package is imported from its folder under the prefix too.
#
#   tests/install_consumer_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -euo pipefail
build=$1 src=$2 python=${3:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/hydrofit_install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/hydrofit include/hydrofit/model.h lib/cmake/hydrofit/hydrofitConfig.cmake \
         lib/cmake/hydrofit/hydrofitConfigVersion.cmake share/hydrofit/data/issc_tlp/regular_current.yaml; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f" >&2; exit 1; }
done
# no public header reaches into src/
if grep -rn '#include "' "$prefix/include/hydrofit" | grep -v '"hydrofit/'; then
  echo "a public header includes a private one" >&2; exit 1
fi
[ -n "$(find "$prefix" -name 'libhydrofit.*')" ] ||
  { echo "libhydrofit not installed" >&2; exit 1; }

if [ -n "$python" ]; then
  module=$(find "$prefix" -name '_hydrofit*.so' | head -n 1)
  [ -n "$module" ] || { echo "the Python module is not installed" >&2; exit 1; }
  site=$(dirname "$(dirname "$module")")
  PYTHONPATH=$site "$python" -c 'import hydrofit, sys; print("python: hydrofit", hydrofit.__version__, "from", hydrofit.__file__)' |
    grep -q "from $site/hydrofit/__init__.py" ||
    { echo "hydrofit does not import from $site" >&2; exit 1; }
  echo "python package installed in ${site#$prefix/}"
fi

cmake -S "$src/examples/consumer" -B "$work/consumer" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" -j2 > "$work/build.log" 2>&1 ||
  { cat "$work/build.log" >&2; exit 1; }

case=$prefix/share/hydrofit/data/issc_tlp/regular_current.yaml
"$work/consumer/heave_stats" "$case" simulation.duration=60 > "$work/api.txt"
"$prefix/bin/hydrofit" simulate "$case" --set simulation.duration=60 \
  --out "$work/cli" --quiet
cat "$work/api.txt"

# the CLI's heave column: samples, min, max, last (9 significant digits,
# as the consumer prints them); its mean from summary.json
col=$(head -n 1 "$work/cli/timeseries.csv" | tr ',' '\n' | grep -n '^heave \[m\]$' | cut -d: -f1)
awk -F, -v c="$col" 'NR > 1 { x = $c + 0; if (n == 0 || x < lo) lo = x;
  if (n == 0 || x > hi) hi = x; last = x; n++ }
  END { printf "samples %d\nheave_min %.9g\nheave_max %.9g\nheave_last %.9g\n", n, lo, hi, last }' \
  "$work/cli/timeseries.csv" > "$work/cli.txt"
status=0
for key in samples heave_min heave_max heave_last; do
  a=$(awk -v k="$key" '$1 == k { print $2 }' "$work/api.txt")
  b=$(awk -v k="$key" '$1 == k { print $2 }' "$work/cli.txt")
  # both are the same doubles rounded to 9 digits: equal as numbers
  if ! awk -v a="$a" -v b="$b" 'BEGIN { exit !(a + 0 == b + 0) }'; then
    echo "$key: library $a, command line $b" >&2; status=1
  fi
done
# the mean: summary.json's (10 digits, a running mean) against the
# consumer's sum / n, within 1e-8 of the heave's range (both sum the same
# doubles; only rounding differs)
mean_cli=$(tr -d '\n' < "$work/cli/summary.json" | grep -o '"heave": {"unit": "m", "mean": [^,]*' | sed 's/.*"mean": //')
mean_api=$(awk '$1 == "heave_mean" { print $2 }' "$work/api.txt")
lo=$(awk '$1 == "heave_min" { print $2 }' "$work/api.txt")
hi=$(awk '$1 == "heave_max" { print $2 }' "$work/api.txt")
if ! awk -v a="$mean_api" -v b="$mean_cli" -v lo="$lo" -v hi="$hi" \
     'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-8 * (hi - lo) + 1e-15) }'; then
  echo "heave mean: library $mean_api, summary.json $mean_cli" >&2; status=1
fi
# the heave moves: a check that compares something
awk -v lo="$lo" -v hi="$hi" 'BEGIN { exit !(hi - lo > 0.01) }' ||
  { echo "heave range $lo..$hi: the case did not move" >&2; status=1; }
[ $status = 0 ] && echo "install_consumer: the installed library gives the command line's numbers"
exit $status
