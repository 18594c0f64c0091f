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
[ "$(wc -l < "$TMP/s.csv")" -eq 9 ] || fail "CSV: header + 8 rows expected"
head -1 "$TMP/s.csv" | grep -q '^cycle,ems,body.mass_kg,driveline.ratio,distance_km,fuel_l_per_100km,' ||
  fail "CSV header: $(head -1 "$TMP/s.csv")"
# the heavier car burns more on the same cycle and ratio (physics, not echo)
python3 - "$TMP/s.csv" <<'PY' || fail "heavier car did not use more fuel"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for cyc in ("udds", "hwfet"):
    for ratio in ("3.5", "4"):
        f = {r["body.mass_kg"]: float(r["fuel_l_per_100km"]) for r in rows
             if r["cycle"] == cyc and r["driveline.ratio"] == ratio}
        assert f["1700"] > f["1300"], (cyc, ratio, f)
PY

json=$("$BIN" sweep power-split --ems rule,ecms --set ems.soc_target=0.55,0.6 --json) || fail "json exit"
python3 -c '
import json, sys
a = json.loads(sys.argv[1])
assert len(a) == 4, len(a)
assert {r["ems"] for r in a} == {"rule", "ecms"}
assert all("set" in r and "ems.soc_target" in r["set"] for r in a)
assert all(r["audit_residual_rel"] < 1e-6 for r in a)
' "$json" || fail "json structure"

err=$("$BIN" sweep seed-series --set body.mass_kg=1500,heavy --out "$TMP/bad.csv" 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "bad value: exit $rc"
echo "$err" | grep -q -- "--set body.mass_kg=heavy: body.mass_kg: 'heavy' is not a number" || fail "message: $err"
[ ! -e "$TMP/bad.csv" ] || fail "CSV left behind"
ls "$TMP" | grep -q tmp && fail "temporary file left behind"

err=$("$BIN" sweep seed-series --set engine.max_speed_rpm=4000 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "file component: exit $rc"
echo "$err" | grep -q "cannot be changed key by key" || fail "message: $err"
err=$("$BIN" sweep seed-series --set nokey 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "usage: exit $rc"
err=$("$BIN" sweep seed-series --ems nosuch 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] || fail "unknown ems: exit $rc"
echo "cli_sweep: ok"
