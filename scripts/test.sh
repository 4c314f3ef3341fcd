#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test.
#   scripts/test.sh          the suite CI runs
#   scripts/test.sh --long   also the long cases (tagged [long], and TINYDEM_LONG=1 cases)
# Parts, in order; a failure in any of them makes the script exit non-zero,
# but the later parts still run:
#   1. build/ (Release) and its ctest, as before;
#   2. build-asan/ (Clang, -DTINYDEM_SANITIZE=ON -DTINYDEM_FUZZ=ON,
#      RelWithDebInfo: address and undefined-behaviour sanitizers, and the
#      libFuzzer targets from the same objects) and its ctest, without the
#      long runs of the built-in scenes (tests named "scene ..."), of the
#      course's exercises ("course ..."), of `tinydem study --quick` and of
#      the stability suite's long settling beds, the cohesive column, the
#      contact report's bed and `tinydem scenes` (its run estimates), which
#      the Release build runs;
#   3. the fuzz targets of build-asan/ (scripts/fuzz.sh): 3 s each, 300 s
#      each with --long.
# The last line is "N passed, M failed": the ctest results of both builds,
# plus one failure for a build that failed and one per fuzz target with a finding.
set -euo pipefail
cd "$(dirname "$0")/.."
long=0
for a in "$@"; do
  case "$a" in
    --long) long=1 ;;
    *) echo "test.sh: unknown option '$a' (expected --long)" >&2; exit 2 ;;
  esac
done
bash scripts/deps.sh

passed=0 failed=0
# Runs ctest in directory $1 (further arguments go to ctest), shows its
# output, and adds its counts.
run_ctest() {
  local dir=$1 log rc=0
  shift
  log=$(mktemp)
  (
    cd "$dir"
    # Tests run two at a time, each with up to two OpenMP threads: threads that
    # wait passively do not steal the cores the other test needs.
    export OMP_WAIT_POLICY=passive
    if [ "$long" = 1 ]; then export TINYDEM_LONG=1; fi
    ctest --output-on-failure -j2 "$@"
  ) 2>&1 | tee "$log" || rc=$?
  # "100% tests passed, 0 tests failed out of 64"
  local line total bad
  line=$(grep -E '[0-9]+ tests failed out of [0-9]+' "$log" | tail -1 || true)
  rm -f "$log"
  if [ -z "$line" ]; then
    echo "test.sh: ctest in $dir printed no result line" >&2
    failed=$((failed + 1))
    return 1
  fi
  total=$(echo "$line" | sed -E 's/.* out of ([0-9]+).*/\1/')
  bad=$(echo "$line" | sed -E 's/.* ([0-9]+) tests failed out of.*/\1/')
  passed=$((passed + total - bad))
  failed=$((failed + bad))
  [ "$rc" = 0 ] && [ "$bad" = 0 ]
}

status=0
start=$(date +%s) mark=$(date +%s)
took() {  # prints how long the part since the last call took
  local now
  now=$(date +%s)
  echo "test.sh: $1 took $((now - mark)) s"
  mark=$now
}
if bash scripts/build.sh; then
  run_ctest build || status=1
else
  echo "test.sh: the build in build/ failed" >&2
  failed=$((failed + 1)) status=1
fi

took "build/ and its tests"

echo
echo "test.sh: sanitizer build (build-asan/, address + undefined behaviour, and the fuzz targets)"
# The test runner, the command line it runs and the fuzz targets, all from
# one Clang build: a second sanitized build for the fuzzers alone took
# 210 s of a 974 s run. RelWithDebInfo at -O1 with line tables (-g1): enough
# for the sanitizers' stack traces (file:line), and the optimisation level
# their documentation recommends.
if [ -f build-asan/CMakeCache.txt ] && ! grep -q '^CMAKE_CXX_COMPILER:.*clang' build-asan/CMakeCache.txt; then
  rm -rf build-asan  # configured with GCC before the sanitizer build moved to Clang
fi
fuzz_targets=()
for f in tests/fuzz/fuzz_*.cpp; do fuzz_targets+=("$(basename "$f" .cpp)"); done
if CXX=clang++ cmake -S . -B build-asan -DTINYDEM_SANITIZE=ON -DTINYDEM_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null &&
   cmake --build build-asan -j"$(nproc)" --target tinydem_tests tinydem "${fuzz_targets[@]}" \
     >build-asan/build.log 2>&1; then
  took "the sanitizer build"
  # Without the runs of the built-in scenes (their exports and the run-time
  # estimates of `tinydem scenes` among them), the course's exercises, the
  # end-to-end `study --quick` and the stability suite's long settling beds
  # (minutes each under the sanitizers; the Release build runs them, and
  # the same code runs under the sanitizers in the shorter tests).
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0} \
    run_ctest build-asan -E '^(scene |course |tinydem study --quick|stability: a (resting pile|bed with)|cohesion: a collapsed column|contact report: the forces sum|cli: `scenes` lists)' || status=1
else
  tail -30 build-asan/build.log >&2 || true
  echo "test.sh: the sanitizer build in build-asan/ failed (log: build-asan/build.log)" >&2
  failed=$((failed + 1)) status=1
fi
took "the sanitizer tests"

echo
echo "test.sh: fuzzing the readers (scripts/fuzz.sh)"
fuzz_log=$(mktemp)
if [ "$long" = 1 ]; then seconds=300; else seconds=3; fi
fuzz_rc=0
FUZZ_BUILD=build-asan bash scripts/fuzz.sh "$seconds" 2>&1 | tee "$fuzz_log" || fuzz_rc=$?
fuzz_bad=$(grep -c -E '^fuzz: [a-z]+: FINDING' "$fuzz_log" || true)
rm -f "$fuzz_log"
if [ "$fuzz_rc" != 0 ]; then
  status=1
  [ "$fuzz_bad" = 0 ] && fuzz_bad=1  # it failed before running a target (the build)
fi
failed=$((failed + fuzz_bad))

took "fuzzing (build and runs)"
echo
echo "test.sh: done in $(( $(date +%s) - start )) s"
echo "$passed passed, $failed failed"
exit "$status"
