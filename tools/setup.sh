#!/usr/bin/env bash
# Installs what heeltoe needs on Debian 12 (only what is missing), then configures and builds it.
#   tools/setup.sh [build-dir] [extra cmake arguments...]
# Environment: HEELTOE_WITH_PYTHON=1 also prepares the Python environment (in <build-dir>/venv) with Pinocchio for
# the oracle tests and the plotting scripts, builds the Python package heeltoe in <build-dir>/python and installs it
# into that environment (docs/python.md); HEELTOE_WITH_FUZZ=1 also installs clang-14, its libFuzzer runtime and
# OpenMP (which SUNDIALS' CMake package asks for) for tools/fuzz.sh; HEELTOE_WITH_BROWSER=1 also installs Debian's
# chromium for the browser test of heeltoe view's page. The page's npm packages (three.js, esbuild, playwright-core)
# go into <build-dir>/web (tools/web_env.sh), with Node.js and npm from Debian when the machine has no npm.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
shift || true

# System packages, installed only when missing (HEELTOE_WITH_FUZZ=1 adds clang-14, libFuzzer, OpenMP).
packages=(build-essential cmake ninja-build libeigen3-dev liburdfdom-dev libsundials-dev catch2 python3 python3-venv)
[ "${HEELTOE_WITH_FUZZ:-0}" = "1" ] && packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
[ "${HEELTOE_WITH_BROWSER:-0}" = "1" ] && packages+=(chromium)
# Node.js and npm for heeltoe view's page; a machine whose node came with its own npm keeps them.
command -v npm > /dev/null 2>&1 || packages+=(nodejs npm)
# The Python package's extension module needs Python's headers (Debian's, for Debian's python3).
[ "${HEELTOE_WITH_PYTHON:-0}" = "1" ] && packages+=(python3-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq >&2
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# Python with Pinocchio (the outside oracle) and matplotlib (plots).
cmake_args=()
if [ "${HEELTOE_WITH_PYTHON:-0}" = "1" ]; then
  python="$(bash "$here/tools/python_env.sh" "$build/venv" | tail -n 1)"
  cmake_args+=("-DHEELTOE_PYTHON=$python" "-DHEELTOE_PYTHON_MODULE=ON")
fi

# heeltoe view's page: three.js and esbuild (and the browser test's playwright-core) from npm.
bash "$here/tools/web_env.sh" "$build/web"
cmake_args+=("-DHEELTOE_WEB_MODULES=$build/web/node_modules")

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}" "$@" >&2
cmake --build "$build" -j "$(nproc)" >&2

# The package built in <build>/python, installed into the venv as a path entry (the module links this build's
# library; `pip install .` makes a wheel instead, docs/python.md).
if [ "${HEELTOE_WITH_PYTHON:-0}" = "1" ]; then
  site="$("$python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
  printf '%s\n' "$build/python" >"$site/heeltoe-build.pth"
  "$python" -c 'import heeltoe' >&2
fi
