#!/usr/bin/env bash
# CLI bad-input checks: each case must exit non-zero (not crash) with a message
# naming the file and the problem. Usage: cli_bad_input_test.sh VTR_BINARY SHARED_DATA_DIR
set -u
VTR="$1"
KITTI="$2/kitti-raw-2011_09_26_drive_0001/2011_09_26_drive_0001_sync"
WORK=$(mktemp -d /tmp/vtr-cli-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
passed=0
failed=0

# check WANT NAME PATTERN... -- ARGS: vtr ARGS must exit with WANT and print every PATTERN.
check() {
  local want="$1" name="$2"; shift 2
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  local out code
  out=$("$VTR" "$@" 2>&1); code=$?
  local ok=1
  [ "$code" -eq "$want" ] || { echo "FAIL $name: exit code $code (want $want): $out"; ok=0; }
  for p in "${patterns[@]}"; do
    grep -qF -- "$p" <<<"$out" || { echo "FAIL $name: output lacks '$p': $out"; ok=0; }
  done
  if [ $ok -eq 1 ]; then passed=$((passed + 1)); echo "ok   $name: $out" | head -1;
  else failed=$((failed + 1)); fi
}
# expect: a refusal (exit 1) with a message; expect_usage: bad flags (exit 2) with a message;
# expect_ok: success (exit 0) with output.
expect() { check 1 "$@"; }
expect_usage() { check 2 "$@"; }
expect_ok() { check 0 "$@"; }

# A small dataset in vtr layout from three real KITTI frames.
make_dataset() {
  local dir="$1" fx="$2" baseline="$3" width="${4:-1242}"
  mkdir -p "$dir/left" "$dir/right"
  for i in 0 1 2; do
    cp "$KITTI/image_00/data/000000000$i.png" "$dir/left/00000$i.png"
    cp "$KITTI/image_01/data/000000000$i.png" "$dir/right/00000$i.png"
    echo "0.$i" >> "$dir/times.txt"
  done
  chmod -R u+w "$dir"  # the shared data may be read-only; the tests damage their copies
  cat > "$dir/rig.yaml" <<YAML
vtr_stereo_rig: 1
image: {width: $width, height: 375}
intrinsics: {fx: $fx, fy: 721.5377, cx: 609.5593, cy: 172.854}
baseline: $baseline
YAML
}

make_dataset "$WORK/good" 721.5377 0.5372
if "$VTR" odometry --dataset "$WORK/good" --out "$WORK/out.txt" >/dev/null 2>&1 &&
   [ "$(wc -l < "$WORK/out.txt")" -eq 3 ]; then
  passed=$((passed + 1)); echo "ok   good dataset: 3 poses written"
else
  failed=$((failed + 1)); echo "FAIL good dataset did not run"
fi

expect "missing folder" "$WORK/nothing-here" -- odometry --dataset "$WORK/nothing-here" --out "$WORK/o.txt"

make_dataset "$WORK/missing-frame" 721.5377 0.5372
rm "$WORK/missing-frame/left/000001.png"
expect "missing left frame" "left/right count mismatch" -- odometry --dataset "$WORK/missing-frame" --out "$WORK/o.txt"
rm "$WORK/missing-frame/right/000001.png"
expect "missing frame" "000001" -- odometry --dataset "$WORK/missing-frame" --out "$WORK/o.txt"

make_dataset "$WORK/corrupt" 721.5377 0.5372
head -c 5000 /dev/urandom > "$WORK/corrupt/right/000002.png"
expect "unreadable image" "000002.png" -- odometry --dataset "$WORK/corrupt" --out "$WORK/o.txt"

make_dataset "$WORK/size" 721.5377 0.5372 640
expect "image size mismatch" "1242x375" "640x375" -- odometry --dataset "$WORK/size" --out "$WORK/o.txt"

make_dataset "$WORK/negative-f" -721.5377 0.5372
expect "negative focal length" "rig.yaml" "fx" -- odometry --dataset "$WORK/negative-f" --out "$WORK/o.txt"

make_dataset "$WORK/zero-b" 721.5377 0.0
expect "zero baseline" "rig.yaml" "baseline" -- odometry --dataset "$WORK/zero-b" --out "$WORK/o.txt"

expect "eval: missing estimate" "$WORK/none.txt" -- eval --estimate "$WORK/none.txt" --dataset "$WORK/good"

# Repeat: bad maps and options are refused before anything runs.
expect "repeat: missing map" "$WORK/none.vtrmap" "does not exist" -- \
  repeat --map "$WORK/none.vtrmap" --dataset "$WORK/good"
head -c 20000 /dev/urandom > "$WORK/corrupt.vtrmap"
expect "repeat: corrupt map" "$WORK/corrupt.vtrmap" -- \
  repeat --map "$WORK/corrupt.vtrmap" --dataset "$WORK/good"
expect_usage "repeat: zero stride" "--every" -- \
  repeat --map "$WORK/corrupt.vtrmap" --dataset "$WORK/good" --every 0
expect_usage "repeat: zero gain" "--gain" -- \
  repeat --map "$WORK/corrupt.vtrmap" --dataset "$WORK/good" --gain 0
expect_usage "teach: zero stride" "--every" -- \
  teach --dataset "$WORK/good" --map "$WORK/t.vtrmap" --every 0

# Config files: the printed defaults check ok; a misspelt key is refused, naming it.
if "$VTR" config > "$WORK/default.yaml" && out=$("$VTR" config --check "$WORK/default.yaml") &&
   [ "$out" = "$WORK/default.yaml: ok" ]; then
  passed=$((passed + 1)); echo "ok   config: printed defaults check ok"
else
  failed=$((failed + 1)); echo "FAIL config: vtr config > f && vtr config --check f"
fi
printf 'odometry:\n  min_inliers: 20\n  max_depth: 50\n' > "$WORK/misspelt.yaml"
expect "config: misspelt key" "$WORK/misspelt.yaml:3" "odometry.max_depth" "did you mean 'max_depth_m'" -- \
  config --check "$WORK/misspelt.yaml"
printf 'localization:\n  ransac: {threshold_px: .nan}\n' > "$WORK/nan.yaml"
expect "config: NaN value" "$WORK/nan.yaml" "localization.ransac.threshold_px" "must be finite" -- \
  config --check "$WORK/nan.yaml"
expect "config: missing file" "$WORK/none.yaml" "does not exist" -- config --check "$WORK/none.yaml"

# One frame with ground truth: the pose is written, the accuracy summary is skipped with a note.
make_dataset "$WORK/one" 721.5377 0.5372
rm "$WORK"/one/left/00000[12].png "$WORK"/one/right/00000[12].png
echo "0.0" > "$WORK/one/times.txt"
echo "0.0 0 0 0 0 0 0 1" > "$WORK/one/groundtruth_camera.tum"
NOTE="accuracy not evaluated: 1 frame with both an estimate and ground truth"
expect_ok "one frame: odometry" "$NOTE" "wrote 1 poses" -- \
  odometry --dataset "$WORK/one" --out "$WORK/one.txt"
if [ "$(wc -l < "$WORK/one.txt")" -eq 1 ]; then
  passed=$((passed + 1)); echo "ok   one frame: 1 pose written"
else
  failed=$((failed + 1)); echo "FAIL one frame: $WORK/one.txt does not hold 1 pose"
fi
expect_ok "one frame: eval" "$NOTE" -- eval --estimate "$WORK/one.txt" --dataset "$WORK/one"
expect_ok "kitti, 1 frame: odometry" "$NOTE" -- odometry --dataset "$2/kitti-raw-2011_09_26_drive_0001" \
  --out "$WORK/k1.tum" --format tum --max-frames 1
expect_ok "kitti, 1-frame estimate: eval" "$NOTE" -- \
  eval --estimate "$WORK/k1.tum" --dataset "$2/kitti-raw-2011_09_26_drive_0001"
# Calibration: bad folders, boards and views are refused with the reason.
BOARDS="$2/opencv-stereo-calib"
calib_dir() {  # calib_dir NAME LEFT_FILE RIGHT_FILE [LEFT_FILE RIGHT_FILE ...]: pairs 01, 02, ...
  local dir="$WORK/$1" n=1; shift
  mkdir -p "$dir"
  while [ $# -ge 2 ]; do
    cp "$1" "$dir/left0$n.jpg"; cp "$2" "$dir/right0$n.jpg"; n=$((n + 1)); shift 2
  done
}
if "$VTR" calibrate --images "$BOARDS/chessboard" --board 9x6 --square 0.025 \
     --out "$WORK/cal/rig.yaml" >"$WORK/cal-out.txt" 2>&1 &&
   grep -q "used 14 of 14 pairs" "$WORK/cal-out.txt" && [ -s "$WORK/cal/rig.png" ] &&
   grep -q "^raw:" "$WORK/cal/rig.yaml"; then
  passed=$((passed + 1)); echo "ok   calibrate: OpenCV sample gives a rig file and a page"
else
  failed=$((failed + 1)); echo "FAIL calibrate on the OpenCV sample: $(cat "$WORK/cal-out.txt")"
fi
expect "calibrate: missing folder" "$WORK/no-boards" "folder not found" -- \
  calibrate --images "$WORK/no-boards" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
mkdir -p "$WORK/empty-boards"
expect "calibrate: no images" "no calibration images" -- \
  calibrate --images "$WORK/empty-boards" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
expect "calibrate: board syntax" "9by6" "COLSxROWS" -- \
  calibrate --images "$BOARDS/chessboard" --board 9by6 --square 0.025 --out "$WORK/r.yaml"
expect "calibrate: board too small" "board 1x6" -- \
  calibrate --images "$BOARDS/chessboard" --board 1x6 --square 0.025 --out "$WORK/r.yaml"
expect "calibrate: zero square" "--square 0: the side of a square must be 0.001 to 1 m" -- \
  calibrate --images "$BOARDS/chessboard" --board 9x6 --square 0 --out "$WORK/r.yaml"
expect "calibrate: charuco without marker" "--marker 0: the side of a marker" -- \
  calibrate --images "$BOARDS/chessboard" --pattern charuco --board 8x6 --square 0.04 --out "$WORK/r.yaml"
calib_dir one-view "$BOARDS/chessboard/left01.jpg" "$BOARDS/chessboard/right01.jpg"
expect "calibrate: single view" "only 1 pair" -- \
  calibrate --images "$WORK/one-view" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
cp "$BOARDS/chessboard/left02.jpg" "$WORK/one-view/left02.jpg"
expect "calibrate: left/right counts" "left02.jpg: no right image" "2 left images, 1 right" -- \
  calibrate --images "$WORK/one-view" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
calib_dir no-board "$BOARDS/left_right_pair/left.jpg" "$BOARDS/left_right_pair/right.jpg"
expect "calibrate: no board in any image" "inner corners were not found" "check --board" -- \
  calibrate --images "$WORK/no-board" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
calib_dir sizes "$BOARDS/chessboard/left01.jpg" "$BOARDS/aloe_middlebury/aloeR.jpg"
expect "calibrate: left/right sizes" "right01.jpg: is 1282x1110 but left01.jpg is 640x480" -- \
  calibrate --images "$WORK/sizes" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
calib_dir pair-sizes "$BOARDS/chessboard/left01.jpg" "$BOARDS/chessboard/right01.jpg" \
  "$BOARDS/aloe_middlebury/aloeL.jpg" "$BOARDS/aloe_middlebury/aloeR.jpg"
expect "calibrate: pair sizes" "left02.jpg: is 1282x1110 but the first pair is 640x480" -- \
  calibrate --images "$WORK/pair-sizes" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
# Boards OpenCV cannot search for and squares it asserted on are refused up front.
expect "calibrate: board OpenCV refuses" "--board 2x2: each side needs 3 to 100 inner corners" -- \
  calibrate --images "$BOARDS/chessboard" --board 2x2 --square 0.025 --out "$WORK/r.yaml"
expect "calibrate: tiny square" "--square 1e-300: the side of a square must be 0.001 to 1 m (1 mm to 1 m)" -- \
  calibrate --images "$BOARDS/chessboard" --board 9x6 --square 1e-300 --out "$WORK/r.yaml"
# An image OpenCV would throw on (a header claiming 10^10 pixels) is refused from its header.
calib_dir huge-header "$BOARDS/chessboard/left01.jpg" "$BOARDS/chessboard/right01.jpg" \
  "$BOARDS/chessboard/left02.jpg" "$BOARDS/chessboard/right02.jpg"
printf 'P5\n100000 100000\n255\n\0' > "$WORK/huge-header/left03.pgm"
cp "$WORK/huge-header/right01.jpg" "$WORK/huge-header/right03.pgm"
expect "calibrate: image OpenCV throws on" \
  "huge-header/left03.pgm: image is 100000x100000 (10000000000 pixels), more than the cap" -- \
  calibrate --images "$WORK/huge-header" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
# --out is checked before any work: a folder, or a path ending in /, is refused at once, and
# nothing of the calibration is printed before the refusal.
mkdir -p "$WORK/out-folder"
for out in "$WORK/out-folder" "$WORK/new-folder/"; do
  why="it is a folder"; [ "$out" = "$WORK/new-folder/" ] && why="a file name is needed, not a folder"
  msg=$("$VTR" calibrate --images "$BOARDS/chessboard" --board 9x6 --square 0.025 --out "$out" 2>&1)
  code=$?
  if [ $code -eq 1 ] && [ "$msg" = "vtr: error: --out $out: cannot be written ($why)" ] &&
     [ ! -e "$WORK/new-folder" ]; then
    passed=$((passed + 1)); echo "ok   calibrate: --out $out refused before the work"
  else
    failed=$((failed + 1)); echo "FAIL calibrate --out $out: exit $code: $msg"
  fi
done
expect "calibrate: page is a folder" "--page $WORK/out-folder: cannot be written (it is a folder)" -- \
  calibrate --images "$BOARDS/chessboard" --board 9x6 --square 0.025 --out "$WORK/r.yaml" \
  --page "$WORK/out-folder"
# ROS camera_calibration's names (left-0000.png / right-0000.png) pair; an unpaired one is named.
mkdir -p "$WORK/ros-names"
for i in 01 02 03 04 05 06 07 08 09 10 11 12 13 14; do
  cp "$BOARDS/chessboard/left$i.jpg" "$WORK/ros-names/left-00$i.jpg"
  cp "$BOARDS/chessboard/right$i.jpg" "$WORK/ros-names/right-00$i.jpg"
done
expect_ok "calibrate: ROS camera_calibration names" "used 14 of 14 pairs" -- \
  calibrate --images "$WORK/ros-names" --board 9x6 --square 0.025 --out "$WORK/ros-cal/rig.yaml"
rm "$WORK/ros-names/right-0006.jpg"
expect "calibrate: unpaired ROS name" \
  "left-0006.jpg: no right image to pair it with (no right-0006.jpg; 14 left images, 13 right)" -- \
  calibrate --images "$WORK/ros-names" --board 9x6 --square 0.025 --out "$WORK/r.yaml"
expect "check-rig: missing dataset" "$WORK/nothing-here" -- check-rig --dataset "$WORK/nothing-here"
expect "sim record: raw rig without raw section" "needs a raw section" -- \
  sim record --frames 1 --raw-rig "$WORK/good/rig.yaml" --out "$WORK/raw-sim"
make_dataset "$WORK/bad-raw" 721.5377 0.5372
printf 'raw:\n  image: {width: 1242, height: 375}\n  left: {intrinsics: {fx: 700}}\n' >> "$WORK/bad-raw/rig.yaml"
expect "raw rig: incomplete raw section" "rig.yaml" "raw.left" -- \
  odometry --dataset "$WORK/bad-raw" --out "$WORK/o.txt"

# The printed defaults as --config teach the same map as no --config; a misspelt key in a
# --config file stops the teach before it starts, naming the key.
KITTI_ROOT="$2/kitti-raw-2011_09_26_drive_0001"
"$VTR" config > "$WORK/run.yaml"
"$VTR" teach --dataset "$KITTI_ROOT" --map "$WORK/plain.vtrmap" --max-frames 40 >/dev/null 2>&1
"$VTR" teach --dataset "$KITTI_ROOT" --map "$WORK/configured.vtrmap" --max-frames 40 \
  --config "$WORK/run.yaml" >/dev/null 2>&1
if plain=$("$VTR" map info "$WORK/plain.vtrmap" | sed -n '/^rig/,$p') &&
   configured=$("$VTR" map info "$WORK/configured.vtrmap" | sed -n '/^rig/,$p') &&
   [ -n "$plain" ] && [ "$plain" = "$configured" ]; then
  passed=$((passed + 1)); echo "ok   config: teach --config (defaults) gives the same map"
else
  failed=$((failed + 1)); echo "FAIL config: teach --config (defaults) gave another map"
fi
expect "config: misspelt key stops a teach" "$WORK/misspelt.yaml" "odometry.max_depth" -- \
  teach --dataset "$KITTI_ROOT" --map "$WORK/never.vtrmap" --config "$WORK/misspelt.yaml"
[ ! -e "$WORK/never.vtrmap" ] || { failed=$((failed + 1)); echo "FAIL config: a map was created"; }

# --replace builds the new route aside: a teach that fails leaves the old route as it was.
# kitti_frames DIR N: the first N KITTI frames in vtr layout (rectified rig of KITTI 0001).
kitti_frames() {
  local dir="$1" n="$2" i
  make_dataset "$dir" 721.5377 0.5372
  for ((i = 3; i < n; i++)); do
    cp "$KITTI/image_00/data/$(printf %010d $i).png" "$dir/left/$(printf %06d $i).png"
    cp "$KITTI/image_01/data/$(printf %010d $i).png" "$dir/right/$(printf %06d $i).png"
    echo "$i.0" >> "$dir/times.txt"
  done
  chmod -R u+w "$dir"
}
kitti_frames "$WORK/cut" 8
head -c 3000 "$KITTI/image_00/data/0000000005.png" > "$WORK/cut/left/000005.png"
cp "$WORK/plain.vtrmap" "$WORK/replace.vtrmap"
expect "teach --replace: a failed teach" "000005.png" "replace.vtrmap was not replaced" -- \
  teach --dataset "$WORK/cut" --map "$WORK/replace.vtrmap" --replace
if [ "$("$VTR" map info "$WORK/replace.vtrmap" | sed -n '/^rig/,$p')" = "$plain" ] &&
   "$VTR" map info "$WORK/replace.vtrmap" | grep -q "^state      complete" &&
   [ ! -e "$WORK/replace.vtrmap.replacing" ]; then
  passed=$((passed + 1)); echo "ok   teach --replace: the old route is kept whole"
else
  failed=$((failed + 1)); echo "FAIL teach --replace: the old route was changed"
fi

# Options and numbers out of range are refused before any work, naming them.
expect_usage "teach: negative stride" "--every: must be a whole number >= 1, got '-1'" -- teach --dataset "$KITTI_ROOT" --map "$WORK/n.vtrmap" --every -1
expect_usage "teach: negative frame count" "--max-frames: must be a whole number >= 0" -- \
  teach --dataset "$KITTI_ROOT" --map "$WORK/n.vtrmap" --max-frames -5
expect "teach: first frame past the end" "--first 1000 is past the end" "(108 frames)" -- \
  teach --dataset "$KITTI_ROOT" --map "$WORK/n.vtrmap" --first 1000
expect "teach: one frame makes no route" "made no submap from its 1 frame" "nothing was saved" -- \
  teach --dataset "$KITTI_ROOT" --map "$WORK/n.vtrmap" --max-frames 1
[ ! -e "$WORK/n.vtrmap" ] || { failed=$((failed + 1)); echo "FAIL teach: a map was left"; }
expect "repeat: first frame past the end" "--first 1000 is past the end" -- \
  repeat --map "$WORK/plain.vtrmap" --dataset "$KITTI_ROOT" --first 1000
expect_usage "repeat: negative stride" "--every: must be a whole number >= 1" -- \
  repeat --map "$WORK/plain.vtrmap" --dataset "$KITTI_ROOT" --every -1
expect_usage "odometry: negative frame count" "--max-frames: must be a whole number >= 0" -- \
  odometry --dataset "$WORK/good" --out "$WORK/o.txt" --max-frames -5
expect_usage "eval: negative segment length" "--lengths: must be a finite number > 0, got '-10'" -- \
  eval --estimate "$WORK/k1.tum" --dataset "$KITTI_ROOT" --lengths -10
expect_usage "eval: zero segment length" "--lengths: must be a finite number > 0, got '0'" -- \
  eval --estimate "$WORK/k1.tum" --dataset "$KITTI_ROOT" --lengths 0
expect_usage "repeat: NaN start offset" "--lateral: must be a number in [-5, 5], got 'nan'" -- \
  repeat --map "$WORK/plain.vtrmap" --sim paper-route --lateral nan
make_dataset "$WORK/tiny-b" 721.5377 1e-9
expect "rig: baseline of 1e-9 m" "rig.yaml" "baseline must be >= 1 mm" -- \
  odometry --dataset "$WORK/tiny-b" --out "$WORK/o.txt"
# Messages: an unknown command is named (with the nearest one); output paths are checked
# before any work; a read-only map folder puts the repeat's log in the current folder.
expect_usage "unknown command" "vtr: unknown command 'tech' (did you mean 'teach'?)" -- tech --map x
expect_usage "unknown subcommand" "vtr sim: unknown command 'prevew' (did you mean 'preview'?)" -- \
  sim prevew --out "$WORK/p"
expect "odometry: --out in a missing folder" "--out $WORK/no-such/o.txt: cannot be written" \
  "folder $WORK/no-such does not exist" -- odometry --dataset "$KITTI_ROOT" --out "$WORK/no-such/o.txt"
expect "odometry: --out is a folder" "--out $WORK: cannot be written (it is a folder)" -- \
  odometry --dataset "$KITTI_ROOT" --out "$WORK"
expect "repeat: --summary in a missing folder" "--summary $WORK/no-such/s.json: cannot be written" -- \
  repeat --map "$WORK/plain.vtrmap" --dataset "$KITTI_ROOT" --summary "$WORK/no-such/s.json"
if [ "$(id -u)" -ne 0 ]; then  # root writes into read-only folders anyway
  mkdir -p "$WORK/ro" && cp "$WORK/plain.vtrmap" "$WORK/ro/" && chmod a-w "$WORK/ro"
  pushd "$WORK" >/dev/null
  expect_ok "repeat: read-only map folder" "is read-only: the log goes to plain.open-loop.csv" -- \
    repeat --map "$WORK/ro/plain.vtrmap" --dataset "$KITTI_ROOT" --every 4
  popd >/dev/null
  chmod u+w "$WORK/ro"
fi
# A route whose teach was interrupted is repeated, and the repeat says it is unfinished.
kitti_frames "$WORK/whole" 16
kitti_frames "$WORK/broken" 16
head -c 3000 "$KITTI/image_00/data/0000000013.png" > "$WORK/broken/left/000013.png"
"$VTR" teach --dataset "$WORK/broken" --map "$WORK/unfinished.vtrmap" >/dev/null 2>&1
expect_ok "repeat: unfinished route" "is unfinished (its teach was interrupted" "finished submaps" -- \
  repeat --map "$WORK/unfinished.vtrmap" --dataset "$WORK/whole" --no-experience

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
