"""`pip install --no-build-isolation ./python` builds and installs a package that imports and
renders (into a venv that sees Debian's numpy; the build reuses this CMake build directory)."""

import importlib.util
import os
import pathlib
import subprocess
import sys

import pytest

PYTHON_DIR = pathlib.Path(__file__).resolve().parents[1]


@pytest.mark.skipif(not os.environ.get("DCSHAPE_BUILD_DIR"), reason="needs DCSHAPE_BUILD_DIR (ctest sets it)")
def test_pip_install_builds_an_importable_package(tmp_path):
    # scripts/install-deps.sh installs python3-venv and python3-pip: their absence is a failure.
    assert importlib.util.find_spec("venv") is not None, "python3-venv is not installed"
    assert importlib.util.find_spec("pip") is not None, "python3-pip is not installed"
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    env = dict(os.environ, DCSHAPE_PIP_BUILD_DIR=os.environ["DCSHAPE_BUILD_DIR"])
    env.pop("PYTHONPATH", None)  # the venv's own copy must be the one imported
    r = subprocess.run(
        [str(venv / "bin" / "pip"), "install", "-q", "--no-build-isolation", "--no-deps", "--no-index", str(PYTHON_DIR)],
        capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    code = ("import dcshape, sys; d = dcshape.Document(8, 8); print(dcshape.__file__); "
            "print(dcshape.render(d).shape)")
    out = subprocess.run([str(venv / "bin" / "python"), "-c", code], capture_output=True, text=True, env=env,
                         cwd=tmp_path, check=True).stdout.split()
    assert out[0].startswith(str(venv)) and out[1:] == ["(8,", "8,", "3)"]
    assert not (PYTHON_DIR / "build").exists() and not list(PYTHON_DIR.glob("*.egg-info"))
