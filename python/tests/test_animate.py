"""Authoring ops and keyframe animations from Python, against `dcshape apply` and `dcshape
animate` on the bundled files."""

import gc

import numpy as np
import pytest

import dcshape
from conftest import EXAMPLES

DRAW = EXAMPLES / "ops" / "draw.json"
ANIMATION = EXAMPLES / "animations" / "poivron.json"


def test_apply_ops_writes_the_command_lines_file(cli, tmp_path):
    cli("new", "--width", 512, "--height", 512, "-o", tmp_path / "new.xml")
    cli("apply", tmp_path / "new.xml", "--ops", DRAW, "-o", tmp_path / "cli.xml")
    doc = dcshape.load(str(tmp_path / "new.xml"))
    results = dcshape.apply_ops(doc, DRAW.read_text(), "draw.json")
    assert len(results) == 9 and results[7]["op"] == "duplicate" and results[7]["index"] == 3
    assert dcshape.save(doc, str(tmp_path / "py.xml")) == []
    assert (tmp_path / "py.xml").read_bytes() == (tmp_path / "cli.xml").read_bytes()


def test_apply_ops_takes_a_list_and_refuses_bad_ops_unchanged(poivron):
    before = poivron.copy()
    added = dcshape.apply_ops(poivron, [{"op": "reverse", "path": 0}, {"op": "reverse", "path": 0}])
    assert [r["op"] for r in added] == ["reverse", "reverse"]
    np.testing.assert_array_equal(poivron.all_points(), before.all_points())  # twice: as it was
    before = poivron.copy()
    with pytest.raises(dcshape.Error, match=r"mine.json: ops\[1\] \(delete_path\): delete path: path 99 does not exist"):
        dcshape.apply_ops(poivron, [{"op": "reverse", "path": 0}, {"op": "delete_path", "path": 99}], "mine.json")
    assert poivron == before
    view = poivron.paths[0].points
    with pytest.raises(BufferError):
        dcshape.apply_ops(poivron, [{"op": "delete_path", "path": 0}])
    del view
    gc.collect()
    dcshape.apply_ops(poivron, [{"op": "delete_path", "path": 0}])
    assert len(poivron.paths) == len(before.paths) - 1


def test_animation_frames_are_the_command_lines(cli, tmp_path):
    anim = dcshape.load_animation(str(ANIMATION))
    assert anim.fps == 24 and anim.frame_count == 97 and anim.key_times[0] == 0
    rest = dcshape.load(str(EXAMPLES / "poivron.xml"))
    frames = dcshape.AnimationFrames(rest, anim, dcshape.bind(rest, anim.rig))
    assert frames.frame_count == anim.frame_count
    cli("animate", EXAMPLES / "poivron.xml", "--animation", ANIMATION, "-o", tmp_path / "png",
        "--frames", "0-13", "--xml", tmp_path / "xml" / "%04d.xml", "--scale", 0.25, "--no-cache")
    for k in (0, 7, 13):
        theirs = dcshape.load(str(tmp_path / "xml" / f"{k:04d}.xml"))
        ours = frames.document(k)
        np.testing.assert_array_equal(ours.all_points(), theirs.all_points())
    # The renders, in order as `dcshape animate` renders them (warm from the frame before).
    for k in range(14):
        image = dcshape.to_rgb8(frames.render(k, scale=0.25))
        png = dcshape.read_png(str(tmp_path / "png" / f"{k:04d}.png"))
        assert np.abs(image.astype(int) - png.astype(int)).max() <= 1, k
    posed = anim.pose_at(2.0)
    assert posed.handle_count == anim.rig.handle_count
    assert not np.allclose(posed.transforms(), anim.rig.transforms())
    again = dcshape.parse_animation(anim.to_json(), "again.json", str(ANIMATION.parent))
    assert again.key_times == anim.key_times
    with pytest.raises(dcshape.Error, match="frame 97 is not in 0..96"):
        frames.document(97)
