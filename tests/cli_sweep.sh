#!/usr/bin/env bash
# hevsim sweep: one row per combination (table, CSV, JSON), located errors,
# exit 2 and no CSV left behind on bad input.
set -u
BIN="$1"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

out=$("$BIN" sweep seed-series --cycle udds,hwfet --set body.mass_kg=1300,1700 \
      --set driveline.ratio=3.5,4 --out "$TMP/s.csv") || fail "sweep exit $?"
rows=$(echo "$out" | grep -cE '^(udds|hwfet) ')
[ "$rows" -eq 8 ] || fail "expected 8 table rows (2 cycles x 2 x 2), got $rows"
[ "$(grep -vc "^#" "$TMP/s.csv")" -eq 9 ] || fail "CSV: header + 8 rows expected"
grep -v "^#" "$TMP/s.csv" | head -1 | grep -q '^variant,cycle,ems,body.mass_kg,driveline.ratio,mass_kg,distance_km,fuel_l_per_100km,' ||
  fail "CSV header: $(grep -v "^#" "$TMP/s.csv" | head -1)"
# the heavier car burns more on the same cycle and ratio (physics, not echo)
awk -F, '/^#/ { next } { R++ } R > 1 { f[$2 "," $5 "," $4] = $8 }
  END { n = 0
        for (k in f) { split(k, p, ","); if (p[3] == "1300") {
            h = p[1] "," p[2] ",1700"; n++
            if (!(f[h] + 0 > f[k] + 0)) { print "not more fuel: " k " " f[k] " vs " f[h]; exit 1 } } }
        if (n != 4) { print "expected 4 pairs, got " n; exit 1 } }' "$TMP/s.csv" ||
  fail "heavier car did not use more fuel"

json=$("$BIN" sweep power-split --ems rule,ecms --set ems.soc_target=0.55,0.6 --json) || fail "json exit"
[ "$(echo "$json" | grep -o '"ems":"rule"' | wc -l)" -eq 2 ] || fail "json: 2 rule rows expected"
[ "$(echo "$json" | grep -o '"ems":"ecms"' | wc -l)" -eq 2 ] || fail "json: 2 ecms rows expected"
[ "$(echo "$json" | grep -o '"set":{"ems.soc_target":"0.5*[0-9]*"}' | wc -l)" -eq 4 ] ||
  fail "json: a set object per row expected"
[ "$(echo "$json" | grep -c '^{"variant":[0-3],.*}$')" -eq 4 ] || fail "json: 4 JSON Lines objects expected"

err=$("$BIN" sweep seed-series --set body.mass_kg=1500,heavy --out "$TMP/bad.csv" 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "bad value: exit $rc"
echo "$err" | grep -q -- "--set body.mass_kg=heavy: body.mass_kg: 'heavy' is not a number" || fail "message: $err"
[ ! -e "$TMP/bad.csv" ] || fail "CSV left behind"
ls "$TMP" | grep -q tmp && fail "temporary file left behind"

# a key of a component the vehicle names by file: reaches that file
"$BIN" sweep seed-series --set engine.max_speed_rpm=4000 >/dev/null || fail "file component: exit $?"
err=$("$BIN" sweep seed-series --set engine.max_speed_rpm=fast 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "file component bad value: exit $rc"
echo "$err" | grep -q -- "--set engine.max_speed_rpm=fast: max_speed_rpm: 'fast' is not a number" || fail "message: $err"
err=$("$BIN" sweep seed-series --set nokey 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "usage: exit $rc"
err=$("$BIN" sweep seed-series --ems nosuch 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "unknown ems: exit $rc"
echo "cli_sweep: ok"
