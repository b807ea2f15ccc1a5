#!/usr/bin/env bash
# Hardening II through the CLI (docs/testing.md "Hardening II"): no route lost to an output
# path or a stale WAL, no pass reported better than it was. Each case is one class of defect:
#   1 outputs equal to an input (by identity)   2 a stale WAL beside a new route
#   3 a refused run keeps the last log           4 a full disk at the final checkpoint
#   5 frames counted as what happened to them    6 a pass ended by the recording, stored as printed
#   7 experiences that could not be stored       8 sensor-fault frames of a teach
# The full-disk and read-only cases mount a small tmpfs / a read-only bind mount; where the
# machine cannot mount (not root, a container without CAP_SYS_ADMIN) they are skipped, said.
# Usage: cli_hardening_test.sh VTR_BINARY SHARED_DATA_DIR
set -u
VTR="$1"
DATA="$2"
K="$DATA/kitti-raw-2011_09_26_drive_0001"
KSYNC="$K/2011_09_26_drive_0001_sync"
EUROC="$DATA/euroc-V1_01_easy-micro"
WORK=$(mktemp -d /tmp/vtr-hardening-test.XXXXXX)
MOUNTS=()
cleanup() {
  for m in "${MOUNTS[@]}"; do umount "$m" 2>/dev/null; done
  rm -rf "$WORK"
}
trap cleanup EXIT
cd "$WORK" || exit 1
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1"; }

# check WANT NAME PATTERN... -- ARGS: vtr ARGS must exit with WANT and print every PATTERN.
check() {
  local want="$1" name="$2"; shift 2
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  local out code
  out=$(timeout 300 "$VTR" "$@" 2>&1); code=$?
  LAST_OUT="$out"
  local good=1
  [ "$code" -eq "$want" ] || { echo "FAIL $name: exit code $code (want $want): $(tail -c 600 <<<"$out")"; good=0; }
  for p in "${patterns[@]}"; do
    grep -qF -- "$p" <<<"$out" || { echo "FAIL $name: output lacks '$p': $(tail -c 600 <<<"$out")"; good=0; }
  done
  if [ $good -eq 1 ]; then passed=$((passed + 1)); echo "ok   $name"; else failed=$((failed + 1)); fi
}
expect() { check 1 "$@"; }
expect_ok() { check 0 "$@"; }
sum() { sha256sum "$1" | cut -d' ' -f1; }
# A small tmpfs (MB) or a read-only bind mount of a folder; false when the machine cannot.
mount_tmpfs() { mkdir -p "$1" && mount -t tmpfs -o "size=${2}m" tmpfs "$1" 2>/dev/null && MOUNTS+=("$1"); }
mount_readonly() {
  mkdir -p "$2" && mount --bind "$1" "$2" 2>/dev/null && MOUNTS+=("$2") &&
    mount -o remount,ro,bind "$2" 2>/dev/null
}

"$VTR" teach --dataset "$K" --map k.vtrmap > teach.log 2>&1 || { fail "teach of K: $(tail -3 teach.log)"; exit 1; }
MAP_SUM=$(sum k.vtrmap)

# --- 1. An output path equal to an input -------------------------------------------------
expect "1 repeat --log = --map" "--log k.vtrmap is the same file as --map k.vtrmap" -- \
  repeat --dataset "$K" --map k.vtrmap --log k.vtrmap
ln -s k.vtrmap link.csv
expect "1 --log through a symlink" "--log link.csv is the same file as --map" -- \
  repeat --dataset "$K" --map k.vtrmap --log link.csv
ln k.vtrmap hard.csv
expect "1 --log a hard link" "--log hard.csv is the same file as --map ./k.vtrmap" -- \
  repeat --dataset "$K" --map ./k.vtrmap --log hard.csv
expect "1 --summary = --log spelt with ./" "--summary ./a.csv is the same file as --log a.csv" -- \
  repeat --dataset "$K" --map k.vtrmap --log a.csv --summary ./a.csv
expect "1 --log = the map's WAL" "--log k.vtrmap-wal is the same file as --map k.vtrmap (its -wal file)" -- \
  repeat --dataset "$K" --map k.vtrmap --log k.vtrmap-wal
expect "1 odometry --out inside the dataset" "is inside the input folder --dataset" -- \
  odometry --dataset "$K" --out "$K/times.txt"
[ ! -e "$K/times.txt" ] && ok "1 nothing written into the dataset" || fail "1 $K/times.txt written"
expect "1 map copy onto itself" "is the same file as route k.vtrmap" -- map copy k.vtrmap ./hard.csv
[ "$(sum k.vtrmap)" = "$MAP_SUM" ] && ok "1 the map is unchanged" || fail "1 the map changed"
rm -f link.csv hard.csv

