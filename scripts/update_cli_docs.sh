#!/usr/bin/env bash
# Rewrites the generated blocks of docs/cli.md from the commands'
# definitions: every block between
#   <!-- generated: hydrofit help --markdown COMMAND -->
# and
#   <!-- end of generated text -->
# is replaced by what `hydrofit help --markdown COMMAND` prints (the usage
# line and the table of arguments). tests/cli_grammar_test.cc fails when
# the two differ; run this after changing a command's arguments.
#
#   scripts/update_cli_docs.sh [HYDROFIT]   (default build/hydrofit)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
BIN=${1:-$REPO/build/hydrofit}
DOC=$REPO/docs/cli.md
[ -x "$BIN" ] || { echo "update_cli_docs: $BIN: not an executable; build first" >&2; exit 2; }
tmp=$(mktemp "$DOC.XXXXXX")
trap 'rm -f "$tmp"' EXIT
skipping=0
while IFS= read -r line || [ -n "$line" ]; do
  if [[ $line =~ ^'<!-- generated: hydrofit help --markdown '([a-z]+)' -->'$ ]]; then
    printf '%s\n' "$line"
    "$BIN" help --markdown "${BASH_REMATCH[1]}"
    skipping=1
  elif [[ $line == '<!-- end of generated text -->' ]]; then
    printf '%s\n' "$line"
    skipping=0
  elif [ $skipping = 0 ]; then
    printf '%s\n' "$line"
  fi
done < "$DOC" > "$tmp"
[ $skipping = 0 ] || { echo "update_cli_docs: $DOC: a generated block is not closed" >&2; exit 1; }
mv "$tmp" "$DOC"
trap - EXIT
echo "update_cli_docs: $DOC rewritten"
