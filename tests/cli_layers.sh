#!/usr/bin/env bash
# cli_layers.sh - the layering of src/ (docs/architecture.md): no include and,
# over the objects of this build, no library call goes up the stack; and the
# picture docs/img/layers.dot is the one the code's includes draw today.
set -u
BIN=${1:?usage: cli_layers.sh path/to/hevsim}
BUILD=$(dirname "$BIN")
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

bash scripts/layers.sh check "$BUILD" || fail "an include or a call goes up the stack (listed above)"
bash scripts/layers.sh dot | diff -u docs/img/layers.dot - \
    || fail "docs/img/layers.dot is not what the code draws: run scripts/layers.sh draw"
# the checker itself: an upward include in a scratch copy must be found
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$TMP/scripts"
cp -r src include "$TMP/"
cp scripts/layers.sh "$TMP/scripts/"
printf '#include "hevsim/sim.h"\n' >> "$TMP/src/numerics/table.c"
if bash "$TMP/scripts/layers.sh" check > "$TMP/out.txt" 2>&1; then
    fail "an include of sim.h from numerics/ was not reported"
fi
grep -q 'src/numerics/table.c (numerics) includes hevsim/sim.h (sim): up the stack' "$TMP/out.txt" \
    || fail "the message names file, layers and header: $(cat "$TMP/out.txt")"

[ $fails -eq 0 ] && echo "cli_layers: all checks passed"
exit $fails
