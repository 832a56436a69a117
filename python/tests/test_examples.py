"""The example scripts run (smoke tests on small inputs): their files exist and differ."""

import pathlib
import shutil
import subprocess
import sys

import numpy as np

import dcshape
from conftest import DATA, EXAMPLES, POIVRON, POIVRON_RIG

SCRIPTS = pathlib.Path(__file__).resolve().parents[1] / "examples"


def run(script, *args):
    r = subprocess.run([sys.executable, str(SCRIPTS / script), *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


def test_batch_render_renders_each_document_and_skips_the_rest(tmp_path):
    src = tmp_path / "in"
    src.mkdir()
    shutil.copy(POIVRON, src / "poivron.xml")
    shutil.copy(EXAMPLES / "lady_bug.xml", src / "lady_bug.xml")
    (src / "notes.txt").write_text("not a document")
    out = tmp_path / "out"
    r = run("batch_render.py", src, out, "--width", 64)
    assert "2 rendered, 1 skipped" in r.stdout
    a, b = dcshape.read_png(str(out / "poivron.png")), dcshape.read_png(str(out / "lady_bug.png"))
    assert a.shape[1] == b.shape[1] == 64 and not np.array_equal(a, b[: a.shape[0]])
    np.testing.assert_array_equal(a, dcshape.to_rgb8(dcshape.render(dcshape.load(str(POIVRON)), 64)))


def test_drag_animation_writes_frames_that_move(tmp_path):
    out = tmp_path / "drag"
    run("drag_animation.py", POIVRON, POIVRON_RIG, out, "--handle", 2, "--frames", 3, "--width", 96)
    frames = sorted(out.glob("frame_*.png"))
    assert [f.name for f in frames] == ["frame_0000.png", "frame_0001.png", "frame_0002.png"]
    images = [dcshape.read_png(str(f)).astype(int) for f in frames]
    assert images[0].shape == (96, 96, 3)
    assert np.abs(images[0] - images[1]).max() > 10 and np.abs(images[1] - images[2]).max() > 10


def test_trace_photo_writes_the_document_and_its_render(tmp_path):
    r = run("trace_photo.py", DATA / "photos" / "coffee.png", tmp_path, "--max-segments", 200)
    assert "PSNR" in r.stdout and "200 segments" in r.stdout
    doc = dcshape.load(str(tmp_path / "coffee.xml"))
    assert (doc.width, doc.height, doc.segment_count) == (512, 341, 200)
    np.testing.assert_array_equal(dcshape.read_png(str(tmp_path / "coffee.png")), dcshape.to_rgb8(dcshape.render(doc)))
