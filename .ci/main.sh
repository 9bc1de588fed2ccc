#!/usr/bin/env bash
# The main job: set up, build, and run the paper's experiments (Sec. III) on the built-in
# robot and crawl: the graph from 100 open-loop executions, open-loop vs graph replay for
# 4 minutes in each condition, the servo-noise study. Writes results/results.md (our numbers
# beside the paper's), results/results.json and the graph files. Pass --quick for a short run.
set -euo pipefail
cd "$(dirname "$0")/.."
.ci/setup.sh release
build/release/app/sensegraph paper --out results "$@"
