#!/usr/bin/env bash
# cli_symbols.sh HEVSIM - libhevsim.so exports its public API and nothing
# else (docs/install.md): every dynamic symbol it defines is a function or
# object declared in include/hevsim/*.h, and every function declared there
# (but the static inline ones) is exported. The declarations are read from
# the preprocessed headers (cc -E: no comments, no macros), independently of
# the version script's own reading (cmake/exports.cmake).
set -u
BIN=${1:?usage: cli_symbols.sh path/to/hevsim}
BUILD=$(dirname "$BIN")
LIB=$BUILD/libhevsim.so
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
if [ ! -e "$LIB" ]; then
    echo "cli_symbols: no $LIB (HEV_BUILD_SHARED=OFF): nothing to check"
    exit 0
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

for h in include/hevsim/*.h; do echo "#include \"hevsim/$(basename "$h")\""; done > "$TMP/all.c"
cc -E -P -Iinclude -I"$BUILD/include" "$TMP/all.c" > "$TMP/pre.c" || fail "the headers do not preprocess"
tr '\n' ' ' < "$TMP/pre.c" | sed 's/;/;\n/g; s/{/{\n/g; s/}/}\n/g' > "$TMP/decl.txt"
# functions: a name before '(' that is not a pointer declarator '(*'
grep -oE '\bhev_[A-Za-z0-9_]+[[:space:]]*\([^*]' "$TMP/decl.txt" | sed 's/[[:space:]]*(.*//' |
    sort -u > "$TMP/functions.txt"
# objects: the name an extern declaration ends with
grep -E '^[[:space:]]*extern\b[^(]*;' "$TMP/decl.txt" |
    sed -nE 's/.*\b(hev_[A-Za-z0-9_]+)[[:space:]]*(\[[^]]*\])?[[:space:]]*;.*/\1/p' | sort -u > "$TMP/objects.txt"
# static inline functions, defined in the headers themselves
grep -oE 'static inline[^;{(]*\bhev_[A-Za-z0-9_]+[[:space:]]*\(' "$TMP/decl.txt" |
    grep -oE 'hev_[A-Za-z0-9_]+' | sort -u > "$TMP/inline.txt"
sort -u "$TMP/functions.txt" "$TMP/objects.txt" > "$TMP/declared.txt"

nm -D --defined-only "$LIB" | awk '$2 != "A" {sub(/@.*/, "", $3); print $3}' | sort -u > "$TMP/exported.txt"
n_exp=$(wc -l < "$TMP/exported.txt")
[ "$n_exp" -gt 100 ] || fail "only $n_exp symbols exported"
while read -r s; do
    fail "exported but declared in no public header: $s"
done < <(comm -23 "$TMP/exported.txt" "$TMP/declared.txt")
while read -r s; do
    fail "declared in a public header but not exported (or not defined): $s"
done < <(comm -13 "$TMP/exported.txt" "$TMP/declared.txt" | comm -23 - "$TMP/inline.txt" |
         grep -vxF -f <(grep -oE '\bhev_[A-Za-z0-9_]+[[:space:]]*\)[[:space:]]*\(' "$TMP/decl.txt" |
                        grep -oE 'hev_[A-Za-z0-9_]+' | sort -u) - || true)
# the private functions are in the library's objects, and not exported
n_all=$(nm -g --defined-only "$BUILD/libhevsim.a" 2> /dev/null | awk '$3 ~ /^hev_/ {print $3}' | sort -u | wc -l)
for p in hev_cfg_open hev_cfg_close hev_engine_def_read hev_vehicle_check; do
    nm -g --defined-only "$BUILD/libhevsim.a" 2> /dev/null | grep -q " $p$" || fail "$p is not in libhevsim.a"
    grep -qx "$p" "$TMP/exported.txt" && fail "the private $p is exported"
done
for p in hev_sim_run hev_vehicle_load_by_name hev_version hev_version_number hev_data_dir; do
    grep -qx "$p" "$TMP/exported.txt" || fail "$p is not exported"
done
echo "cli_symbols: $n_exp symbols exported of the $n_all global hev_ symbols of libhevsim.a"
[ $fails -eq 0 ] && echo "cli_symbols: all checks passed"
exit $fails
