#!/usr/bin/env bash
# Sets vtr up (packages + Release build), runs the threaded tests under ThreadSanitizer, the
# pipeline's tests under ASan + UBSan (scripts/sanitize.sh --quick), each fuzz target for
# VTR_FUZZ_SECONDS (default 6 s, scripts/fuzz.sh) and then every test. Each step's wall time
# is printed as it ends, and all of them at the end.
# Usage: bash scripts/test.sh   (docs/testing.md says what each step checks)
set -euo pipefail
cd "$(dirname "$0")/.."
times=()
step() {  # step NAME COMMAND...: runs it, notes its wall time
  local name=$1 start=$SECONDS
  shift
  "$@"
  times+=("$name $((SECONDS - start)) s")
  echo "[test] $name took $((SECONDS - start)) s"
}
step setup bash scripts/setup.sh
step format bash scripts/check_format.sh
step tsan bash scripts/tsan.sh
step sanitize bash scripts/sanitize.sh --quick
step fuzz bash scripts/fuzz.sh "${VTR_FUZZ_SECONDS:-6}"
export MESA_SHADER_CACHE_DISABLE=true
step ctest ctest --test-dir build/current --output-on-failure -j "$(nproc)" --timeout 900
echo "[test] all passed in $SECONDS s: $(IFS=,; echo "${times[*]}" | sed 's/,/, /g')"
