#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/: the scenario reader and the learnt.json reader)
# with clang under ASan and UBSan into build-fuzz/, then runs each for SECONDS (default 60)
# from its seed corpus. Exits 1 if any target crashed, leaked, hung or hit undefined
# behaviour; the input is kept in build-fuzz/crashes/TARGET/ and goes into
# tests/data/fuzz_regressions/TARGET/ (replayed by ctest) once the bug is fixed.
# Usage: tools/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
jobs=${PILSIM_JOBS:-2}
dir=build-fuzz
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
if [ -f "$dir/CMakeCache.txt" ]; then gen=(); fi
CC=clang CXX=clang++ cmake -S . -B "$dir" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPILSIM_FUZZ=ON -DPILSIM_TESTS=OFF -DPILSIM_BENCH=OFF >/dev/null
cmake --build "$dir" -j "$jobs" --target fuzz_scenario fuzz_learnt

status=0
for target in scenario learnt; do
  corpus=$dir/corpus/$target    # what the fuzzer finds; the seed folders are only read
  crashes=$dir/crashes/$target
  mkdir -p "$corpus" "$crashes"
  seeds=(tests/data/fuzz_regressions/$target)
  case $target in
    scenario) seeds+=(assets/scenes tests/data/bad_scenarios) ;;
    learnt) seeds+=(tests/fuzz/seeds/learnt tests/data/bad_scenarios/ref) ;;
  esac
  echo "fuzz: fuzz_$target for $secs s"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1 \
       UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
       "$dir/fuzz_$target" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
         -dict=tests/fuzz/json.dict -artifact_prefix="$crashes/" -print_final_stats=1 \
         "$corpus" "${seeds[@]}" > "$dir/fuzz_$target.log" 2>&1; then
    tail -60 "$dir/fuzz_$target.log"
    echo "fuzz: FAIL: fuzz_$target crashed; the input: $(ls "$crashes" | head -3 | sed "s|^|$crashes/|")"
    echo "fuzz: fix the bug, then add the input to tests/data/fuzz_regressions/$target/"
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$dir/fuzz_$target.log" | tr '\n' ' '
    echo
  fi
done
exit $status
