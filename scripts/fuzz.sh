#!/usr/bin/env bash
# fuzz.sh [SECONDS] [HARNESS...]: builds the libFuzzer harnesses (build-fuzz,
# clang, -DHEV_FUZZ=ON) and runs each for SECONDS (default 60) over its seed
# corpora (data/, the shared cycles read in place) with its dictionary.
# New inputs are kept in build-fuzz/corpus/<harness> (so a later run goes on
# from there), crashes in build-fuzz/fuzz-artifacts/. Prints each harness's
# executions per second; exits non-zero when one finds a crash, leak, hang
# or undefined behaviour. Harnesses: yaml cycle set (default: all three).
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(yaml cycle set)

CC=clang cmake -S . -B build-fuzz -DHEV_FUZZ=ON >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}" >/dev/null

d=data
shared=../shared/cycles
declare -A seeds=(
  [yaml]="$d/vehicles $d/engines $d/motors $d/batteries $d/ultracaps $d/transmissions $d/ecvt $d/chemistries"
  [cycle]="$d/cycles $shared"
  [set]="tests/fuzz/set_seeds"
)
mkdir -p build-fuzz/fuzz-artifacts
status=0
for h in "${harnesses[@]}"; do
  corpus=build-fuzz/corpus/$h
  mkdir -p "$corpus"
  dirs=()
  for s in ${seeds[$h]}; do [ -d "$s" ] && dirs+=("$s"); done
  log=build-fuzz/fuzz-$h.log
  echo "fuzz.sh: fuzz_$h for ${secs}s (log $log)"
  if ! build-fuzz/fuzz_"$h" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
      -dict=tests/fuzz/"$h".dict -artifact_prefix=build-fuzz/fuzz-artifacts/fuzz_"$h"- \
      -print_final_stats=1 "$corpus" "${dirs[@]}" >"$log" 2>&1; then
    echo "fuzz.sh: fuzz_$h FOUND A PROBLEM (see $log and build-fuzz/fuzz-artifacts/)"
    status=1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1)
  echo "fuzz.sh: fuzz_$h: ${runs:-?} executions, ${rate:-?} exec/s, $cov"
done
exit $status
