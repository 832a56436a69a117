// Local shape editing (edit/local_edit.h, edit/picking.h): pick a curve point, joint, junction
// or end and drag it, one undoable step a drag, as `dcshape edit` and the editor's L tool do.
//
// Index: Pick · LocalEditor (pick, begin/move/end/cancel drag, drag, undo/redo).
#include "common.h"
#include "dcshape/edit/local_edit.h"

namespace dcshape::py {

namespace {

/// The Python LocalEditor: it keeps the document it edits alive, and the history of its drags.
struct PyLocalEditor {
  DocPtr box;
  History history;
  std::unique_ptr<LocalEditor> editor;
  std::uint64_t structure = 0;  ///< box->structure when the picker and the history were valid

  /// After paths came or went, or a path's point count changed, in Python: the picker is
  /// rebuilt and the history (whose steps name paths and points by index) cleared.
  LocalEditor& synced() {
    if (box->structure != structure) {
      if (editor->dragging()) editor->cancel_drag();
      history.clear();
      editor->document_changed();
      structure = box->structure;
    }
    return *editor;
  }
};

pyb::tuple xy(Vec2 p) { return pyb::make_tuple(p.x, p.y); }

}  // namespace

void register_edit(pyb::module_& m) {
  pyb::class_<Pick>(
      m, "Pick",
      "What a click grabs (edit/picking.h); kind 'nothing' when nothing is within the radius.")
      .def_property_readonly(
          "kind", [](const Pick& p) { return std::string(to_string(p.kind)); },
          "'nothing', 'simulation point', 'curve point', 'joint', 'junction' or 'path end'.")
      .def_property_readonly("found", &Pick::found)
      .def_readonly("path", &Pick::path, "Index into doc.paths; -1 for nothing.")
      .def_readonly("segment", &Pick::segment, "Segment of the path the pick lies on.")
      .def_readonly("t", &Pick::t, "Bezier parameter on the segment, [0, 1].")
      .def_readonly("point", &Pick::point,
                    "Control point index (simulation point, joint or end); -1 for a curve point.")
      .def_readonly("junction", &Pick::junction, "Junction index for a junction, else -1.")
      .def_property_readonly(
          "position", [](const Pick& p) { return xy(p.position); }, "The picked point, pixels.")
      .def_readonly("distance", &Pick::distance, "|position - click|, pixels.")
      .def("__repr__", [](const Pick& p) {
        return "<dcshape.Pick " + std::string(to_string(p.kind)) +
               (p.found()
                    ? ", path " + std::to_string(p.path) + ", segment " + std::to_string(p.segment)
                    : std::string()) +
               ">";
      });

  pyb::class_<PyLocalEditor>(
      m, "LocalEditor",
      "Local shape editing of a document in place (paper Section III-B): each drag is one\n"
      "step of its undo history. After changing the document otherwise, call\n"
      "document_changed().")
      .def(pyb::init([](DocPtr doc, const std::string& mode, double radius, double end_radius,
                        bool keep_smooth, bool keep_angles) {
             if (mode != "follow" && mode != "paper")
               throw pyb::value_error("mode: 'follow' or 'paper'");
             auto e = std::make_unique<PyLocalEditor>();
             e->box = std::move(doc);
             LocalEditor::Options o;
             o.pick.mode = mode == "paper" ? EditMode::kPaper : EditMode::kFollow;
             o.pick.radius = radius;
             o.pick.end_radius = end_radius;
             o.drag.keep_smooth = keep_smooth;
             o.drag.keep_angles = keep_angles;
             e->editor = std::make_unique<LocalEditor>(e->box->doc, e->history, o);
             e->structure = e->box->structure;
             return e;
           }),
           pyb::arg("doc"), pyb::kw_only(), pyb::arg("mode") = "follow", pyb::arg("radius") = 8.0,
           pyb::arg("end_radius") = 3.0, pyb::arg("keep_smooth") = true,
           pyb::arg("keep_angles") = true,
           "mode 'follow': the grabbed curve point follows the cursor (least change of c2, c3);\n"
           "'paper': the drag moves the control point of the nearest simulation point. radius: "
           "pick\n"
           "radius, canvas pixels; end_radius: an end this near wins over a nearer curve point.\n"
           "keep_smooth: turn the opposite handle at smooth joints (False: --break-smooth).\n"
           "keep_angles: move tangent control points with a dragged end (Eq. 6).")
      .def_property_readonly(
          "document", [](const PyLocalEditor& e) { return e.box; }, "The document edited.")
      .def(
          "pick",
          [](PyLocalEditor& e, pyb::object q) { return e.synced().pick(to_vec2(q, "q")); },
          pyb::arg("q"), "What a click at q = (x, y) pixels would grab; does not edit.")
      .def(
          "begin_drag",
          [](PyLocalEditor& e, pyb::object q) { return e.synced().begin_drag(to_vec2(q, "q")); },
          pyb::arg("q"), "Picks at q and starts dragging it (nothing picked: no drag starts).")
      .def(
          "move_drag",
          [](PyLocalEditor& e, pyb::object c) { e.synced().move_drag(to_vec2(c, "cursor")); },
          pyb::arg("cursor"), "Moves the drag to cursor (x, y) pixels: the document changes.")
      .def(
          "end_drag", [](PyLocalEditor& e) { return e.synced().end_drag(); },
          "Ends the drag as one undo step; returns whether it changed anything.")
      .def(
          "cancel_drag", [](PyLocalEditor& e) { e.synced().cancel_drag(); },
          "Ends the drag, document as at its start.")
      .def_property_readonly("dragging",
                             [](const PyLocalEditor& e) { return e.editor->dragging(); })
      .def(
          "drag",
          [](PyLocalEditor& e, pyb::object from, pyb::object to) {
            const Pick p = e.synced().begin_drag(to_vec2(from, "from_"));
            if (p.found()) {
              e.synced().move_drag(to_vec2(to, "to"));
              e.synced().end_drag();
            }
            return p;
          },
          pyb::arg("from_"), pyb::arg("to"),
          "One drag from from_ to to (pixels), as `dcshape edit --drag X0,Y0:X1,Y1` does; returns "
          "the\n"
          "Pick (kind 'nothing' and no change when nothing was within the radius).")
      .def(
          "undo", [](PyLocalEditor& e) { return e.synced().undo(); },
          "Undoes the last drag (bit for bit).")
      .def(
          "redo", [](PyLocalEditor& e) { return e.synced().redo(); },
          "Re-applies the last undone drag.")
      .def_property_readonly("can_undo",
                             [](const PyLocalEditor& e) { return e.history.can_undo(); })
      .def_property_readonly("can_redo",
                             [](const PyLocalEditor& e) { return e.history.can_redo(); })
      .def(
          "document_changed",
          [](PyLocalEditor& e) {
            e.synced();
            e.editor->document_changed();
          },
          "Re-index after the document's points were moved elsewhere (through views, set_all_points,\n"
          "a Deformer): the picker finds curves where they were until then. Paths added or deleted,\n"
          "or a point count changed, are noticed without it (the history is then cleared).");
}

}  // namespace dcshape::py
