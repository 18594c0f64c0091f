#!/usr/bin/env bash
# cli_python.sh HEVSIM - the Python package (python/, docs/python.md):
#   - its pytest tests (python/tests) with this build's library and command
#     (HEVSIM_LIB, HEVSIM_BIN, PYTHONPATH=python);
#   - `pip install --no-build-isolation --no-index` of ./python into a
#     scratch target, offline, then the installed package used from another
#     directory against an installed copy of this build (cmake --install),
#     found without HEVSIM_LIB through pkg-config (PKG_CONFIG_PATH), with
#     the fuel of `hevsim run --json`.
# A sanitizer build's libhevsim.so needs the ASan runtime loaded first: the
# runtimes it links (ldd) are preloaded into python (leak checks off: they
# would report the interpreter's own allocations); if they cannot be found
# the script says "skipped under ASan" and passes.
set -u
BIN=${1:?usage: cli_python.sh path/to/hevsim}
BUILD=$(cd "$(dirname "$BIN")" && pwd)
BIN=$BUILD/$(basename "$BIN")
LIB=$BUILD/libhevsim.so
SRC=$(pwd)
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
if [ ! -e "$LIB" ]; then
    echo "cli_python: no $LIB (HEV_BUILD_SHARED=OFF): nothing to check"
    exit 0
fi
# a Python with the package's dependencies (Debian's python3-cffi,
# python3-numpy, python3-pytest); HEVSIM_PYTHON names one explicitly
PY=""
for p in ${HEVSIM_PYTHON:-} python3 /usr/bin/python3; do
    if command -v "$p" > /dev/null && "$p" -c 'import cffi, numpy, pytest' 2> /dev/null; then
        PY=$p
        break
    fi
done
if [ -z "$PY" ]; then
    echo "FAIL: no python3 with cffi, numpy and pytest (scripts/setup.sh installs" \
         "python3-cffi python3-numpy python3-pytest)"
    exit 1
fi
PRELOAD=""
if ldd "$LIB" | grep -q 'libasan'; then
    for rt in libasan libubsan; do
        f=$(ldd "$LIB" | awk -v r="$rt" 'index($1, r) == 1 {print $3}')
        [ -n "$f" ] && [ -e "$f" ] && PRELOAD="$PRELOAD $f"
    done
    if ! echo "$PRELOAD" | grep -q libasan; then
        echo "cli_python: skipped under ASan (the sanitizer runtime of $LIB was not found" \
             "to preload into an uninstrumented python)"
        exit 0
    fi
    export LD_PRELOAD="${PRELOAD# }" ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
    echo "cli_python: sanitizer build: python runs with LD_PRELOAD=$LD_PRELOAD"
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
export MPLCONFIGDIR=$TMP/mpl PYTHONDONTWRITEBYTECODE=1

# 1. the tests, on the build tree
HEVSIM_LIB=$LIB HEVSIM_BIN=$BIN PYTHONPATH=$SRC/python \
    timeout 600 "$PY" -m pytest -q -p no:cacheprovider "$SRC/python/tests" ||
    fail "python/tests failed"

# 2. installed offline with pip, against an installed prefix
if "$PY" -m pip --version > /dev/null 2>&1; then
    # from a copy (setuptools builds in the folder: python/build, *.egg-info);
    # --no-deps: a --target install does not see the system's cffi and numpy
    cp -r "$SRC/python" "$TMP/src"
    rm -rf "$TMP/src/build" "$TMP/src/"*.egg-info
    if timeout 120 "$PY" -m pip install -q --no-build-isolation --no-index --no-deps \
            --target "$TMP/site" "$TMP/src" > "$TMP/pip.log" 2>&1; then
        [ -f "$TMP/site/hevsim/__init__.py" ] || fail "pip installed no hevsim/__init__.py"
    else
        cat "$TMP/pip.log"
        fail "pip install --no-index ./python failed"
    fi
    if timeout 120 cmake --install "$BUILD" --prefix "$TMP/p" > "$TMP/install.log" 2>&1; then
        pc=$(find "$TMP/p" -name hevsim.pc | head -1)
        mkdir -p "$TMP/elsewhere"
        out=$(cd "$TMP/elsewhere" && env -u HEVSIM_LIB -u HEVSIM_DATA_PATH \
            PKG_CONFIG_PATH="$(dirname "$pc")" PYTHONPATH="$TMP/site" timeout 120 "$PY" -c '
import hevsim
r = hevsim.run("power-split", cycle="udds")
print(hevsim.LIB_PATH, hevsim.LIB_FOUND_BY, repr(r["fuel_l_per_100km_soc_corrected"]))' 2>&1)
        echo "cli_python: installed: $out"
        case "$out" in
            "$TMP/p/"*" pkg-config "*) ;;
            *) fail "the installed package did not find the installed library: $out" ;;
        esac
        want=$(timeout 120 "$BIN" run power-split --cycle udds --json |
            "$PY" -c 'import json, sys; print(repr(json.load(sys.stdin)["fuel_l_per_100km_soc_corrected"]))')
        [ "${out##* }" = "$want" ] || fail "installed package's fuel ${out##* } != hevsim's $want"
    else
        cat "$TMP/install.log"
        fail "cmake --install failed"
    fi
else
    echo "cli_python: no pip for $PY: the pip install is not checked"
fi

if [ "$fails" -eq 0 ]; then
    echo "cli_python: all checks passed"
    exit 0
fi
echo "cli_python: $fails check(s) failed"
exit 1
