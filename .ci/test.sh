#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with ctest: the release build (warnings as
# errors), then the same suite under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
.ci/setup.sh release
ctest --preset release
.ci/setup.sh asan
ctest --preset asan
