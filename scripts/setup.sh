#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (when missing) and configures a Release build.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake arguments...]    (default BUILD_DIR: ./build)
# Runs as root on a fresh Debian 12 machine.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
shift || true

"$root/scripts/install_packages.sh" cmake g++ make libcgal-dev libcgal-demo libeigen3-dev libtbb-dev \
  libboost-dev libboost-program-options-dev nlohmann-json3-dev libmetis-dev pkg-config libdxflib-dev python3-ezdxf librsvg2-bin libcairo2-dev poppler-utils \
  pybind11-dev python3-dev python3-numpy python3-pytest python3-meshio

# The Python module is built for, and tested with, Debian's python3 (whose NumPy, pytest and
# meshio the packages above install), even where another python3 comes first on the PATH.
python=()
if [ -x /usr/bin/python3 ]; then
  python=(-DPython_EXECUTABLE=/usr/bin/python3)
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${python[@]}" "$@"
