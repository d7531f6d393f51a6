#!/bin/bash
# Runs `meander clean` on every public plan in ../shared/data (HouseExpo JSON, ROS maps, IPA
# images), two at a time, and prints one line per plan from its metrics.json.
#   tools/run_public_plans.sh [OUT=runs/public] [SEED=1] [extra meander clean flags...]
# The IPA images are 43-60 m across: they get --resolution 0.05 --free-above 250 and a belief
# map of +-40 m. Plans larger than about 150 m^2 run into cleaner.max_sim_time (6 h).
# MEANDER_DATA overrides the data folder, MEANDER the binary (default build/meander).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/public}
seed=${2:-1}
shift $(( $# > 2 ? 2 : $# ))
data=${MEANDER_DATA:-../shared/data}
[ -d "$data" ] || { echo "no $data: nothing to run" >&2; exit 0; }
mkdir -p "$out"
{
  for f in "$data"/houseexpo/*.json; do if [ -e "$f" ]; then echo "$(basename "$f" .json) $f"; fi; done
  for f in "$data"/maps/*.yaml; do if [ -e "$f" ]; then echo "$(basename "$f" .yaml) $f"; fi; done
  for f in "$data"/ipa/*.png; do
    if [ -e "$f" ]; then echo "$(basename "$f" .png) $f --resolution 0.05 --free-above 250 --set cleaner.belief_extent=40"; fi
  done
} | xargs -P 2 -L1 sh -c 'name=$0; '"${MEANDER:-./build/meander}"' clean "$@" --out "'"$out"'/$name" --seed '"$seed"' '"$*"' > "'"$out"'/$name.log" 2>&1; echo "$name exit $?"'
for m in "$out"/*/metrics.json; do
  python3 -c "import json,sys; m=json.load(open(sys.argv[1])); print('%-40s cleanable %7.1f m2  coverage %5.1f %%  repeated %5.1f %%  parts %3d  dock error %.2f m  %5.0f min' % (sys.argv[1].split('/')[-2], m['cleanable_m2'], 100*m['coverage'], 100*m['repeated'], m['parts'], m['dock_error_m'], m['sim_time_s']/60))" "$m"
done
