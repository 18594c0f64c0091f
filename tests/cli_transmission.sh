#!/bin/sh
# cli_transmission.sh HEVSIM - `hevsim check` accepts the transmission data
# files and rejects a bad one with exit 2 and its file:line:col location.
set -eu
BIN="$1"
TMP="${HEV_TEST_TMP:-/tmp}/cli_transmission.$$"
mkdir -p "$TMP"
trap 'rm -rf "$TMP"' EXIT
for f in data/transmissions/planetary_seed.yaml data/transmissions/tc_generic.yaml \
         data/transmissions/at6.yaml data/transmissions/shift_at6.yaml data/ecvt/prius_like.yaml; do
    "$BIN" check "$f" > /dev/null
done
printf 'kind: shift\nupshift_load_fraction: 0.9\ndownshift_load_fraction: 0.5\n' > "$TMP/bad.yaml"
set +e
"$BIN" check "$TMP/bad.yaml" > /dev/null 2> "$TMP/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "bad.yaml:3:[0-9]*: downshift_load_fraction: " "$TMP/err.txt"
echo "cli_transmission: ok"
