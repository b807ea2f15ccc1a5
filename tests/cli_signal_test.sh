#!/usr/bin/env bash
# SIGINT / SIGTERM during teach and repeat (issue 11), on real processes: the pass stops
# within 5 s, the process exits 128 + signal (130, 143) and says in one line what the map
# kept; the map store opens (`vtr map info`), lists every finished submap and passes SQLite's
# integrity check. Usage: cli_signal_test.sh VTR_BINARY SHARED_DATA_DIR
#
# "One line after the signal", precisely: from the moment the signal is sent, stdout gets no
# byte, and stderr, once the progress line's redraws (each "\r...ESC[K", no newline) are taken
# out, is exactly one newline-terminated line, "vtr: stopped by SIG...; ...".
set -u
VTR="$1"
KITTI_ROOT="$2/kitti-raw-2011_09_26_drive_0001"
WORK=$(mktemp -d /tmp/vtr-signal-test.XXXXXX)
PID=""
cleanup() {
  [ -n "$PID" ] && kill -9 "$PID" 2>/dev/null
  rm -rf "$WORK"
}
trap cleanup EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }

# start NAME ARGS...: runs vtr ARGS in the background, output in $WORK/NAME.{out,err}.
start() {
  local name="$1"; shift
  : >"$WORK/$name.out"
  : >"$WORK/$name.err"
  "$VTR" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" &
  PID=$!
}

# wait_for NAME REGEX SECONDS: until stderr matches (extended regex); 1 if it never does or
# the process ended first.
wait_for() {
  local name="$1" regex="$2" limit="$3" start=$SECONDS
  while [ $((SECONDS - start)) -lt "$limit" ]; do
    tr '\r' '\n' <"$WORK/$name.err" | grep -Eq -- "$regex" && return 0
    kill -0 "$PID" 2>/dev/null || return 1
    sleep 0.2
  done
  return 1
}

