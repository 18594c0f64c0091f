#!/usr/bin/env bash
# cli_contract.sh - the command line's exit-status contract (README "Exit
# status"), outputs committed together, strict option numbers, lists without
# empty values, `check` through the option parser, `hppc identify` without
# pulses. (The corpus, cli_bad_inputs.sh, covers many more inputs.)
set -u
BIN=$(realpath "${1:?usage: cli_contract.sh path/to/hevsim}")
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# expect CODE PATTERN CMD...: exit status CODE and PATTERN in stderr
expect() {
    local code=$1 pat=$2
    shift 2
    (cd "$TMP/w" && "$BIN" "$@" > "$TMP/out" 2> "$TMP/err" < /dev/null)
    local rc=$?
    [ $rc -eq "$code" ] || fail "$* : exit $rc, expected $code ($(head -c 200 "$TMP/err"))"
    grep -qF -- "$pat" "$TMP/err" || fail "$* : no '$pat' in: $(head -c 200 "$TMP/err")"
}
mkdir -p "$TMP/w"
empty() { [ -z "$(ls -A "$TMP/w")" ] || fail "$1: left behind: $(ls -A "$TMP/w")"; rm -rf "$TMP/w"/*; }

# 1. the contract is in the usage text, every code with its meaning
"$BIN" help > "$TMP/help" || fail "help: exit $?"
grep -q '^Exit status' "$TMP/help" || fail "help: no 'Exit status' section"
for c in '0  ok' '1  a run failed on valid input' '2  bad input or usage' '3  a resource limit'; do
    grep -qF "  $c" "$TMP/help" || fail "help: no '$c'"
done

# 2. outputs: every path checked before the run, all committed or none
expect 2 "--plot 'BAD/r.svg'" run bev --out r.csv --plot BAD/r.svg
empty "run --out --plot BAD/"
mkdir "$TMP/w/r.svg"
expect 2 "--plot 'r.svg': is a directory" run bev --out r.csv --plot r.svg
rmdir "$TMP/w/r.svg"; empty "run --plot DIR"
expect 2 "is the same file as --out" run bev --out x.svg --plot ./x.svg
empty "run --out F --plot F"
for c in "example 3.1" "example 3.3" "cycle udds" "hppc generate" "sweep bev --set body.mass_kg=1500"; do
    # shellcheck disable=SC2086
    expect 2 "--out 'NO/x.csv': no such directory 'NO'" $c --out NO/x.csv
done
expect 2 "--out 'NO/x.svg': no such directory 'NO'" plot x.csv --out NO/x.svg
empty "bad output directories"
(cd "$TMP/w" && "$BIN" run bev --out r.csv --plot r.svg > /dev/null) || fail "run --out --plot: exit $?"
[ -s "$TMP/w/r.csv" ] && [ -s "$TMP/w/r.svg" ] || fail "run --out --plot: not both written"
(cd "$TMP/w" && "$BIN" run bev --out alone.csv > /dev/null) || fail "run --out: exit $?"
cmp -s "$TMP/w/r.csv" "$TMP/w/alone.csv" || fail "the series with --plot differs from --out alone"
ls "$TMP/w" | grep -q '\.tmp\.' && fail "temporary file left: $(ls "$TMP/w")"
rm -rf "$TMP/w"/*

# 3. option numbers: the whole text is the number, finite, normal, in range
for v in '' ' 0.5' '0.5x' 'half' '1e999' '1e-320' 'nan' 'inf' '0x1p-1' '1.5' '-0.1' '0.5 '; do
    expect 2 "--soc needs a fraction in [0, 1], got '$v'" run bev --soc "$v"
done
for v in '0.5' '.5' '5e-1' '+0.5' '0.50'; do
    out=$(cd "$TMP/w" && "$BIN" run bev --soc "$v" --json) || fail "--soc '$v': exit $?"
    echo "$out" | grep -q '"soc_initial":0.5,' || fail "--soc '$v' is not 0.5: $out"
done
expect 2 "--engine-temp-c needs a temperature" run conventional --engine-temp-c ''
for v in '' '0' '-1' '1.5' '1e3' '99999999999' '2147483648' '1000001' ' 5'; do
    expect 2 "--runs needs a whole number of runs in [1, 1000000], got '$v'" bench bev --runs "$v"
done
expect 2 "option '--dt' needs a value" run bev --dt
expect 2 "--cycle needs a value, got ''" run bev --cycle ''
expect 2 "option '--out' needs a value" run bev --out
empty "option values"

# 4. lists and overrides: every value given is meant
expect 2 "--set body.mass_kg: an empty value in '1500,,1600'" sweep bev --set body.mass_kg=1500,,1600
expect 2 "--set body.mass_kg: an empty value in '1500,'" sweep bev --set body.mass_kg=1500,
expect 2 "--cycle 'udds,,us06': an empty name" sweep bev --cycle udds,,us06
empty "lists"

# 5. check reads its arguments with the option parser
expect 2 "check: give one or more files" check --json
cp data/motors/prius_mg2.yaml "$TMP/w/--json"
(cd "$TMP/w" && "$BIN" check ./--json > "$TMP/out") || fail "check ./--json: exit $?"
grep -q '^./--json: ok' "$TMP/out" || fail "check ./--json: $(cat "$TMP/out")"
rm -f "$TMP/w/--json"

# 6. hppc identify: no pulse in the record is bad input, with --out or not
printf 'time_s,current_a,voltage_v\n0,0,3.7\n1,0,3.7\n2,0,3.7\n' > "$TMP/np.csv"
expect 2 "np.csv: no charge or discharge pulse" hppc identify "$TMP/np.csv"
expect 2 "np.csv: no charge or discharge pulse" hppc identify "$TMP/np.csv" --out p.yaml
empty "hppc identify without pulses"

if [ $fails -ne 0 ]; then
    echo "cli_contract: $fails failure(s)"
    exit 1
fi
echo "cli_contract: all checks passed"
