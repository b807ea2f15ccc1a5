#!/usr/bin/env bash
# The closed loop over ROS (issue 22): scripts/ros_demo.sh teaches the first 12 m of
# paper-route through the teach action while the simulator's pilot drives, repeats it
# forward and in reverse through the repeat action, and this asserts, from the ground truth
# (summary.json) and the bag: both repeats completed, lateral RMS < 0.10 m and max < 0.40 m,
# and the bag holds cmd_vel and status messages. Usage: ros_closed_loop_test.sh OUT
set -euo pipefail
OUT="${1:?usage: ros_closed_loop_test.sh OUT}"
HERE="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$OUT"
bash "$HERE/../../scripts/ros_demo.sh" "$OUT" --teach-length 12 --timeout 300
/usr/bin/python3 - "$OUT" <<'PY'
import json, subprocess, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
repeats = s["repeats"]
names = [r["name"] for r in repeats]
assert names == ["forward", "reverse"], names
for r in repeats:
    print(r["name"], r["outcome"], "lateral RMS", r["lateral_rms_m"], "max", r["lateral_max_m"])
    assert r["completed"], r
    assert r["lateral_rms_m"] < 0.10 and r["lateral_max_m"] < 0.40, r
    assert r["distance_m"] > 10.0, r
info = subprocess.run(["rosbag", "info", "--yaml", out + "/ros_demo.bag"], capture_output=True,
                      text=True, check=True).stdout
counts = {}
topic = None
for line in info.splitlines():
    line = line.strip()
    if line.startswith("- topic:"): topic = line.split(":", 1)[1].strip()
    if line.startswith("messages:") and topic: counts[topic] = int(line.split(":")[1])
print(counts)
assert counts.get("/cmd_vel", 0) > 100, counts
assert counts.get("/vtr/status", 0) > 200, counts
assert counts.get("/ground_truth", 0) > 200, counts
print("ros closed loop: ok")
PY
