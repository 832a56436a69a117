"""dcshape.trace: a picture (a file or an array) into a document, as `dcshape trace` makes it."""

import concurrent.futures
import math
import pathlib
import threading

import numpy as np
import pytest

import dcshape
from conftest import DATA, pause_while

COFFEE = DATA / "photos" / "coffee.png"
REPORT_KEYS = {
    "paths", "segments", "closed_paths", "junctions", "color_stops", "blur_stops", "edge_pixels", "chains",
    "chains_kept", "fit_iterations", "psnr", "ssim", "times_ms", "total_ms", "width", "height", "detail",
}  # fmt: skip
STAGES = ["edges", "chains", "curves", "blur", "colours", "score", "done"]


@pytest.fixture(scope="module")
def coffee():
    """coffee.png traced by path (an os.PathLike) as the CLI test traces it: (Document, report)."""
    return dcshape.trace(pathlib.Path(COFFEE), max_segments=300, threads=1)


def disc(size=48):
    """(size, size) float64 grey: a dark disc on a light ground, edges a little soft."""
    y, x = np.mgrid[0:size, 0:size]
    r = np.hypot(x - size / 2 + 0.3, y - size / 2 - 0.2)
    return 0.9 - 0.7 / (1 + np.exp((r - size / 3) * 2.0))


def test_a_trace_by_path_is_the_command_lines(coffee, cli, tmp_path):
    doc, report = coffee
    xml, png = tmp_path / "cli.xml", tmp_path / "cli.png"
    j = cli.json("trace", COFFEE, "-o", xml, "--max-segments", 300, "--threads", 1, "--png", png)
    dcshape.save(doc, str(tmp_path / "py.xml"))
    assert (tmp_path / "py.xml").read_bytes() == xml.read_bytes()
    assert set(report) == REPORT_KEYS | {"render"}
    for key in REPORT_KEYS - {"times_ms", "total_ms"}:
        assert report[key] == j[key], key
    assert report["segments"] == doc.segment_count == 300 and report["psnr"] > 20
    assert list(report["times_ms"]) == STAGES[:-1] and set(j["times_ms"]) == set(STAGES[:-1])  # the CLI's sorted
    render = report["render"]
    assert render.dtype == np.uint8 and render.shape == (341, 512, 3) and render.flags.c_contiguous
    np.testing.assert_array_equal(render, dcshape.read_png(str(png)))


def test_arrays_trace_as_the_file_does(coffee):
    """uint8, float32 in [0, 1] (a strided view) and uint16 (Fortran order) give the file's document."""
    rgb8 = dcshape.read_png(str(COFFEE))
    rgba32 = np.zeros(rgb8.shape[:2] + (4,), np.float32)
    rgba32[..., :3] = rgb8.astype(np.float32) / 255
    arrays = {"uint8": rgb8, "float32": rgba32[..., :3], "uint16": np.asfortranarray(rgb8.astype(np.uint16) * 257)}
    assert not arrays["float32"].flags.c_contiguous and not arrays["uint16"].flags.c_contiguous
    # Three at once (the GIL is released while each traces): the suite stays short on two cores.
    with concurrent.futures.ThreadPoolExecutor(3) as pool:
        docs = dict(zip(arrays, pool.map(lambda a: dcshape.trace(a, max_segments=300, threads=1)[0], arrays.values())))
    for name, doc in docs.items():
        assert doc == coffee[0], name


def test_alpha_is_composited_over_the_background(tmp_path):
    rgba = np.random.default_rng(1).integers(0, 256, (30, 40, 4), dtype=np.uint8)
    rgba[..., 3] = 0
    doc, report = dcshape.trace(rgba)
    assert (doc.width, doc.height, len(doc.paths)) == (40, 30, 0) and doc.background == (255.0, 255.0, 255.0)
    assert report["psnr"] == math.inf and (report["render"] == 255).all()
    doc, _ = dcshape.trace(rgba, background=(10, 20, 30))
    assert doc.background == (10.0, 20.0, 30.0)
    assert dcshape.trace(rgba, background="#0a141e")[0] == doc
    dcshape.save(doc, str(tmp_path / "flat.xml"))
    assert 'dcshape_background="#0a141e"' in (tmp_path / "flat.xml").read_text()
    # Half transparent: composited over the background, (200 + 100) / 2 each channel.
    rgba[...] = (200, 200, 200, 128)
    doc, _ = dcshape.trace(rgba, background=(100, 100, 100))
    assert doc.background == (150.0, 150.0, 150.0)
    # An opaque disc fading out: the array traces as its RGBA PNG does, over either background.
    rgba = np.zeros((48, 48, 4), np.uint8)
    rgba[..., :3] = (200, 40, 90)
    rgba[..., 3] = np.round(255 * (0.9 - disc()) / 0.7)
    dcshape.write_png(str(tmp_path / "rgba.png"), rgba)
    for background in ((0, 50, 255), (255, 255, 255)):
        doc = dcshape.trace(rgba, threads=1, background=background)[0]
        assert len(doc.paths) >= 1 and doc == dcshape.trace(tmp_path / "rgba.png", threads=1, background=background)[0]
    assert doc != dcshape.trace(rgba, threads=1, background=(0, 50, 255))[0]


def test_grey_traces_as_the_same_picture_in_rgb():
    grey = disc()
    doc, report = dcshape.trace(grey, threads=1)
    assert len(doc.paths) >= 1 and report["psnr"] > 25
    assert dcshape.trace(np.stack([grey] * 3, axis=-1), threads=1)[0] == doc
    # float64 values outside [0, 1] are clamped; +-inf too.
    wild = grey.copy()
    wild[0, :4] = (-3.0, 7.0, np.inf, -np.inf)
    clamped = grey.copy()
    clamped[0, :4] = (0.0, 1.0, 1.0, 0.0)
    assert dcshape.trace(wild, threads=1)[0] == dcshape.trace(clamped, threads=1)[0]


