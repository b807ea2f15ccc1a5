#!/usr/bin/env bash
# vtr over ROS, end to end (docs/ros.md): starts its own rosmaster on a free local port
# with the simulator robot (vtr_sim_ros) and the vtr node (ros/launch/sim_demo.launch),
# teaches paper-route through the teach action while the pilot drives, repeats it forward
# and in reverse through the repeat action, records cmd_vel, vtr's status and the ground
# truth into OUT/ros_demo.bag and writes OUT/summary.json and OUT/index.html (the fields of
# `vtr demo`) from the ground truth. Everything goes through ROS topics and actions.
# Usage: bash scripts/ros_demo.sh OUT [--teach-length M] [--no-reverse] [--timeout S]
#        (run bash scripts/setup.sh first; VTR_BUILD: the build folder, default build/current)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:?usage: scripts/ros_demo.sh OUT [--teach-length M] [--no-reverse] [--timeout S]}"
shift
BUILD="${VTR_BUILD:-build/current}"
PKG="$BUILD/ros/vtr"
[ -x "$PKG/vtr_ros" ] || { echo "ros_demo: no $PKG/vtr_ros: run bash scripts/setup.sh" >&2; exit 2; }
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
rm -f "$OUT/ros_demo.bag" "$OUT"/ros_demo.bag.active
rm -rf "$OUT/maps"

PORT="$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://127.0.0.1:$PORT" ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_PACKAGE_PATH="$(cd "$BUILD/ros" && pwd):/usr/share"
export ROS_HOME="$OUT/ros-home" ROS_LOG_DIR="$OUT/ros-home/log"
export MESA_SHADER_CACHE_DISABLE=true
# Debian's ROS Python tools need Debian's Python first on PATH.
export PATH="/usr/bin:$PATH"

pids=()
stop_all() {
  # Newest first: the recorder closes its bag, roslaunch stops its nodes and its master.
  for ((i=${#pids[@]}-1; i>=0; i--)); do kill -INT "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
  pids=()
}
trap stop_all EXIT

echo "ros_demo: rosmaster on 127.0.0.1:$PORT, logs in $OUT/ros-home/log"
roslaunch -p "$PORT" vtr sim_demo.launch maps:="$OUT/maps" > "$OUT/roslaunch.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 300); do
  rostopic list 2>/dev/null | grep -q '^/vtr/status$' && break
  kill -0 "${pids[0]}" 2>/dev/null || { cat "$OUT/roslaunch.log" >&2; echo "ros_demo: roslaunch ended" >&2; exit 1; }
  sleep 0.2
done
rosbag record -O "$OUT/ros_demo.bag" /cmd_vel /vtr/status /ground_truth /odom /sim_status \
  /vtr/teach/result /vtr/repeat/result __name:=vtr_demo_record > "$OUT/rosbag.log" 2>&1 &
pids+=($!)
sleep 1

# The node's process, for its CPU time per frame (the demo prints it beside the latency).
VTR_PID="$(pgrep -n -f '/vtr_ros __name:=vtr' || echo 0)"
status=0
"$PKG/vtr_ros_demo" --out "$OUT" --vtr-pid "$VTR_PID" "$@" || status=$?
stop_all
trap - EXIT
rosbag info "$OUT/ros_demo.bag" | sed -n '1,40p'
exit "$status"
