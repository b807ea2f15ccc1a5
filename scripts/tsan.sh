#!/usr/bin/env bash
# Builds the threaded tests with ThreadSanitizer (preset tsan) and runs them: the runtime
# (threads, hand-overs, commands racing their timeout, observers coming and going, bounded
# shutdown), the session's source thread and the map store used from several threads.
# Fails on any data race report. Usage: bash scripts/tsan.sh (after scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j "$(nproc)" --target vtr_runtime_tests vtr_session_tests \
  vtr_map_thread_tests
export TSAN_OPTIONS="halt_on_error=1 exitcode=66"
build/tsan/src/vtr/runtime/vtr_runtime_tests --gtest_brief=1
build/tsan/src/vtr/session/vtr_session_tests --gtest_brief=1
build/tsan/src/vtr/map/vtr_map_thread_tests --gtest_brief=1
echo "[tsan] threaded tests clean"
