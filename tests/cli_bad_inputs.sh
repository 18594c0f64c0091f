#!/usr/bin/env bash
# cli_bad_inputs.sh BIN - runs the bad-input corpus of tests/bad-inputs/
# (format: tests/bad-inputs/README.md) against the hevsim binary BIN, from the
# repository root (ctest runs it for every build, the sanitizer build too).
#
# Each case runs in a fresh scratch directory holding copies of its files
# (outputs go there too), under `timeout 10`, and is checked for: no crash
# (exit < 128, no sanitizer report), no hang, the expected exit status, its
# pattern in the message (stderr; stdout for the must-succeed cases), no
# file left behind by a failure (and no temporary file by a success), no NaN
# or inf in stdout. Prints the totals and every failing case at the end.
# Cases listed in tests/bad-inputs/pending.txt (fixed by another part of
# the work, not merged yet) are reported but do not fail the test, unless
# HEV_BAD_INPUTS_STRICT=1.
set -u
BIN=$(realpath "${1:?usage: cli_bad_inputs.sh path/to/hevsim}")
ROOT=$PWD
CORPUS=$ROOT/tests/bad-inputs
DATA=$ROOT/data
SHARED=${HEVSIM_SHARED_DIR:-$(realpath "$ROOT/../shared")}
export BIN DATA SHARED
TMP=$(mktemp -d "${TMPDIR:-/tmp}/cli_bad_inputs.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
STRICT=${HEV_BAD_INPUTS_STRICT:-0}
# Memory cap of one case (2 GiB): a case that asks for unbounded memory fails
# instead of taking the machine. The sanitizer build reserves a huge address
# space, so there the sanitizer's own RSS limit is used.
if ldd "$BIN" 2>/dev/null | grep -q 'libasan'; then
    export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=2048"
    MEMCAP=:
else
    MEMCAP="ulimit -v 2097152"
fi

declare -A pending=()
while read -r name why; do
    [ -n "$name" ] && [ "${name:0:1}" != "#" ] && pending[$name]=$why
done < "$CORPUS/pending.txt"

n_cases=0 n_accept=0 n_crash=0 n_hang=0 n_exit=0 n_loc=0 n_partial=0 n_nan=0
failed=() pend_failed=() pend_passed=()

trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; echo "${s%"${s##*[![:space:]]}"}"; }

# Copies a corpus file (or directory) into the scratch directory, the
# placeholders @DATA@ and @SHARED@ replaced by the directories' paths.
place() {
    local dst=$1 src=$CORPUS/files/$2
    [ -e "$src" ] || { echo "corpus: no file $2" >&2; return 1; }
    mkdir -p -- "$(dirname -- "$dst")"
    cp -r -- "$src" "$dst"
    grep -rlZ -e '@DATA@' -e '@SHARED@' "$dst" 2>/dev/null |
        xargs -0 -r sed -i -e "s|@DATA@|$DATA|g" -e "s|@SHARED@|$SHARED|g"
}

# The FILES field: '-', or tokens NAME / DEST=SRC (copies), fifo:NAME,
# dir:NAME, hex:NAME:HEXBYTES.
setup() {
    local tok
    for tok in $1; do
        case $tok in
        -) ;;
        fifo:*) mkfifo "${tok#fifo:}" ;;
        dir:*) mkdir -p "${tok#dir:}" ;;
        hex:*)
            local rest=${tok#hex:}
            printf "$(echo "${rest#*:}" | sed 's/../\\x&/g')" > "${rest%%:*}" ;;
        *=*) place "${tok%%=*}" "${tok#*=}" || return 1 ;;
        *) place "$tok" "$tok" || return 1 ;;
        esac
    done
}

