#!/usr/bin/env bash
# The installed library as another project meets it: `cmake --install` into a fresh prefix,
# examples/ configured on its own with find_package(dcshape) and built against that prefix, the
# first example run on a bundled file; then `cpack -G DEB`, whose package must hold the CMake
# package and the programs and depend on Debian's packages only. Run by ctest (PackageInstall).
#
#   bash tests/package/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== cmake --install $build --prefix $work/prefix"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for f in include/dcshape/formats/document_io.h lib/libdcshape_core.a lib/cmake/dcshape/dcshapeConfig.cmake \
         lib/cmake/dcshape/dcshapeTargets.cmake bin/dcshape; do
  [ -e "$work/prefix/$f" ] || { echo "install_test: $f was not installed"; exit 1; }
done
# No path into the source or build tree may leak into the installed package config.
if grep -rqF -e "$src/src" -e "$build" "$work/prefix/lib/cmake/dcshape"; then
  echo "install_test: the installed CMake files name the source or build folder:"
  grep -rnF -e "$src/src" -e "$build" "$work/prefix/lib/cmake/dcshape"
  exit 1
fi

if [ -d "$build/python/dcshape" ]; then
  echo "== the installed Python package"
  site="$work/prefix/lib/python3/dist-packages"
  (cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -c "
import dcshape, sys
assert dcshape.__file__.startswith('$site'), dcshape.__file__
doc = dcshape.load('$src/data/examples/poivron.xml')
print('python:', doc, dcshape.render(doc, 64, 64).shape)")
fi

echo "== examples/ against the installed package"
cmake -S "$src/examples" -B "$work/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/examples" -j2 >"$work/build.log" || { cat "$work/build.log"; exit 1; }
out=$("$work/examples/01_info" "$src/data/examples/poivron.xml")
echo "$out" | head -2
echo "$out" | grep -q "paths" || { echo "install_test: 01_info printed no paths"; exit 1; }
"$work/examples/04_deform" "$src/data/examples/poivron.xml" "$work/deformed.xml" >/dev/null
[ -s "$work/deformed.xml" ] || { echo "install_test: 04_deform wrote nothing"; exit 1; }

echo "== cpack -G DEB"
(cd "$build" && cpack -G DEB -B "$work/deb" >"$work/cpack.log") || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/deb/*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "$(basename "$deb"): Depends: $depends"
for p in libeigen3-dev libcgal-dev libsuitesparse-dev libc6; do
  echo "$depends" | grep -q "$p" || { echo "install_test: the package does not depend on $p"; exit 1; }
done
contents=$(dpkg-deb -c "$deb")
expected=(./usr/bin/dcshape ./usr/lib/cmake/dcshape/dcshapeConfig.cmake ./usr/include/dcshape/model/document.h)
if [ -d "$build/python/dcshape" ]; then
  expected+=(./usr/lib/python3/dist-packages/dcshape/__init__.py ./usr/lib/python3/dist-packages/dcshape/_dcshape)
  echo "$depends" | grep -q "python3-numpy" || { echo "install_test: the package does not depend on python3-numpy"; exit 1; }
fi
for f in "${expected[@]}"; do
  echo "$contents" | grep -qF " $f" || { echo "install_test: the package lacks $f"; exit 1; }
done
echo "install_test: ok"
