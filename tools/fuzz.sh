#!/usr/bin/env bash
# The libFuzzer targets of tests/fuzz: set up clang-14 (only when missing), build them in build-fuzz, run each on a
# copy of its seed corpus for a bounded time. Exits non-zero when any target finds a crash, a sanitizer report, a
# leak, an exception other than heeltoe::Error, or an input that runs longer than 10 s; the input is kept in
# build-fuzz/findings/<target>/ (copy it into tests/fuzz/<target>/ and add a regression test to the suite).
#   tools/fuzz.sh [seconds per target, default 50] [targets...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-fuzz"
seconds="${1:-50}"
shift || true
targets=("$@")
[ "${#targets[@]}" -eq 0 ] && targets=(urdf key_value scenario dh csv_columns csv_table cli)

HEELTOE_WITH_FUZZ=1 bash "$here/tools/setup.sh" "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DHEELTOE_FUZZ=ON \
  -DHEELTOE_BUILD_TESTS=OFF -DHEELTOE_BUILD_APPS=OFF

# urdfdom leaks its own link graph on a URDF whose joints form a loop (tests/lsan.supp); halt on any UB report.
export LSAN_OPTIONS="suppressions=$here/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
failed=()
for target in "${targets[@]}"; do
  corpus="$build/corpus/$target" findings="$build/findings/$target"
  mkdir -p "$corpus" "$findings"
  echo "fuzz: $target for ${seconds} s" >&2
  # New inputs go to the copy of the corpus; the seeds in tests/fuzz/<target> are read only.
  if ! (cd "$build" && "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "$here/tests/fuzz/$target" \
        > "$build/fuzz_$target.log" 2>&1); then
    echo "fuzz: $target FAILED, input(s) in $findings:" >&2
    ls "$findings" >&2
    grep -E "ERROR|SUMMARY|==[0-9]+==|deadly|timeout|leak" "$build/fuzz_$target.log" | head -20 >&2 || true
    failed+=("$target")
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz_$target.log" | tail -2 >&2 || true
  fi
done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: no findings in ${targets[*]}" >&2
