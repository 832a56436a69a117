#!/usr/bin/env bash
# The README's second command (and all that CI runs): installs what is missing, builds and runs
# every test in the release build, then again under AddressSanitizer + UndefinedBehaviorSanitizer,
# then fuzzes each file reader briefly (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
export OMP_WAIT_POLICY=passive

echo "== release build and tests"
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release

echo "== ASan + UBSan build and tests"
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan

# A short libFuzzer run of each reader (CurveSetXML, SceneXML, rig JSON, replay JSON) from its committed seeds;
# about 4 minutes with the build. Longer runs: bash scripts/fuzz.sh 600.
echo "== fuzzing (40 s per target)"
bash scripts/fuzz.sh 40
