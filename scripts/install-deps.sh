#!/usr/bin/env bash
# Installs polyform's build and run dependencies from Debian 12's archive. Idempotent.
# Run as root, or as a user with sudo.
set -euo pipefail
packages=(
  cmake g++ make pkg-config          # toolchain
  libeigen3-dev                      # vectors and small matrices
  nlohmann-json3-dev                 # experiment and robot model files
  libbullet-dev                      # rigid-body physics (double-precision build)
  libosmesa6-dev                     # headless software OpenGL
  libpng-dev                         # PNG frames and figures
  libfreetype-dev fonts-dejavu-core  # text in frames and figures
  ffmpeg                             # H.264 video
  libgtest-dev libgmock-dev          # tests
  libbenchmark-dev                   # benchmarks
  python3-matplotlib                 # figures of scripts/reproduce.py and examples/analyse_run.py
  pybind11-dev python3-dev           # the polyform Python module (python/)
  python3-numpy python3-pandas       # its arrays; examples/analyse_run.py
  python3-pytest                     # its tests (tests/python/)
  clang-14 libfuzzer-14-dev libclang-rt-14-dev  # fuzzing (scripts/fuzz.sh); ASan/TSan come with g++
)
as_root=()
if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
