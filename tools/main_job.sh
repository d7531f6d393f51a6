#!/usr/bin/env bash
# Sets up, builds, and runs the main job: a whole-apartment cleaning run on a shipped apartment,
# writing its coverage map and the other outputs to runs/<plan>/.
#   tools/main_job.sh [PLAN] [OUT] [extra meander clean flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target meander
plan=${1:-floorplans/family_apartment.yaml}
out=${2:-runs/$(basename "${plan%.*}")}
shift $(( $# > 2 ? 2 : $# ))
./build/meander show "$plan" --out "$out/floorplan.png"
# Frames of an earlier run would mix with this one's.
rm -rf "$out/frames"
./build/meander clean "$plan" --out "$out" --homing minwarp --frames "$out/frames" --frame-interval 120 "$@"
echo "main job: coverage map $out/coverage.png, metrics $out/metrics.json, frames $out/frames/, summary:"
cat "$out/summary.txt"
