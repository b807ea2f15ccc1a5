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
