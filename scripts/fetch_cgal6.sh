#!/usr/bin/env bash
# Unpacks CGAL 6.0.1 (header-only Debian 13 package) into a folder without installing it, so the
# package can be built and tested against it as well as against Debian 12's CGAL 5.5.1.
# Usage: scripts/fetch_cgal6.sh [DIR]  (default /tmp/cgal6); prints the CGAL_DIR to use.
set -euo pipefail
dir=${1:-/tmp/cgal6}
cmake_dir="$dir/root/usr/lib/x86_64-linux-gnu/cmake/CGAL"
if [ ! -f "$cmake_dir/CGALConfig.cmake" ]; then
  mkdir -p "$dir/lists" "$dir/pkg"
  echo "deb http://deb.debian.org/debian trixie main" > "$dir/sources.list"
  o="-o Dir::Etc::SourceList=$dir/sources.list -o Dir::Etc::SourceParts=/dev/null -o Dir::State::Lists=$dir/lists"
  apt-get $o update -qq >&2
  (cd "$dir/pkg" && apt-get $o download libcgal-dev >&2)
  dpkg -x "$dir"/pkg/libcgal-dev_*.deb "$dir/root"
fi
echo "$cmake_dir"
