#!/usr/bin/env bash
# cli_io_reliability.sh - the input-reading classes of issue 13 end to end:
# no hang (every command under timeout) on text libfyaml loops on, nor on a
# named pipe; exit 2 with a located message (file:line:col, or the --set
# option) for bad text, pipes, directories, broken or empty overrides and
# wrong references; a folder named like a shipped vehicle does not shadow it.
set -u
BIN=${1:?usage: cli_io_reliability.sh path/to/hevsim}
BIN=$(cd "$(dirname "$BIN")" && pwd)/$(basename "$BIN")
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect RC PATTERN CMD...: the command (under a 20 s timeout) exits RC and
# its stderr holds PATTERN (fixed text)
expect() {
    local want=$1 pat=$2
    shift 2
    timeout 20 "$@" > "$TMP/out.txt" 2> "$TMP/err.txt"
    local rc=$?
    [ $rc -ne 124 ] || { fail "hang: $*"; return; }
    [ $rc -eq "$want" ] || fail "exit $rc, expected $want: $* ($(head -c 300 "$TMP/err.txt"))"
    grep -qF -- "$pat" "$TMP/err.txt" || fail "message of '$*': $(head -c 300 "$TMP/err.txt"), expected '$pat'"
}

# 1. the directive-line hang: a vehicle, a component file, a --set value
printf '%%\xff' > "$TMP/h.yaml"
expect 2 "h.yaml:1:2: byte 0xff is not valid UTF-8" "$BIN" check "$TMP/h.yaml"
printf 'kind: motor\n%%FOO \xc3\n' > "$TMP/h2.yaml"
expect 2 "h2.yaml:2:6: byte 0xc3" "$BIN" check "$TMP/h2.yaml"
sed "s#^engine: .*#engine: $TMP/h.yaml#" data/vehicles/seed-series.yaml > "$TMP/v.yaml"
expect 2 "h.yaml:1:2:" "$BIN" run "$TMP/v.yaml" --cycle udds
expect 2 "--set body.mass_kg=%\\xff: body.mass_kg:" "$BIN" sweep seed-series --set $'body.mass_kg=%\xff'

# 2. pipes and directories: refused before any read, exit 2
mkfifo "$TMP/p.csv" "$TMP/p.yaml"
for c in "cycle $TMP/p.csv" "plot $TMP/p.csv" "hppc identify $TMP/p.csv" "check $TMP/p.yaml" \
         "battery $TMP/p.yaml" "chemistry $TMP/p.yaml" "run $TMP/p.yaml --cycle udds" \
         "run seed-series --cycle $TMP/p.csv"; do
    # shellcheck disable=SC2086
    expect 2 "not a regular file" "$BIN" $c
done
mkdir "$TMP/dir.yaml"
expect 2 "dir.yaml: cannot open: is a directory" "$BIN" check "$TMP/dir.yaml"
expect 2 "is a directory" "$BIN" cycle "$TMP/dir.yaml"

# 8, 12. broken and empty override values: the --set is blamed, exit 2
expect 2 "--set body.mass_kg=[1: body.mass_kg: '[1' is not a YAML value" \
    "$BIN" sweep seed-series --set 'body.mass_kg=[1'
# (the library refuses an empty value, test_io_reliability; the CLI's own list
# splitting refuses it before: either way exit 2 naming the --set)
expect 2 "--set body.mass_kg" "$BIN" sweep seed-series --set 'body.mass_kg='
# 11. a cross-field error of an override is the override's
expect 2 "--set driveline.ratio=3: driveline:" "$BIN" sweep power-split --set driveline.ratio=3

# 9. two documents
printf 'kind: motor\n---\nkind: motor\n' > "$TMP/two.yaml"
expect 2 "two.yaml:2:1: a second YAML document" "$BIN" check "$TMP/two.yaml"

# 10. references: empty, a directory, the wrong kind, at the reference's line
line=$(grep -n '^store:' data/vehicles/seed-series.yaml | cut -d: -f1)
mkdir -p "$TMP/tree/vehicles"
cp -r data/* "$TMP/tree/"
sed 's#^store: .*#store: ../motors/prius_mg2.yaml#' data/vehicles/seed-series.yaml \
    > "$TMP/tree/vehicles/k.yaml"
expect 2 "k.yaml:$line:8: store: " "$BIN" check "$TMP/tree/vehicles/k.yaml"
grep -qF "is a file of kind 'motor'; 'store' needs kind battery or ultracap" "$TMP/err.txt" ||
    fail "wrong kind: $(cat "$TMP/err.txt")"
sed 's#^store: .*#store: ../motors#' data/vehicles/seed-series.yaml > "$TMP/tree/vehicles/d.yaml"
expect 2 "d.yaml:$line:8: store: '../motors'" "$BIN" check "$TMP/tree/vehicles/d.yaml"
sed 's#^store: .*#store: ""#' data/vehicles/seed-series.yaml > "$TMP/tree/vehicles/e.yaml"
expect 2 "e.yaml:$line:" "$BIN" check "$TMP/tree/vehicles/e.yaml"
grep -qF "an empty file name" "$TMP/err.txt" || fail "empty name: $(cat "$TMP/err.txt")"

# a folder named like a shipped vehicle in the current directory: no shadow
mkdir "$TMP/cwd" "$TMP/cwd/seed-series"
(cd "$TMP/cwd" && timeout 60 "$BIN" run seed-series --cycle udds > out.txt 2> err.txt) ||
    fail "a folder seed-series shadowed the shipped vehicle: $(cat "$TMP/cwd/err.txt")"

[ $fails -eq 0 ] || { echo "cli_io_reliability: $fails failure(s)"; exit 1; }
echo "cli_io_reliability: all checks passed"
