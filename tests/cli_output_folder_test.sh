#!/usr/bin/env bash
# Output folders and files are checked before any work (apps/vtr/output_folder.hpp,
# output_paths.hpp): a non-empty --out FOLDER is refused naming it and --overwrite; with
# --overwrite the command first deletes the files it writes there and keeps every other file.
# Usage: cli_output_folder_test.sh VTR_BINARY
set -u
VTR="$1"
WORK=$(mktemp -d /tmp/vtr-out-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }
# same NAME WANT GOT: GOT must equal WANT.
same() { [ "$2" = "$3" ] && ok "$1: $3" || fail "$1: got '$3', want '$2'"; }
# refused NAME FOLDER ARGS...: vtr ARGS exits 1 naming FOLDER and --overwrite.
refused() {
  local name="$1" folder="$2"; shift 2
  local out code
  out=$("$VTR" "$@" 2>&1); code=$?
  if [ "$code" -eq 1 ] && grep -qF -- "--out $folder: the folder is not empty" <<<"$out" &&
     grep -qF -- "pass --overwrite" <<<"$out"; then ok "$name: $out"
  else fail "$name: exit $code: $out"; fi
}
count() { find "$1" -type f | wc -l; }

# sim record: 8 frames, then 3 over them. Refused as it is; with --overwrite exactly 3
# frames remain (the dataset reads) and the files vtr did not write stay.
REC="$WORK/rec"
"$VTR" sim record --world paper-route --frames 8 --out "$REC" >/dev/null 2>&1 ||
  fail "sim record: 8 frames did not record"
same "sim record: first recording" 8 "$(ls "$REC/left" | wc -l)"
echo "mine" >"$REC/notes.txt"
mkdir -p "$REC/mine" && echo "mine" >"$REC/mine/keep.txt"
refused "sim record: non-empty --out" "$REC" sim record --world paper-route --frames 3 --out "$REC"
same "sim record: the refused run left the recording" 8 "$(ls "$REC/right" | wc -l)"
"$VTR" sim record --world paper-route --frames 3 --out "$REC" --overwrite >/dev/null 2>&1 ||
  fail "sim record --overwrite failed"
same "sim record --overwrite: left frames" "000000.png 000001.png 000002.png" \
  "$(ls "$REC/left" | tr '\n' ' ' | sed 's/ $//')"
same "sim record --overwrite: right frames" 3 "$(ls "$REC/right" | wc -l)"
same "sim record --overwrite: times" 3 "$(wc -l <"$REC/times.txt")"
same "sim record --overwrite: ground truth" 3 "$(wc -l <"$REC/groundtruth_camera.tum")"
same "sim record --overwrite: other files kept" "mine mine" \
  "$(cat "$REC/notes.txt") $(cat "$REC/mine/keep.txt")"
out=$("$VTR" odometry --dataset "$REC" --out "$WORK/rec.txt" 2>&1) &&
  grep -q "wrote 3 poses" <<<"$out" && ok "sim record --overwrite: the dataset reads" ||
  fail "sim record --overwrite: the dataset does not read: $out"
echo "x" >"$WORK/a-file"
out=$("$VTR" sim record --frames 1 --out "$WORK/a-file" 2>&1); code=$?
[ "$code" -eq 1 ] && grep -qF -- "--out $WORK/a-file: is not a folder" <<<"$out" &&
  ok "sim record: --out is a file: $out" || fail "sim record: --out is a file: exit $code: $out"
out=$("$VTR" sim record --frames 1 --out /proc/vtr-rec 2>&1); code=$?
[ "$code" -eq 1 ] && grep -qF -- "--out /proc/vtr-rec: cannot be written" <<<"$out" &&
  ok "sim record: --out in /proc: $out" || fail "sim record: --out in /proc: exit $code: $out"

# sim preview: a stale sample of an earlier preview goes, the rest stays.
PRE="$WORK/preview"
mkdir -p "$PRE" && echo "old" >"$PRE/sample_07_s100.png" && echo "mine" >"$PRE/notes.txt"
refused "sim preview: non-empty --out" "$PRE" sim preview --samples 1 --out "$PRE"
"$VTR" sim preview --samples 1 --out "$PRE" --overwrite >/dev/null 2>&1 ||
  fail "sim preview --overwrite failed"
same "sim preview --overwrite: files" "map.png notes.txt sample_00_s063.png" \
  "$(ls "$PRE" | tr '\n' ' ' | sed 's/ $//')"

# demo: refused before any work (no teach), an empty folder is fine; with --overwrite the
# old route and report go; --reuse-teach keeps the teach and replaces the rest.
DEMO="$WORK/demo"
mkdir -p "$DEMO" && echo "mine" >"$DEMO/notes.txt"
refused "demo: non-empty --out" "$DEMO" demo --quick --max-length 4 --out "$DEMO"
same "demo: nothing written by the refused run" "notes.txt" "$(ls "$DEMO")"
echo "an old route" >"$DEMO/teach.vtrmap"
echo "old" >"$DEMO/repeat_plain-9_gt.tum"
"$VTR" demo --quick --max-length 4 --out "$DEMO" --overwrite >"$WORK/demo.log" 2>&1
"$VTR" map info "$DEMO/teach.vtrmap" >/dev/null 2>&1 && ok "demo --overwrite: a new route" ||
  fail "demo --overwrite: no new route: $(tail -3 "$WORK/demo.log")"
same "demo --overwrite: files" \
  "corridor.png cost.png errors.png index.html notes.txt pitch_roll.png repeat_plain-1.csv repeat_plain-1_gt.tum summary.json teach.vtrmap teach_gt.tum" \
  "$(ls "$DEMO" | tr '\n' ' ' | sed 's/ $//')"
teach_gt=$(md5sum <"$DEMO/teach_gt.tum")
"$VTR" demo --quick --reuse-teach --passes reverse --out "$DEMO" >"$WORK/reuse.log" 2>&1
grep -q "reusing the teach pass" "$WORK/reuse.log" && ok "demo --reuse-teach: reused" ||
  fail "demo --reuse-teach: $(tail -3 "$WORK/reuse.log")"
same "demo --reuse-teach: the teach's truth kept" "$teach_gt" "$(md5sum <"$DEMO/teach_gt.tum")"
same "demo --reuse-teach: files" \
  "corridor.png cost.png errors.png index.html notes.txt pitch_roll.png repeat_reverse.csv repeat_reverse_gt.tum summary.json teach.vtrmap teach_gt.tum" \
  "$(ls "$DEMO" | tr '\n' ' ' | sed 's/ $//')"

# odometry --out: an empty path and a file no one can create are refused before any work:
# the missing dataset is never looked at.
out=$("$VTR" odometry --dataset "$WORK/no-dataset" --out "" 2>&1); code=$?
same "odometry --out '': refused" "1 vtr: error: --out: the path is empty" "$code $out"
out=$("$VTR" odometry --dataset "$WORK/no-dataset" --out /proc/x 2>&1); code=$?
same "odometry --out /proc/x: refused" \
  "1 vtr: error: --out /proc/x: cannot be written (no file can be created in folder /proc: No such file or directory)" \
  "$code $out"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
