#!/usr/bin/env bash
# cli_build_options.sh HEVSIM - the CMake options of docs/install.md, each
# configured and built from scratch in a scratch directory:
#   1. -DHEV_BUILD_CLI=OFF -DHEV_BUILD_TESTS=OFF: the library alone, which
#      looks up libfyaml only (not cJSON, PLplot or cmocka) and links
#      libfyaml and libm only;
#   2. the same directory reconfigured -DHEV_BUILD_CLI=ON -DHEV_WITH_PLPLOT=OFF
#      (the library's objects are reused): a hevsim without PLplot, whose plot
#      and run --plot say so and exit 2 before anything runs, and whose runs
#      give what this build's hevsim gives.
# (~30-40 s on two cores: the library is compiled once.)
set -u
BIN=${1:?usage: cli_build_options.sh path/to/hevsim}
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
B=$TMP/b
T() { timeout 300 "$@"; }

# ---- 1. the library alone ----------------------------------------------------
if ! T cmake -S . -B "$B" -DHEV_BUILD_CLI=OFF -DHEV_BUILD_TESTS=OFF > "$TMP/log" 2>&1 ||
   ! T cmake --build "$B" -j2 >> "$TMP/log" 2>&1; then
    tail -30 "$TMP/log"; fail "library-only configure + build"; exit 1
fi
[ -e "$B/libhevsim.a" ] || fail "library-only: no libhevsim.a"
[ -e "$B/libhevsim.so" ] || fail "library-only: no libhevsim.so"
[ -e "$B/hevsim" ] && fail "library-only: hevsim was built"
grep -q '^pkgcfg_lib_HEV_libfyaml_fyaml:' "$B/CMakeCache.txt" || fail "library-only: libfyaml not looked up"
for dep in CJSON PLPLOT CMOCKA; do
    grep -q "^pkgcfg_lib_${dep}_" "$B/CMakeCache.txt" && fail "library-only: $dep looked up"
done
needed=$(objdump -p "$B/libhevsim.so" | awk '$1 == "NEEDED" {print $2}' | sort | tr '\n' ' ')
case $needed in
    *plplot* | *cmocka*) fail "libhevsim.so needs: $needed" ;; # cJSON: hev_results_to_json
esac
echo "$needed" | grep -q libfyaml || fail "libhevsim.so does not need libfyaml: $needed"

# ---- 2. the command without PLplot -----------------------------------------
if ! T cmake -S . -B "$B" -DHEV_BUILD_CLI=ON -DHEV_WITH_PLPLOT=OFF > "$TMP/log" 2>&1 ||
   ! T cmake --build "$B" -j2 >> "$TMP/log" 2>&1; then
    tail -30 "$TMP/log"; fail "HEV_WITH_PLPLOT=OFF configure + build"; exit 1
fi
H=$B/hevsim
ldd "$H" | grep -q plplot && fail "hevsim without PLplot links PLplot"
[ "$("$H" --version)" = "$("$BIN" --version)" ] || fail "--version differs"
printf 'time_s,speed_mps\n0,0\n1,1\n' > "$TMP/r.csv"
"$H" plot "$TMP/r.csv" --out "$TMP/r.svg" 2> "$TMP/e.txt"
[ $? -eq 2 ] || fail "plot without PLplot: not exit 2"
grep -q 'built without PLplot' "$TMP/e.txt" || fail "plot: $(cat "$TMP/e.txt")"
"$H" run seed-series --cycle udds --out "$TMP/o.csv" --plot "$TMP/o.svg" 2> "$TMP/e.txt"
[ $? -eq 2 ] || fail "run --plot without PLplot: not exit 2"
grep -q 'built without PLplot' "$TMP/e.txt" || fail "run --plot: $(cat "$TMP/e.txt")"
[ -e "$TMP/o.csv" ] || [ -e "$TMP/o.svg" ] || [ -e "$TMP/r.svg" ] && fail "an output was left behind"
a=$("$H" run power-split --cycle udds --json) || fail "run without PLplot: exit $?"
b=$("$BIN" run power-split --cycle udds --json)
[ "$a" = "$b" ] || fail "run without PLplot gives another result"

[ $fails -eq 0 ] && echo "cli_build_options: all checks passed"
exit $fails
