#!/usr/bin/env bash
# Benchmark, not a test (minutes per world): teaches each test world in the simulator and
# repeats it from an offset start under a plain, a lighting and a gravel pass (no stored
# experience), then prints each world's summary table (outcome, localized %, longest
# dropout, lateral error against ground truth). Exit status 0 only if every pass completed.
#   bash scripts/bench_worlds.sh [--out DIR] [--lateral M] [--heading DEG] [--passes LIST] [WORLD...]
# Defaults: build/bench-worlds, 0.5 m, 10 deg, plain,lighting,gravel, the five test worlds.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/bench-worlds lateral=0.5 heading=10 passes=plain,lighting,gravel worlds=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --lateral) lateral=$2; shift 2 ;;
    --heading) heading=$2; shift 2 ;;
    --passes) passes=$2; shift 2 ;;
    *) worlds+=("$1"); shift ;;
  esac
done
[ ${#worlds[@]} -gt 0 ] || worlds=(dusk-gravel noon-meadow morning-road overcast-quarry yard)
vtr=build/current/apps/vtr/vtr
[ -x "$vtr" ] || { echo "bench_worlds: $vtr not built (run scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
failed=0
for w in "${worlds[@]}"; do
  dir="$out/${w//[:\/]/_}"
  echo "== $w (start $lateral m, $heading deg; passes $passes) -> $dir"
  if ! "$vtr" demo --out "$dir" --overwrite --world "$w" --passes "$passes" \
      --start-lateral "$lateral" --start-heading "$heading" >"$dir.log" 2>&1; then
    failed=$((failed + 1))
  fi
  # The demo's last summary table (from its header line to the wall-time line).
  awk '/^repeat  /{table=""} {table=table $0 "\n"} /^demo wall time/{printf "%s", table}' \
    "$dir.log" || true
  tail -2 "$dir.log"
done
echo "bench_worlds: ${#worlds[@]} worlds, $failed with a pass that did not complete"
[ "$failed" -eq 0 ]
