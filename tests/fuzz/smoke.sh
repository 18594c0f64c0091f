#!/usr/bin/env bash
# smoke.sh HARNESS DICT RUNS SEED_DIR...: a short, fixed fuzz run (the test
# suite's smoke stage): RUNS executions from seed 1 over the seed corpora,
# new inputs kept in a scratch directory that is removed afterwards, crash
# artifacts written under the build tree. Fails when the harness finds a
# crash, leak, hang (-timeout) or undefined behaviour.
set -euo pipefail
bin=$1 dict=$2 runs=$3
shift 3
work=$(mktemp -d "$(dirname "$bin")/fuzz-smoke.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$bin")/fuzz-artifacts"
seeds=()
for d in "$@"; do [ -d "$d" ] && seeds+=("$d"); done
"$bin" -seed=1 -runs="$runs" -timeout=10 -rss_limit_mb=2048 -dict="$dict" \
  -artifact_prefix="$(dirname "$bin")/fuzz-artifacts/$(basename "$bin")-" \
  -print_final_stats=1 "$work" "${seeds[@]}" 2>&1 | tail -n 25
echo "$(basename "$bin"): smoke run of $runs executions passed"
