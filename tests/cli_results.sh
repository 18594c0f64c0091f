#!/usr/bin/env bash
# cli_results.sh - what hevsim writes: every documented --json output parses
# (python3 -m json.tool); null in JSON and empty in CSV for what a vehicle
# lacks; every CSV opens with the # hevsim/vehicle/cycle/mode/ems/dt lines and
# `hevsim plot` reads it; the CLI's SOC-corrected figure is the balance's;
# YAML written with the emitter reads back (a record named we"ird.csv, a
# sized pack a vehicle then uses); warnings for values outside a vehicle's
# own limits, with the exit status unchanged.
set -u
BIN=${1:?usage: cli_results.sh path/to/hevsim}
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
TMP=$(mktemp -d "${TMPDIR:-/tmp}/cli_results.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
jq_() { python3 -c "import json,sys; d=json.load(sys.stdin); print(json.dumps(eval(sys.argv[1], {'d': d})))" "$1"; }

# 1. every --json output parses (docs/cli.md lists them)
"$BIN" hppc generate --dt 1 --out "$TMP/rec.csv" > /dev/null || fail "hppc generate"
while IFS= read -r line; do
    [ -z "$line" ] && continue
    eval "set -- $line"
    "$BIN" "$@" > "$TMP/o.json" 2> "$TMP/e" || fail "$line: exit $?: $(head -2 "$TMP/e")"
    # one JSON document, or JSON Lines (sweep --json: one object per run)
    python3 -c 'import json,sys
t = open(sys.argv[1]).read()
try:
    json.loads(t)
except ValueError:
    [json.loads(l) for l in t.splitlines() if l.strip()]' "$TMP/o.json" 2> /dev/null ||
        fail "$line: not JSON: $(head -c 200 "$TMP/o.json")"
done <<LIST
run power-split --cycle udds --json
run bev --cycle us06 --forward --json
run conventional --json
balance power-split --json
sweep bev --set body.mass_kg=1500,1600 --json
list --json
bench bev --runs 1 --json
perf power-split --json
example list --json
example 3.1 --json
example 3.2 --json
example 3.3 --json
example 3.4 --json
example 3.5 --json
example ecvt --json
example all --json
battery default --json
battery default peak-power --json
battery default round-trip --json
cycle udds --json
hppc generate --dt 1 --out $TMP/rec2.csv --json
hppc identify $TMP/rec.csv --json
chemistry --json
chemistry nmc --json
chemistry nmc --energy-kwh 1.3 --power-kw 30 --voltage 200 --json
check --json data/vehicles/bev.yaml
LIST
# check --json reports a failure in JSON too (and exits 2)
printf 'kind: battery\nname: x\n' > "$TMP/bad.yaml"
"$BIN" check --json "$TMP/bad.yaml" > "$TMP/o.json" 2> /dev/null; rc=$?
[ $rc -eq 2 ] || fail "check --json of a bad file: exit $rc"
[ "$(jq_ 'd["files"][0]["ok"]' < "$TMP/o.json")" = false ] || fail "check --json: bad file not reported"

# 2. null for what a vehicle lacks, numbers for what it has
"$BIN" run conventional --json > "$TMP/c.json"
for k in soc_initial soc_final elec_wh_per_km store_temp_final_c store_current_max_a; do
    [ "$(jq_ "d['$k']" < "$TMP/c.json")" = null ] || fail "conventional: $k is not null"
done
[ "$(jq_ "d['fuel_l'] > 0" < "$TMP/c.json")" = true ] || fail "conventional: no fuel"
"$BIN" run bev --json > "$TMP/b.json"
for k in fuel_l fuel_l_per_100km mpg_us co2_g_per_km engine_temp_final_c engine_on_s \
         fuel_l_per_100km_soc_corrected cold_start; do
    [ "$(jq_ "d['$k']" < "$TMP/b.json")" = null ] || fail "bev: $k is not null"
done
[ "$(jq_ "d['elec_wh_per_km'] > 0" < "$TMP/b.json")" = true ] || fail "bev: no electric energy"
# the same in CSV: empty fields
"$BIN" run conventional --out "$TMP/c.csv" > /dev/null
"$BIN" run bev --out "$TMP/b.csv" > /dev/null
col_values() { # file column -> the distinct values of that column
    grep -v '^#' "$1" | awk -F, -v c="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == c) k = i; next }
        { print $k }' | sort -u | head -3 | tr '\n' '|'
}
[ "$(col_values "$TMP/c.csv" soc)" = "|" ] || fail "conventional CSV soc: $(col_values "$TMP/c.csv" soc)"
[ "$(col_values "$TMP/c.csv" store_temp_c)" = "|" ] || fail "conventional CSV store_temp_c not empty"
[ "$(col_values "$TMP/b.csv" fuel_cum_l)" = "|" ] || fail "bev CSV fuel_cum_l not empty"
[ "$(col_values "$TMP/b.csv" engine_temp_c)" = "|" ] || fail "bev CSV engine_temp_c not empty"
[ "$(col_values "$TMP/b.csv" soc)" != "|" ] || fail "bev CSV soc is empty"
# and in a sweep's rows (a conventional car once printed -0.0000 Wh/km and SOC 0)
"$BIN" sweep conventional --set body.mass_kg=1400 --out "$TMP/sc.csv" > /dev/null
"$BIN" sweep bev --set body.mass_kg=1500 --out "$TMP/sb.csv" > /dev/null
for k in elec_wh_per_km soc_initial soc_final; do
    [ "$(col_values "$TMP/sc.csv" $k)" = "|" ] || fail "conventional sweep $k: $(col_values "$TMP/sc.csv" $k)"
done
for k in fuel_l_per_100km fuel_l_per_100km_soc_corrected mpg_us co2_g_per_km mpgge engine_starts \
         engine_start_fuel_g; do
    [ "$(col_values "$TMP/sb.csv" $k)" = "|" ] || fail "bev sweep $k: $(col_values "$TMP/sb.csv" $k)"
done
[ "$(col_values "$TMP/sc.csv" fuel_l_per_100km)" != "|" ] || fail "conventional sweep: no fuel"
[ "$(col_values "$TMP/sb.csv" elec_wh_per_km)" != "|" ] || fail "bev sweep: no Wh/km"

# 3. every CSV opens with the comment lines; plot reads hevsim's own CSVs
"$BIN" run power-split --cycle us06 --forward --out "$TMP/r.csv" > /dev/null
"$BIN" sweep bev --set body.mass_kg=1500,1600 --out "$TMP/s.csv" > /dev/null
"$BIN" cycle udds --dt 2 --out "$TMP/u.csv" > /dev/null
"$BIN" example 3.5 --out "$TMP/e35.csv" > /dev/null
"$BIN" example 3.1 --out "$TMP/e31.csv" > /dev/null
"$BIN" example 3.4 --out "$TMP/e34.csv" > /dev/null
"$BIN" example ecvt --out "$TMP/ecvt.csv" > /dev/null
for f in r s u e35 e31 e34 ecvt rec c b; do
    head -6 "$TMP/$f.csv" | sed 's/:.*//' | tr '\n' ' ' > "$TMP/h"
    grep -q "^# hevsim [0-9][^ ]* # vehicle # cycle # mode # ems # dt $" "$TMP/h" ||
        fail "$f.csv: comment lines: $(head -6 "$TMP/$f.csv" | tr '\n' '|')"
done
grep -q '^# vehicle: power-split$' "$TMP/r.csv" && grep -q '^# cycle: us06$' "$TMP/r.csv" &&
    grep -q '^# mode: forward$' "$TMP/r.csv" && grep -q '^# ems: rule$' "$TMP/r.csv" &&
    grep -q '^# dt: 0.1 s$' "$TMP/r.csv" || fail "run CSV: comment values: $(head -6 "$TMP/r.csv" | tr '\n' '|')"
grep -q '^# dt: 2 s$' "$TMP/u.csv" || fail "cycle CSV: no dt line"
for f in r u e35 c b; do
    "$BIN" plot "$TMP/$f.csv" --out "$TMP/$f.svg" 2> "$TMP/e" && [ -s "$TMP/$f.svg" ] ||
        fail "plot $f.csv: $(head -2 "$TMP/e")"
done
"$BIN" hppc identify "$TMP/rec.csv" > /dev/null || fail "hppc identify does not read a record with comment lines"

# 4. one SOC-corrected figure: run's is the balance's
for v in power-split seed-parallel seed-series; do
    a=$("$BIN" run $v --json | jq_ "[d['fuel_l_per_100km_soc_corrected'], d['soc_correction']]")
    b=$("$BIN" balance $v --json | jq_ "[d['fuel_l_per_100km_soc_corrected'], d['soc_correction']]")
    [ "$a" = "$b" ] || fail "$v: run reports $a, balance $b"
done

# 5. YAML written with the emitter: a record named we"ird.csv
cp "$TMP/rec.csv" "$TMP/we\"ird.csv"
"$BIN" hppc identify "$TMP/we\"ird.csv" --series 40 --out "$TMP/id.yaml" > /dev/null || fail "identify we\"ird.csv"
"$BIN" check "$TMP/id.yaml" > /dev/null 2> "$TMP/e" || fail "check of identify's file: $(cat "$TMP/e")"
grep -q 'we\\"ird.csv' "$TMP/id.yaml" || fail "the source note does not name the record"
# a sized pack as a battery file: checked, and a vehicle runs with it
"$BIN" chemistry nmc --energy-kwh 1.3 --power-kw 30 --voltage 200 --out "$TMP/pack.yaml" --json > "$TMP/z.json" ||
    fail "chemistry --out"
"$BIN" check "$TMP/pack.yaml" > /dev/null 2> "$TMP/e" || fail "check pack.yaml: $(cat "$TMP/e")"
ns=$(jq_ "d['n_series']" < "$TMP/z.json")
"$BIN" battery "$TMP/pack.yaml" --json > "$TMP/p.json" || fail "battery pack.yaml"
[ "$(jq_ "abs(d['capacity_ah'] - $(jq_ "d['cell_capacity_ah']" < "$TMP/z.json")) < 1e-9" < "$TMP/p.json")" = true ] ||
    fail "pack.yaml: capacity differs from the sizing"
"$BIN" sweep power-split --set store="$TMP/pack.yaml" --set store_cells.n_series="$ns" \
    --set store_cells.n_parallel=1 --json > "$TMP/v.json" 2> "$TMP/e" || fail "vehicle with pack.yaml: $(cat "$TMP/e")"
vmax=$(head -1 "$TMP/v.json" | jq_ "d['store_voltage_max_v']") # JSON Lines: the first run
vcell=$(grep -A3 '^limits:' "$TMP/pack.yaml" | sed -n 's/.*v_cell_max_v: //p')
awk -v v="$vmax" -v n="$ns" -v c="$vcell" 'BEGIN { exit !(v > 0 && v <= n * c) }' ||
    fail "store voltage $vmax V above $ns x $vcell V"
"$BIN" chemistry nmc --out "$TMP/x.yaml" > /dev/null 2>&1 && fail "chemistry --out without sizing accepted"
[ -e "$TMP/x.yaml" ] && fail "chemistry --out without sizing left a file"

# 6. warnings outside a vehicle's own limits: stderr, exit unchanged
"$BIN" run power-split --soc 0.1 --json > "$TMP/o.json" 2> "$TMP/e"; rc=$?
[ $rc -eq 0 ] || fail "--soc 0.1: exit $rc"
grep -q "warning: --soc 0.1 is outside power-split's SOC window 0.40-0.80" "$TMP/e" || fail "--soc 0.1: $(cat "$TMP/e")"
python3 -m json.tool "$TMP/o.json" > /dev/null || fail "--soc 0.1: stdout is not JSON"
"$BIN" run power-split --soc 0.6 > /dev/null 2> "$TMP/e"; [ -s "$TMP/e" ] && fail "--soc 0.6 warned: $(cat "$TMP/e")"
"$BIN" run bev --dt 2 > /dev/null 2> "$TMP/e" || fail "--dt 2: exit $?"
grep -q "warning: --dt 2 s is longer than the cycle's own samples (1 s)" "$TMP/e" || fail "--dt 2: $(cat "$TMP/e")"
"$BIN" run conventional --soc 0.5 > /dev/null 2> "$TMP/e"; grep -q "has no store" "$TMP/e" || fail "conventional --soc: no warning"
"$BIN" run bev --cold > /dev/null 2> "$TMP/e"; grep -q "has no engine" "$TMP/e" || fail "bev --cold: no warning"

[ $fails -eq 0 ] && echo "cli_results: all checks passed"
exit $fails
