#!/usr/bin/env bash
# heeltoe beside Pinocchio: sets up the Python environment, builds the benchmark, runs it pinned to one core.
#
#   bench/run.sh [--states N] [--rounds R] [--batch-ms T]
#
# Environment: HEELTOE_BENCH_BUILD (build folder, default <repo>/build-bench), BENCH_CPU (core to pin to, default
# the last one), JOBS (parallel compile jobs, default 2). The first build compiles one header-only Pinocchio
# translation unit: about 5 minutes and 5.5 GB of memory with GCC 12. Later runs rebuild only what changed.
# Prints the Markdown table on stdout; set-up and build messages go to stderr.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${HEELTOE_BENCH_BUILD:-$repo/build-bench}"
cpu="${BENCH_CPU:-$(($(nproc) - 1))}"
mkdir -p "$build"

# Python: pin + example-robot-data (the oracle's venv recipe), plus the two cmeel packages that pin's CMake config
# needs (the versions the wheel was built with).
py="$(bash "$repo/tools/python_env.sh" "$build/venv" | tail -n 1)"
extra=(cmeel-eigen==3.4.1 cmeel-urdfdom-headers==3.0.0)
stamp="$build/venv/.heeltoe-bench-stamp"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "${extra[*]}" ]; then
  echo "run.sh: installing ${extra[*]}" >&2
  "$py" -m pip install --disable-pip-version-check --no-input -q "${extra[@]}" >&2
  printf '%s\n' "${extra[*]}" >"$stamp"
fi
prefix="$("$py" -c 'import os, sysconfig; print(os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix"))')"

# Models: Pinocchio text archives from the pin wheel's own URDF parser, and the manifest the benchmark reads.
"$py" "$repo/bench/prepare_models.py" --list "$repo/bench/models.txt" --repo "$repo" --out "$build/models" >&2

# Build: heeltoe from this repository and header-only Pinocchio, both -O3 -march=native.
cmake -S "$repo/bench" -B "$build/cmake" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPINOCCHIO_PREFIX="$prefix" >&2
cmake --build "$build/cmake" -j"${JOBS:-2}" >&2

# Run, pinned to one core.
{
  echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores, pinned to core $cpu"
  echo "compiler: $(c++ --version | head -n 1); flags: -O3 -DNDEBUG -march=native; Pinocchio $("$py" -c 'import pinocchio; print(pinocchio.__version__)') header-only"
} >&2
taskset -c "$cpu" "$build/cmake/heeltoe_bench" "$build/models/manifest.txt" "$@"
