#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with ctest: the release build (warnings as
# errors), the same suite under AddressSanitizer + UndefinedBehaviorSanitizer, the threaded
# tests under ThreadSanitizer, and every fuzz target over its seed corpus plus a short
# mutation run (docs/fuzzing.md). Prints each stage's wall time at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

timings=()
# stage NAME COMMAND...: runs the command and records its wall time.
stage() {
  local name="$1" start=$SECONDS
  shift
  "$@"
  timings+=("$(printf '%-22s %5d s' "$name" $((SECONDS - start)))")
}

stage "release build" .ci/setup.sh release
stage "release tests" ctest --preset release
stage "asan build" .ci/setup.sh asan
stage "asan tests" ctest --preset asan
stage "tsan build" .ci/setup.sh tsan
stage "tsan tests" ctest --preset tsan
stage "fuzz build" .ci/setup.sh fuzz
stage "fuzz corpora" tests/fuzz/run_corpus.sh build/fuzz 20

echo "CI stages (wall time):"
printf '  %s\n' "${timings[@]}"
echo "  total                  $SECONDS s"
