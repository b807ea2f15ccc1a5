#!/usr/bin/env bash
# CLI checks of the files vtr reads: a device, FIFO or oversized file as --config or as a
# dataset's file is refused at once naming it; a config with a second YAML document or a value
# that cannot run is refused naming the key; an image far larger than the rig is refused from
# its header. Each command runs under `timeout 20`: a hang fails (exit 124) instead of blocking.
# Usage: cli_file_limits_test.sh VTR_BINARY SHARED_DATA_DIR
set -u
VTR="$1"
KITTI="$2/kitti-raw-2011_09_26_drive_0001/2011_09_26_drive_0001_sync"
WORK=$(mktemp -d /tmp/vtr-cli-limits.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
passed=0
failed=0

# expect NAME PATTERN... -- ARGS: vtr ARGS must exit 1 within 20 s and print every PATTERN.
expect() {
  local name="$1"; shift
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  local out code ok=1
  out=$(timeout 20 "$VTR" "$@" 2>&1); code=$?
  [ "$code" -eq 1 ] || { echo "FAIL $name: exit code $code (want 1): ${out:0:300}"; ok=0; }
  for p in "${patterns[@]}"; do
    grep -qF -- "$p" <<<"$out" || { echo "FAIL $name: output lacks '$p': ${out:0:300}"; ok=0; }
  done
  [ "${#out}" -lt 2000 ] || { echo "FAIL $name: ${#out} characters of output"; ok=0; }
  if [ $ok -eq 1 ]; then passed=$((passed + 1)); echo "ok   $name: $out" | head -1;
  else failed=$((failed + 1)); fi
}

expect "config: /dev/zero" "/dev/zero: is a character device, not a regular config file" -- \
  config --check /dev/zero
mkfifo "$WORK/fifo.yaml"
expect "config: a FIFO" "$WORK/fifo.yaml: is a FIFO, not a regular config file" -- \
  config --check "$WORK/fifo.yaml"
{ echo "vtr_config: 1"; head -c 2000000 /dev/zero | tr '\0' '#'; echo; } > "$WORK/big.yaml"
expect "config: over 1 MiB" "$WORK/big.yaml: config file is 2000015 bytes, more than the cap of 1048576 bytes (1 MiB)" -- \
  config --check "$WORK/big.yaml"
printf 'odometry: {min_inliers: 30}\n---\nodometry: {min_inliers: 5}\n' > "$WORK/two.yaml"
expect "config: two YAML documents" "$WORK/two.yaml:2: holds 2 YAML documents" -- \
  config --check "$WORK/two.yaml"

# Values a 2-core robot cannot run, each named by its key.
check_value() {
  local name="$1" yaml="$2" key="$3"
  printf '%s\n' "$yaml" > "$WORK/$name.yaml"
  expect "config: $name" "$WORK/$name.yaml:" "$key: must be" -- config --check "$WORK/$name.yaml"
}
check_value ransac "odometry: {ransac_iterations: 2147483647}" "odometry.ransac_iterations"
check_value edge "extractor: {orb: {edge_threshold: 100000}}" "extractor.orb.edge_threshold"
check_value patch "extractor: {orb: {patch_size: 100000}}" "extractor.orb.patch_size"
check_value grid "extractor: {grid: {cols: 100000, rows: 100000}}" "extractor.grid.cols"
check_value features "extractor: {orb: {max_features: 2000000000}}" "extractor.orb.max_features"
# A 50 MB value is quoted as its first 80 characters and its length.
{ printf 'odometry: {min_inliers: '; head -c 900000 /dev/zero | tr '\0' '7'; printf '}\n'; } \
  > "$WORK/long.yaml"
expect "config: a long value is quoted short" "odometry.min_inliers" "... (900000 bytes)" -- \
  config --check "$WORK/long.yaml"

# A dataset in vtr layout from three KITTI frames; its second left image claims 30000x30000.
mkdir -p "$WORK/ds/left" "$WORK/ds/right"
for i in 0 1 2; do
  cp "$KITTI/image_00/data/000000000$i.png" "$WORK/ds/left/00000$i.png"
  cp "$KITTI/image_01/data/000000000$i.png" "$WORK/ds/right/00000$i.png"
  echo "0.$i" >> "$WORK/ds/times.txt"
done
chmod -R u+w "$WORK/ds"
cat > "$WORK/ds/rig.yaml" <<YAML
vtr_stereo_rig: 1
image: {width: 1242, height: 375}
intrinsics: {fx: 721.5377, fy: 721.5377, cx: 609.5593, cy: 172.854}
baseline: 0.5372
YAML
# Signature, IHDR of 30000x30000 8-bit grey, then nothing: a decoder would allocate 900 MB.
printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x75\x30\x00\x00\x75\x30\x08\x00\x00\x00\x00' \
  > "$WORK/ds/left/000001.png"
expect "dataset: a 30000x30000 image" \
  "$WORK/ds/left/000001.png: image is 30000x30000 but the calibration says 1242x375" -- \
  odometry --dataset "$WORK/ds" --out "$WORK/o.txt"
cp "$KITTI/image_00/data/0000000001.png" "$WORK/ds/left/000001.png"
mv "$WORK/ds/times.txt" "$WORK/times.txt" && mkfifo "$WORK/ds/times.txt"
expect "dataset: timestamps as a FIFO" "$WORK/ds/times.txt: is a FIFO, not a regular timestamps file" -- \
  odometry --dataset "$WORK/ds" --out "$WORK/o.txt"
rm "$WORK/ds/times.txt" && mv "$WORK/times.txt" "$WORK/ds/times.txt"
mv "$WORK/ds/rig.yaml" "$WORK/rig.yaml" && mkfifo "$WORK/ds/rig.yaml"
expect "dataset: rig as a FIFO" "$WORK/ds/rig.yaml: is a FIFO, not a regular rig file" -- \
  odometry --dataset "$WORK/ds" --out "$WORK/o.txt"
rm "$WORK/ds/rig.yaml" && { cat "$WORK/rig.yaml"; printf -- '---\nbaseline: 1\n'; } > "$WORK/ds/rig.yaml"
expect "dataset: rig with two YAML documents" "$WORK/ds/rig.yaml: holds 2 YAML documents" -- \
  odometry --dataset "$WORK/ds" --out "$WORK/o.txt"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
