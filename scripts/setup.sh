#!/usr/bin/env bash
# Installs vtr's Debian packages (idempotent, as root on Debian 12) and builds
# vtr in Release into build/release. Usage: bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libopencv-dev libceres-dev libyaml-cpp-dev libcli11-dev
  libspdlog-dev libfmt-dev libsqlite3-dev sqlite3 libcairo2-dev
  libegl-dev libegl1-mesa-dev libgles-dev libgl-dev libgl1-mesa-dri
  libgtest-dev libgmock-dev libbenchmark-dev valgrind clang-format
  # the console (vtr console) and the one JSON serializer; its test in a real browser
  nlohmann-json3-dev libcpp-httplib-dev chromium chromium-driver python3-selenium
  # ROS 1 (docs/ros.md): the vtr_ros node, vtr_sim_ros, --bag input; the message definitions
  # (ros-*-msgs) for gencpp; rosmaster, roslaunch, rosbag and rostopic for the demo and tests
  libroscpp-dev librosbag-dev libimage-transport-dev libcv-bridge-dev libmessage-filters-dev
  libtf2-ros-dev libactionlib-dev libactionlib-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev
  libnav-msgs-dev libstd-msgs-dev libtf2-msgs-dev librosconsole-dev python3-gencpp python3-genmsg
  ros-std-msgs ros-actionlib-msgs ros-geometry-msgs ros-sensor-msgs ros-nav-msgs
  ros-rosgraph-msgs ros-tf2-msgs python3-rosmaster python3-roslaunch python3-rostopic
  python3-rosbag python3-rosnode python3-rosservice python3-rosgraph python3-roslib python3-rospy
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs
  python3-rosgraph-msgs python3-tf2-msgs python3-actionlib-msgs
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer and the sanitizer runtimes, llvm-symbolizer
  clang clang-14 libclang-rt-14-dev llvm-14
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[setup] installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

PRESET="${VTR_PRESET:-release}"
if [ "${CI:-}" = "true" ]; then PRESET=ci; fi
cmake --preset "$PRESET" >/dev/null
cmake --build --preset "$PRESET" -j "$(nproc)"
# A stable path to the CLI whatever preset built it.
ln -sfn "$PRESET" build/current
echo "[setup] built build/$PRESET/apps/vtr/vtr"
