#!/usr/bin/env bash
# property.sh [RUNS] [SEED] - the random-vehicle property test at any size
# (tests/test_property.c; the suite runs 300): random valid vehicles over
# random cycles, every strategy, both modes; asserts no crash, no NaN, the
# audit <= 1e-9 and repeatable results, and prints the residual distribution.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/test_property ] || { cmake -S . -B build >/dev/null && cmake --build build -j"$(nproc)" --target test_property; }
HEV_PROPERTY_RUNS=${1:-2000} HEV_PROPERTY_SEED=${2:-20240613} ./build/test_property