# --- 2. A stale WAL is never replayed into a new route ----------------------------------
"$VTR" teach --dataset "$K" --map w.vtrmap > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do  # until the teach has written submaps into its WAL
  [ "$(stat -c %s w.vtrmap-wal 2>/dev/null || echo 0)" -gt 400000 ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
if [ "$(stat -c %s w.vtrmap-wal 2>/dev/null || echo 0)" -gt 0 ]; then
  rm w.vtrmap  # the map deleted, its -wal and -shm left
  expect_ok "2 a new teach over a stale WAL" "teach: 88 frames" -- \
    teach --dataset "$K" --map w.vtrmap --first 20
  expect_ok "2 the new route is the new teach" "frames 20 + 1 k" "complete" -- map info w.vtrmap
  [ ! -e w.vtrmap-wal ] && ok "2 one file left" || fail "2 a WAL is left beside the new route"
else
  fail "2 the killed teach left no WAL to test with"
fi
# A WAL beside a map closed as one file (here: another route's) is refused, not replayed.
"$VTR" teach --dataset "$K" --map w2.vtrmap --max-frames 40 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do
  [ "$(stat -c %s w2.vtrmap-wal 2>/dev/null || echo 0)" -gt 300000 ] && break
  sleep 0.05
done
cp w2.vtrmap-wal orphan-wal 2>/dev/null
wait "$pid"
cp orphan-wal k.vtrmap-wal
expect "2 a foreign WAL beside a map is refused" "k.vtrmap-wal beside it is not its own" \
  "closed as a single file" -- map info k.vtrmap
rm -f k.vtrmap-wal k.vtrmap-shm
[ "$(sum k.vtrmap)" = "$MAP_SUM" ] && ok "2 the map is unchanged" || fail "2 the map changed"

# --- 3. A refused run keeps the last good log -------------------------------------------
cp k.vtrmap r1.vtrmap
expect_ok "3 a good open-loop run" "log: r1.open-loop.csv" -- \
  repeat --dataset "$K" --map r1.vtrmap --no-experience
LOG_SUM=$(sum r1.open-loop.csv)
expect "3 a run refused for its rig" "r1.vtrmap" -- repeat --dataset "$EUROC" --map r1.vtrmap
[ "$(sum r1.open-loop.csv)" = "$LOG_SUM" ] && ok "3 the last log is kept" ||
  fail "3 the refused run changed r1.open-loop.csv"
leftover=$(find . -name '.*.partial-*' | head -3)
[ -z "$leftover" ] && ok "3 no temporary file left" || fail "3 temporary files left: $leftover"

# --- 4. A full disk at the final checkpoint: the store and the message agree --------------
if mount_tmpfs "$WORK/small" 3; then
  check 0 "4 a teach onto a 3 MB disk: complete, said to need its WAL" \
    "the route is complete, but" "vtr map checkpoint" "vtr map copy" -- \
    teach --dataset "$K" --map small/s.vtrmap
  expect_ok "4 map info: complete" "complete" -- map info small/s.vtrmap
  expect_ok "4 the route repeats" "pass: completed" -- \
    repeat --dataset "$K" --map small/s.vtrmap --no-experience --log s.csv
  expect_ok "4 map copy makes one file elsewhere" "copied small/s.vtrmap to s-copy.vtrmap" "one file" -- \
    map copy small/s.vtrmap s-copy.vtrmap
  expect_ok "4 the copy opens alone" "complete" -- map info s-copy.vtrmap
  expect "4 checkpoint on the full disk says why" "still whole in small/s.vtrmap and small/s.vtrmap-wal" -- \
    map checkpoint small/s.vtrmap
  expect_ok "4 the store still opens after the failed checkpoint" "complete" -- map info small/s.vtrmap
  cp small/s.vtrmap alone.vtrmap
  expect "4 the .vtrmap alone is refused as truncated" "is truncated" -- map info alone.vtrmap
else
  echo "skip 4 full disk: cannot mount a tmpfs here (needs root and CAP_SYS_ADMIN)"
fi

# --- 5. Frames are counted and logged as what happened to them ---------------------------
"$VTR" teach --dataset "$K" --map k60.vtrmap --max-frames 60 > /dev/null 2>&1
expect_ok "5 a 60-frame map, a 108-frame recording" \
  "open loop: 60 frames processed of 108 selected" "48 after the pass ended" "pass: completed" -- \
  repeat --dataset "$K" --map k60.vtrmap --no-experience
max=$(grep -o 'max [0-9.]* over 60 localized frames' <<<"$LAST_OUT" | cut -d' ' -f2)
awk -v m="${max:-9}" 'BEGIN { exit !(m < 0.3) }' && ok "5 max error $max m over the frames processed" ||
  fail "5 max error '${max:-}' m (want < 0.3)"
rows=$(($(wc -l < k60.open-loop.csv) - 1))
[ "$rows" -eq 60 ] && ok "5 60 rows logged" || fail "5 $rows rows logged (want 60)"

# A black frame: skipped by the teach and by the repeat, and said (items 5 and 8).
mkdir -p black/left black/right
for i in $(seq 0 39); do
  f=$(printf '%010d.png' "$i"); o=$(printf '%06d.png' "$i")
  cp "$KSYNC/image_00/data/$f" "black/left/$o"; cp "$KSYNC/image_01/data/$f" "black/right/$o"
  echo "$i" | awk '{ printf "%.6f\n", $1 * 0.1 }' >> black/times.txt
done
chmod -R u+w black
cat > black/rig.yaml <<YAML
vtr_stereo_rig: 1
image: {width: 1242, height: 375}
intrinsics: {fx: 721.5377, fy: 721.5377, cx: 609.5593, cy: 172.854}
baseline: 0.5372
YAML
python3 - black/left/000020.png <<'PY'
import struct, sys, zlib
w, h = 1242, 375
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
raw = b"".join(b"\0" + bytes(w) for _ in range(h))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
open(sys.argv[1], "wb").write(png + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
PY
expect_ok "8 a teach skips a black frame and says so" "teach: 39 frames (+1 skipped)" \
  "sensor faults: 1 frame skipped (1 black" "39 of 40 frames taught" -- \
  teach --dataset black --map b.vtrmap
expect_ok "5 the repeat skips it and counts it" "open loop: 39 frames processed of 40 selected" \
  "1 skipped for sensor faults" -- repeat --dataset black --map b.vtrmap --no-experience
skipped=$(grep -c ',skipped_fault$' b.open-loop.csv)
[ "$skipped" -eq 1 ] && ok "5 one row says skipped_fault" || fail "5 $skipped skipped_fault rows"
grep ',skipped_fault$' b.open-loop.csv | grep -q '^20,20,[0-9.]*,,,' && ok "5 no pose on the skipped row" ||
  fail "5 the skipped row: $(grep ',skipped_fault$' b.open-loop.csv)"

# --- 6. A pass ended by its recording is stored with the figures printed -----------------
cp k.vtrmap e.vtrmap
expect_ok "6 --every 2 ends before the route's end" "pass: stopped: the recording ended" -- \
  repeat --dataset "$K" --map e.vtrmap --every 2
printed=$(grep -o 'pass: stopped.*' <<<"$LAST_OUT" | grep -o '[0-9.]* m driven' | cut -d' ' -f1)
stored=$("$VTR" map info e.vtrmap | awk '$1 == "2" && $2 == "repeat" { print $3 " " $6 }')
[ "$stored" = "aborted $printed" ] && ok "6 stored as printed: $stored m" ||
  fail "6 printed $printed m, stored '$stored'"

# --- 7. Experiences that could not be stored are said, and fail the run ------------------
mkdir -p rosrc && cp k.vtrmap rosrc/
if mount_readonly "$WORK/rosrc" "$WORK/ro"; then
  expect "7 open loop on a read-only map" "experiences: experiences not stored: map" \
    "storing the pass's experiences failed" -- repeat --dataset "$K" --map ro/k.vtrmap --log ro.csv
  expect_ok "7 --no-experience runs on it" "pass: completed" -- \
    repeat --dataset "$K" --map ro/k.vtrmap --log ro.csv --no-experience
else
  echo "skip 7 read-only map: cannot bind-mount here (needs root and CAP_SYS_ADMIN)"
fi

# --- Messages of the map store (item 14): the cause, not a staging file or SQLite's words ---
ln -s nowhere.vtrmap dangling.vtrmap
expect "14 a dangling symlink map" "is a symbolic link to nowhere.vtrmap, which does not exist" -- \
  teach --dataset "$K" --map dangling.vtrmap
ln -s loop2.vtrmap loop1.vtrmap; ln -s loop1.vtrmap loop2.vtrmap
expect "14 a symlink loop" "loop1.vtrmap: cannot be read: Too many levels of symbolic links" -- \
  map info loop1.vtrmap
long="$WORK"; for i in 1 2 3 4 5; do long="$long/$(printf 'd%.0s' $(seq 1 100))"; done
mkdir -p "$long"
expect "14 a path too long for SQLite" "bytes long, SQLite opens at most" -- \
  teach --dataset "$K" --map "$long/r.vtrmap"
if [ -d "$WORK/ro" ] && ! touch "$WORK/ro/probe" 2>/dev/null; then
  expect "14 a read-only folder" "cannot create it in folder ro: Read-only file system" -- \
    teach --dataset "$K" --map ro/new.vtrmap
fi

echo "cli hardening: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
