#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with ctest: the release build (warnings as
# errors), the same suite under AddressSanitizer + UndefinedBehaviorSanitizer, the threaded
# tests under ThreadSanitizer, and every fuzz target over its seed corpus plus a short
# mutation run (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
.ci/setup.sh release
ctest --preset release
.ci/setup.sh asan
ctest --preset asan
.ci/setup.sh tsan
ctest --preset tsan
.ci/setup.sh fuzz
tests/fuzz/run_corpus.sh build/fuzz 20