# interrupt NAME SIGNAL WANT_CODE LINE_REGEX: sends SIGNAL to $PID and checks the exit code,
# the time to exit (< 5 s) and the one line after the signal. Sets LINE to it.
interrupt() {
  local name="$1" sig="$2" want="$3" regex="$4"
  local out_before err_before t0 t1 code
  out_before=$(stat -c %s "$WORK/$name.out")
  err_before=$(stat -c %s "$WORK/$name.err")
  t0=$(date +%s%N)
  kill -s "$sig" "$PID"
  for _ in $(seq 1 100); do kill -0 "$PID" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$PID" 2>/dev/null; then
    fail "$name: still running 10 s after $sig"; kill -9 "$PID"; wait "$PID"; PID=""; return
  fi
  wait "$PID"; code=$?; PID=""
  t1=$(date +%s%N)
  local ms=$(((t1 - t0) / 1000000))
  local took="$((ms / 1000)).$(printf %03d $((ms % 1000)))"
  [ "$code" -eq "$want" ] && ok "$name: exit $code after $sig" ||
    fail "$name: exit $code after $sig (want $want): $(tail -c 300 "$WORK/$name.err")"
  [ "$ms" -lt 5000 ] && ok "$name: exited ${took} s after $sig" ||
    fail "$name: took ${took} s to exit after $sig"
  local new_out
  new_out=$(($(stat -c %s "$WORK/$name.out") - out_before))
  [ "$new_out" -eq 0 ] && ok "$name: nothing on stdout after $sig" ||
    fail "$name: $new_out bytes on stdout after $sig: $(tail -c "$new_out" "$WORK/$name.out")"
  tail -c +"$((err_before + 1))" "$WORK/$name.err" | sed 's/\r[^\x1b]*\x1b\[K//g' >"$WORK/$name.after"
  local lines
  lines=$(wc -l <"$WORK/$name.after")
  LINE=$(head -1 "$WORK/$name.after")
  if [ "$lines" -eq 1 ] && [ "$(wc -c <"$WORK/$name.after")" -eq $((${#LINE} + 1)) ] &&
    grep -Eq -- "$regex" <<<"$LINE"; then
    ok "$name: one line: $LINE"
  else
    fail "$name: after $sig want one line matching '$regex', got $lines: $(cat -A "$WORK/$name.after")"
  fi
}

# check_store NAME MAP SUBMAPS STATE: map info works, lists SUBMAPS submaps in STATE, and
# SQLite finds the file intact.
check_store() {
  local name="$1" map="$2" submaps="$3" state="$4" info
  if info=$("$VTR" map info "$map" 2>&1); then ok "$name: vtr map info exits 0"; else
    fail "$name: vtr map info failed: $info"; return; fi
  grep -Eq "^$submaps submaps, " <<<"$info" && ok "$name: map info lists $submaps submaps" ||
    fail "$name: map info does not list $submaps submaps: $(grep -E 'submaps, ' <<<"$info")"
  grep -Eq "^state +$state" <<<"$info" && ok "$name: map state $state" ||
    fail "$name: map state is not $state: $(grep -E '^state' <<<"$info")"
  local integrity
  integrity=$(sqlite3 "$map" "PRAGMA integrity_check" 2>&1)
  [ "$integrity" = "ok" ] && ok "$name: SQLite integrity ok" ||
    fail "$name: SQLite integrity: $integrity"
}

# 1. Simulator teach, SIGTERM once two submaps are stored.
start sim-teach teach --sim paper-route --map "$WORK/sim.vtrmap" --speed 1.0
if wait_for sim-teach ", [2-9] submaps" 120; then
  interrupt sim-teach TERM 143 "^vtr: stopped by SIGTERM; map .*sim.vtrmap keeps [0-9]+ finished submaps? \(state 'teaching': teach interrupted\)$"
  kept=$(sed -E 's/.* keeps ([0-9]+) finished.*/\1/' <<<"$LINE")
  [ "${kept:-0}" -ge 2 ] 2>/dev/null && ok "sim-teach: $kept submaps kept" ||
    fail "sim-teach: kept '${kept:-}' submaps (want >= 2)"
  check_store sim-teach "$WORK/sim.vtrmap" "${kept:-x}" teaching
  kept_sim="$kept"
else
  fail "sim-teach: no second submap within 120 s: $(tail -c 300 "$WORK/sim-teach.err")"
  kill -9 "$PID"; PID=""
fi

# 2. Dataset teach (KITTI, played at its camera rate so that it is still running when the
#    signal comes, however fast the machine), SIGINT once a submap is stored.
start kitti-teach teach --dataset "$KITTI_ROOT" --map "$WORK/kitti.vtrmap" --pace 1
if wait_for kitti-teach ", [1-9] submaps" 120; then
  interrupt kitti-teach INT 130 "^vtr: stopped by SIGINT; map .*kitti.vtrmap keeps [0-9]+ finished submaps? \(state 'teaching': teach interrupted\)$"
  kept=$(sed -E 's/.* keeps ([0-9]+) finished.*/\1/' <<<"$LINE")
  check_store kitti-teach "$WORK/kitti.vtrmap" "${kept:-x}" teaching
  kept_kitti="$kept"
else
  fail "kitti-teach: no submap within 120 s: $(tail -c 300 "$WORK/kitti-teach.err")"
  kill -9 "$PID"; PID=""
fi

# 3. Simulator repeat of the interrupted route, SIGTERM after the first handoff: the pass is
#    aborted with the reason, the experience of the submap it finished is kept.
if [ -f "$WORK/sim.vtrmap" ]; then
  start sim-repeat repeat --sim paper-route --map "$WORK/sim.vtrmap" --log "$WORK/r.csv"
  if wait_for sim-repeat "submap [1-9][0-9]*, lat" 120; then
    interrupt sim-repeat TERM 143 "^vtr: stopped by SIGTERM; map .*sim.vtrmap: repeat pass [0-9]+ aborted \('stopped by SIGTERM'\), [0-9]+ submap experiences? kept$"
    check_store sim-repeat "$WORK/sim.vtrmap" "${kept_sim:-x}" teaching
    passes=$("$VTR" map info "$WORK/sim.vtrmap" | grep -c "aborted")
    [ "$passes" -ge 1 ] && ok "sim-repeat: map info shows the aborted pass" ||
      fail "sim-repeat: no aborted pass in map info"
  else
    fail "sim-repeat: no handoff within 120 s: $(tail -c 300 "$WORK/sim-repeat.err")"
    kill -9 "$PID"; PID=""
  fi
fi

# 3b. Open-loop repeat of the KITTI route (dataset), SIGINT while it localizes.
if [ -f "$WORK/kitti.vtrmap" ]; then
  start kitti-repeat repeat --dataset "$KITTI_ROOT" --map "$WORK/kitti.vtrmap" --log "$WORK/k.csv" \
    --pace 1
  if wait_for kitti-repeat "\[localize\] [1-9][0-9]*/" 120; then
    interrupt kitti-repeat INT 130 "^vtr: stopped by SIGINT; map .*kitti.vtrmap: repeat pass [0-9]+ aborted \('stopped by SIGINT'\), [0-9]+ submap experiences? kept$"
    check_store kitti-repeat "$WORK/kitti.vtrmap" "${kept_kitti:-x}" teaching
  else
    fail "kitti-repeat: no frame localized within 120 s: $(tail -c 300 "$WORK/kitti-repeat.err")"
    kill -9 "$PID"; PID=""
  fi
fi

# 4. A command that does not stop cleanly ends by the signal, as before.
start record sim record --world paper-route --out "$WORK/rec" --frames 100000
sleep 1
kill -s TERM "$PID"; wait "$PID"; code=$?; PID=""
[ "$code" -eq 143 ] && ok "sim record: ended by SIGTERM (exit $code)" ||
  fail "sim record: exit $code after SIGTERM (want 143)"

# 5. Two signals at once: the second may end the process at once; either way the exit is
#    128 + the first signal handled, within 5 s, and the store opens whole.
start double teach --sim paper-route --map "$WORK/double.vtrmap" --speed 1.0
if wait_for double ", [1-9] submaps" 120; then
  t0=$(date +%s%N)
  kill -s TERM "$PID"; kill -s INT "$PID"
  for _ in $(seq 1 100); do kill -0 "$PID" 2>/dev/null || break; sleep 0.1; done
  wait "$PID"; code=$?; PID=""
  ms=$((($(date +%s%N) - t0) / 1000000))
  { [ "$code" -eq 143 ] || [ "$code" -eq 130 ]; } && [ "$ms" -lt 5000 ] &&
    ok "two signals: exit $code after ${ms} ms" || fail "two signals: exit $code after ${ms} ms"
  info=$("$VTR" map info "$WORK/double.vtrmap" 2>&1) && ok "two signals: vtr map info exits 0" ||
    fail "two signals: vtr map info failed: $info"
  integrity=$(sqlite3 "$WORK/double.vtrmap" "PRAGMA integrity_check" 2>&1)
  [ "$integrity" = "ok" ] && ok "two signals: SQLite integrity ok" ||
    fail "two signals: SQLite integrity: $integrity"
else
  fail "two signals: no submap within 120 s"; kill -9 "$PID"; PID=""
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