# run_case KIND NAME EXIT PATTERN FILES COMMAND (KIND: bad | accept)
run_case() {
    local kind=$1 name=$2 want=$3 pat=$4 files=$5 cmd=$6
    local dir=$TMP/case/$name problems=()
    rm -rf "$dir" && mkdir -p "$dir"
    if ! (cd "$dir" && setup "$files"); then
        problems+=("setup failed")
    fi
    (cd "$dir" && find . -mindepth 1 | sort) > "$TMP/before"
    (cd "$dir" && $MEMCAP && timeout -k 2 10 bash -c "$cmd" > "$TMP/out" 2> "$TMP/err" < /dev/null)
    local rc=$?
    (cd "$dir" && find . -mindepth 1 | sort) > "$TMP/after"
    n_cases=$((n_cases + 1))
    [ "$kind" = accept ] && n_accept=$((n_accept + 1))
    if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
        n_hang=$((n_hang + 1)); problems+=("hang (timeout 10 s)")
    elif [ $rc -ge 128 ] || grep -q 'Sanitizer\|runtime error:' "$TMP/err"; then
        n_crash=$((n_crash + 1)); problems+=("crash (exit $rc)")
    fi
    if [ "$rc" != "$want" ]; then
        n_exit=$((n_exit + 1)); problems+=("exit $rc, expected $want")
    fi
    local where=$TMP/err
    [ "$kind" = accept ] && where=$TMP/out
    if [ "$pat" != "-" ] && ! grep -qF -- "$pat" "$where"; then
        n_loc=$((n_loc + 1)); problems+=("no '$pat' in the message")
    fi
    local new
    new=$(comm -13 "$TMP/before" "$TMP/after")
    [ $rc -eq 0 ] && new=$(echo "$new" | grep '\.tmp\.' || true)
    if [ -n "$new" ]; then
        n_partial=$((n_partial + 1)); problems+=("left behind: $(echo $new)")
    fi
    if grep -Eiq '(^|[^[:alnum:]_.])[-+]?(nan|inf)([^[:alnum:]_]|$)' "$TMP/out"; then
        n_nan=$((n_nan + 1)); problems+=("NaN or inf in stdout")
    fi
    local line="$name: ${problems[*]:-}"
    if [ ${#problems[@]} -gt 0 ]; then
        line="$name: $(IFS=';'; echo "${problems[*]}") | $(head -c 200 "$TMP/err" | tr '\n' ' ')"
        if [ -n "${pending[$name]+x}" ] && [ "$STRICT" != 1 ]; then
            pend_failed+=("$line [pending: ${pending[$name]}]")
        else
            failed+=("$line")
        fi
    elif [ -n "${pending[$name]+x}" ]; then
        pend_passed+=("$name")
    fi
    rm -rf "$dir"
}

declare -A seen=()
for list in cases accept; do
    kind=bad
    [ $list = accept ] && kind=accept
    while IFS='|' read -r name want pat files cmd; do
        name=$(trim "$name")
        [ -z "$name" ] || [ "${name:0:1}" = "#" ] && continue
        if [ -n "${seen[$name]+x}" ]; then
            failed+=("$name: duplicate case name"); continue
        fi
        seen[$name]=1
        run_case $kind "$name" "$(trim "$want")" "$(trim "$pat")" "$(trim "$files")" \
            "$(trim "$cmd")"
    done < "$CORPUS/$list.txt"
done

echo "cli_bad_inputs: cases $n_cases ($n_accept must succeed), crashes $n_crash, hangs $n_hang," \
     "wrong exits $n_exit, messages without location $n_loc, partial outputs $n_partial," \
     "NaN outputs $n_nan"
if [ ${#pend_failed[@]} -gt 0 ]; then
    echo "pending (${#pend_failed[@]}: fixed by another part, see pending.txt):"
    printf '  %s\n' "${pend_failed[@]}"
fi
if [ ${#pend_passed[@]} -gt 0 ]; then
    echo "listed in pending.txt but passing now (remove them there): ${pend_passed[*]}"
fi
if [ ${#failed[@]} -gt 0 ]; then
    echo "FAILED (${#failed[@]}):"
    printf '  %s\n' "${failed[@]}"
    exit 1
fi
echo "cli_bad_inputs: all checks passed"
