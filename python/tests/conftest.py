"""Fixtures of the Python suite: the bundled examples and the command-line tool to compare with.

ctest (python/CMakeLists.txt, test PythonTests) sets PYTHONPATH to the built package, DCSHAPE_CLI
to the `dcshape` executable of the same build and DCSHAPE_DATA_DIR to data/.
"""

import json
import os
import pathlib
import subprocess
import threading
import time

import pytest

import dcshape

DATA = pathlib.Path(os.environ.get("DCSHAPE_DATA_DIR", pathlib.Path(__file__).resolve().parents[2] / "data"))
EXAMPLES = DATA / "examples"
POIVRON = EXAMPLES / "poivron.xml"
POIVRON_RIG = EXAMPLES / "rigs" / "poivron_points.json"


@pytest.fixture(scope="session")
def cli():
    """Runs the command-line tool: cli("render", FILE, "-o", OUT) -> CompletedProcess (checked)."""
    exe = os.environ.get("DCSHAPE_CLI")
    if not exe:
        pytest.skip("DCSHAPE_CLI is not set (ctest sets it)")

    def run(*args, check=True):
        r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"dcshape {' '.join(map(str, args))} failed: {r.stderr}")
        return r

    run.json = lambda *args: json.loads(run(*args, "--json").stdout)
    return run


@pytest.fixture()
def poivron():
    return dcshape.load(str(POIVRON))


@pytest.fixture()
def poivron_rig():
    return dcshape.load_rig(str(POIVRON_RIG))


@pytest.fixture(scope="session")
def poivron_binding():
    """The bundled rig bound to poivron with the default options (what `dcshape deform` binds)."""
    return dcshape.bind(dcshape.load(str(POIVRON)), dcshape.load_rig(str(POIVRON_RIG)))


def pause_while(work):
    """Runs work() while a Python thread spins, and returns (the seconds work took, the
    spinner's longest pause). With the GIL released during work the pause stays far below the
    work's time; with it held the spinner would stop for all of it."""
    gaps, stop = [0.0], threading.Event()

    def spin():
        last = time.perf_counter()
        while not stop.is_set():
            now = time.perf_counter()
            gaps[0] = max(gaps[0], now - last)
            last = now

    thread = threading.Thread(target=spin)
    thread.start()
    time.sleep(0.02)
    gaps[0] = 0.0
    start = time.perf_counter()
    work()
    seconds = time.perf_counter() - start
    stop.set()
    thread.join()
    return seconds, gaps[0]
