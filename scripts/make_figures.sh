#!/usr/bin/env bash
# Makes the figures of the manual and the README (doc/Developable_approximation/fig/*.png) from
# real runs of the package's programs, so that they cannot drift from the code: builds the
# command-line program in BUILD (configured by scripts/setup.sh if needed), then runs each figure
# script of doc/Developable_approximation/fig/ with Debian's Python and matplotlib. About 10 minutes
# on a 2-core machine.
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
python=/usr/bin/python3
made() { echo "Figure: $*"; }

$python "$fig/make_teaser.py" "$program" "$meshes/elephant.off" "$fig/teaser_elephant.png"
made "$fig/teaser_elephant.png"
$python "$fig/make_pattern_figures.py" "$program" "$meshes/fandisk.off" "$fig/fandisk"
made "$fig/fandisk_pieces.png $fig/fandisk_pattern.png $fig/fandisk_assembly_map.png"

# The paper's figures are on the Stanford bunny, which the workplace's shared data has (CGAL's demo
# data has none of its size), and so are the authors' timings; without them, the figures in the
# repository are kept.
shared=../shared
bunny=$shared/data/meshes/bunny.off
if [ -f "$bunny" ]; then
  # The program's own picture of its result (--picture), at the defaults.
  work=$(mktemp -d)
  "$program" --quiet --picture "$work/picture.png" "$bunny" "$work/result.off" > /dev/null
  cp "$work/picture.png" "$fig/picture_bunny.png"
  rm -r "$work"
  made "$fig/picture_bunny.png"
  $python "$fig/make_parameter_figure.py" "$program" "$bunny" "$fig/cone_angle_bunny.png" --min-angle 2.5 5 10 20
  made "$fig/cone_angle_bunny.png"
  $python "$fig/make_parameter_figure.py" "$program" "$bunny" "$fig/radius_bunny.png" --radius 0.05 0.1 0.2
  made "$fig/radius_bunny.png"
  $python "$fig/make_gauss_image_figure.py" "$program" "$bunny" "$fig/gauss_image_bunny.png"
  made "$fig/gauss_image_bunny.png"
  $python "$fig/make_fidelity_figure.py" "$program" "$bunny" "$fig/fidelity_bunny.png"
  made "$fig/fidelity_bunny.png"
  # The performance figure: from one run of the speed benchmark (6 minutes), which the manual's
  # table of Performance quotes.
  cmake --build "$build" -j2 --target developable_approximation_speed
  speed=$(mktemp)
  "$build/benchmark/Developable_approximation/developable_approximation_speed" --sequential | tee "$speed"
  $python "$fig/make_performance_figure.py" "$speed" "$shared/reference/timings.csv" "$fig/performance_bunny.png"
  rm "$speed"
  made "$fig/performance_bunny.png"
else
  echo "Not remade: the figures on the Stanford bunny (they need $bunny)"
fi
