#!/usr/bin/env bash
# Builds vtr with AddressSanitizer + UndefinedBehaviorSanitizer (preset sanitize) and runs the
# tests under them. Any sanitizer report fails the test it happens in (exit codes 86/87, so a
# report is never mistaken for a refusal the CLI test expects). Leaks in Mesa's software
# renderer are suppressed (scripts/lsan.supp); leaks in vtr are not.
#
# Usage: bash scripts/sanitize.sh [--quick]   (after scripts/setup.sh)
#   (default)  every test except the long closed-loop runs (EXCLUDE below, which the Release
#              suite runs): all modules, the CLI's bad-input cases, the renderer.
#   --quick    CI's subset: the tests of the modules a robot runs frame by frame, from images
#              to commands (QUICK_MODULES). The readers of files (map store, datasets, config,
#              rig, world) are left to the fuzz targets, which run them under ASan + UBSan
#              (scripts/fuzz.sh), and to the full run; so are eval, the simulator and the CLI.
# Built at -O1 -g1 (the preset): half the compile time of -O2 -g, line numbers in reports.
set -euo pipefail
cd "$(dirname "$0")/.."
QUICK_MODULES="core geometry camera vision odometry localization control navigation runtime session"
EXCLUDE="Example|SimPasses|LiveCamera|RawRecording"

cmake --preset sanitize >/dev/null
labels=""
if [ "${1:-}" = "--quick" ]; then
  targets=()
  for m in $QUICK_MODULES; do targets+=("vtr_${m}_tests"); done
  cmake --build --preset sanitize -j "$(nproc)" --target "${targets[@]}"
  labels="^($(echo "$QUICK_MODULES" | tr ' ' '|'))\$"
else
  cmake --build --preset sanitize -j "$(nproc)"
fi

export ASAN_OPTIONS="exitcode=86:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="exitcode=87:halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export MESA_SHADER_CACHE_DISABLE=true
args=(--test-dir build/sanitize --output-on-failure -j "$(nproc)" --timeout 900 -E "$EXCLUDE")
[ -n "$labels" ] && args+=(-L "$labels")
ctest "${args[@]}"
echo "[sanitize] ASan + UBSan ${1:+($1) }tests clean (excluded: $EXCLUDE${labels:+; modules: $QUICK_MODULES})"
