#!/usr/bin/env bash
# Benchmark, not a test (a minute or two per repeat): teaches each world in the simulator
# once, then repeats it under each set of changes from each start offset with no stored
# experience, and prints one row per repeat: the outcome, the localized share, how visual
# odometry's motion was had (frames tracked, predicted by the command, lost), the largest
# difference of the estimated heading from the true one on a frame VO tracked (head, deg), and
# the start search's processing time (st_ms: the frames up to the first localized one). Exit status 0 only if every repeat completed.
#   bash scripts/bench_night.sh [--out DIR] [--changes LIST] [--starts LIST] [WORLD...]
# LIST entries are separated by spaces: --changes "lowlight blur lighting,gravel,objects,blur,lowlight"
# --starts "0.5/10 -1.0/-15" (lateral m / heading deg). Defaults: build/bench-night, lowlight
# and blur, 0.5/10, paper-route and the five test worlds. VTR=path: another build.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/bench-night changes="lowlight blur" starts="0.5/10" worlds=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --changes) changes=$2; shift 2 ;;
    --starts) starts=$2; shift 2 ;;
    *) worlds+=("$1"); shift ;;
  esac
done
[ ${#worlds[@]} -gt 0 ] ||
  worlds=(paper-route dusk-gravel noon-meadow morning-road overcast-quarry yard)
vtr=${VTR:-build/current/apps/vtr/vtr}
[ -x "$vtr" ] || { echo "bench_night: $vtr not built (run scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
failed=0 runs=0
printf '%-16s %-40s %-10s %-9s %6s %6s %6s %5s %6s %6s\n' world changes start outcome 'loc%' \
  tracked predict lost 'head' 'st_ms'
for w in "${worlds[@]}"; do
  name=${w//[:\/]/_}
  map="$out/$name.vtrmap"
  if [ ! -f "$map" ]; then
    echo "== teaching $w -> $map"
    "$vtr" teach --sim "$w" --map "$map" >"$map.log" 2>&1
  fi
  for c in $changes; do
    for st in $starts; do
      lateral=${st%/*} heading=${st#*/}
      base="$out/$name-${c//,/+}-${lateral}_${heading}"
      "$vtr" repeat --map "$map" --sim "$w" --changes "$c" --no-experience --lateral "$lateral" \
        --heading "$heading" --log "$base.csv" --summary "$base.json" >"$base.log" 2>&1 || true
      runs=$((runs + 1))
      row=$(python3 - "$base.csv" "$base.json" <<'PY'
import csv, json, sys
try:
    s = json.load(open(sys.argv[2]))["repeats"][0]
except Exception as e:
    print("refused", "", "", "", "", "", "")
    sys.exit()
rows = list(csv.DictReader(open(sys.argv[1])))
states = [r["vo_state"] for r in rows if r["status"] == "processed"]
first = next((i for i, r in enumerate(rows) if r["localized"] == "1"), len(rows))
start_ms = sum(float(r["total_ms"] or 0) for r in rows[:first + 1])
print("completed" if s["completed"] else "STOPPED", "%.1f" % s["localized_percent"],
      states.count("tracked"), states.count("predicted"), states.count("lost"),
      "%.1f" % s["vo_tracked_heading_error_max_deg"], "%.0f" % start_ms)
PY
)
      read -r outcome loc tracked predicted lost head start <<<"$row"
      printf '%-16s %-40s %-10s %-9s %6s %6s %6s %5s %6s %6s\n' "$w" "$c" "$st" "$outcome" \
        "$loc" "$tracked" "$predicted" "$lost" "$head" "$start"
      [ "$outcome" = completed ] || {
        failed=$((failed + 1))
        sed -n 's/^    stop: /    stop: /p' "$base.log" | head -1
      }
    done
  done
done
echo "bench_night: $runs repeats, $failed did not complete"
[ "$failed" -eq 0 ]
