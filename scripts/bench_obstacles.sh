#!/usr/bin/env bash
# Benchmark, not a test (about a minute per repeat): teaches each world in the simulator, then
# repeats it once per seed with a new obstacle on the route (`--changes obstacle`: a seeded box
# or rock, on flat ground or a slope) and prints one row per repeat: the obstacle, whether the
# rover stopped for it, collisions and the closest approach of its body. The rover should stop
# at least 0.5 m before contact every time, with no collision. Each repeat ends stopped for
# the obstacle after obstacles.wait_timeout_s (3 s here).
#   bash scripts/bench_obstacles.sh [--out DIR] [--seeds N] [--changes obstacle] [WORLD...]
# Defaults: build/bench-obstacles, 12 seeds, paper-route and yard.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/bench-obstacles seeds=12 changes=obstacle worlds=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --changes) changes=$2; shift 2 ;;
    *) worlds+=("$1"); shift ;;
  esac
done
[ ${#worlds[@]} -gt 0 ] || worlds=(paper-route yard)
vtr=build/current/apps/vtr/vtr
[ -x "$vtr" ] || { echo "bench_obstacles: $vtr not built (run scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
printf 'repeat:\n  obstacles:\n    wait_timeout_s: 3.0\n' >"$out/config.yaml"
config="$out/config.yaml"
bad=0 runs=0
for w in "${worlds[@]}"; do
  map="$out/${w//[:\/]/_}.vtrmap"
  if [ ! -f "$map" ]; then
    echo "== teaching $w -> $map"
    "$vtr" teach --sim "$w" --map "$map" >"$map.log" 2>&1
  fi
  for seed in $(seq 1 "$seeds"); do
    log="$out/${w//[:\/]/_}-$seed.log"
    "$vtr" repeat --map "$map" --sim "$w" --changes "$changes" --seed "$seed" --no-experience \
      --config "$config" --log "$out/${w//[:\/]/_}-$seed.csv" >"$log" 2>&1 || true
    obstacle=$(sed -n 's/^obstacle: //p' "$log" | head -1)
    result=$(sed -n 's/^    obstacles: //p' "$log" | head -1)
    stop=$(sed -n 's/^    stop: //p' "$log" | head -1)
    printf '%-12s seed %2d | %s\n    %s | %s\n' "$w" "$seed" "$obstacle" "${result:-no obstacle line}" \
      "${stop:-completed}"
    runs=$((runs + 1))
    closest=$(sed -n 's/.*closest approach \([0-9.]*\) m.*/\1/p' <<<"$result")
    collisions=$(sed -n 's/.* \([0-9]*\) collisions.*/\1/p' <<<"$result")
    if [ -z "$closest" ] || [ "${collisions:-1}" != 0 ] || awk "BEGIN{exit !($closest < 0.5)}"; then
      bad=$((bad + 1))
    fi
  done
done
echo "bench_obstacles: $runs repeats, $bad with a collision or a stop closer than 0.5 m"
[ "$bad" -eq 0 ]
