#!/usr/bin/env bash
# Benchmark, not a test (about a minute per repeat): teaches each world in the simulator, then
# repeats it once per seed with a new obstacle on the route (`--changes obstacle`: a seeded box
# or rock, on flat ground or a slope) and prints one row per repeat: the obstacle, whether the
# rover stopped for it, collisions and the closest approach of its body. The rover should stop
# at least 0.5 m before contact every time, with no collision. Each repeat ends stopped for
# the obstacle after obstacles.wait_timeout_s (3 s here).
# With --changes obstacle-side the object stands off to one side and leaves room: the rover
# should go around it (a detour), never touch it, be back within 0.10 m of the taught path
# less than 5 m past it, and complete the route. The row adds the detours and where it was
# back on the path; the last lines give the cost per frame of the check and of the planner.
#   bash scripts/bench_obstacles.sh [--out DIR] [--seeds N] [--first K] [--changes obstacle]
#                                   [WORLD...]
# Defaults: build/bench-obstacles, 12 seeds from 1, paper-route and yard.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/bench-obstacles seeds=12 first=1 changes=obstacle worlds=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --first) first=$2; shift 2 ;;
    --changes) changes=$2; shift 2 ;;
    *) worlds+=("$1"); shift ;;
  esac
done
[ ${#worlds[@]} -gt 0 ] || worlds=(paper-route yard)
vtr=${VTR:-build/current/apps/vtr/vtr}  # VTR=path: another build
[ -x "$vtr" ] || { echo "bench_obstacles: $vtr not built (run scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
# The stop on its own for `obstacle` (detours off: an object centred on the path that happens
# to leave room is not gone around), detours on for obstacle-side.
config="$out/config-$changes.yaml"
detour=false
[ "$changes" = obstacle-side ] && detour=true
printf 'repeat:\n  obstacles:\n    wait_timeout_s: 3.0\n    detour:\n      enabled: %s\n' "$detour" \
  >"$config"
bad=0 runs=0
for w in "${worlds[@]}"; do
  map="$out/${w//[:\/]/_}.vtrmap"
  if [ ! -f "$map" ]; then
    echo "== teaching $w -> $map"
    "$vtr" teach --sim "$w" --map "$map" >"$map.log" 2>&1
  fi
  for seed in $(seq "$first" $((first + seeds - 1))); do
    log="$out/${w//[:\/]/_}-$changes-$seed.log"
    "$vtr" repeat --map "$map" --sim "$w" --changes "$changes" --seed "$seed" --no-experience \
      --config "$config" --log "${log%.log}.csv" >"$log" 2>&1 || true
    obstacle=$(sed -n 's/^obstacle: //p' "$log" | head -1)
    result=$(sed -n 's/^    obstacles: //p' "$log" | head -1)
    stop=$(sed -n 's/^    stop: //p' "$log" | head -1)
    printf '%-12s seed %2d | %s\n    %s | %s\n' "$w" "$seed" "$obstacle" "${result:-no obstacle line}" \
      "${stop:-completed}"
    runs=$((runs + 1))
    closest=$(sed -n 's/.*closest approach \([0-9.]*\) m.*/\1/p' <<<"$result")
    collisions=$(sed -n 's/.* \([0-9]*\) collisions.*/\1/p' <<<"$result")
    if [ "$changes" = obstacle-side ]; then  # around it, back on the path, to the end
      rejoin=$(sed -n 's/.*back on the path \([0-9.]*\) m past it.*/\1/p' <<<"$result")
      detours=$(sed -n 's/.* \([0-9]*\) detours.*/\1/p' <<<"$result")
      if [ -n "$stop" ] || [ "${collisions:-1}" != 0 ] || [ "${detours:-0}" = 0 ] ||
        [ -z "$rejoin" ] || awk "BEGIN{exit !($rejoin > 5.0)}"; then
        bad=$((bad + 1))
      fi
    elif [ -z "$closest" ] || [ "${collisions:-1}" != 0 ] || awk "BEGIN{exit !($closest < 0.5)}"; then
      bad=$((bad + 1))
    fi
  done
done
# Cost per frame of the check (planning included) and of the planner on frames it planned.
python3 - "$out" "$changes" <<'PY'
import csv, glob, statistics, sys
check, plan = [], []
for f in glob.glob(f"{sys.argv[1]}/*-{sys.argv[2]}-*.csv"):
    for row in csv.DictReader(open(f)):
        if row.get("obstacle_state") in ("clear", "slowing", "stopped", "detouring"):
            check.append(float(row["obstacle_check_ms"]))
            if float(row["detour_plan_ms"]) > 0: plan.append(float(row["detour_plan_ms"]))
def line(name, v):
    if not v: return print(f"{name}: no frames")
    v.sort()
    print(f"{name}: {len(v)} frames, median {statistics.median(v):.3f} ms, "
          f"p95 {v[int(0.95 * (len(v) - 1))]:.3f} ms, max {v[-1]:.3f} ms")
line("obstacle check per frame", check)
line("detour planner, frames it planned", plan)
PY
if [ "$changes" = obstacle-side ]; then
  echo "bench_obstacles: $runs repeats, $bad with a collision, no detour, not back on the path within 5 m or not completed"
else
  echo "bench_obstacles: $runs repeats, $bad with a collision or a stop closer than 0.5 m"
fi
[ "$bad" -eq 0 ]
