#!/usr/bin/env bash
# cli_hppc.sh - `hevsim hppc generate|identify` and `hevsim chemistry`:
# exit codes, located errors with no output left behind, the identified
# table of the Table 3.3 pack against the seed's numbers (typed in here),
# sizing by hand.
set -u
BIN=${1:?usage: cli_hppc.sh path/to/hevsim}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
num() { echo "$2" | sed -n "s/.*\"$1\":\([-0-9.eE+]*\).*/\1/p" | head -1; }
near() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN{d=a-b; if(d<0)d=-d; exit !(d <= r*(b<0?-b:b))}'; }

# 1. generate the Fig. 3.20 test on the Table 3.3 pack (30-min OCV rests,
#    still > 28 tau), identify it, write and check the battery file.
out=$("$BIN" hppc generate --long-rest-s 1800 --out "$TMP/rec.csv" --json) || fail "generate exit $?"
[ -s "$TMP/rec.csv" ] || fail "no record written"
grep -v "^#" "$TMP/rec.csv" | head -1 | grep -qx 'time_s,current_a,voltage_v' || fail "header: $(grep -v "^#" "$TMP/rec.csv" | head -1)"
near "$(num levels "$out")" 11 0 || fail "levels: $out"
near "$(num pulse_current_a "$out")" 22 1e-12 || fail "pulse current (5C of 4.4 A*h): $out"
id=$("$BIN" hppc identify "$TMP/rec.csv" --capacity-ah 4.4 --series 40 --out "$TMP/id.yaml" --json) \
    || fail "identify exit $?"
"$BIN" check "$TMP/id.yaml" | grep -q ': ok$' || fail "identified file does not check"
# Table 3.3 at 50 % SOC (the 6th point): V_oc 144.04, R_ohm 0.0836/0.0868,
# R_dyn 0.3276/0.2436, C_dyn 125.7/114.7 - within 2 %.
p50=$(echo "$id" | sed 's/},{/}\n{/g' | sed -n 6p)
for kv in v_oc_v:144.04 r_ohm_chg_ohm:0.0836 r_ohm_dis_ohm:0.0868 r_dyn_chg_ohm:0.3276 \
          r_dyn_dis_ohm:0.2436 c_dyn_chg_f:125.7 c_dyn_dis_f:114.7; do
    k=${kv%%:*}; v=${kv#*:}
    near "$(num "$k" "$p50")" "$v" 0.02 || fail "$k at 50 %: $(num "$k" "$p50") vs Table 3.3 $v"
done
near "$(num soc_pct "$p50")" 50 1e-9 || fail "6th point not at 50 %: $p50"

# 2. a bad CSV: exit 2, file:line:col: column message, no output left behind
printf 'time_s,current_a,voltage_v\n0,0,162\n1,-22,abc\n' > "$TMP/bad.csv"
"$BIN" hppc identify "$TMP/bad.csv" --out "$TMP/bad.yaml" > "$TMP/o.txt" 2> "$TMP/e.txt"
rc=$?
[ $rc -eq 2 ] || fail "bad csv: exit $rc, expected 2"
grep -q "^$TMP/bad.csv:3:7: voltage_v: 'abc' is not a finite number" "$TMP/e.txt" \
    || fail "bad csv message: $(cat "$TMP/e.txt")"
[ ! -e "$TMP/bad.yaml" ] || fail "output left behind"
ls "$TMP" | grep -q 'tmp\.' && fail "temporary output left behind"

# 3. a record without pulses cannot give a table: exit 2, nothing written
printf 'time_s,current_a,voltage_v\n0,0,162\n1,0,162\n2,0,162\n' > "$TMP/rest.csv"
"$BIN" hppc identify "$TMP/rest.csv" --out "$TMP/rest.yaml" > /dev/null 2> "$TMP/e.txt"
[ $? -eq 2 ] || fail "rest-only record: exit not 2"
[ ! -e "$TMP/rest.yaml" ] || fail "rest-only record: output written"

# 4. generate with a bad pack file: exit 2, no record
printf 'kind: battery\nn_series: 0\n' > "$TMP/badpack.yaml"
"$BIN" hppc generate --pack "$TMP/badpack.yaml" --out "$TMP/x.csv" > /dev/null 2>&1
[ $? -eq 2 ] || fail "bad pack: exit not 2"
[ ! -e "$TMP/x.csv" ] || fail "bad pack: record written"

# 5. chemistry: list, sizing by hand (NMC 50 Wh/kg, 1000 W/kg, 3.75 V:
#    1.5 kWh -> 30 kg, 40 kW -> 40 kg: power binds, 54 cells for 200 V)
"$BIN" chemistry | grep -q '^lfp ' || fail "chemistry list lacks lfp"
s=$("$BIN" chemistry nmc --energy-kwh 1.5 --power-kw 40 --voltage 200 --json) || fail "sizing exit $?"
echo "$s" | grep -q '"binding":"power"' || fail "binding: $s"
near "$(num mass_kg "$s")" 40 1e-9 || fail "mass: $s"
near "$(num n_series "$s")" 54 0 || fail "n_series: $s"
"$BIN" chemistry nosuch > /dev/null 2>&1
[ $? -eq 2 ] || fail "unknown chemistry: exit not 2"

[ $fails -eq 0 ] && echo "cli_hppc: all passed"
exit $fails
