#!/usr/bin/env bash
# Unpacks CGAL 6.0.1 (header-only Debian 13 package) into a folder without installing it, so the
# package can be built and tested against it as well as against Debian 12's CGAL 5.5.1.
# Usage: scripts/fetch_cgal6.sh [DIR]  (default /tmp/cgal6); prints the CGAL_DIR to use.
# The package comes from the Debian mirror this machine's apt already uses (its deb822 sources,
# else its classic source list), with the suite trixie instead of the machine's own.
set -euo pipefail
dir=${1:-/tmp/cgal6}
cmake_dir="$dir/root/usr/lib/x86_64-linux-gnu/cmake/CGAL"
if [ ! -f "$cmake_dir/CGALConfig.cmake" ]; then
  mirror=""
  for sources in /etc/apt/sources.list.d/*.sources; do
    [ -f "$sources" ] || continue
    # The first URI of a stanza that serves the main archive (not the security archive).
    mirror=$(awk '/^URIs:/ { for(i = 2; i <= NF; ++i) if($i !~ /security/) { print $i; exit } }' "$sources")
    [ -n "$mirror" ] && break
  done
  if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
    mirror=$(awk '$1 == "deb" && $0 !~ /security/ { for(i = 2; i <= NF; ++i) if($i ~ /:\/\//) { print $i; exit } }' /etc/apt/sources.list)
  fi
  if [ -z "$mirror" ]; then
    echo "fetch_cgal6.sh: no Debian mirror found in /etc/apt/sources.list.d/*.sources or /etc/apt/sources.list" >&2
    exit 1
  fi
  mkdir -p "$dir/lists" "$dir/pkg"
  echo "deb $mirror trixie main" > "$dir/sources.list"
  o="-o Dir::Etc::SourceList=$dir/sources.list -o Dir::Etc::SourceParts=/dev/null -o Dir::State::Lists=$dir/lists"
  apt-get $o update -qq >&2
  (cd "$dir/pkg" && apt-get $o download libcgal-dev >&2)
  dpkg -x "$dir"/pkg/libcgal-dev_*.deb "$dir/root"
fi
echo "$cmake_dir"
