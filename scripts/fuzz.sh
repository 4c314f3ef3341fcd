#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/fuzz_*.cpp) with clang into
# build-fuzz/ and runs each for a bounded time on a copy of its seed corpus.
#   scripts/fuzz.sh [seconds-per-target] [target ...]     (default: 20 s, all targets)
# Exits non-zero when any target reports a finding (crash, hang > 10 s,
# out-of-memory > 2 GB, sanitizer report, uncaught exception); the input that
# caused it is kept in build-fuzz/findings/<target>/ and named in the output.
# New corpus entries stay in build-fuzz/corpus/<target>/ (not in the source tree).
# FUZZ_BUILD=DIR uses the targets of a build already configured with
# -DTINYDEM_FUZZ=ON (scripts/test.sh's build-asan/) instead of build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
case "$seconds" in
  ''|*[!0-9]*) echo "fuzz.sh: expected a number of seconds per target, got '$seconds'" >&2; exit 2 ;;
esac
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in tests/fuzz/fuzz_*.cpp; do n=$(basename "$f" .cpp); targets+=("${n#fuzz_}"); done
fi

# -O1 -g1, as the sanitizer build: the sanitizers' documented level, line
# tables for their reports, and well under half the compile time of -O2 -g.
bdir=${FUZZ_BUILD:-build-fuzz}
if [ -z "${FUZZ_BUILD:-}" ]; then
  CXX=clang++ cmake -S . -B build-fuzz -DTINYDEM_FUZZ=ON -DTINYDEM_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
fi
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build "$bdir" -j"$(nproc)" --target "${build_targets[@]}" >"$bdir"/fuzz-build.log 2>&1 || {
  tail -30 "$bdir"/fuzz-build.log >&2
  echo "fuzz.sh: building the fuzz targets failed (log: $bdir/fuzz-build.log)" >&2
  exit 1
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
findings=0
for t in "${targets[@]}"; do
  corpus=$bdir/corpus/$t found=$bdir/findings/$t
  rm -rf "$corpus"
  mkdir -p "$corpus" "$found"
  cp tests/fuzz/corpus/"$t"/* "$corpus"/
  dict=()
  [ -f tests/fuzz/"$t".dict ] && dict=(-dict=tests/fuzz/"$t".dict)
  log=$bdir/fuzz_$t.log
  if "$bdir"/fuzz_"$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      "${dict[@]}" -artifact_prefix="$found"/ "$corpus" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz: $t: ${runs:-?} runs in ${seconds} s, no finding"
  else
    findings=$((findings + 1))
    echo "fuzz: $t: FINDING (log: $log)"
    grep -E "ERROR|SUMMARY|runtime error|finding|Test unit written|uncaught|terminate" "$log" | head -20 | sed 's/^/  /'
  fi
done
if [ "$findings" -gt 0 ]; then
  echo "fuzz: $findings target(s) with findings; inputs in $bdir/findings/"
  exit 1
fi
