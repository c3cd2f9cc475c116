#!/usr/bin/env bash
# Makes the figures of the manual and the README (doc/Developable_approximation/fig/*.png) from
# real runs of the package's programs, so that they cannot drift from the code: builds the
# command-line program in BUILD (configured by scripts/setup.sh if needed), then runs each figure
# script of doc/Developable_approximation/fig/ with Debian's Python and matplotlib.
# Usage: scripts/make_figures.sh [BUILD]   (default build; runs as root on Debian 12)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
scripts/install_packages.sh python3-matplotlib librsvg2-bin
[ -f "$build/CMakeCache.txt" ] || scripts/setup.sh "$build"
cmake --build "$build" -j2 --target developable_approximation_cli
program="$build/examples/Developable_approximation/developable_approximation"
meshes="$build/cgal_data/data/meshes"
fig=doc/Developable_approximation/fig
/usr/bin/python3 "$fig/make_teaser.py" "$program" "$meshes/elephant.off" "$fig/teaser_elephant.png"
echo "Figure: $fig/teaser_elephant.png"
# The paper's figures are on the Stanford bunny, which the workplace's shared data has (CGAL's demo
# data has none of its size); without it, the figure in the repository is kept.
bunny=../shared/data/meshes/bunny.off
if [ -f "$bunny" ]; then
  /usr/bin/python3 "$fig/make_cone_angle_figure.py" "$program" "$bunny" "$fig/cone_angle_bunny.png"
  echo "Figure: $fig/cone_angle_bunny.png"
else
  echo "Not remade: $fig/cone_angle_bunny.png (needs $bunny)"
fi
