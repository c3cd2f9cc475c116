#!/usr/bin/env bash
# Builds the API reference and user manual into build/doc/html, with Doxygen's warnings as errors
# (any warning makes this script fail), then copies MathJax next to the pages so that the formulas
# render offline, from disk. No LaTeX is needed.
# Usage: scripts/build_docs.sh        (runs as root on Debian 12; installs what is missing)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

scripts/install_packages.sh doxygen libjs-mathjax

html=build/doc/html
mathjax_source=/usr/share/javascript/mathjax
mkdir -p build/doc

# Doxygen prints nothing when all is well; with WARN_AS_ERROR = FAIL_ON_WARNINGS it prints every
# warning and exits non-zero, which stops this script (set -e).
doxygen doc/Developable_approximation/Doxyfile

# The pages load mathjax/MathJax.js (MATHJAX_RELPATH in the Doxyfile) with the TeX input and the
# SVG output. These are the files MathJax 2 loads for that set-up (about 2.5 MB of the 54 MB that
# libjs-mathjax installs): the loader, its extensions (tex2jax, the menu, the TeX extensions loaded
# on demand), the TeX input, the element jax, and the SVG output with its TeX font only.
if [ ! -f "$mathjax_source/MathJax.js" ]; then
  echo "build_docs.sh: $mathjax_source/MathJax.js is missing (package libjs-mathjax)" >&2
  exit 1
fi
rm -rf "$html/mathjax"
mkdir -p "$html/mathjax/jax/input" "$html/mathjax/jax/output/SVG/fonts" "$html/mathjax/localization"
cp -L "$mathjax_source/MathJax.js" "$html/mathjax/"
cp -RL "$mathjax_source/extensions" "$html/mathjax/"
cp -RL "$mathjax_source/jax/element" "$html/mathjax/jax/"
cp -RL "$mathjax_source/jax/input/TeX" "$html/mathjax/jax/input/"
cp -L "$mathjax_source/jax/output/SVG/config.js" "$mathjax_source/jax/output/SVG/jax.js" \
  "$html/mathjax/jax/output/SVG/"
cp -RL "$mathjax_source/jax/output/SVG/autoload" "$html/mathjax/jax/output/SVG/"
cp -RL "$mathjax_source/jax/output/SVG/fonts/TeX" "$html/mathjax/jax/output/SVG/fonts/"
if [ -d "$mathjax_source/localization/en" ]; then
  cp -RL "$mathjax_source/localization/en" "$html/mathjax/localization/"
fi

echo "Documentation: $(pwd)/$html/index.html"
