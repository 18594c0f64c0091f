#!/usr/bin/env bash
# cli_battery.sh HEVSIM - `hevsim example 3.5` (JSON keys, the ranges the
# seed's Figs. 3.23-3.24 show, CSV with units, failed --out leaves nothing),
# `hevsim battery` reports, `hevsim check` of the storage files, and a bad
# battery file rejected with file:line:col: key and exit 2.
set -u
BIN=${1:?usage: cli_battery.sh path/to/hevsim}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
num() { echo "$out" | sed -n "s/.*\"$1\":\([-0-9.eE+]*\).*/\1/p"; }
within() { awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN{exit !(v >= lo && v <= hi)}'; }

# 1. Example 3.5: keys and ranges (seed: ~130-160 V, ~45-80 % SOC; this
#    profile documents 127.5-161.2 V and 45-76 %, see docs/battery.md)
out=$("$BIN" example 3.5 --json) || fail "example 3.5 --json exit $?"
for k in v_terminal_min_v v_terminal_max_v soc_min soc_max; do
    echo "$out" | grep -q "\"$k\":" || fail "key $k missing in: $out"
done
within "$(num v_terminal_min_v)" 120 135 || fail "v_terminal_min_v $(num v_terminal_min_v)"
within "$(num v_terminal_max_v)" 155 165 || fail "v_terminal_max_v $(num v_terminal_max_v)"
within "$(num soc_min)" 0.40 0.50 || fail "soc_min $(num soc_min)"
within "$(num soc_max)" 0.70 0.80 || fail "soc_max $(num soc_max)"
within "$(num energy_audit_rel)" -1e-12 1e-12 || fail "energy audit $(num energy_audit_rel)"

# 2. CSV with units in the header, one row per second + the end point
"$BIN" example 3.5 --out "$TMP/ex35.csv" > /dev/null || fail "example 3.5 --out exit $?"
grep -v "^#" "$TMP/ex35.csv" | head -1 | grep -q '^time_s,current_a,v_terminal_v,v_oc_v,v_dyn_v,soc_pct,temp_c$' ||
    fail "CSV header: $(grep -v "^#" "$TMP/ex35.csv" | head -1)"
[ "$(grep -vc "^#" "$TMP/ex35.csv")" -eq 2502 ] || fail "CSV rows: $(grep -vc "^#" "$TMP/ex35.csv")"
"$BIN" example 3.5 --out "$TMP/nodir/x.csv" > /dev/null 2>&1
[ $? -ne 0 ] || fail "--out into a missing directory succeeded"
[ ! -e "$TMP/nodir" ] || fail "output left behind"

# 3. characterization reports
out=$("$BIN" battery data/batteries/seed_table33.yaml summary --json) || fail "battery summary exit $?"
for k in energy_wh p_charge_peak_kw p_discharge_peak_kw pe_ratio_per_h specific_energy_wh_kg \
         specific_power_w_kg round_trip_efficiency; do
    echo "$out" | grep -q "\"$k\":" || fail "key $k missing in: $out"
done
# nominal energy = 4.4 A*h x trapezoid of Table 3.3 V_oc over SOC = 619.04 Wh (hand sum)
within "$(num energy_wh)" 619.0 619.1 || fail "energy_wh $(num energy_wh)"
within "$(num round_trip_efficiency)" 0.9 1.0 || fail "round trip $(num round_trip_efficiency)"
out=$("$BIN" battery default peak-power --soc 0.3 --pulse-s 2 --json) || fail "peak-power exit $?"
echo "$out" | grep -q '"p_discharge_peak_kw":' || fail "peak-power: $out"
"$BIN" battery default round-trip --c-rate 2 --soc-lo 0.3 --soc-hi 0.7 > /dev/null || fail "round-trip exit"
"$BIN" battery default --soc 1.5 > /dev/null 2>&1
[ $? -eq 2 ] || fail "--soc 1.5 accepted"

# 4. check, and a bad file: exit 2, file:line:col: key
"$BIN" check data/batteries/seed_table33.yaml data/ultracaps/maxwell_bcap3000.yaml > /dev/null ||
    fail "check of the storage files"
printf 'kind: battery\nn_series: 2\nn_parallel: 1\ncapacity_ah: 4\ntables:\n  soc_pct: [0, 100]\n  temp_c: [25]\n  v_oc_v: [3.0, 0]\n' > "$TMP/bad.yaml"
"$BIN" battery "$TMP/bad.yaml" > "$TMP/o.txt" 2> "$TMP/e.txt"
[ $? -eq 2 ] || fail "bad file: exit not 2"
grep -q "^$TMP/bad.yaml:8:17: tables.v_oc_v\[1\]: 0 must be > 0" "$TMP/e.txt" || fail "bad file message: $(cat "$TMP/e.txt")"
"$BIN" check "$TMP/bad.yaml" > /dev/null 2>&1
[ $? -eq 2 ] || fail "check bad file: exit not 2"

[ $fails -eq 0 ] && echo "cli_battery: all passed"
exit $fails
