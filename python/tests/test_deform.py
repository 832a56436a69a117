"""Rigs, binding and the global deformation from Python: the same results as `dcshape bind` and
`dcshape deform` (tests/weights, tests/deform)."""

import json
import threading

import numpy as np
import pytest

import dcshape
from conftest import POIVRON, POIVRON_RIG


def test_rig_file_round_trip(poivron_rig, tmp_path):
    assert poivron_rig.handle_count == 8 and not poivron_rig.has_cage
    T = poivron_rig.transforms()
    assert T.shape == (8, 2, 3)
    np.testing.assert_allclose(T[2], [[1, 0, 40], [0, 1, -20]])  # handle 2 translates by (40, -20)
    out = tmp_path / "rig.json"
    dcshape.save_rig(poivron_rig, str(out))
    again = dcshape.load_rig(str(out))
    np.testing.assert_array_equal(again.transforms(), T)
    assert json.loads(again.to_json())["name"].startswith("poivron")  # unknown fields survive
    np.testing.assert_array_equal(dcshape.parse_rig(poivron_rig.to_json()).transforms(), T)


def test_rig_errors_name_the_file_and_field(tmp_path):
    bad = tmp_path / "bad_rig.json"
    bad.write_text('{"version": 1, "handles": [{"rest": [1]}]}')
    with pytest.raises(dcshape.Error) as e:
        dcshape.load_rig(str(bad))
    assert str(bad) in str(e.value) and "handles[0].rest" in str(e.value)


def test_rigs_made_in_python(poivron):
    rig = dcshape.Rig([dcshape.PointHandle((100, 100)), dcshape.PointHandle((300, 300), pin=True)])
    rig.set_handle(0, translate=(5, 0), rotate_deg=10)
    assert rig.handles[0].translate == (5.0, 0.0) and rig.handles[1].pin
    np.testing.assert_allclose(rig.transforms()[1], [[1, 0, 0], [0, 1, 0]])
    dcshape.check_rig(poivron, rig)
    cage = dcshape.default_cage(poivron)
    assert cage.handle_count == 4 and cage.has_cage
    dcshape.check_rig(poivron, cage)
    assert dcshape.grid_handles(poivron, 9).handle_count == 9
    assert dcshape.ellipse_cage(poivron, 12).cage.rest.shape == (12, 2)
    far = dcshape.Rig([dcshape.PointHandle((5000, 5000))])
    with pytest.raises(dcshape.Error, match="outside"):
        dcshape.check_rig(poivron, far)


def test_bind_is_the_command_lines(poivron_binding, cli, tmp_path):
    info = cli.json("bind", POIVRON, "--rig", POIVRON_RIG)
    b = poivron_binding
    assert b.handle_count == info["handles"] == 8
    assert b.vertices.shape == (info["mesh_vertices"], 2)
    assert b.triangles.shape == (info["mesh_triangles"], 3)
    assert b.sample_count == info["samples"]
    W = b.weights
    assert W.shape == (info["mesh_vertices"], 8) and not W.flags.writeable
    np.testing.assert_allclose(W.sum(axis=1), 1.0, atol=1e-12)
    assert W.min() >= 0 and W.max() <= 1
    assert np.shares_memory(W, b.weights)


def test_bind_progress_reports_stages_and_can_cancel(poivron, poivron_rig):
    calls = []
    dcshape.bind(poivron, poivron_rig, progress=lambda stage, done, total: calls.append((stage, done, total)))
    assert calls[0][0] == "meshing" and ("weights", 8, 8) in calls
    assert threading.current_thread() is threading.main_thread()

    with pytest.raises(dcshape.Cancelled) as e:
        dcshape.bind(poivron, poivron_rig, progress=lambda stage, done, total: stage == "meshing")
    assert isinstance(e.value, dcshape.Error) and str(e.value) == "cancelled"

    class Stop(Exception):
        pass

    def boom(stage, done, total):
        if stage == "weights":
            raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        dcshape.bind(poivron, poivron_rig, progress=boom)


def test_bind_errors_are_dcshape_errors(poivron):
    two = dcshape.Rig([dcshape.PointHandle((100, 100)), dcshape.PointHandle((100, 100))])
    with pytest.raises(dcshape.Error, match="my_rig"):
        dcshape.bind(poivron, two, name="my_rig")


def test_update_is_the_command_lines_deform(poivron, poivron_rig, poivron_binding, cli, tmp_path):
    out = tmp_path / "deformed.xml"
    cli("deform", POIVRON, "--rig", POIVRON_RIG, "-o", out, "--no-cache", "--repeat", 1)
    expected = dcshape.load(str(out))
    d = dcshape.Deformer(poivron, poivron_binding)
    T = poivron_rig.transforms()
    points = d.update(T)
    assert points.shape == (d.point_count, 2) == (poivron.point_count, 2)
    np.testing.assert_array_equal(points, expected.all_points())
    # deform() is the document the command writes, byte for byte.
    mine = tmp_path / "mine.xml"
    dcshape.save(d.deform(T), str(mine))
    assert mine.read_bytes() == out.read_bytes()
    # (H, 3, 3) matrices are the same transforms.
    T3 = np.concatenate([T, np.broadcast_to([[[0.0, 0.0, 1.0]]], (8, 1, 3))], axis=1)
    np.testing.assert_array_equal(d.update(T3), points)


def test_update_view_is_the_deformers_buffer(poivron, poivron_rig, poivron_binding):
    d = dcshape.Deformer(poivron, poivron_binding)
    rest = np.tile(np.eye(2, 3), (8, 1, 1))
    a = d.update_view(rest)
    np.testing.assert_array_equal(a, poivron.all_points())  # the identity is exact
    assert not a.flags.writeable
    b = d.update_view(poivron_rig.transforms())
    assert np.shares_memory(a, b)
    np.testing.assert_array_equal(a, d.update(poivron_rig.transforms()))
    doc = poivron.copy()
    d.apply(b, doc)
    np.testing.assert_array_equal(doc.all_points(), b)


def test_update_errors(poivron, poivron_binding):
    d = dcshape.Deformer(poivron, poivron_binding)
    with pytest.raises(dcshape.Error):
        d.update(np.tile(np.eye(2, 3), (7, 1, 1)))
    bad = np.tile(np.eye(2, 3), (8, 1, 1))
    bad[3, 0, 2] = np.inf
    with pytest.raises(dcshape.Error):
        d.update(bad)
    with pytest.raises(ValueError):
        d.update(np.zeros((8, 2, 2)))


def test_binding_file_round_trip(poivron, poivron_rig, poivron_binding, tmp_path):
    path = tmp_path / "poivron.dcbind"
    poivron_binding.save(str(path))
    loaded = dcshape.load_binding(str(path))
    assert loaded.matches(poivron, poivron_rig)
    np.testing.assert_array_equal(loaded.weights, poivron_binding.weights)
    T = poivron_rig.transforms()
    np.testing.assert_array_equal(
        dcshape.Deformer(poivron, loaded).update(T), dcshape.Deformer(poivron, poivron_binding).update(T)
    )
    cached = dcshape.load_or_bind(poivron, poivron_rig, str(path))
    assert cached.from_cache


def test_accuracy_of_the_refit(poivron, poivron_rig, poivron_binding):
    d = dcshape.Deformer(poivron, poivron_binding)
    T = poivron_rig.transforms()
    acc = d.accuracy(d.deform(T), T)
    assert 0 <= acc["max_sample_error_px"] and acc["max_refit_error_px"] < 2.0
    assert len(acc["per_segment"]) == poivron.segment_count
    assert d.deform_samples(T).shape == (poivron_binding.sample_count, 2)
