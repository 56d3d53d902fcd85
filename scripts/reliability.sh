#!/usr/bin/env bash
# Reliability checks (sanitizers and fuzzing), run by scripts/test.sh after the main ctest:
#  (a) an ASan+UBSan build of core and the CLI (build-asan, no GUI) runs the core and CLI tests;
#  (b) a libFuzzer build (build-fuzz, clang) replays the seed corpus, then fuzzes a copy of it for a bounded
#      time; any crash fails the script, and the crashing input is kept in build-fuzz/crashes/ (add it to
#      tests/fuzz/corpus/ once fixed).
# Environment: FUZZ_SECONDS (default 60), JOBS (default 2), RELIABILITY_SKIP_ASAN=1 / RELIABILITY_SKIP_FUZZ=1.
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
JOBS=${JOBS:-2}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
start=$(date +%s)

if [ "${RELIABILITY_SKIP_ASAN:-0}" != 1 ]; then
  echo "== reliability: ASan+UBSan build (build-asan)"
  # clang when present: its sanitizers build faster here and match the fuzz build; gcc otherwise.
  if command -v clang++ >/dev/null; then cxx=clang++; cc=clang; else cxx=g++; cc=gcc; fi
  # RelWithDebInfo: optimised enough for the tests' time limits, with lines in the reports.
  CC=$cc CXX=$cxx cmake -S . -B build-asan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMETAVOL_SANITIZE=ON -DMETAVOL_GUI=OFF -DMETAVOL_MESH=OFF -DMETAVOL_TESTS=ON >/dev/null
  cmake --build build-asan -j"$JOBS" --target metavol metavol_core_tests metavol_cli_tests metavol_fuzz_replay
  # Any report is fatal; a leak is a report too.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  # The accuracy tests against the ray oracle are left to the main run: their references are keyed by the
  # exact bits of what the Release build computes, and the oracle itself under ASan would take an hour.
  accuracy='Oracle|TrueVolume|ErrorControlSect3|CertifiedBoundsSect3|CertifiedControlSect3|LeafRuleSect3|TrueVolumeStays'
  (cd build-asan && ctest --output-on-failure -j"$JOBS" -L 'core|cli' -E "$accuracy")
  echo "== reliability: sanitizer run clean ($(( $(date +%s) - start )) s so far)"
fi

if [ "${RELIABILITY_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== reliability: libFuzzer build (build-fuzz)"
  CC=clang CXX=clang++ cmake -S . -B build-fuzz "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMETAVOL_FUZZ=ON -DMETAVOL_GUI=OFF -DMETAVOL_TESTS=OFF >/dev/null
  cmake --build build-fuzz -j"$JOBS" --target metavol_scene_fuzzer
  fuzzer=build-fuzz/bin/metavol_scene_fuzzer
  rm -rf build-fuzz/corpus build-fuzz/crashes
  mkdir -p build-fuzz/corpus build-fuzz/crashes
  cp tests/fuzz/corpus/* build-fuzz/corpus/
  export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
  # Every seed and every past crash first, each once.
  "$fuzzer" -runs=0 tests/fuzz/corpus/ 2>&1 | tail -n 2
  log=build-fuzz/fuzz.log
  set +e
  "$fuzzer" -max_total_time="$FUZZ_SECONDS" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/crashes/ build-fuzz/corpus/ >"$log" 2>&1
  status=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  crashes=$(find build-fuzz/crashes -type f | wc -l)
  if [ "$status" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    tail -n 60 "$log"
    echo "== reliability: FUZZER FOUND A CRASH (exit $status); inputs in build-fuzz/crashes/:"
    ls -l build-fuzz/crashes/
    exit 1
  fi
  echo "== reliability: fuzzing ${FUZZ_SECONDS} s: ${execs:-?} executions, 0 crashes"
fi
echo "== reliability: done in $(( $(date +%s) - start )) s"
