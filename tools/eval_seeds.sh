#!/usr/bin/env bash
# Compare a setting over plans and seeds: runs `meander clean` for every plan × seed, two runs at a
# time (one per core), skips runs whose metrics.json exists, and prints per plan the coverage mean
# with the per-seed values, repeated coverage, runs back within 0.3 m of the dock, collisions,
# parts, path, transit share and time, and the estimate's mean error and shares of time lost.
#
#   tools/eval_seeds.sh OUT HOMING LOCALIZATION "PLANS" "SEEDS" [extra meander clean flags...]
#   e.g. tools/eval_seeds.sh runs/eval/field minwarp filter "studio apartment_a" "1 2 3 4 5 6 7 8 9 10" \
#          --set filter.map_ray_cast=false
#
# PLANS are names under floorplans/ (without .yaml). MEANDER (env) is the binary (default
# build/meander). Five seeds were not enough in session 8: apartment_a gave 90.3 % on seeds 1-5 and
# 73.8 % on seeds 6-10 with the same settings.
set -euo pipefail
if [ $# -lt 5 ]; then sed -n 2,13p "$0" >&2; exit 2; fi
OUT=$1 HOM=$2 LOC=$3 PLANS=$4 SEEDS=$5
shift 5
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${MEANDER:-$ROOT/build/meander}
[ -x "$BIN" ] || { echo "eval_seeds.sh: no meander binary at $BIN (build first, or set MEANDER)" >&2; exit 2; }
mkdir -p "$OUT"
jobs=()
for p in $PLANS; do
  [ -f "$ROOT/floorplans/$p.yaml" ] || { echo "eval_seeds.sh: no plan floorplans/$p.yaml" >&2; exit 2; }
  for s in $SEEDS; do [ -f "$OUT/$p-$s/metrics.json" ] || jobs+=("$p $s"); done
done
EXTRA=""
[ $# -eq 0 ] || EXTRA=$(printf '%q ' "$@")
if [ ${#jobs[@]} -gt 0 ]; then
  printf '%s\n' "${jobs[@]}" | xargs -P2 -L1 bash -c \
    'p=$0; s=$1; "'"$BIN"'" clean "'"$ROOT"'/floorplans/$p.yaml" --homing "'"$HOM"'" --localization "'"$LOC"'" --seed "$s" --out "'"$OUT"'/$p-$s" '"$EXTRA"' > "'"$OUT"'/$p-$s.log" 2>&1 || echo "failed: $p seed $s (see '"$OUT"'/$p-$s.log)" >&2'
fi
python3 - "$OUT" "$PLANS" "$SEEDS" <<'PY'
import json, os, sys
out, plans, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
for p in plans:
    ms = [json.load(open(f)) for s in seeds if os.path.exists(f := f"{out}/{p}-{s}/metrics.json")]
    if not ms:
        print(f"{p}: no finished run"); continue
    n = len(ms)
    mean = lambda k, f=1.0: sum(m[k] for m in ms) / n * f
    print(f"{p:18s} coverage {mean('coverage', 100):5.1f} % [{' '.join('%.1f' % (m['coverage'] * 100) for m in ms)}]"
          f" repeated {mean('repeated', 100):5.1f} % dock {sum(m['dock_error_m'] < 0.3 for m in ms)}/{n}"
          f" collisions {mean('collisions'):.0f} parts {mean('parts'):.0f} path {mean('path_length_m'):.0f} m"
          f" transit {mean('transit_share', 100):.1f} % sim {mean('sim_time_s', 1 / 60):.0f} min wall {mean('wall_time_s'):.0f} s")
    loc = [m['localization_error'] for m in ms if 'localization_error' in m]
    if loc:  # runs with the filter (older metrics.json files have no heading figures)
        line = (f"{'':18s} estimate: mean error {sum(l['mean_position_error_m'] for l in loc) / len(loc):.2f} m,"
                f" > 0.3 m off {100 * sum(l['lost_share'] for l in loc) / len(loc):.1f} % of the time")
        if all('heading_lost_share' in l for l in loc):
            lost = [l['heading_lost_share'] for l in loc]
            line += (f", heading > 0.3 rad off {100 * sum(lost) / len(loc):.1f} %"
                     f" [{' '.join('%.0f' % (100 * x) for x in lost)}]")
        print(line)
    sw = [m['sweeps'] for m in ms if 'sweeps' in m]
    if sw:  # the final sweeps (metrics.json from session 18 on)
        ends = {}
        for x in sw: ends[x['end']] = ends.get(x['end'], 0) + 1
        print(f"{'':18s} sweeps: {sum(x['count'] for x in sw) / len(sw):.0f} a run, planned {sum(x['planned_m2'] for x in sw) / len(sw):.2f} m^2,"
              f" cleaned {sum(x['cleaned_m2'] for x in sw) / len(sw):.2f} m^2 by the robot's account; ended "
              + ", ".join(f"{k} {v}" for k, v in sorted(ends.items())))
PY
