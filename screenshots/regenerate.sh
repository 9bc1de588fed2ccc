#!/usr/bin/env bash
# Regenerates every image in screenshots/ with the program itself (headless, OSMesa): robot
# renders from `sensegraph snapshot`, the paper's figures from `sensegraph paper --quick`, and
# the desktop app's pictures from `sensegraph gui --headless` running screenshots/gui_tour.txt.
# Usage: screenshots/regenerate.sh [BUILD_DIR]   (default build/release; builds nothing)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/release}/app/sensegraph"
out=screenshots
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$bin" snapshot --motion assets/motions/crawl.json --time 6 --out "$out/crawl_flat.png"
"$bin" snapshot --motion assets/motions/crawl.json --time 6 --color fsr --camera side \
  --out "$out/crawl_fsr.png"
"$bin" snapshot --motion assets/motions/crawl.json --condition rough --time 6 \
  --out "$out/crawl_rough.png"
"$bin" snapshot --motion assets/motions/crawl.json --condition slope=20 --time 6 \
  --out "$out/crawl_slope.png"
"$bin" snapshot --motion assets/motions/turn_over.json --time 4.5 --out "$out/turn_over.png"

"$bin" gui --headless --script screenshots/gui_tour.txt >/dev/null

"$bin" paper --quick --out "$work/paper" >/dev/null
for f in fig2_graph fig3_postures fig4_flat fig4_mass_0.5 velocity_bars velocity_flat decisions; do
  cp "$work/paper/$f.png" "$out/$f.png"
done
cp "$work/paper/results.md" "$out/results_quick.md"
# The tour edits crawl.json without saving; its autosave beside the asset is not wanted.
rm -f assets/motions/.crawl.json.autosave.json
echo "screenshots regenerated in $out/"
