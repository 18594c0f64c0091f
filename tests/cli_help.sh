#!/usr/bin/env bash
# cli_help.sh - the command line's contract for help and options: every
# command and subcommand answers --help and -h with exit 0, its usage and
# every option of its table with a description; --opt=value is the same as
# --opt value in every command; a missing value is named; an unknown option,
# command, key, vehicle, cycle or strategy gets the nearest known name.
set -u
BIN=${1:?usage: cli_help.sh path/to/hevsim}
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
TMP=$(mktemp -d "${TMPDIR:-/tmp}/cli_help.XXXXXX")
trap 'rm -rf "$TMP"' EXIT

cmds="check run balance sweep list bench perf example battery cycle hppc chemistry plot"
for c in $cmds "hppc generate" "hppc identify"; do
    for h in --help -h; do
        $BIN $c $h > "$TMP/h" 2> "$TMP/e"; rc=$?
        [ $rc -eq 0 ] || fail "$c $h: exit $rc"
        [ -s "$TMP/e" ] && fail "$c $h: wrote to stderr: $(head -2 "$TMP/e")"
        grep -q "^usage: hevsim $c" "$TMP/h" || fail "$c $h: no usage line"
    done
    [ "$c" = hppc ] && { grep -q "hppc generate" "$TMP/h" || fail "hppc --help: no subcommands"; continue; }
    grep -q -- "-h, --help" "$TMP/h" || fail "$c --help: --help not listed"
    # every option line has a description after the name and its value's form
    while read -r line; do
        set -- $line
        [ $# -ge 2 ] || fail "$c --help: option without description: '$line'"
    done < <(grep '^  --' "$TMP/h" | grep -v '^  --[a-z-]*\( [^ ]*\)\?$')
    # a number option states its unit or range, and help wins over a bad argument
    $BIN $c --no-such-option --help > /dev/null 2>&1 || fail "$c: --help after a bad option is not 0"
done
$BIN run --help | grep -q -- '--dt X .*s, in (0, 10\] (default: 1 backward, 0.1 forward, 0.01 dynamic)' ||
    fail "run --help: --dt without unit, range and default: $($BIN run --help | grep -- --dt)"
$BIN run --help | grep -q -- '--plot' || fail "run --help: no --plot"
$BIN balance --help | grep -q -- '--plot' && fail "balance --help lists run's --plot"
$BIN help run | cmp -s - <($BIN run --help) || fail "'help run' differs from 'run --help'"
# a value that is -h is a value, not a request for help
$BIN plot --title -h --help > /dev/null || fail "plot --title -h --help: exit $?"

# --opt=value in every command (the same result as --opt value)
same() { # label, then the two command lines separated by ::
    local label=$1; shift
    local a=() b=() in_b=0
    for x in "$@"; do
        if [ "$x" = :: ]; then in_b=1; elif [ $in_b -eq 0 ]; then a+=("$x"); else b+=("$x"); fi
    done
    "$BIN" "${a[@]}" > "$TMP/a" 2>&1; ra=$?
    "$BIN" "${b[@]}" > "$TMP/b" 2>&1; rb=$?
    [ $ra -eq 0 ] || fail "$label: exit $ra: $(head -2 "$TMP/a")"
    [ $ra -eq $rb ] && cmp -s "$TMP/a" "$TMP/b" || fail "$label: --opt=value differs from --opt value"
}
same run run bev --cycle=us06 --dt=2 --json :: run bev --cycle us06 --dt 2 --json
same balance balance power-split --cycle=udds --soc=0.6 --json :: balance power-split --cycle udds --soc 0.6 --json
same sweep sweep bev --set=body.mass_kg=1500,1600 --cycle=udds :: sweep bev --set body.mass_kg=1500,1600 --cycle udds
"$BIN" bench bev --runs=1 --cycle=us06 --json | grep -q '"runs":1' || fail "bench --runs=1: not one run"
same perf perf bev --grade-speed-kmh=40 :: perf bev --grade-speed-kmh 40
same battery battery default peak-power --soc=0.4 :: battery default peak-power --soc 0.4
same cycle cycle udds --dt=2 --json :: cycle udds --dt 2 --json
same chemistry chemistry nmc --pick=max :: chemistry nmc --pick max
same hppc-generate hppc generate --dt=1 --out="$TMP/g.csv" --json :: hppc generate --dt 1 --out "$TMP/g.csv" --json
same hppc-identify hppc identify "$TMP/g.csv" --capacity-ah=4.4 --json :: hppc identify "$TMP/g.csv" --capacity-ah 4.4 --json
same example example 3.5 --out="$TMP/x.csv" :: example 3.5 --out "$TMP/x.csv"
same list list --json :: list --json
same check check --json data/vehicles/bev.yaml :: check --json data/vehicles/bev.yaml
"$BIN" cycle udds --out="$TMP/u.csv" > /dev/null && "$BIN" plot "$TMP/u.csv" --out="$TMP/u.svg" > /dev/null &&
    [ -s "$TMP/u.svg" ] || fail "plot --out=FIG: no figure"

# the messages: missing value, did you mean
expect() { # exit, text, args...
    local want=$1 text=$2; shift 2
    "$BIN" "$@" > /dev/null 2> "$TMP/e"; rc=$?
    [ $rc -eq "$want" ] || fail "$*: exit $rc, want $want"
    grep -qF -- "$text" "$TMP/e" || fail "$*: no '$text' in: $(cat "$TMP/e")"
}
expect 2 "hevsim: run: option '--cycle' needs a value" run bev --cycle
expect 2 "did you mean '--cycle'?" run bev --cyle udds
expect 2 "did you mean '--cycle'?" run bev --cyle=udds
expect 2 "did you mean '--capacity-ah'?" hppc identify x.csv --capacity-a 3
expect 2 "did you mean 'run'?" rnu bev
expect 2 "did you mean 'power-split'?" run power-splt
expect 2 "did you mean 'us06'?" run bev --cycle us60
expect 2 "did you mean 'ecms'?" run power-split --ems ecsm
expect 2 "did you mean 'ecms'?" sweep power-split --ems ecsm
expect 2 "did you mean 'us06'?" cycle us60
expect 2 "did you mean 'mass_kg'?" sweep bev --set body.mas_kg=1500
sed 's/^architecture:/architecure:/' data/vehicles/power-split.yaml > "$TMP/v.yaml"
expect 2 "unknown key 'architecure' (did you mean 'architecture'?)" check "$TMP/v.yaml"
# nothing near: no suggestion
"$BIN" run bev --zzzzzz 2> "$TMP/e"; grep -q "did you mean" "$TMP/e" && fail "--zzzzzz got a suggestion: $(cat "$TMP/e")"

[ $fails -eq 0 ] && echo "cli_help: all checks passed"
exit $fails
