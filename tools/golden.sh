#!/usr/bin/env bash
# Golden outputs: the defaults and every shipped config on 3 plans x 2 seeds (noise-model homing,
# the particle filter), hashed: coverage.pgm and summary.txt without its timing words. A
# refactoring step must leave them unchanged; a behaviour change shows which runs it moved.
#   tools/golden.sh write [FILE]    run everything and write the hashes (default tools/golden.txt)
#   tools/golden.sh check [FILE]    run everything and compare with FILE; exit 1 on a difference
# MEANDER (env) is the binary (default build/meander); OUT (env) the run folder (/tmp/meander-golden).
set -euo pipefail
mode=${1:-check}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
file=${2:-$ROOT/tools/golden.txt}
BIN=${MEANDER:-$ROOT/build/meander}
[ -x "$BIN" ] && BIN=$(cd "$(dirname "$BIN")" && pwd)/$(basename "$BIN")
OUT=${OUT:-/tmp/meander-golden}
[ -x "$BIN" ] || { echo "golden.sh: no meander binary at $BIN (build first, or set MEANDER)" >&2; exit 2; }
case "$mode" in write|check) ;; *) sed -n 2,8p "$0" >&2; exit 2 ;; esac
variants=("defaults:")
for c in "$ROOT"/configs/*.yaml; do
  grep -q '^cleaner:' "$c" && variants+=("$(basename "${c%.yaml}"):--config configs/$(basename "$c")")
done
jobs=()
for v in "${variants[@]}"; do
  for p in studio apartment_a family_apartment; do
    for s in 1 2; do jobs+=("${v%%:*} $p $s ${v#*:}"); done
  done
done
mkdir -p "$OUT"
run_one() {
  local name=$1 plan=$2 seed=$3
  shift 3
  (cd "$ROOT" && "$BIN" clean "floorplans/$plan.yaml" --out "$OUT/$name-$plan-$seed" --seed "$seed" "$@" \
    > "$OUT/$name-$plan-$seed.log" 2>&1) || echo "golden.sh: $name $plan $seed failed (see $OUT/$name-$plan-$seed.log)" >&2
}
export -f run_one
export BIN ROOT OUT
printf '%s\n' "${jobs[@]}" | xargs -d '\n' -P"$(nproc)" -I{} bash -c 'run_one {}'
result=$(mktemp)
for j in "${jobs[@]}"; do
  read -r name plan seed _ <<< "$j"
  d="$OUT/$name-$plan-$seed"
  cov=$(md5sum < "$d/coverage.pgm" | cut -d' ' -f1)
  sum=$(sed -E 's/ simulated in [0-9.]+ s/ simulated/' "$d/summary.txt" | md5sum | cut -d' ' -f1)
  echo "$name $plan $seed coverage.pgm $cov summary.txt $sum" >> "$result"
done
if [ "$mode" = write ]; then
  mv "$result" "$file"
  echo "golden.sh: wrote $(wc -l < "$file") runs to $file"
else
  if diff "$file" "$result"; then echo "golden.sh: all $(wc -l < "$result") runs as in $file"; rm -f "$result"
  else echo "golden.sh: runs differ from $file (above)" >&2; rm -f "$result"; exit 1; fi
fi
