#!/usr/bin/env bash
# Instructions per frame of the stereo front end + visual odometry, counted by
# valgrind's callgrind over the processing only (images preloaded).
# Usage: bash scripts/bench_instructions.sh [DATASET_DIR]  (default: shared KITTI sequence)
set -euo pipefail
cd "$(dirname "$0")/.."
DATASET="${1:-../shared/data/kitti-raw-2011_09_26_drive_0001}"
BENCH=build/current/benchmarks/vtr_bench_odometry_sequence
[ -x "$BENCH" ] || { echo "build first: bash scripts/setup.sh" >&2; exit 1; }
OUT=$(mktemp /tmp/vtr-callgrind.XXXXXX)
LOG=$(mktemp /tmp/vtr-callgrind-log.XXXXXX)
valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$OUT" "$BENCH" "$DATASET" > "$LOG" 2>/dev/null
frames=$(grep -m1 '^==' "$LOG" | sed -E 's/.*: ([0-9]+) frames.*/\1/')
total=$(callgrind_annotate "$OUT" 2>/dev/null | grep 'PROGRAM TOTALS' | awk '{gsub(",","",$1); print $1}')
echo "dataset: $DATASET"
echo "frames: $frames"
echo "instructions (processing only): $total"
echo "instructions per frame: $((total / frames / 1000000)) M"
rm -f "$OUT" "$LOG"
