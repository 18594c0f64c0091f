#!/usr/bin/env bash
# cli_plot_kinds.sh - the figures of `hevsim plot` besides the time series:
# --map engine|mg1|mg2|motor (operating points on the engine's BSFC map and
# the machines' efficiency maps), --modes (mode and gear timeline), --audit
# (the energy audit's bars from run --json), --scatter; PNG, SVG and PDF by
# the name's ending. Each figure is checked for its file type (magic bytes)
# and for numbers it must agree with the run's own report (the time the
# engine ran, the time in each mode, the audit's balance), and each error
# (bad map, machine the vehicle lacks, missing column, bad JSON, options of
# another figure) for its exit status 2, a message naming it and no file.
set -u
BIN=${1:?usage: cli_plot_kinds.sh path/to/hevsim}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
enc() { # PLplot's svg driver writes each character of a text as &#xNN;
    local s=$1 out="" h i
    for ((i = 0; i < ${#s}; i++)); do
        printf -v h '%x' "'${s:i:1}"
        out+="&#x$h;"
    done
    printf '%s' "$out"
}
has_text() { grep -qF "$(enc "$2")" "$1"; }
magic() { head -c "$2" "$1" | od -An -tx1 | tr -d ' \n'; }
is_png() { [ -s "$1" ] && [ "$(magic "$1" 8)" = "89504e470d0a1a0a" ]; }
is_pdf() { [ -s "$1" ] && [ "$(magic "$1" 5)" = "255044462d" ]; } # %PDF-
is_svg() { [ -s "$1" ] && head -c 200 "$1" | grep -q '<?xml' && grep -q '<svg' "$1"; }
json() { python3 -c "import json,sys; d=json.load(open('$1')); print($2)"; }
expect_fail() { # file-prefix message args...: exit 2, message, nothing left
    local pre=$1 msg=$2
    shift 2
    "$BIN" plot "$@" > /dev/null 2> "$TMP/e.txt"
    local rc=$?
    [ $rc -eq 2 ] || fail "plot $*: exit $rc, expected 2"
    grep -qF -- "$msg" "$TMP/e.txt" || fail "plot $*: message '$(cat "$TMP/e.txt")', expected '$msg'"
    ls "$TMP" | grep -q "^$pre" && fail "plot $*: left $(ls "$TMP" | grep "^$pre")"
}

"$BIN" run power-split --cycle udds --out "$TMP/ps.csv" > /dev/null || fail "run power-split"
"$BIN" run power-split --cycle udds --json > "$TMP/ps.json" || fail "run --json"
"$BIN" run bev --cycle udds --out "$TMP/bev.csv" > /dev/null || fail "run bev"
"$BIN" run conventional --cycle hwfet --out "$TMP/cv.csv" > /dev/null || fail "run conventional"

# 1. engine map: PNG, SVG, PDF; the time the engine ran is the run's
for ext in png svg pdf; do
    "$BIN" plot "$TMP/ps.csv" --map engine --out "$TMP/me.$ext" 2> "$TMP/e.txt" ||
        fail "--map engine .$ext exit $?: $(cat "$TMP/e.txt")"
done
is_png "$TMP/me.png" || fail "me.png is not a PNG"
is_pdf "$TMP/me.pdf" || fail "me.pdf is not a PDF"
is_svg "$TMP/me.svg" || fail "me.svg is not an SVG"
on=$(json "$TMP/ps.json" "'%.0f' % d['engine_on_s']")
dur=$(json "$TMP/ps.json" "'%.0f' % d['duration_s']")
has_text "$TMP/me.svg" "running on $on s of $dur s" || fail "engine map: not 'running on $on s of $dur s'"
for t in "BSFC (g/kWh)" "thick: maximum torque" "brake torque (N·m)" "engine speed (rpm)" \
         "power-split on udds: engine operating points"; do
    has_text "$TMP/me.svg" "$t" || fail "engine map: no '$t'"
done
# the best BSFC shown is above the thermodynamic floor: 3600 kJ/kWh over the
# fuel's lower heating value (gasoline ~43 MJ/kg) is 84 g/kWh at 100 % efficiency
best=$(grep -o '&#x73;&#x74;&#x61;&#x72;&#x3a;[^<]*' "$TMP/me.svg" | sed 's/&#x\([0-9a-f]*\);/\\x\1/g' |
       xargs -0 printf '%b' | grep -o 'BSFC [0-9]*' | awk '{print $2}')
[ -n "$best" ] && [ "$best" -gt 84 ] && [ "$best" -lt 400 ] || fail "best BSFC '$best' g/kWh not in (84, 400)"

# 2. machine maps: MG1 and MG2 of the power split, the BEV's motor
"$BIN" plot "$TMP/ps.csv" --map mg1 --out "$TMP/g.svg" || fail "--map mg1 exit $?"
has_text "$TMP/g.svg" "generator (MG1)" || fail "mg1 map: no 'generator (MG1)'"
has_text "$TMP/g.svg" "efficiency (%)" || fail "mg1 map: no efficiency key"
"$BIN" plot "$TMP/ps.csv" --map mg2 --out "$TMP/m2.png" || fail "--map mg2 exit $?"
is_png "$TMP/m2.png" || fail "m2.png"
"$BIN" plot "$TMP/bev.csv" --map motor --out "$TMP/bm.svg" || fail "bev --map motor exit $?"
has_text "$TMP/bm.svg" "motor (MG2)" || fail "bev motor map"
# --vehicle names the maps' vehicle when the CSV's is not a shipped name
sed 's/^# vehicle: .*/# vehicle: my-own-car/' "$TMP/ps.csv" > "$TMP/own.csv"
expect_fail own.svg "give its file with --vehicle FILE" "$TMP/own.csv" --map engine --out "$TMP/own.svg"
"$BIN" plot "$TMP/own.csv" --map engine --vehicle power-split --out "$TMP/own.svg" ||
    fail "--vehicle power-split exit $?"

# 3. map errors: exit 2 naming the map, the machine, the column
expect_fail x.svg "--map 'turbine': give engine, mg1" "$TMP/ps.csv" --map turbine --out "$TMP/x.svg"
expect_fail x.svg "vehicle 'bev' has no engine" "$TMP/bev.csv" --map engine --out "$TMP/x.svg"
expect_fail x.svg "vehicle 'conventional' has no traction motor" "$TMP/cv.csv" --map motor --out "$TMP/x.svg"
cut -d, -f1-6 "$TMP/ps.csv" > "$TMP/cut.csv"
expect_fail x.svg "no column 'engine_torque_nm'" "$TMP/cut.csv" --map engine --out "$TMP/x.svg"
expect_fail x.svg "--x, --y and --scatter draw time series" "$TMP/ps.csv" --map engine --y soc --out "$TMP/x.svg"
expect_fail x.svg "give one of --map, --modes and --audit" "$TMP/ps.csv" --map engine --modes --out "$TMP/x.svg"
expect_fail x.svg "--vehicle names the vehicle of --map" "$TMP/ps.csv" --vehicle bev --out "$TMP/x.svg"

# 4. modes: every mode's time is the run's time_in_mode_s
"$BIN" plot "$TMP/ps.csv" --modes --out "$TMP/mo.svg" || fail "--modes exit $?"
for m in standstill electric engine assist charge regen; do
    s=$(json "$TMP/ps.json" "'%.0f' % d['time_in_mode_s']['$m']")
    has_text "$TMP/mo.svg" "$m $s s" || fail "modes: no '$m $s s'"
done
"$BIN" plot "$TMP/cv.csv" --modes --out "$TMP/mc.pdf" || fail "conventional --modes exit $?"
is_pdf "$TMP/mc.pdf" || fail "mc.pdf"
"$BIN" plot "$TMP/cv.csv" --modes --out "$TMP/mc.svg" || fail "conventional --modes svg"
has_text "$TMP/mc.svg" "gear" || fail "conventional modes: no gear panel"
printf 'time_s,speed_mps\n0,0\n1,1\n' > "$TMP/nomode.csv"
expect_fail x.svg "--modes: no column 'mode'" "$TMP/nomode.csv" --modes --out "$TMP/x.svg"

# 5. audit: the balance of the JSON's audit, in MJ
"$BIN" plot "$TMP/ps.json" --audit --out "$TMP/au.svg" || fail "--audit exit $?"
l=$(json "$TMP/ps.json" "'%.4g' % ((d['audit']['fuel_j'] + d['audit']['store_j'] + d['audit']['starter_j']) / 1e6)")
has_text "$TMP/au.svg" "in $l MJ" || fail "audit: no 'in $l MJ'"
for t in "fuel (LHV)" "engine loss" "aerodynamic drag" "power-split on udds: energy audit"; do
    has_text "$TMP/au.svg" "$t" || fail "audit: no '$t'"
done
"$BIN" plot "$TMP/ps.json" --audit --out "$TMP/au.png" || fail "--audit png"
is_png "$TMP/au.png" || fail "au.png"
expect_fail x.svg "not JSON" "$TMP/ps.csv" --audit --out "$TMP/x.svg"
python3 -c "import json; d=json.load(open('$TMP/ps.json')); del d['audit']['loss_motor_j']; json.dump(d, open('$TMP/bad.json','w'))"
expect_fail x.svg "audit.loss_motor_j: missing" "$TMP/bad.json" --audit --out "$TMP/x.svg"

# 6. scatter: one mark per sample, no line joining them (the line figure of
#    the same pair is a polyline of many points in the series colour)
"$BIN" plot "$TMP/ps.csv" --scatter --x engine_speed_rpm --y engine_torque_nm --out "$TMP/sc.svg" ||
    fail "--scatter exit $?"
"$BIN" plot "$TMP/ps.csv" --x engine_speed_rpm --y engine_torque_nm --out "$TMP/ln.svg" || fail "line x/y"
rows=$(grep -vc '^#' "$TMP/ps.csv")
marks=$(grep -ci 'fill="#E69F00"' "$TMP/sc.svg") # a mark is a filled glyph
[ "$marks" -ge $((rows - 1)) ] || fail "scatter: $marks marks for $((rows - 1)) rows"
longest() { awk '/stroke="#E69F00"/ {c = 1} c && /points=/ {n = 0} c {n += gsub(/,/, ",")} c && /\/>/ {if (n > m) m = n; c = 0} END {print m + 0}' "$1"; }
[ "$(longest "$TMP/sc.svg")" -le 20 ] || fail "scatter: a polyline of $(longest "$TMP/sc.svg") points joins them"
[ "$(longest "$TMP/ln.svg")" -gt 100 ] || fail "the line figure has no long polyline (the check cannot see lines)"

# 7. an engine_state panel is ticked with the states' names, and only that
#    panel (the numbers 0..3 of a gear panel stay numbers)
"$BIN" run conventional --cycle udds --dynamic --dt 0.1 --out "$TMP/dy.csv" > /dev/null 2>&1 || fail "dynamic run"
"$BIN" plot "$TMP/dy.csv" --y engine_state --out "$TMP/st.svg" || fail "--y engine_state exit $?"
for t in off crank idle on; do
    has_text "$TMP/st.svg" "$t" || fail "engine_state panel: no tick '$t'"
done
"$BIN" plot "$TMP/dy.csv" --y gear --out "$TMP/gr.svg" || fail "--y gear exit $?"
has_text "$TMP/gr.svg" "idle" && fail "gear panel: named like engine states"

# 8. default names: the kind of figure added, none overwriting another
mkdir "$TMP/d" && cp "$TMP/ps.csv" "$TMP/ps.json" "$TMP/d/"
"$BIN" plot "$TMP/d/ps.csv" > /dev/null && "$BIN" plot "$TMP/d/ps.csv" --map engine > /dev/null &&
    "$BIN" plot "$TMP/d/ps.csv" --modes > /dev/null && "$BIN" plot "$TMP/d/ps.json" --audit > /dev/null ||
    fail "default names: exit $?"
[ "$(ls "$TMP/d" | tr '\n' ' ')" = "ps-audit.svg ps-engine.svg ps-modes.svg ps.csv ps.json ps.svg " ] ||
    fail "default names: $(ls "$TMP/d" | tr '\n' ' ')"

[ $fails -eq 0 ] && echo "cli_plot_kinds: all checks passed"
exit $fails
