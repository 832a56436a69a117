#!/usr/bin/env bash
# Installs the Debian 12 packages dcshape needs, only those that are missing.
# Runs apt-get as root (directly, or through sudo when not root). Never downloads anything else.
set -euo pipefail

# What the library, the command-line tool, the tests and the benchmarks build with, and the
# fuzzers (scripts/fuzz.sh): clang, its libFuzzer and sanitizer runtimes (libclang-rt-dev), and
# llvm-symbolizer (llvm) for readable crash stacks; the editor: Dear ImGui (with its GLFW and
# OpenGL 3 backends), GLFW, OpenGL, and Xvfb with Mesa's software OpenGL for headless replays;
# xdotool types real X key events at the editor in one test (fast key taps); DejaVu Sans gives
# the editor's font the library's typographic characters (×, σ, ≤, …); FFmpeg's libraries
# (libavcodec with libx264 and libvpx, libavformat, libswscale) write the animations' videos;
# chromium (headless) screenshots the SVG export in a test, a real browser's view of it; the
# Python module (python/, docs/python.md): pybind11, Python's headers, numpy and pytest, all for
# Debian's python3, and pip, venv and setuptools for its `pip install` test; the tracer
# (dcshape trace): libjpeg-turbo for JPEG pictures and OpenCV's core and imgproc for its filters.
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsuitesparse-dev libopenblas0-pthread libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libpugixml-dev libcli11-dev nlohmann-json3-dev libpng-dev libstb-dev libjpeg-dev libopencv-imgproc-dev
  libgtest-dev libbenchmark-dev
  libavcodec-dev libavformat-dev libswscale-dev
  clang libclang-rt-dev llvm
  libimgui-dev libglfw3-dev libgl-dev libgl1-mesa-dri xvfb xauth xdotool fonts-dejavu-core
  chromium
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
  python3-pip python3-venv python3-setuptools python3-wheel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
