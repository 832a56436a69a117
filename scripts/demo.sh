#!/usr/bin/env bash
# The README's first command: installs what is missing, builds (release), and runs the main job
# on the bundled example. Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
mkdir -p out
./build/release/dcshape info data/examples/poivron.xml
./build/release/dcshape render data/examples/poivron.xml -o out/poivron.png
echo "demo: wrote out/poivron.png"
