#!/usr/bin/env bash
# cli_engine.sh - engine data files and examples 3.1/3.2 through the CLI:
# `hevsim check` ok / exit 2 with a located message; example JSON keys and the
# seed's figures; --out CSV header with units; a failing --out leaves nothing.
set -u
BIN=${1:?usage: cli_engine.sh path/to/hevsim}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# 1. the shipped engine files validate
for f in data/engines/*.yaml; do
    out=$("$BIN" check "$f") || fail "check $f: exit $?"
    [ "$out" = "$f: ok" ] || fail "check $f printed: $out"
done

# 2. a bad engine file: exit 2, file:line:col: key: message on stderr
sed 's/^idle_speed_rpm: 770 .*/idle_speed_rpm: 300/' data/engines/seed_diesel_1p8.yaml > "$TMP/bad.yaml"
"$BIN" check "$TMP/bad.yaml" > "$TMP/o.txt" 2> "$TMP/e.txt"
rc=$?
[ $rc -eq 2 ] || fail "bad file: exit $rc, expected 2"
line=$(grep -n '^firing_speed_rpm:' "$TMP/bad.yaml" | cut -d: -f1)
grep -q "^$TMP/bad.yaml:$line:19: firing_speed_rpm: 350 rpm must be below the idle speed" "$TMP/e.txt" \
    || fail "bad file message: $(cat "$TMP/e.txt")"
sed 's/^  coulomb_nm: \[17.27\]/  coulomb_nm: [-17.27]/' data/engines/seed_diesel_1p8.yaml > "$TMP/bad2.yaml"
"$BIN" check "$TMP/bad2.yaml" 2> "$TMP/e.txt" > /dev/null
[ $? -eq 2 ] || fail "negative coefficient: exit not 2"
line=$(grep -n '^  coulomb_nm:' "$TMP/bad2.yaml" | cut -d: -f1)
grep -q "^$TMP/bad2.yaml:$line:16: closed_throttle.coulomb_nm\[0\]: " "$TMP/e.txt" \
    || fail "negative coefficient message: $(cat "$TMP/e.txt")"

num() { echo "$2" | sed -n "s/.*\"$1\":\([-0-9.eE+]*\).*/\1/p"; }

# 3. example 3.1: keys and the seed's figures (fires within 0.2-0.3 s, ~770 rpm at 1 s)
out=$("$BIN" example 3.1 --json) || fail "example 3.1 exit $?"
for k in fire_time_s speed_1s_rpm; do
    echo "$out" | grep -q "\"$k\":" || fail "3.1 key $k missing: $out"
done
awk -v t="$(num fire_time_s "$out")" 'BEGIN{exit !(t > 0.2 && t < 0.3)}' || fail "fire_time_s: $out"
awk -v w="$(num speed_1s_rpm "$out")" 'BEGIN{exit !(w > 754.6 && w < 785.4)}' || fail "speed_1s_rpm: $out"

# 4. example 3.2: keys, settles, steady error small with the Eq. 3.8 feed-forward
out=$("$BIN" example 3.2 --json) || fail "example 3.2 exit $?"
for k in settle_time_s steady_error_rpm steady_error_no_feedforward_rpm; do
    echo "$out" | grep -q "\"$k\":" || fail "3.2 key $k missing: $out"
done
awk -v t="$(num settle_time_s "$out")" 'BEGIN{exit !(t > 0.3 && t < 1.0)}' || fail "settle_time_s: $out"
awk -v e="$(num steady_error_rpm "$out")" 'BEGIN{exit !(e > -1 && e < 1)}' || fail "steady_error_rpm: $out"

# 5. --out: CSV with units in the header, 1001 rows after it
"$BIN" example 3.1 --out "$TMP/crank.csv" > /dev/null || fail "3.1 --out exit $?"
grep -v "^#" "$TMP/crank.csv" | head -1 | grep -q '^time_s,speed_rpm,mode,torque_gen_nm,torque_cct_nm,torque_access_nm$' \
    || fail "CSV header: $(grep -v "^#" "$TMP/crank.csv" | head -1)"
[ "$(grep -vc "^#" "$TMP/crank.csv")" -eq 1002 ] || fail "CSV rows: $(grep -vc "^#" "$TMP/crank.csv")"

# 6. an unwritable --out: non-zero exit, nothing left behind
"$BIN" example 3.1 --out "$TMP/nodir/x.csv" > /dev/null 2> "$TMP/e.txt"
[ $? -ne 0 ] || fail "unwritable --out succeeded"
[ ! -e "$TMP/nodir" ] || fail "output left behind"

[ $fails -eq 0 ] && echo "cli_engine: all passed"
exit $fails
