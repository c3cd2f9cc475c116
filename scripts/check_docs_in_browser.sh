#!/usr/bin/env bash
# Opens every page of the built documentation (scripts/build_docs.sh) in headless Chromium and
# checks what a reader sees: links, images, formulas rendered by MathJax, the teaser on the first
# page (doc/Developable_approximation/check_pages_in_browser.py says what exactly).
# Usage: scripts/check_docs_in_browser.sh   (runs as root on Debian 12; installs what is missing)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install_packages.sh chromium python3
[ -f build/doc/html/index.html ] || scripts/build_docs.sh
/usr/bin/python3 doc/Developable_approximation/check_pages_in_browser.py build/doc/html "$(command -v chromium)"
