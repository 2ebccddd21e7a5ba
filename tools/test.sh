#!/usr/bin/env bash
# The whole test suite: set up (with the Pinocchio oracle and the Python package), build, and run every test through
# ctest (the Python tests of tests/python are ctest tests too, label python).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HEELTOE_WITH_PYTHON=1 bash "$here/tools/setup.sh" "$here/build"
cd "$here/build"
ctest --output-on-failure -j "$(nproc)"
