#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (release preset) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
.ci/setup.sh release
ctest --preset release