def test_bad_pictures_and_arguments_raise_saying_what_is_accepted(tmp_path):
    grey = disc(8)
    with pytest.raises(ValueError, match=r"shape \(8, 8, 2\).*\(H, W, 3\)"):
        dcshape.trace(np.zeros((8, 8, 2), np.uint8))
    with pytest.raises(ValueError, match=r"shape \(8,\)"):
        dcshape.trace(np.zeros(8, np.uint8))
    with pytest.raises(ValueError, match=r"1 × 1 pixels .* too small to trace \(at least 2 × 2\)"):
        dcshape.trace(np.zeros((1, 1, 3), np.uint8))
    with pytest.raises(TypeError, match="dtype int64: .*uint8 .*uint16 .*float32 or float64"):
        dcshape.trace(np.zeros((8, 8, 3), np.int64))
    with pytest.raises(TypeError, match="got list.*a path"):
        dcshape.trace([[0.0, 1.0], [1.0, 0.0]])
    nan = grey.copy()
    nan[5, 3] = np.nan
    with pytest.raises(ValueError, match=r"image\[5, 3\] is NaN"):
        dcshape.trace(nan)
    with pytest.raises(ValueError, match="max_segments is -1"):
        dcshape.trace(grey, max_segments=-1)
    with pytest.raises(ValueError, match="max_segments is 0: a budget of at least 1 segment"):
        dcshape.trace(grey, max_segments=0)
    with pytest.raises(ValueError, match="detail is 2: expected a number from 0"):
        dcshape.trace(grey, detail=2)
    with pytest.raises(ValueError, match="background"):
        dcshape.trace(grey, background=(0, 0, 300))
    with pytest.raises(ValueError, match="over max_pixels"):
        dcshape.trace(grey, max_pixels=63)
    missing = tmp_path / "no such picture.png"
    with pytest.raises(dcshape.Error, match="no such picture.png"):
        dcshape.trace(missing)
    dcshape.write_png(str(tmp_path / "dot.png"), np.zeros((1, 1, 3), np.uint8))
    with pytest.raises(dcshape.Error, match=r"dot.png: a picture of 1 × 1 pixels is too small"):
        dcshape.trace(str(tmp_path / "dot.png"))
    dcshape.write_png(str(tmp_path / "big.png"), np.zeros((10, 10, 3), np.uint8))
    with pytest.raises(dcshape.Error, match=r"big.png: .*99 pixels"):
        dcshape.trace(tmp_path / "big.png", max_pixels=99)


def test_progress_reports_each_stage_and_can_cancel():
    grey = disc()
    calls, threads = [], set()

    def record(stage, done):
        calls.append((stage, done))
        threads.add(threading.current_thread())

    dcshape.trace(grey, threads=1, progress=record)
    assert threads == {threading.current_thread()}  # called on the thread that traces, with the GIL
    stages = [s for i, (s, _) in enumerate(calls) if i == 0 or calls[i - 1][0] != s]
    assert stages == STAGES and calls.count(("done", 1.0)) == 1 and calls[0] == ("edges", 0.0)
    fractions = [d for _, d in calls]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and len(calls) > len(STAGES)

    seen = []

    def stop_at_chains(stage, done):
        seen.append(stage)
        return stage != "chains"

    with pytest.raises(dcshape.Cancelled) as e:
        dcshape.trace(grey, threads=1, progress=stop_at_chains)
    assert isinstance(e.value, dcshape.Error) and str(e.value) == "trace cancelled"
    assert seen == ["edges", "chains"]  # the trace stopped there, and the callable was not called again

    class Stop(Exception):
        pass

    def boom(stage, done):
        if stage == "colours":
            raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        dcshape.trace(grey, threads=1, progress=boom)
    with pytest.raises(TypeError, match="progress"):
        dcshape.trace(grey, progress=3)


def test_the_gil_is_released_while_tracing():
    # A Python thread keeps running during a trace: its longest pause stays well below the
    # trace's time (with the GIL held it would pause for all of it).
    seconds, pause = pause_while(lambda: dcshape.trace(COFFEE, max_segments=300, fit_colours=False, threads=1))
    assert seconds > 0.1 and pause < seconds / 2


def test_document_background_round_trips(tmp_path):
    doc = dcshape.Document(8, 6)
    assert doc.background == (0.0, 0.0, 0.0)
    doc.background = (12, 34.4, np.float32(56))
    assert doc.background == (12.0, 34.4, 56.0)
    dcshape.save(doc, str(tmp_path / "bg.xml"))
    assert 'dcshape_background="#0c2238"' in (tmp_path / "bg.xml").read_text()
    back = dcshape.load(str(tmp_path / "bg.xml"))
    assert back.background == (12.0, 34.0, 56.0)
    np.testing.assert_array_equal(dcshape.to_rgb8(dcshape.render(back))[0, 0], (12, 34, 56))
    lost = dcshape.save(back, str(tmp_path / "bg.dvg"))
    assert len(lost) == 1 and "#0c2238" in lost[0]
    doc.background = "#FF8000"  # as the CLI's --background
    assert doc.background == (255.0, 128.0, 0.0)
    bad = [((1, 2), ValueError), ((0, 0, 256), ValueError), ((0, np.nan, 0), ValueError), ("#12345", ValueError), (None, TypeError)]
    for value, error in bad:
        with pytest.raises(error, match="background"):
            doc.background = value
