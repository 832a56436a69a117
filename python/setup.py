"""Builds the module _dcshape with CMake (the project's own build) for `pip install`.

The CMake build directory is build/pip in the source tree (DCSHAPE_PIP_BUILD_DIR picks another,
e.g. an existing release build: it is then only built, not configured again). The interpreter
running pip is the one the module is built for.
"""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        named = os.environ.get("DCSHAPE_PIP_BUILD_DIR")
        build = pathlib.Path(named) if named else SOURCE / "build" / "pip"
        if named and not build.is_absolute():
            # pip runs this file from python/, not from where the user typed the command.
            raise SystemExit(f"DCSHAPE_PIP_BUILD_DIR={named}: give an absolute path (pip runs setup.py "
                             f"from {HERE}, so a relative one would name a folder there)")
        if named and not (build / "CMakeCache.txt").exists():
            raise SystemExit(f"DCSHAPE_PIP_BUILD_DIR={named} is not a configured CMake build of dcshape "
                             "(no CMakeCache.txt): configure it first, or unset it to build in build/pip")
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(
                ["cmake", "-S", str(SOURCE), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                 "-DDCSHAPE_BUILD_TESTS=OFF", "-DDCSHAPE_BUILD_BENCH=OFF", "-DDCSHAPE_BUILD_EXAMPLES=OFF",
                 "-DDCSHAPE_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"],
                check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "_dcshape", "-j", str(os.cpu_count() or 1)],
                       check=True)
        built = next((build / "python" / "dcshape").glob("_dcshape*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)


# setuptools' own scratch (build/, the egg-info) goes under the project's build/, not the sources.
SCRATCH = SOURCE / "build" / "pip-setuptools"
SCRATCH.mkdir(parents=True, exist_ok=True)

setup(
    options={"build": {"build_base": str(SCRATCH)}, "egg_info": {"egg_base": str(SCRATCH)}},
    packages=["dcshape"],
    package_data={"dcshape": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("dcshape._dcshape", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
