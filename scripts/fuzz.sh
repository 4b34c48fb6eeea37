#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang (-DSTORMER_FUZZ=ON:
# -fsanitize=fuzzer,address,undefined, every sanitizer report fatal) into build-fuzz/ and runs
# them one after another, each for SECONDS (default 60), with a per-input timeout, an RSS and a
# single-allocation limit. Prints per target the executions run and whether anything was found.
# A finding (crash, sanitizer report, leak, timeout, out-of-memory) is saved under
# build-fuzz/findings/<target>/ and copied to tests/fuzz/regressions/<target>/, which the normal
# test suite replays (fuzz_replay_tests). Exit status 1 if anything was found.
#
# Usage: scripts/fuzz.sh [SECONDS]; FUZZ_TARGETS="conf rcg" runs a subset. The working corpus
# grows in build-fuzz/work/<target>/ (the seeds in tests/fuzz/corpus/ are never modified).
set -euo pipefail
seconds=${1:-60}
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "fuzz.sh: SECONDS must be a positive integer, got '$seconds'" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-fuzz"
all_targets="conf net_file checkpoint trace_episode command rcg curve_csv"
targets=${FUZZ_TARGETS:-$all_targets}

# clang with libFuzzer (Debian's clang ships it); install it when root, else say how.
if ! command -v clang++ >/dev/null 2>&1 ||
  ! compgen -G "/usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && apt-get install -y -qq clang
  else
    echo "fuzz.sh: clang with libFuzzer is missing; run: sudo apt-get install -y clang" >&2
    exit 1
  fi
fi

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSTORMER_FUZZ=ON -DSTORMER_BUILD_TESTS=OFF >/dev/null
build_targets=()
for t in $targets; do build_targets+=("fuzz_$t"); done
cmake --build "$build" -j "$(nproc)" --target "${build_targets[@]}" >/dev/null

export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
found_any=0
for t in $targets; do
  seeds="$root/tests/fuzz/corpus/$t"
  work="$build/work/$t"
  findings="$build/findings/$t"
  log="$build/logs/$t.log"
  mkdir -p "$work" "$findings" "$(dirname "$log")"
  before=$(ls "$findings" | wc -l)
  status=0
  "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=256 -print_final_stats=1 -artifact_prefix="$findings/" \
    "$work" "$seeds" >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  ran=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  new=$(ls -t "$findings" | head -n $(($(ls "$findings" | wc -l) - before)))
  if [ "$status" -eq 0 ] && [ -z "$new" ]; then
    echo "fuzz $t: ${ran:-$seconds} s, ${execs:-?} executions, nothing found"
    continue
  fi
  found_any=1
  echo "fuzz $t: FOUND after ${execs:-?} executions (exit $status; log $log)"
  grep -m3 -E "ERROR: |runtime error:|SUMMARY: |terminate called|what\(\)" "$log" | sed 's/^/  /' || true
  mkdir -p "$root/tests/fuzz/regressions/$t"
  for f in $new; do
    cp "$findings/$f" "$root/tests/fuzz/regressions/$t/$f"
    echo "  saved $findings/$f -> tests/fuzz/regressions/$t/$f"
  done
done
exit "$found_any"
