#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds Release and runs every test through ctest,
# then runs the unit tests once more under AddressSanitizer and UndefinedBehaviorSanitizer,
# then the fuzz targets (tools/fuzz.sh, clang) for PILSIM_FUZZ_SECONDS each (default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
ctest --test-dir build --output-on-failure -j 2
bash tools/build.sh asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j 2 -L unit
bash tools/fuzz.sh "${PILSIM_FUZZ_SECONDS:-60}"
