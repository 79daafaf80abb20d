#!/usr/bin/env bash
# Installs polyform's build and run dependencies from Debian 12's archive, and the Node packages
# of polyform view's pages (web/package-lock.json, npm ci). Idempotent.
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
  chromium                           # the browser tests of polyform view's pages (web/test/)
)
# Node.js and npm build the pages (esbuild) and drive the browser tests: Debian's, unless a node
# is installed already.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)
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

# playwright-core needs Node.js 20 or newer (Debian 12's own is 18).
if [ "$(node -p 'process.versions.node.split(".")[0]')" -lt 20 ]; then
  echo "install-deps.sh: Node.js $(node --version) is too old for the browser tests (playwright-core needs 20 or newer)" >&2
  exit 1
fi
# The pages' libraries and tools, exactly as pinned by web/package-lock.json (skipped when
# node_modules was installed from this lock file already).
web="$(cd "$(dirname "$0")/.." && pwd)/web"
if [ ! -f "$web/node_modules/.package-lock.json" ] || [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; then
  echo "installing web/node_modules (npm ci)"
  npm ci --prefix "$web" --no-audit --no-fund --loglevel=error
fi
