#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (every agm library in that build is
# instrumented too: AddressSanitizer, UndefinedBehaviorSanitizer, fuzzer coverage) and runs
# each target for SECONDS (default 60) on a working corpus seeded from the committed one in
# tests/fuzz/corpus/<target>. A crash, leak, sanitizer report, timeout or out-of-memory fails
# the run; the input that caused it is kept as <build>/artifacts/<target>-*.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 600 fuzz_agm_file
#
# Environment: AGM_FUZZ_BUILD_DIR (default build-fuzz), AGM_JOBS (default 2: targets run two
# at a time), AGM_FUZZ_RUNS
# (stop each target after this many inputs, or SECONDS, whichever comes first).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
agm_install_deps

seconds="${1:-60}"
if [ $# -gt 0 ]; then shift; fi
all_targets=(fuzz_agm_file fuzz_world_file fuzz_simulation fuzz_carmen_log fuzz_ros_map fuzz_insert_scan)
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=("${all_targets[@]}"); fi
jobs="${AGM_JOBS:-2}"
build="${AGM_FUZZ_BUILD_DIR:-build-fuzz}"

# -O1 with line tables (-g1) and without NDEBUG: asserts stay on and stack traces name lines.
# Tests, benchmarks and the CLI are not needed here. A folder that is a fuzz build already
# (scripts/test.sh's sanitizer build, which has the tests too) keeps its configuration.
if ! grep -q '^AGM_BUILD_FUZZ:BOOL=ON$' "$build/CMakeCache.txt" 2>/dev/null; then
  cmake -S . -B "$build" $(agm_generator_args "$build") -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DAGM_BUILD_FUZZ=ON \
    -DAGM_BUILD_TESTS=OFF -DAGM_BUILD_BENCH=OFF -DAGM_BUILD_TOOLS=OFF -DAGM_BUILD_PYTHON=OFF \
    -DAGM_INSTALL=OFF >/dev/null
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
mkdir -p "$build/artifacts" "$build/logs"
# Runs one target on its working corpus; its exit status goes to $build/logs/<target>.status.
fuzz_one() {
  local target="$1" seeds="tests/fuzz/corpus/$1" work="$build/corpus/$1" log="$build/logs/$1.log"
  mkdir -p "$work"
  local limits=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                -artifact_prefix="$build/artifacts/$target-")
  if [ -n "${AGM_FUZZ_RUNS:-}" ]; then limits+=(-runs="$AGM_FUZZ_RUNS"); fi
  local status=0
  # The working corpus comes first: libFuzzer adds new inputs there, never to the seeds.
  "$build/tests/fuzz/$target" "${limits[@]}" "$work" "$seeds" >"$log" 2>&1 || status=$?
  echo "$status" > "$build/logs/$target.status"
}

# AGM_JOBS targets at a time (each fuzzer is one process on one core).
running=0
for target in "${targets[@]}"; do
  echo "agm: fuzzing $target for ${seconds} s${AGM_FUZZ_RUNS:+ or $AGM_FUZZ_RUNS inputs} (log: $build/logs/$target.log)"
  fuzz_one "$target" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

failed=()
summary=()
for target in "${targets[@]}"; do
  log="$build/logs/$target.log"
  status=$(cat "$build/logs/$target.status" 2>/dev/null || echo 1)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  time_s=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  if [ "$status" -ne 0 ] || grep -q -E "ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:" "$log"; then
    failed+=("$target")
    summary+=("$(printf '%-18s FAILED after %s inputs; see %s' "$target" "${runs:-?}" "$log")")
    tail -n 40 "$log" >&2
  else
    summary+=("$(printf '%-18s %10s inputs in %s s, no crash, leak or sanitizer report' \
                 "$target" "${runs:-?}" "${time_s:-?}")")
  fi
done
printf '%s\n' "${summary[@]}"
if [ ${#failed[@]} -ne 0 ]; then
  echo "agm: fuzzing failed: ${failed[*]}; inputs in $build/artifacts" >&2
  exit 1
fi
