#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, CMake preset fuzz: clang, ASan + UBSan) and runs each one
# for SECONDS_PER_TARGET seconds (default 60), one after the other, on a working copy of its
# committed seed corpus (build/fuzz/corpus/<target>; fuzz/corpus/ is never written).
# Exits non-zero if any target found a crash, a hang, a leak or ran out of memory; what it found
# is left in build/fuzz/artifacts/, the fuzzer's output in build/fuzz/logs/.
#
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET]
#   CMAKE_BUILD_PARALLEL_LEVEL=1 bash scripts/fuzz.sh 300   # build on one core
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS_PER_TARGET]   (a whole number > 0; default 60)" >&2
  exit 2
fi

bash scripts/install-deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

out=build/fuzz
mkdir -p "$out/artifacts" "$out/logs"
# Bounds for one input: the largest seed is ~11 KB (XML), ~1 KB (JSON), ~7 KB (.dvg, .mvg) or ~1 KB
# (pictures); a unit over 5 s is a hang; the readers' limits keep memory proportional to the input
# (the picture target's to 4 Mi pixels), and 2 GiB leaves room for libFuzzer's corpus and ASan's
# quarantine (about 0.5 GiB after 5 minutes).
declare -A max_len=([curveset_xml]=16384 [scene_xml]=16384 [rig]=4096 [replay]=8192 [animation]=8192 [ops]=8192 [dvg]=8192 [mvg]=8192 [picture]=16384)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

status=0
summary=()
for target in curveset_xml scene_xml rig replay animation ops dvg mvg picture; do
  work="$out/corpus/$target"
  mkdir -p "$work"
  cp -f fuzz/corpus/"$target"/* "$work/"
  chmod u+w "$work"/*
  log="$out/logs/$target.log"
  echo "== fuzz $target for ${seconds} s (corpus $work, log $log)"
  rc=0
  "$out/fuzz/fuzz_$target" "$work" \
    -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len="${max_len[$target]}" \
    -dict="fuzz/$target.dict" -artifact_prefix="$out/artifacts/$target-" -print_final_stats=1 \
    >"$log" 2>&1 || rc=$?
  # A target that fails on its first input prints no coverage line: none of these may end the
  # script before the failure is reported.
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" || true)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" || true)
  cov=$({ grep -o 'cov: [0-9]*' "$log" || true; } | tail -1 | cut -d' ' -f2)
  if [ "$rc" -ne 0 ]; then
    status=1
    summary+=("$target: FAILED (exit $rc) after ${runs:-?} runs; see $log")
    echo "fuzz: $target failed (exit $rc); the end of its log:" >&2
    grep -v '^#[0-9]' "$log" | tail -40 >&2
    echo "fuzz: reproduce with: $out/fuzz/fuzz_$target $out/artifacts/$target-<file>" >&2
  else
    summary+=("$target: ok, ${runs:-?} runs, ${speed:-?} runs/s, coverage ${cov:-?} edges")
  fi
done

echo "== fuzz summary (${seconds} s per target)"
printf '  %s\n' "${summary[@]}"
if [ "$status" -ne 0 ]; then
  ls -l "$out/artifacts" >&2
fi
exit "$status"
