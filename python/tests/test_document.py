"""Documents from Python: load/save round trips, views of the C++ arrays, junctions, errors
(the facts tests/formats and tests/model check in C++)."""

import gc

import numpy as np
import pytest

import dcshape
from conftest import POIVRON


def test_load_reads_the_canvas_paths_and_stops(poivron, cli):
    info = cli.json("info", POIVRON)
    assert (poivron.width, poivron.height) == (info["width"], info["height"]) == (512, 512)
    assert len(poivron.paths) == info["paths"] == 38
    assert poivron.segment_count == info["segments"]
    assert sum(len(p.left_colors) for p in poivron.paths) == info["left_color_stops"]
    assert sum(len(p.right_colors) for p in poivron.paths) == info["right_color_stops"]
    assert sum(len(p.blur) for p in poivron.paths) == info["blur_stops"]
    assert poivron.warnings == [] and poivron.format == "CurveSetXML"
    for p in poivron.paths:
        assert p.points.shape == (3 * p.segment_count + 1, 2) and p.points.dtype == np.float64
        assert p.left_colors.shape[1] == 4 and p.blur.shape[1] == 2
        c = np.concatenate([p.left_colors, p.right_colors])
        assert ((c[:, 1:] >= 0) & (c[:, 1:] <= 255)).all()
        assert ((c[:, 0] >= 0) & (c[:, 0] <= p.segment_count)).all()


def test_round_trip_load_save_load_is_equal(poivron, tmp_path):
    out = tmp_path / "round.xml"
    dcshape.save(poivron, str(out))
    again = dcshape.load(str(out))
    assert again == poivron
    np.testing.assert_array_equal(again.all_points(), poivron.all_points())
    # And once more: the file dcshape writes is a fixed point.
    dcshape.save(again, str(tmp_path / "round2.xml"))
    assert (tmp_path / "round2.xml").read_bytes() == out.read_bytes()


def test_points_and_stops_are_views_of_the_document(poivron, tmp_path):
    path = poivron.paths[3]
    a, b = path.points, poivron.paths[3].points
    assert np.shares_memory(a, b)
    assert np.shares_memory(path.left_colors, poivron.paths[3].left_colors)
    assert np.shares_memory(path.blur, poivron.paths[3].blur)
    before = a[0].copy()
    a[0] += (5.0, -2.0)
    np.testing.assert_array_equal(poivron.paths[3].points[0], before + (5.0, -2.0))
    off = poivron.path_offsets()
    np.testing.assert_array_equal(poivron.all_points()[off[3]], before + (5.0, -2.0))
    # What is written through the view is what is saved.
    poivron.paths[3].right_colors[0, 1:] = (1, 2, 3)
    dcshape.save(poivron, str(tmp_path / "moved.xml"))
    again = dcshape.load(str(tmp_path / "moved.xml"))
    np.testing.assert_array_equal(again.paths[3].points[0], before + (5.0, -2.0))
    np.testing.assert_array_equal(again.paths[3].right_colors[0, 1:], (1, 2, 3))


def test_a_view_keeps_its_document_alive():
    points = dcshape.load(str(POIVRON)).paths[0].points
    expected = dcshape.load(str(POIVRON)).paths[0].points.copy()
    gc.collect()
    np.testing.assert_array_equal(points, expected)


def test_assigning_points_of_the_same_length_writes_in_place(poivron):
    path = poivron.paths[0]
    view = path.points
    path.points = view + 1.0
    assert np.shares_memory(view, path.points)
    del view  # a new length frees the old storage: only without views (BufferError otherwise)
    gc.collect()
    path.points = np.zeros((4, 2))
    assert path.segment_count == 1 and len(poivron.paths[0].points) == 4


def test_set_all_points_and_copies(poivron):
    copy = poivron.copy()
    assert copy == poivron
    pts = poivron.all_points()
    poivron.set_all_points(pts + 1)
    assert copy != poivron
    np.testing.assert_array_equal(poivron.all_points(), pts + 1)
    with pytest.raises(ValueError):
        poivron.set_all_points(pts[:-1])


