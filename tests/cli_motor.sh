#!/bin/bash
# cli_motor.sh - `hevsim check` on the motor data files: ok / exit 0, and a
# bad motor file: exit 2 with "file:line:col: key: message" on stderr.
# arg 1: the hevsim binary; cwd: repository root.
set -u
bin="$1"
fail() { echo "FAIL: $*"; exit 1; }
out=$("$bin" check data/motors/*.yaml) || fail "check of data/motors failed: $out"
for f in seed_table32 prius_mg1 prius_mg2 bev_leaf_em61; do
    grep -q "data/motors/$f.yaml: ok" <<<"$out" || fail "no ok line for $f"
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/bad.yaml" <<'YAML'
kind: motor
inertia_kgm2: 0.03
max_speed_rpm: 7000
max_torque:
  peak_torque_nm: 220
  max_power_kw: 58.6
efficiency:
  speed_rpm: [1400, 2100]
  torque_nm: [34, 68]
  efficiency_pct: [[94, 94], [95, 0]]
YAML
"$bin" check "$tmp/bad.yaml" >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] || fail "exit $rc, expected 2"
want="$tmp/bad.yaml:10:35: efficiency.efficiency_pct[1][1]: efficiency 0 % is outside (0, 100]"
grep -qF "$want" "$tmp/err" || fail "stderr '$(cat "$tmp/err")' lacks '$want'"
[ ! -s "$tmp/out" ] || fail "stdout not empty: $(cat "$tmp/out")"
echo "cli_motor: ok"
