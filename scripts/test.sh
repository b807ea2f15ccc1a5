#!/usr/bin/env bash
# Sets vtr up (packages + Release build), runs the threaded tests under ThreadSanitizer, the
# core modules' tests under AddressSanitizer + UndefinedBehaviorSanitizer, and then
# every test. Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_format.sh
bash scripts/tsan.sh
bash scripts/sanitize.sh --quick
export MESA_SHADER_CACHE_DISABLE=true
ctest --test-dir build/current --output-on-failure -j "$(nproc)" --timeout 900