def test_paths_made_in_python_are_appended_as_copies(poivron):
    p = dcshape.Path([[0, 0], [10, 0], [20, 0], [30, 0]])
    p.left_colors = [[0, 255, 0, 0]]
    n = len(poivron.paths)
    poivron.paths.append(p)
    assert len(poivron.paths) == n + 1 and poivron.paths[-1] == p
    p.points[0] = (1, 1)
    assert poivron.paths[-1] != p
    del poivron.paths[-1]
    assert len(poivron.paths) == n
    with pytest.raises(IndexError):
        poivron.paths[n]


def test_junctions_are_the_command_lines(poivron, cli):
    info = cli.json("info", POIVRON)
    junctions = poivron.junctions
    assert len(junctions) == info["junctions"]
    assert sum(j.smooth for j in junctions) == info["smooth_junctions"]
    assert len(poivron.joints) == info["joints"]
    assert sum(j.smooth for j in poivron.joints) == info["smooth_joints"]
    for j in junctions:
        assert len(j.ends) >= 2
        for path, at_end in j.ends:
            pts = poivron.paths[path].points
            assert np.hypot(*(pts[-1 if at_end else 0] - j.position)) < 0.5


def test_errors_carry_the_librarys_message_naming_the_file(tmp_path, cli):
    text = POIVRON.read_text().replace('y="310.5"', 'y="abc"', 1)
    broken = tmp_path / "broken.xml"
    broken.write_text(text)
    with pytest.raises(dcshape.Error) as e:
        dcshape.load(str(broken))
    message = str(e.value)
    assert str(broken) in message and "not a number" in message and "'abc'" in message
    assert isinstance(e.value, RuntimeError)
    # Verbatim: the command line prints the same sentence.
    r = cli("info", broken, check=False)
    assert r.returncode == 1 and f"dcshape: error: {message}" in r.stderr
    with pytest.raises(dcshape.Error, match="nothing-here.xml"):
        dcshape.load(str(tmp_path / "nothing-here.xml"))


def test_save_refuses_a_document_it_could_not_read_back(tmp_path):
    doc = dcshape.Document(64, 64)
    doc.paths.append(dcshape.Path([[0, 0], [1, 1]]))
    out = tmp_path / "bad.xml"
    with pytest.raises(dcshape.Error):
        dcshape.save(doc, str(out))
    assert not out.exists()


def test_parse_reads_bytes_as_load_reads_the_file(poivron):
    assert dcshape.parse(POIVRON.read_bytes(), "poivron.xml") == poivron


def test_dvg_and_mvg_load_and_save_by_extension(tmp_path):
    """The other formats: read by content, written by extension, with what they lose said."""
    from conftest import DATA
    neko = dcshape.load(str(DATA / "formats" / "mvg" / "neko.mvg"))
    assert neko.format == "mvg"
    assert len(neko.paths) == 96
    assert any("mesh faces" in w for w in neko.warnings)
    assert dcshape.save(neko, str(tmp_path / "neko.xml")) == []
    poivron = dcshape.load(str(DATA / "examples" / "poivron.xml"))
    lost = dcshape.save(poivron, str(tmp_path / "p.mvg"))
    assert any("blur" in l for l in lost), lost
    back = dcshape.load(str(tmp_path / "p.mvg"))
    assert back.format == "mvg" and len(back.paths) == len(poivron.paths)
    np.testing.assert_allclose(back.all_points(), poivron.all_points(), atol=1e-6)
    assert dcshape.save(poivron, str(tmp_path / "p.dvg")) is not None
    assert dcshape.load(str(tmp_path / "p.dvg")).format == "dvg"


def test_a_live_view_blocks_what_would_free_its_memory(poivron):
    """Views never dangle: a length change or a deletion waits until the views are gone."""
    p = poivron.paths[0]
    view = p.points
    with pytest.raises(BufferError, match="numpy view"):
        p.points = np.zeros((7, 2))
    with pytest.raises(BufferError):
        del poivron.paths[3]
    p.points = view[::-1].copy()  # the same length: written in place, the view sees it
    assert view[0, 0] == p.points[0, 0]
    del view
    gc.collect()
    p.points = np.zeros((7, 2))  # no view left: allowed
    del poivron.paths[3]
    assert len(poivron.paths) == 37 and p.points.shape == (7, 2)


def test_assigning_a_path_its_own_points_is_exact(poivron):
    before = np.array(poivron.paths[1].points)
    poivron.paths[1].points = poivron.paths[1].points
    np.testing.assert_array_equal(poivron.paths[1].points, before)
