#!/usr/bin/env bash
# The main job: set up, build, and run the built-in crawl open-loop for the paper's 4 minutes
# on flat ground and under each of the paper's changed conditions, printing the velocities.
set -euo pipefail
cd "$(dirname "$0")/.."
.ci/setup.sh release
out="${1:-results}"
mkdir -p "$out"
exe=build/release/app/sensegraph
for condition in flat friction=0.1 mass=0.5 slope=20 rough; do
  name="${condition//[=:,]/_}"
  "$exe" play --motion assets/motions/crawl.json --condition "$condition" --duration 240 \
    --json "$out/play_${name}.json"
done
