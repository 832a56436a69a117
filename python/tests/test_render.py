"""Rendering from Python: the CLI's PNG pixel for pixel, warm frames, views (tests/render)."""

import threading

import numpy as np
import pytest

import dcshape
from conftest import POIVRON, pause_while


def test_render_is_the_command_lines_png(poivron, cli, tmp_path):
    png = tmp_path / "cli.png"
    cli("render", POIVRON, "-o", png)
    image = dcshape.render(poivron)
    assert image.shape == (512, 512, 3) and image.dtype == np.float32
    assert 0.0 <= image.min() and image.max() <= 1.0
    np.testing.assert_array_equal(dcshape.to_rgb8(image), dcshape.read_png(str(png)))
    # write_png rounds as the CLI does and encodes the same bytes.
    mine = tmp_path / "module.png"
    dcshape.write_png(str(mine), image)
    np.testing.assert_array_equal(dcshape.read_png(str(mine)), dcshape.read_png(str(png)))
    assert mine.read_bytes() == png.read_bytes()


def test_render_options_are_the_command_lines(poivron, cli, tmp_path):
    png = tmp_path / "small.png"
    cli("render", POIVRON, "-o", png, "--width", 200, "--no-blur")
    image = dcshape.render(poivron, 200, blur=False)
    assert image.shape == (200, 200, 3)
    np.testing.assert_array_equal(dcshape.to_rgb8(image), dcshape.read_png(str(png)))


def test_renderer_starts_warm_after_a_small_move(poivron):
    r = dcshape.Renderer()
    cold = r.render(poivron, width=256)
    assert not r.stats()["warm"]
    poivron.paths[0].points[:] += 0.5
    warm = r.render(poivron, width=256)
    assert r.stats()["warm"] and r.stats()["iterations"] >= 1
    again_cold = dcshape.render(poivron, 256)
    # warm_tolerance is 1/255 per iteration; the frames stay within a few 255ths of a cold render.
    assert np.abs(warm - again_cold).max() < 4 / 255
    assert not np.shares_memory(cold, warm)
    r.reset_warm_start()
    r.render(poivron, width=256)
    assert not r.stats()["warm"]


def test_renderer_frames_own_their_pixels(poivron):
    r = dcshape.Renderer()
    a = r.render(poivron, width=128)
    first = a.copy()
    assert a.flags.writeable and a.flags.c_contiguous and a.base is not None
    poivron.paths[0].points[:] += 20
    b = r.render(poivron, width=128)
    assert not np.shares_memory(a, b) and not np.array_equal(b, first)
    np.testing.assert_array_equal(a, first)  # the renderer never writes a frame it handed over
    del a
    for _ in range(3):  # dropped frames' buffers are reused
        c = r.render(poivron, width=128)
        assert np.abs(c - b).max() < 1 / 255  # warm: a few more iterations from the last frame
        del c
    d = r.render(poivron, width=64)
    assert d.shape == (64, 64, 3)


def test_a_window_is_that_part_of_the_image(poivron):
    whole = dcshape.render(poivron, 256)
    part = dcshape.Renderer().render(poivron, width=256, window=(64, 32, 100, 80))
    assert part.shape == (80, 100, 3)
    assert np.abs(part - whole[32:112, 64:164]).max() <= 1.5 / 255


def test_render_errors_are_dcshape_errors(poivron):
    poivron.paths[0].points[0] = (np.nan, 0)
    with pytest.raises(dcshape.Error, match="path 1"):
        dcshape.render(poivron)
    with pytest.raises(ValueError):
        dcshape.write_png("/tmp/never.png", np.zeros((4, 4)))


def test_the_gil_is_released_while_rendering(poivron):
    # A Python thread keeps running during a long render: its longest pause stays well below the
    # render's time (with the GIL held it would pause for all of it).
    seconds, pause = pause_while(lambda: dcshape.render(poivron, 1024))
    assert seconds > 0.05 and pause < seconds / 2


def test_two_threads_can_share_a_renderer(poivron):
    """Renders from two threads take turns on one Renderer; every frame is a whole render."""
    renderer = dcshape.Renderer()
    ref = dcshape.render(poivron, 128, 128)
    frames, errors = [], []

    def work():
        try:
            for _ in range(6):
                frames.append(renderer.render(poivron, width=128, height=128, warm_start=False))
                if len(frames) > 4:
                    frames.pop(0)  # dropped frames go back to the free list meanwhile
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for f in frames:
        assert np.abs(f - ref).max() <= 1.5 / 255
