#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz, fuzz/) and runs each for SECONDS seconds, one
# after the other on one core, from the seeds of fuzz/corpus/<target>/ and the inputs earlier
# runs found (build/fuzz/corpus/<target>/, where new ones go: the seeds in git stay as they
# are). Prints per target the executions and whether it was clean; exits non-zero when any
# target crashed, hung, ran out of memory, or a sanitizer reported something. The input that
# did it is in build/fuzz/artifacts/, the target's output in build/fuzz/logs/<target>.log.
#
# Usage: bash scripts/fuzz.sh [SECONDS] [TARGET...]   (default 60 s, every target)
# Reproduce a finding: build/fuzz/fuzz/fuzz_<target> build/fuzz/artifacts/<target>-crash-...
# Extra libFuzzer flags: FUZZ_FLAGS="-use_value_profile=1" bash scripts/fuzz.sh 600 rig_file
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

build=build/fuzz
mkdir -p "$build/artifacts" "$build/corpus" "$build/logs"
if [ $# -gt 0 ]; then
  targets=("$@")
else
  mapfile -t targets < <(sed -n 's/^vtr_fuzz_target(\([a-z_0-9]*\).*/\1/p' fuzz/CMakeLists.txt)
fi

# Readers that take a path get files in a scratch folder per process: in memory when there is
# /dev/shm (rewriting a file on ext4 waits for the disk), removed when done.
shm=/dev/shm
[ -d "$shm" ] && [ -w "$shm" ] || shm="$build"
scratch="$(mktemp -d "$shm/vtr-fuzz.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
export TMPDIR="$scratch"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
[ -x "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"

failed=0
printf '%-20s %12s %8s  %s\n' target executions exec/s result
for t in "${targets[@]}"; do
  bin="$build/fuzz/fuzz_$t"
  [ -x "$bin" ] || { echo "no fuzz target $t ($bin)"; failed=1; continue; }
  mkdir -p "$build/corpus/$t"
  dict=()
  [ -f "fuzz/dict/$t.dict" ] && dict=(-dict="fuzz/dict/$t.dict")
  log="$build/logs/$t.log"
  rc=0
  # shellcheck disable=SC2086
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" "${dict[@]}" ${FUZZ_FLAGS:-} \
    "$build/corpus/$t" "fuzz/corpus/$t" >"$log" 2>&1 || rc=$?
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  if [ "$rc" -eq 0 ]; then
    result=clean
  else
    failed=1
    artifact="$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)"
    reason="$(grep -m1 -E '==FINDING==|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:' "$log" || true)"
    result="FAILED (exit $rc): ${reason:-see $log}${artifact:+; input $artifact}"
  fi
  printf '%-20s %12s %8s  %s\n' "$t" "${runs:-?}" "${rate:-?}" "$result"
done
[ "$failed" -eq 0 ] && echo "[fuzz] ${#targets[@]} targets clean, ${seconds} s each"
exit "$failed"
