#!/usr/bin/env bash
# Sets up (Debian packages), builds with warnings as errors, and runs every test.
#   tools/test.sh              the normal build in build/
#   tools/test.sh --sanitize   the same under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh

build=build
flags=(-DCMAKE_BUILD_TYPE=Release -DMEANDER_WERROR=ON)
if [ "${1:-}" = "--sanitize" ]; then
  build=build-asan
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEANDER_WERROR=ON -DMEANDER_SANITIZE=ON -DMEANDER_BUILD_BENCHMARKS=OFF)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
jobs=$(nproc)
cmake -S . -B "$build" -G Ninja "${flags[@]}"
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"
