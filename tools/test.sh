#!/usr/bin/env bash
# The whole test suite: set up (with the Pinocchio oracle, the Python package and Chromium for the viewer's browser
# test), build, and run every test through ctest (the Python tests of tests/python are ctest tests too, label python).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HEELTOE_WITH_PYTHON=1 HEELTOE_WITH_BROWSER=1 bash "$here/tools/setup.sh" "$here/build"
cd "$here/build"
ctest --output-on-failure -j "$(nproc)"
