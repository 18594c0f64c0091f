#!/usr/bin/env bash
# cli_cycle.sh - `hevsim cycle`: JSON keys and values against PROVENANCE.md,
# exit 2 with a located message for a bad file and no output file left
# behind, the not-found message, the EPA text format, --dt resampling.
set -u
BIN=${1:?usage: cli_cycle.sh path/to/hevsim}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# 1. udds --json: every key present, values as in ../shared/cycles/PROVENANCE.md
out=$("$BIN" cycle udds --json) || fail "cycle udds --json exit $?"
for k in name path points duration_s distance_km distance_mi max_speed_kmh max_speed_mph \
         avg_speed_kmh idle_fraction max_accel_mps2 max_decel_mps2; do
    echo "$out" | grep -q "\"$k\":" || fail "key $k missing in: $out"
done
echo "$out" | grep -q '"name":"udds"' || fail "name: $out"
echo "$out" | grep -q '"points":1370[,}]' || fail "points: $out"
echo "$out" | grep -q '"duration_s":1369[,}]' || fail "duration: $out"
num() { echo "$out" | sed -n "s/.*\"$1\":\([-0-9.eE+]*\).*/\1/p"; }
awk -v d="$(num distance_km)" 'BEGIN{exit !(d > 11.99015 && d < 11.99025)}' || fail "distance_km $(num distance_km) != 11.9902"
awk -v d="$(num max_speed_mph)" 'BEGIN{exit !(d > 56.695 && d < 56.705)}' || fail "max_speed_mph $(num max_speed_mph) != 56.70"
awk -v d="$(num idle_fraction)" 'BEGIN{exit !(d > 0.1885 && d < 0.1895)}' || fail "idle_fraction $(num idle_fraction) != 0.189"

# 2. a bad file: exit 2, file:line:col message, and no --out file (nor temp) left
printf 'time_s,speed_mps\n0,0\n1,2\n2,-3\n' > "$TMP/bad.csv"
"$BIN" cycle "$TMP/bad.csv" --out "$TMP/out.csv" > "$TMP/o.txt" 2> "$TMP/e.txt"
rc=$?
[ $rc -eq 2 ] || fail "bad file: exit $rc, expected 2"
grep -q "^$TMP/bad.csv:4:3: speed: negative speed -3" "$TMP/e.txt" || fail "bad file message: $(cat "$TMP/e.txt")"
[ ! -e "$TMP/out.csv" ] || fail "output file left behind"
ls "$TMP" | grep -q 'out.csv.tmp' && fail "temporary output left behind"
[ ! -s "$TMP/o.txt" ] || fail "stdout not empty on error: $(cat "$TMP/o.txt")"

printf 'time_s,speed_mps\n0,0\n1,x\n' > "$TMP/bad2.csv"
"$BIN" cycle "$TMP/bad2.csv" --json > /dev/null 2> "$TMP/e.txt"
[ $? -eq 2 ] || fail "non-numeric: exit not 2"
grep -q "^$TMP/bad2.csv:3:3: " "$TMP/e.txt" || fail "non-numeric message: $(cat "$TMP/e.txt")"

# 3. unknown name: exit 2, places looked and the EPA address
HEVSIM_CYCLE_PATH="$TMP/nowhere" "$BIN" cycle no_such_cycle 2> "$TMP/e.txt"
rc=$?
[ $rc -eq 2 ] || fail "not found: exit $rc"
grep -q "$TMP/nowhere" "$TMP/e.txt" || fail "not found: search dir missing: $(cat "$TMP/e.txt")"
grep -q "shared/cycles" "$TMP/e.txt" || fail "not found: shared dir missing"
grep -q "https://www.epa.gov/vehicle-and-fuel-emissions-testing/dynamometer-drive-schedules" "$TMP/e.txt" \
    || fail "not found: EPA address missing"

# 4. EPA text format by name through HEVSIM_CYCLE_PATH, CRLF; --dt and --out
printf 'EPA Test Schedule\r\nTest Time, secs\tTarget Speed, mph\r\n0\t0.0\r\n1\t10.0\r\n2\t10.0\r\n3\t0.0\r\n' > "$TMP/mytrace.txt"
out=$(HEVSIM_CYCLE_PATH="$TMP" "$BIN" cycle mytrace --json --dt 0.5 --out "$TMP/r.csv") || fail "EPA text: exit $?"
echo "$out" | grep -q '"points":7[,}]' || fail "EPA text resampled points: $out"
# distance = 10 mph * 0.44704 * 2 s = 8.9408 m
awk -v d="$(num distance_km)" 'BEGIN{exit !(d > 0.0089407 && d < 0.0089409)}' || fail "EPA distance $(num distance_km)"
[ -f "$TMP/r.csv" ] || fail "--out not written"
grep -v "^#" "$TMP/r.csv" | head -1 | grep -q '^time_s,speed_mps,grade_rad$' || fail "--out header"
[ "$(grep -vc "^#" "$TMP/r.csv")" -eq 8 ] || fail "--out rows"

# 5. usage errors
"$BIN" cycle udds --dt -1 2> /dev/null; [ $? -eq 2 ] || fail "--dt -1 not rejected"
"$BIN" cycle 2> /dev/null; [ $? -eq 2 ] || fail "no argument not rejected"

[ $fails -eq 0 ] && echo "cli_cycle: all checks passed"
exit $fails
