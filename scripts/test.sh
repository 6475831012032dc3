#!/usr/bin/env bash
# The README's test command: installs what is missing, builds agm (Release, warnings as
# errors) with its tests and benchmarks, and runs the whole suite. Exits non-zero on any
# failure.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
agm_install_deps

jobs="${AGM_JOBS:-2}"
build="${AGM_BUILD_DIR:-build}"

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DAGM_WARNINGS_AS_ERRORS=ON
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"
