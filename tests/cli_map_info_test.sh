#!/usr/bin/env bash
# `vtr map info` on the route of KITTI 0001 and on copies of it damaged as a stray write
# could: it reports the route's length along the teach path, and refuses (exit 1) what a
# repeat refuses, with the repeat's own words: edges with a gap, a cycle or a branch, and a
# meta format_version that disagrees with the schema. `vtr map show --out` refuses a
# non-empty folder unless --overwrite. Usage: cli_map_info_test.sh VTR_BINARY SHARED_DATA_DIR
set -u
VTR="$1"
K="$2/kitti-raw-2011_09_26_drive_0001"
WORK=$(mktemp -d /tmp/vtr-map-info-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }

"$VTR" teach --dataset "$K" --map "$WORK/k.vtrmap" >"$WORK/teach.log" 2>&1 ||
  { echo "FAIL teach of $K: $(tail -3 "$WORK/teach.log")"; exit 1; }
out=$("$VTR" map info "$WORK/k.vtrmap" 2>&1); code=$?
line=$(grep -E '^[0-9]+ submaps, ' <<<"$out")
[ "$code" -eq 0 ] && grep -qE '^[0-9]+ submaps, [0-9]+ edges, 107\.4 m of route \(summed submap paths [0-9.]+ m, overlaps included\)' <<<"$line" &&
  ok "map info: $line" || fail "map info: exit $code, length line '$line'"
taught=$(sed -n 's/^teach: 108 frames, \([0-9.]*\) m, .*/\1/p' "$WORK/teach.log")
pass=$(awk '$2 == "teach" {print $6}' <<<"$out")
[ "$taught" = "107.4" ] && [ "$pass" = "107.4" ] &&
  ok "map info: the teach said $taught m, its pass in the store $pass m" ||
  fail "map info: the teach said '$taught' m, its pass '$pass' m (want 107.4)"

# broken NAME SQL WANT: a copy of the route changed by SQL: map info and repeat both refuse it,
# with the message WANT (after "map FILE: ").
broken() {
  local name="$1" sql="$2" want="$3" file="$WORK/$1.vtrmap"
  cp "$WORK/k.vtrmap" "$file"
  sqlite3 "$file" "$sql" || { fail "$name: sqlite3 failed"; return; }
  local out code
  out=$("$VTR" map info "$file" 2>&1); code=$?
  local last
  last=$(tail -1 <<<"$out")
  if [ "$code" -eq 1 ] && [ "$last" = "vtr: error: $want" ]; then ok "map info, $name: $last"
  else fail "map info, $name: exit $code, last line '$last' (want 'vtr: error: $want')"; fi
  out=$("$VTR" repeat --map "$file" --dataset "$K" --every 50 --no-experience 2>&1); code=$?
  local reason="${want% (a repeat refuses this map)}"
  if [ "$code" -ne 0 ] && grep -qF -- "$reason" <<<"$out"; then ok "repeat, $name: refused alike"
  else fail "repeat, $name: exit $code: $(tail -2 <<<"$out")"; fi
}
last=$(sqlite3 "$WORK/k.vtrmap" "SELECT max(id) FROM submaps")
broken gap "DELETE FROM edges WHERE from_id = 1" \
  "map $WORK/gap.vtrmap: the route has a gap: the submaps do not form one chain (2 starts: submaps 0, 2) (a repeat refuses this map)"
broken cycle "INSERT INTO edges SELECT $last, 0, T_from_to FROM edges WHERE from_id = 0" \
  "map $WORK/cycle.vtrmap: the edges make a cycle: no submap starts the route (a repeat refuses this map)"
broken branch "INSERT INTO edges SELECT 0, 2, T_from_to FROM edges WHERE from_id = 0" \
  "map $WORK/branch.vtrmap: the route branches at submap 0 (two edges leave it) (a repeat refuses this map)"
broken version "UPDATE meta SET value = '3' WHERE key = 'format_version'" \
  "map store $WORK/version.vtrmap: meta format_version is '3' but the schema is map format version 2 (user_version); the two must agree"

# map show: a non-empty --out is refused; with --overwrite an earlier figure goes, the rest stays.
FIG="$WORK/figures"
mkdir -p "$FIG" && echo "old" >"$FIG/submap_99.png" && echo "mine" >"$FIG/notes.txt"
out=$("$VTR" map show "$WORK/k.vtrmap" --submap 1 --out "$FIG" 2>&1); code=$?
[ "$code" -eq 1 ] && grep -qF -- "--out $FIG: the folder is not empty" <<<"$out" &&
  grep -qF -- "pass --overwrite" <<<"$out" && ok "map show: non-empty --out: $out" ||
  fail "map show: non-empty --out: exit $code: $out"
"$VTR" map show "$WORK/k.vtrmap" --submap 1 --out "$FIG" --overwrite >/dev/null 2>&1 ||
  fail "map show --overwrite failed"
files=$(ls "$FIG" | tr '\n' ' ')
[ "$files" = "notes.txt submap_1.png submaps_1.png " ] && ok "map show --overwrite: $files" ||
  fail "map show --overwrite: files $files"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
