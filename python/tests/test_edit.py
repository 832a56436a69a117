"""Local edits from Python: the same drags as `dcshape edit`, undo bit for bit (tests/edit)."""

import numpy as np

import dcshape
from conftest import POIVRON


def test_a_drag_is_the_command_lines(poivron, cli, tmp_path):
    start = poivron.paths[5].eval(0.5)
    to = (start[0] + 6.0, start[1] - 4.0)
    out = tmp_path / "edited.xml"
    cli("edit", POIVRON, "--drag", f"{start[0]!r},{start[1]!r}:{to[0]!r},{to[1]!r}", "-o", out)
    editor = dcshape.LocalEditor(poivron)
    pick = editor.drag(start, to)
    assert pick.found and pick.kind == "curve point" and pick.path == 5
    assert pick.distance < 1e-6
    mine = tmp_path / "mine.xml"
    dcshape.save(poivron, str(mine))
    assert mine.read_bytes() == out.read_bytes()


def test_undo_restores_the_document_bit_for_bit(poivron):
    before = poivron.copy()
    editor = dcshape.LocalEditor(poivron, mode="paper")
    a = poivron.paths[2].eval(1 / 3)
    pick = editor.begin_drag(a)
    assert pick.kind == "simulation point" and editor.dragging
    editor.move_drag((a[0] + 10, a[1]))
    assert poivron != before
    assert editor.end_drag() and editor.can_undo
    assert editor.undo() and poivron == before
    assert editor.redo() and poivron != before


def test_a_junction_drag_moves_every_end_that_meets_there(poivron):
    j = next(j for j in poivron.junctions if len(j.ends) >= 2)
    editor = dcshape.LocalEditor(poivron)
    pick = editor.drag(j.position, (j.position[0] + 3, j.position[1] + 2))
    assert pick.kind == "junction"
    for path, at_end in j.ends:
        p = poivron.paths[path].points[-1 if at_end else 0]
        np.testing.assert_allclose(p, np.add(j.position, (3, 2)), atol=0.5)
    # The ends still meet: the junction structure is kept.
    assert len(poivron.junctions) == len(dcshape.load(str(POIVRON)).junctions)


def test_a_click_on_nothing_picks_nothing(poivron):
    editor = dcshape.LocalEditor(poivron, radius=2)
    before = poivron.copy()
    pick = editor.drag((1, 1), (50, 50))
    assert not pick.found and pick.kind == "nothing" and pick.path == -1
    assert poivron == before and not editor.can_undo


def test_an_editor_follows_paths_deleted_in_python():
    """After paths are deleted, picks name existing paths and the stale history is dropped."""
    doc = dcshape.load(str(POIVRON))
    editor = dcshape.LocalEditor(doc)
    last = doc.paths[len(doc.paths) - 1]
    at = tuple(last.eval(0.5))
    assert editor.drag(at, (at[0] + 5, at[1])).found
    assert editor.can_undo
    while len(doc.paths) > 1:
        del doc.paths[len(doc.paths) - 1]
    pick = editor.pick(at)
    assert not pick.found or pick.path == 0
    assert not editor.can_undo  # its steps named paths that are gone
    assert not editor.undo()
