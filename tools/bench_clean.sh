#!/usr/bin/env bash
# Whole-run benchmark of `meander clean` (issue 5): wall time against simulated time, and the
# planner's decision times, for one plan over several seeds, one run at a time (one core each).
#   tools/bench_clean.sh [PLAN] [SEEDS] [HOMING] [extra meander clean flags...]
#   defaults: floorplans/apartment_a.yaml "1 2 3" minwarp
# Needs a Release build in build/ (tools/test.sh or tools/main_job.sh make one). Prints one
# markdown table row per seed and the mean; the run folders go to a temporary directory.
set -euo pipefail
cd "$(dirname "$0")/.."
plan=${1:-floorplans/apartment_a.yaml}
seeds=${2:-1 2 3}
homing=${3:-minwarp}
shift $(( $# > 3 ? 3 : $# ))
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| plan | homing | seed | simulated [min] | wall [s] | real-time factor | decisions | decision mean [ms] | decision max [ms] | OMPL total [s] |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for s in $seeds; do
  ./build/meander clean "$plan" --homing "$homing" --seed "$s" --out "$tmp/$s" "$@" > /dev/null 2>&1
  python3 - "$tmp/$s/metrics.json" "$plan" "$homing" "$s" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
print("| %s | %s | %s | %.1f | %.1f | %.0f× | %d | %.1f | %.1f | %.2f |" % (
    sys.argv[2], sys.argv[3], sys.argv[4], m["sim_time_s"] / 60, m["wall_time_s"],
    m["sim_time_s"] / m["wall_time_s"], m["planner_decisions"], 1e3 * m["planner_decision_mean_s"],
    1e3 * m["planner_decision_max_s"], m["ompl_total_s"]))
PY
done
