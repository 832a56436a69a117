#!/usr/bin/env bash
# The README's first command: installs what is missing, builds (release), and runs the main job
# on the bundled example: render it, deform it with the bundled rig, then open the editor on it —
# or, where there is no display, replay a recorded editing session headless (xvfb-run) and write
# its screenshot. Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
mkdir -p out
./build/release/dcshape info data/examples/poivron.xml
./build/release/dcshape render data/examples/poivron.xml -o out/poivron.png
cp data/examples/rigs/poivron_points.json out/poivron_points.json
./build/release/dcshape deform data/examples/poivron.xml --rig out/poivron_points.json \
  -o out/poivron_deformed.xml --png out/poivron_deformed.png
echo "demo: wrote out/poivron.png (before) and out/poivron_deformed.png (after)"
if [ -x build/release/dcshape-editor ]; then
  if [ -n "${DISPLAY:-}" ]; then
    echo "demo: opening the editor (F1 lists the shortcuts)"
    cp data/examples/poivron.xml out/poivron_edit.xml
    ./build/release/dcshape-editor out/poivron_edit.xml
  else
    xvfb-run -a -s "-screen 0 1280x1024x24" ./build/release/dcshape-editor data/examples/poivron.xml \
      --replay data/examples/replays/editor_demo.json --screenshot out/editor.png --autosave-interval 0
    echo "demo: no display; replayed an editing session headless: out/editor.png"
  fi
fi
