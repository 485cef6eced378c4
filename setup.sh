#!/usr/bin/env bash
# Installs exactly the Debian packages the build and tests need (idempotent; sudo when not root),
# then configures and builds. Usage: ./setup.sh [build-dir] [extra cmake args...]
set -euo pipefail
cd "$(dirname "$0")"
packages=(build-essential cmake pkg-config ccache libimgui-dev libglfw3-dev python3-glad libeigen3-dev
  libtinyobjloader-dev libcoin-dev doctest-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libtbb-dev fonts-dejavu-core libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri xvfb xauth xdotool
  chromium  # chromium: the instructions page is checked in a real browser (tests/ui/instructions_test.cpp)
  libocct-data-exchange-dev  # STEP/IGES import (engine/io/step_reader.h); pulls in the other libocct-*-dev
  clang libclang-rt-14-dev)  # the readers' libFuzzer targets (tests/fuzz), a short run of which CI makes
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}" >&2
  for attempt in 1 2 3 4 5; do  # another process may hold the dpkg lock for a moment
    if $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
      break
    fi
    [ "$attempt" -eq 5 ] && { echo "setup: apt-get failed" >&2; exit 1; }
    sleep 5
  done
fi
build=${1:-build}
shift || true
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
