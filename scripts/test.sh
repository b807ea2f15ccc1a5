#!/usr/bin/env bash
# Sets vtr up (packages + Release build), runs the threaded tests under ThreadSanitizer, the
# pipeline's tests under ASan + UBSan (scripts/sanitize.sh --quick), each fuzz target for
# VTR_FUZZ_SECONDS (default 10 s, scripts/fuzz.sh) and then every test.
# Usage: bash scripts/test.sh   (docs/testing.md says what each step checks)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_format.sh
bash scripts/tsan.sh
bash scripts/sanitize.sh --quick
bash scripts/fuzz.sh "${VTR_FUZZ_SECONDS:-10}"
export MESA_SHADER_CACHE_DISABLE=true
ctest --test-dir build/current --output-on-failure -j "$(nproc)" --timeout 900
