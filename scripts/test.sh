#!/usr/bin/env bash
# The README's second command (and all that CI runs): installs what is missing, builds and runs
# every test in the release build, then again under AddressSanitizer + UndefinedBehaviorSanitizer,
# then fuzzes each file reader briefly (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
export OMP_WAIT_POLICY=passive

# ctest for a preset; then every test that reported "Skipped" must be listed in
# tests/expected_skips.txt (a test that skips where CI did not expect it is lost coverage).
run_tests() {
  local log status=0
  log=$(mktemp)
  ctest --preset "$1" 2>&1 | tee "$log" || status=$?
  while read -r name; do
    if ! grep -qxF "$name" tests/expected_skips.txt; then
      echo "test.sh: $name was skipped, which tests/expected_skips.txt does not expect"
      status=1
    fi
  done < <(sed -nE 's/^[[:space:]]*[0-9]+ - (.*) \(Skipped\)$/\1/p' "$log")
  rm -f "$log"
  return "$status"
}

echo "== release build and tests"
cmake --preset release >/dev/null
cmake --build --preset release
run_tests release

echo "== ASan + UBSan build and tests"
cmake --preset asan >/dev/null
cmake --build --preset asan
run_tests asan

# A short libFuzzer run of each reader (CurveSetXML, SceneXML, rig JSON, replay JSON) from its committed seeds;
# about 4 minutes with the build. Longer runs: bash scripts/fuzz.sh 600.
echo "== fuzzing (26 s per target)"
bash scripts/fuzz.sh 26
