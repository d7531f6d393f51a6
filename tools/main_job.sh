#!/usr/bin/env bash
# Sets up, builds, and runs the main job on a shipped apartment, writing its results to runs/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target meander
plan=${1:-floorplans/apartment_a.yaml}
out=${2:-runs/apartment_a}
mkdir -p "$out"
./build/meander show "$plan" --out "$out/plan.png"
./build/meander render "$plan" --out "$out/dock_view.png"
echo "main job: wrote $out/plan.png and $out/dock_view.png"
