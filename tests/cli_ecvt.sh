#!/bin/sh
# cli_ecvt.sh HEVSIM - `hevsim example ecvt`: table, CSV with units, JSON, and
# a failed --out leaves nothing behind (exit 2).
set -eu
BIN="$1"
TMP="${HEV_TEST_TMP:-/tmp}/cli_ecvt.$$"
mkdir -p "$TMP"
trap 'rm -rf "$TMP"' EXIT

"$BIN" example ecvt > "$TMP/table.txt"
grep -q "mechanical point (MG1 at rest): 95.9 km/h" "$TMP/table.txt"
# 13 speeds 0..120 km/h
test "$(grep -cE '^ +[0-9]+ (series|power_split|load_sharing) ' "$TMP/table.txt")" -eq 13

"$BIN" example ecvt --out "$TMP/ecvt.csv" > /dev/null
grep -v "^#" "$TMP/ecvt.csv" | head -1 | grep -q '^v_kmh,mode,engine_rpm,engine_nm,ring_rpm,mg1_rpm,mg1_nm,mg2_rpm,mg2_nm,p_mech_kw,p_elec_kw,elec_share_pct'
test "$(grep -vc "^#" "$TMP/ecvt.csv")" -eq 14
# at standstill all engine power goes through MG1 (series, 100 %)
grep -q '^0,series,2000.0,.*,100.0000,' "$TMP/ecvt.csv"

"$BIN" example ecvt --json > "$TMP/out.json"
grep -q '"points":\[' "$TMP/out.json"
if grep -q 'nan\|NaN\|null' "$TMP/out.json"; then echo "non-finite value in JSON"; exit 1; fi

# unwritable output: exit 2, no file
set +e
"$BIN" example ecvt --out "$TMP/nodir/x.csv" > /dev/null 2> "$TMP/err.txt"
rc=$?
set -e
test "$rc" -eq 2
test ! -e "$TMP/nodir/x.csv"
echo "cli_ecvt: ok"
