#!/usr/bin/env bash
# Builds the API reference and user manual into build/doc/html (needs LaTeX for the formulas).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install_packages.sh doxygen texlive-latex-base texlive-latex-extra ghostscript
mkdir -p build
doxygen doc/Developable_approximation/Doxyfile
echo "Documentation: $(pwd)/build/doc/html/index.html"
