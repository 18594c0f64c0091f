#!/usr/bin/env bash
# bench/ratios.sh [ROUNDS] [VEHICLE...] - issue 9's figures as the ratios it
# sets its targets in, measured side by side: in each round the limit proxy
# (../shared/bench/limit.c, compiled here into a temporary directory; it is
# reference code and stays where it is) runs just before each vehicle's
# `hevsim bench` (backward 1 s and forward 10 ms), so a shared machine's load
# falls on both; also a dynamic run at 10 ms (issue 8's figure, in ms).
# Prints, per vehicle, the medians over the rounds and their ratios to the
# proxy's median; then the whole-process figures against
# /bin/true (build/bench_process). Figures, never a pass or a fail.
# Needs build/hevsim and build/bench_process (scripts/setup.sh), gcc and jq.
set -euo pipefail
cd "$(dirname "$0")/.."
shared=${HEVSIM_SHARED:-../shared}
rounds=${1:-3}
[ $# -gt 0 ] && shift
vehicles=("$@")
[ ${#vehicles[@]} -gt 0 ] || vehicles=(bev conventional power-split seed-series seed-parallel p2)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
gcc -O2 -o "$tmp/limit" "$shared/bench/limit.c" -lm
udds="$shared/cycles/udds.csv"

median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

printf '%-14s %8s %16s %16s %16s %16s %10s\n' vehicle proxy_us us_per_cycle us_per_balanced \
    us_load forward_10ms_ms dynamic_ms
for v in "${vehicles[@]}"; do
    : > "$tmp/p"; : > "$tmp/c"; : > "$tmp/b"; : > "$tmp/l"; : > "$tmp/f"; : > "$tmp/d"
    for _ in $(seq "$rounds"); do
        "$tmp/limit" "$udds" | awk '{print $1}' >> "$tmp/p"
        build/hevsim bench "$v" --cycle udds --json > "$tmp/j"
        jq -r .us_per_cycle < "$tmp/j" >> "$tmp/c"
        jq -r .us_per_balanced < "$tmp/j" >> "$tmp/b"
        jq -r .us_load < "$tmp/j" >> "$tmp/l"
        "$tmp/limit" "$udds" | awk '{print $1}' >> "$tmp/p"
        build/hevsim bench "$v" --cycle udds --forward --dt 0.01 --runs 3 --json |
            jq -r .us_per_cycle >> "$tmp/f"
        build/hevsim bench "$v" --cycle udds --dynamic --runs 3 --json |
            jq -r .us_per_cycle >> "$tmp/d"
    done
    p=$(median < "$tmp/p")
    c=$(median < "$tmp/c"); b=$(median < "$tmp/b"); l=$(median < "$tmp/l"); f=$(median < "$tmp/f")
    d=$(median < "$tmp/d")
    awk -v v="$v" -v p="$p" -v c="$c" -v b="$b" -v l="$l" -v f="$f" -v d="$d" 'BEGIN {
        printf "%-14s %8.1f %8.0f (%5.1fx) %8.0f (%5.1fx) %8.0f (%5.1fx) %8.1f (%5.0fx) %10.1f\n",
               v, p, c, c / p, b, b / p, l, l / p, f / 1000, f / p, d / 1000 }'
done
echo
build/bench_process build/hevsim 21 "${vehicles[@]}"
