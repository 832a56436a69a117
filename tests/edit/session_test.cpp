// EditorSession (global and local edits in any order, one history, binding on a worker thread)
// and View (zoom about the cursor, fit), with no window.
#include "dcshape/edit/session.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

#include "common/shapes.h"

#include "dcshape/edit/view.h"
#include "dcshape/formats/curveset_xml.h"
#include "dcshape/model/junctions.h"
#include <cstdio>
#include "edit/edit_test_util.h"

namespace dcshape {
namespace {

SessionOptions quick() {
  SessionOptions o;
  o.bind.mesh.samples_per_segment = 20;  // a quicker bind; the logic is the same
  return o;
}

double max_move(const Document& a, const Document& b) { return testing::max_point_distance(a, b); }

TEST(View, ZoomAboutTheCursorKeepsThePointUnderIt) {
  View v;
  v.fit(512, 512, 1000, 700);
  EXPECT_NEAR(v.to_window({256, 256}).x, 500, 1e-9);
  EXPECT_NEAR(v.to_window({256, 256}).y, 350, 1e-9);
  const Vec2 cursor{123, 456};
  const Vec2 under = v.to_canvas(cursor);
  v.zoom_about(cursor, 1.7);
  EXPECT_NEAR(distance(v.to_canvas(cursor), under), 0.0, 1e-9);
  v.zoom_about(cursor, 1e9);  // clamped
  EXPECT_EQ(v.zoom, View::kMaxZoom);
  EXPECT_NEAR(distance(v.to_canvas(cursor), under), 0.0, 1e-6);
  v.pan({10, -5});
  EXPECT_NEAR(distance(v.to_canvas(cursor + Vec2{10, -5}), under), 0.0, 1e-6);
  // A box beyond the canvas (a cage): its centre at the window centre, all of it inside.
  Box2 box;
  box.add(Vec2{-100, -50});
  box.add(Vec2{600, 450});
  v.fit_box(box, 1000, 700, 20);
  EXPECT_NEAR(v.to_window({250, 200}).x, 500, 1e-9);
  EXPECT_NEAR(v.to_window({250, 200}).y, 350, 1e-9);
  EXPECT_NEAR(v.zoom, 660.0 / 500.0, 1e-12);
  v.actual_size(512, 512, 1000, 700);
  EXPECT_EQ(v.zoom, 1.0);
  EXPECT_NEAR(v.to_window({256, 256}).x, 500, 1e-12);
  // An odd difference of sizes: the canvas still starts on a whole window pixel (the screenshot
  // then holds the rendered pixels unfiltered), half a pixel from the centre.
  v.actual_size(512, 511, 1001, 700);
  EXPECT_EQ(v.offset, Vec2(244, 94));
}

TEST(EditorSession, HandleDragDeformsAndUndoRestoresBoth) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  EXPECT_EQ(s.bind_state(), BindState::kNoHandles);
  s.add_handle({150, 150});
  s.add_handle({360, 370});
  const int h = s.add_handle({360, 150});
  EXPECT_EQ(s.bind_state(), BindState::kStale);
  EXPECT_FALSE(s.begin_handle_drag(h));  // not bound yet
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  EXPECT_GT(s.last_bind_seconds(), 0.0);

  ASSERT_TRUE(s.begin_handle_drag(h));
  for (int k = 1; k <= 5; ++k) s.move_handle_drag(Vec2{360, 150} + Vec2{4.0 * k, -2.0 * k});
  EXPECT_TRUE(s.end_handle_drag());
  EXPECT_GT(max_move(s.document(), original), 5.0);
  EXPECT_EQ(s.handle_position(h), (Vec2{380, 140}));
  EXPECT_TRUE(s.modified());
  EXPECT_EQ(s.undo_label(), "move handle");
  EXPECT_EQ(s.bind_state(), BindState::kReady);

  // The document is exactly what a deformer bound independently makes of the handles.
  Rig at_rest = s.rig();
  for (PointHandle& p : at_rest.handles) p = PointHandle{p.rest, {}, 0, 1};
  Result<Binding> b = bind(original, at_rest, quick().bind);
  ASSERT_TRUE(b.ok());
  Result<Deformer> ref = Deformer::build(original, std::make_shared<const Binding>(std::move(*b)));
  ASSERT_TRUE(ref.ok());
  Result<Document> expected = ref->deform(handle_transforms(s.rig()));
  ASSERT_TRUE(expected.ok());
  EXPECT_LT(max_move(*expected, s.document()), 1e-12);

  const Document deformed = s.document();
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), original);
  EXPECT_EQ(s.handle_position(h), (Vec2{360, 150}));
  EXPECT_EQ(s.bind_state(), BindState::kReady);  // the binding still fits: no rebind
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.document(), deformed);
  // Undo everything: the handles go too.
  while (s.undo()) {
  }
  EXPECT_TRUE(s.handles().empty());
  EXPECT_EQ(s.document(), original);
  EXPECT_EQ(s.bind_state(), BindState::kNoHandles);
}

TEST(EditorSession, LocalAfterGlobalRebindsOnTheCurrentShape) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  s.add_handle({150, 150});
  const int h = s.add_handle({360, 370});
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  ASSERT_TRUE(s.begin_handle_drag(h));
  s.move_handle_drag({380, 380});
  s.end_handle_drag();

  // A local drag on a curve: the binding no longer fits.
  const Vec2 q = s.document().paths[11].segment(0).eval(0.5);
  const Pick pick = s.begin_local_drag(q);
  ASSERT_TRUE(pick.found());
  s.move_local_drag(q + Vec2{6, 4});
  EXPECT_TRUE(s.end_local_drag());
  EXPECT_EQ(s.bind_state(), BindState::kStale);
  const Document after_local = s.document();
  EXPECT_FALSE(s.begin_handle_drag(h));

  // Rebinding keeps every handle where it is and the document as it is.
  s.start_bind();
  EXPECT_EQ(s.handle_position(h), (Vec2{380, 380}));
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  EXPECT_EQ(s.document(), after_local);
  // A drag that puts the handle back where it was leaves the local edit in place.
  ASSERT_TRUE(s.begin_handle_drag(h));
  s.move_handle_drag({380, 380});
  EXPECT_LT(max_move(s.document(), after_local), 1e-9);
  s.move_handle_drag({370, 360});
  EXPECT_TRUE(s.end_handle_drag());
  EXPECT_GT(max_move(s.document(), after_local), 1.0);

  // Three steps back: the handle drag, the local drag, the first handle drag.
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), after_local);
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), original);
}

TEST(EditorSession, BindErrorsAndCancellation) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  s.add_handle({5000, 5000});  // outside the domain
  s.start_bind();
  s.wait_for_bind();
  EXPECT_EQ(s.bind_state(), BindState::kFailed);
  EXPECT_NE(s.bind_error().find("outside"), std::string::npos) << s.bind_error();
  s.remove_handle(0);
  EXPECT_EQ(s.bind_state(), BindState::kNoHandles);
  s.add_handle({200, 200});
  s.add_handle({300, 300});
  s.start_bind();
  s.cancel_bind();
  EXPECT_EQ(s.bind_state(), BindState::kStale);
  EXPECT_EQ(s.document(), original);
}

TEST(EditorSession, AHandleAddedWhileABindRunsRestartsItAtOnce) {
  // The first bind is held at its start until the handle is added: it is running then.
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  std::vector<int> started;
  SessionOptions o = quick();
  o.on_bind_start = [&](int handles) {
    std::unique_lock<std::mutex> lock(m);
    started.push_back(handles);
    cv.notify_all();
    if (handles == 2) cv.wait(lock, [&] { return release; });
  };
  EditorSession s(testing::load_example("poivron.xml"), o);
  s.add_handle({200, 200});
  s.add_handle({300, 300});
  s.start_bind();
  {
    // Until the worker has reached the hold, a restart could start before it (ASan runs showed
    // {3, 2} once): wait for it.
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return !started.empty(); });
  }
  ASSERT_EQ(s.bind_state(), BindState::kRunning);
  EXPECT_EQ(s.pending_handles(), 2);
  s.add_handle({250, 350});
  // Restarted with the new rig, not queued behind the old bind.
  EXPECT_EQ(s.bind_state(), BindState::kRunning);
  EXPECT_EQ(s.pending_handles(), 3);
  {
    std::lock_guard<std::mutex> lock(m);
    release = true;
  }
  cv.notify_all();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  ASSERT_NE(s.deformer(), nullptr);
  EXPECT_EQ(s.deformer()->handle_count(), 3);
  s.cancel_bind();  // joins the cancelled first bind too
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(started, (std::vector<int>{2, 3}));
}

TEST(EditorSession, KnownHandlesStayDraggableUntilTheNewBindingLands) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  s.add_handle({150, 150});
  const int h = s.add_handle({360, 370});
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  std::shared_ptr<const Binding> two = std::make_shared<const Binding>(s.deformer()->binding());

  const int added = s.add_handle({360, 150});
  EXPECT_EQ(s.bind_state(), BindState::kStale);
  EXPECT_EQ(s.bound_handles(), 2);
  EXPECT_TRUE(s.can_drag_handle(h));
  EXPECT_FALSE(s.can_drag_handle(added));
  EXPECT_FALSE(s.begin_handle_drag(added));
  // The known handle moves through the two-handle binding, exactly as a deformer of it would.
  ASSERT_TRUE(s.begin_handle_drag(h));
  s.move_handle_drag({380, 380});
  ASSERT_TRUE(s.end_handle_drag());
  Result<Deformer> d = Deformer::build(original, two);
  ASSERT_TRUE(d.ok()) << d.error().message;
  std::vector<Affine2> t = handle_transforms(s.rig());
  t.resize(2);
  Result<Document> expected = d->deform(t);
  ASSERT_TRUE(expected.ok());
  EXPECT_EQ(s.document(), *expected);

  // The bind of three handles makes the new one draggable, where everything now rests.
  const Document moved = s.document();
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  EXPECT_EQ(s.bound_handles(), 3);
  EXPECT_TRUE(s.can_drag_handle(added));
  EXPECT_EQ(s.document(), moved);
  EXPECT_EQ(s.handle_position(h), (Vec2{380, 380}));

  // Removing a bound handle leaves nothing draggable until the next bind.
  s.remove_handle(0);
  EXPECT_EQ(s.bound_handles(), 0);
  EXPECT_FALSE(s.can_drag_handle(0));
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  EXPECT_EQ(s.bound_handles(), 2);
}

TEST(EditorSession, SavedStateFollowsUndo) {
  EditorSession s(testing::load_example("poivron.xml"), quick());
  EXPECT_FALSE(s.modified());
  s.add_handle({200, 200});
  EXPECT_TRUE(s.modified());
  s.mark_saved();
  EXPECT_FALSE(s.modified());
  s.undo();
  EXPECT_TRUE(s.modified());
}

TEST(EditorSession, CageDragDeformsAsAnIndependentDeformerAndUndoRestoresTheCage) {
  const Document original = testing::load_example("lady_bug.xml");
  EditorSession s(original, quick());
  ASSERT_TRUE(s.set_default_cage(8).ok());
  ASSERT_TRUE(s.has_cage());
  EXPECT_EQ(s.cage().rest.size(), 8u);
  EXPECT_EQ(s.undo_label(), "add cage");
  EXPECT_EQ(s.bind_state(), BindState::kStale);
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();

  const Vec2 v0 = s.cage_vertex(0);
  EXPECT_EQ(s.cage_vertex_at(v0 + Vec2{2, 1}, 5.0), 0);
  EXPECT_EQ(s.cage_vertex_at(v0 + Vec2{20, 0}, 5.0), -1);
  ASSERT_TRUE(s.begin_cage_drag(0));
  EXPECT_FALSE(s.begin_handle_drag(0));  // one drag at a time
  for (int k = 1; k <= 4; ++k) s.move_handle_drag(v0 + Vec2{-10.0 * k, 5.0 * k});
  EXPECT_TRUE(s.end_handle_drag());
  EXPECT_EQ(s.undo_label(), "move cage vertex");
  EXPECT_EQ(s.cage_vertex(0), (v0 + Vec2{-40, 20}));
  EXPECT_GT(max_move(s.document(), original), 3.0);

  // Exactly what the command line's path makes of the same rig: bind the rest cage, deform.
  Rig at_rest = s.rig();
  at_rest.cage.target = at_rest.cage.rest;
  Result<Binding> b = bind(original, at_rest, quick().bind);
  ASSERT_TRUE(b.ok()) << b.error().message;
  Result<Deformer> ref = Deformer::build(original, std::make_shared<const Binding>(std::move(*b)));
  ASSERT_TRUE(ref.ok());
  Result<Document> expected = ref->deform(handle_transforms(s.rig()));
  ASSERT_TRUE(expected.ok());
  EXPECT_LT(max_move(*expected, s.document()), 1e-12);

  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), original);
  EXPECT_EQ(s.cage_vertex(0), v0);
  EXPECT_EQ(s.bind_state(), BindState::kReady);  // no rebind
  ASSERT_TRUE(s.undo());                          // the cage goes
  EXPECT_FALSE(s.has_cage());
  EXPECT_EQ(s.bind_state(), BindState::kNoHandles);
  ASSERT_TRUE(s.redo());
  EXPECT_TRUE(s.has_cage());
}

TEST(EditorSession, CageAndPointHandlesTogetherAndBadCagesRefused) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  EXPECT_FALSE(s.set_cage({{0, 0}, {100, 0}}).ok());                 // two vertices
  EXPECT_FALSE(s.set_cage({{0, 0}, {100, 0}, {200, 0}}).ok());       // zero area
  const Status bowtie = s.set_cage({{0, 0}, {500, 500}, {500, 0}, {0, 500}});
  ASSERT_FALSE(bowtie.ok());
  EXPECT_NE(bowtie.error().message.find("cross"), std::string::npos) << bowtie.error().message;
  EXPECT_FALSE(s.set_cage({{0, 0}, {1, std::nan("")}, {5, 5}}).ok());
  EXPECT_FALSE(s.has_cage());
  EXPECT_FALSE(s.can_undo());  // refused cages are not steps

  ASSERT_TRUE(s.set_cage({{-20, -20}, {540, -20}, {540, 540}, {-20, 540}}).ok());
  const int h = s.add_handle({256, 256});
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  ASSERT_TRUE(s.begin_handle_drag(h));
  s.move_handle_drag({270, 250});
  s.end_handle_drag();
  const Document after_handle = s.document();
  EXPECT_GT(max_move(after_handle, original), 3.0);
  // The rig carries both, cage first in the weights' order.
  const Rig r = s.rig();
  EXPECT_EQ(r.handle_count(), 5);
  EXPECT_EQ(handle_transforms(r).size(), 5u);

  // A handle outside the cage: the bind fails with the binding's message, nothing changes.
  s.add_handle({600, 600});
  s.start_bind();
  s.wait_for_bind();
  EXPECT_EQ(s.bind_state(), BindState::kFailed);
  EXPECT_NE(s.bind_error().find("outside"), std::string::npos) << s.bind_error();
  EXPECT_EQ(s.document(), after_handle);

  // set_rig replaces everything in one step, placed where the rig puts it now.
  Rig rig;
  rig.handles.push_back(PointHandle{{100, 100}, {5, 5}, 0, 1});
  ASSERT_TRUE(s.set_rig(rig).ok());
  EXPECT_FALSE(s.has_cage());
  ASSERT_EQ(s.handles().size(), 1u);
  EXPECT_EQ(s.handle_position(0), (Vec2{105, 105}));
  EXPECT_EQ(s.undo_label(), "load rig");
  s.undo();
  EXPECT_TRUE(s.has_cage());
  EXPECT_EQ(s.handles().size(), 2u);
}

TEST(EditorSession, PaperModeDragsAsTheLocalEditorInPaperMode) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  EXPECT_EQ(s.local_mode(), EditMode::kFollow);
  s.set_local_mode(EditMode::kPaper);
  EXPECT_EQ(s.local_mode(), EditMode::kPaper);
  // Mid-segment, away from the ends: the modes move different control points.
  const Vec2 q = original.paths[2].segment(1).eval(0.45), to = q + Vec2{6, -8};
  const Pick p = s.begin_local_drag(q);
  ASSERT_TRUE(p.found());
  EXPECT_EQ(p.path, 2);
  s.move_local_drag(to);
  ASSERT_TRUE(s.end_local_drag());
  // The same drag through a LocalEditor of its own in paper mode.
  Document doc = original;
  History h;
  LocalEditor::Options o;
  o.pick.mode = EditMode::kPaper;
  LocalEditor ed(doc, h, o);
  ASSERT_TRUE(ed.begin_drag(q).found());
  ed.move_drag(to);
  ed.end_drag();
  EXPECT_EQ(s.document(), doc);
  // Follow mode gives another shape for the same drag.
  EditorSession f(original, quick());
  ASSERT_TRUE(f.begin_local_drag(q).found());
  f.move_local_drag(to);
  f.end_local_drag();
  EXPECT_FALSE(f.document() == s.document());
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// The document saved and read back: what a user's next session opens.
Document saved_and_read(const Document& doc, const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  EXPECT_TRUE(save_document(doc, path).ok());
  Result<LoadedDocument> back = load_document(path);
  EXPECT_TRUE(back.ok()) << (back.ok() ? "" : back.error().message);
  EXPECT_TRUE(back->junctions_stored);
  std::remove(path.c_str());
  return back.ok() ? back->document : Document{};
}

TEST(EditorSessionJunctions, DragsOfEveryKindKeepTheJunctionStructure) {
  const Document original = testing::load_example("poivron.xml");
  ASSERT_TRUE(original.junctions.has_value());
  const Topology before = topology_of(original);
  EditorSession s(original, quick());
  s.add_handle({150, 150});
  s.add_handle({360, 370});
  const int h = s.add_handle({360, 150});
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  auto expect_kept = [&](const char* what) {
    SCOPED_TRACE(what);
    EXPECT_EQ(s.document().junctions, original.junctions);
    const Document back = saved_and_read(s.document(), "kept.xml");
    EXPECT_EQ(back.junctions, original.junctions);
    const Topology t = topology_of(back);
    EXPECT_EQ(t.junctions.size(), before.junctions.size());
    EXPECT_EQ(t.smooth_junction_count(), before.smooth_junction_count());
    EXPECT_EQ(t.corner_junction_count(), before.corner_junction_count());
    EXPECT_EQ(t.smooth_joint_count(), before.smooth_joint_count());
  };
  // A handle dragged far and turned.
  ASSERT_TRUE(s.begin_handle_drag(h));
  s.move_handle_drag({420, 110}, 25.0, 1.2);
  ASSERT_TRUE(s.end_handle_drag());
  expect_kept("handle drag");
  // Follow-mode drags in the middle of each segment next to a corner junction: they bend the
  // segment's end, which a detection after the drag could read as smooth.
  int corners = 0;
  for (const Junction& j : before.junctions) {
    if (j.smooth) continue;
    const PathEnd e = j.ends.front();
    const Path& p = s.document().paths[std::size_t(e.path)];
    const int seg = e.at_end ? p.segment_count() - 1 : 0;
    const Vec2 q = p.segment(seg).eval(0.5);
    const Pick pick = s.begin_local_drag(q);
    ASSERT_TRUE(pick.found());
    s.move_local_drag(q + Vec2{12, -9});
    s.end_local_drag();
    ++corners;
  }
  EXPECT_GT(corners, 0);
  expect_kept("follow-mode drags next to the corners");
  // A junction dragged, in paper mode too.
  const Vec2 jp = topology_of(s.document()).junctions.front().position;
  ASSERT_TRUE(s.begin_local_drag(jp).found());
  s.move_local_drag(jp + Vec2{7, 5});
  s.end_local_drag();
  s.set_local_mode(EditMode::kPaper);
  const Vec2 q = s.document().paths[5].segment(0).eval(1.0 / 3.0);
  ASSERT_TRUE(s.begin_local_drag(q).found());
  s.move_local_drag(q + Vec2{-6, 8});
  s.end_local_drag();
  expect_kept("junction drag, paper-mode drag");
}

TEST(EditorSessionJunctions, ACornerMadeStraightStaysACorner) {
  // Two lines meeting at 90°: a corner. An edit that makes them collinear (as a drag could)
  // keeps it a corner once saved and read back; detection from the geometry would call it smooth.
  Document d;
  d.width = d.height = 200;
  Path a, b;
  a.points = {{10, 100}, {40, 100}, {70, 100}, {100, 100}};
  b.points = {{100, 100}, {100, 130}, {100, 160}, {100, 190}};
  d.paths = {a, b};
  Result<LoadedDocument> loaded = parse_document(write_curveset_xml(d), "two.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  Document doc = loaded->document;
  ASSERT_EQ(topology_of(doc).corner_junction_count(), 1);
  doc.paths[1].points = {{100, 100}, {130, 100}, {160, 100}, {190, 100}};  // straight on
  EXPECT_EQ(find_topology(doc).smooth_junction_count(), 1);                // what detection says
  const Document back = saved_and_read(doc, "straight.xml");
  EXPECT_EQ(topology_of(back).corner_junction_count(), 1);
  EXPECT_EQ(topology_of(back).smooth_junction_count(), 0);
  // And ends moved together stay one junction; ends a drag brought near do not join.
  Document near = back;
  near.paths.push_back(Path{{{190.2, 100.1}, {195, 120}, {198, 150}, {199, 180}}, {}, {}, {}});
  EXPECT_EQ(find_topology(near).junctions.size(), 2u);  // detection would join the new end
  near.junctions->joints.clear();  // a structure of the old paths only: recomputed below
  for (const Joint& j : structure_of(find_topology(near)).joints) near.junctions->joints.push_back(j);
  EXPECT_EQ(topology_of(saved_and_read(near, "near.xml")).junctions.size(), 1u);
}

TEST(EditorSessionHistory, ModifiedFollowsTheHistoryAndRecoveryIsOneStep) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  EXPECT_FALSE(s.modified());
  s.add_handle({200, 200});
  s.add_handle({300, 300});
  EXPECT_TRUE(s.modified());
  s.mark_saved();
  EXPECT_FALSE(s.modified());
  s.add_handle({250, 350});
  EXPECT_TRUE(s.modified());
  ASSERT_TRUE(s.undo());
  EXPECT_FALSE(s.modified());  // back at the saved step: clean again
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.modified());
  ASSERT_TRUE(s.redo());
  EXPECT_FALSE(s.modified());
  // A new step after undoing past the saved one drops that state from the history for good.
  ASSERT_TRUE(s.undo());
  s.add_handle({100, 100});
  EXPECT_TRUE(s.modified());
  while (s.undo()) {
  }
  EXPECT_TRUE(s.modified());

  // A recovered autosave (document, handles and cage) is one step over the file.
  EditorSession r(original, quick());
  Document changed = original;
  changed.paths[3].points[1] += Vec2{4, -3};
  Rig rig;
  rig.handles = {PointHandle{{150, 150}, {5, 5}, 0, 1}, PointHandle{{350, 350}, {}, 0, 1}};
  rig.cage.rest = {{0, 0}, {512, 0}, {512, 512}, {0, 512}};
  ASSERT_TRUE(r.replace_all(changed, rig).ok());
  EXPECT_EQ(r.document(), changed);
  ASSERT_EQ(r.handles().size(), 2u);
  EXPECT_EQ(r.handle_position(0), (Vec2{155, 155}));
  EXPECT_TRUE(r.has_cage());
  EXPECT_EQ(r.undo_label(), "recover");
  ASSERT_TRUE(r.undo());
  EXPECT_EQ(r.document(), original);
  EXPECT_TRUE(r.handles().empty());
  EXPECT_FALSE(r.has_cage());
  EXPECT_FALSE(r.can_undo());
  EXPECT_FALSE(r.modified());
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Issue 22 in the session: a pin is bound but never dragged; "bind selection" is one step that
// undo restores; the selection survives undo; the paths outside the region stay bit for bit; a
// group change keeps the binding.
TEST(EditorSessionRegion, PinsRegionSelectionAndGroups) {
  const Document original = testing::load_example("poivron.xml");
  EditorSession s(original, quick());
  s.add_handle({150, 150});
  const int h = s.add_handle({360, 150});
  const int pin = s.add_pin({256, 300});
  EXPECT_TRUE(s.handles()[std::size_t(pin)].pin);
  EXPECT_EQ(s.undo_label(), "add pin");
  s.set_selection({7, 3, 3, 99, 0, 1, 2, 4});
  EXPECT_EQ(s.selection(), (Selection{0, 1, 2, 3, 4, 7}));  // sorted, the index out of range dropped
  ASSERT_TRUE(s.set_region(s.selection()).ok());
  EXPECT_EQ(s.undo_label(), "bind selection");
  {
    // A region set over a live whole-document binding: that binding no longer drags anything.
    EditorSession t(original, quick());
    t.add_handle({150, 150});
    t.start_bind();
    t.wait_for_bind();
    ASSERT_TRUE(t.can_drag_handle(0));
    ASSERT_TRUE(t.set_region({0, 1}).ok());
    EXPECT_FALSE(t.can_drag_handle(0));
    EXPECT_EQ(t.bind_state(), BindState::kStale);
  }
  EXPECT_EQ(s.rig().region, (Selection{0, 1, 2, 3, 4, 7}));
  EXPECT_FALSE(s.set_region({500}).ok());
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady) << s.bind_error();
  EXPECT_EQ(s.deformer()->binding().region, s.region());
  EXPECT_FALSE(s.can_drag_handle(pin));
  EXPECT_FALSE(s.begin_handle_drag(pin));
  ASSERT_TRUE(s.begin_handle_drag(h));
  s.move_handle_drag({390, 130});
  ASSERT_TRUE(s.end_handle_drag());
  const std::vector<unsigned char> in = region_mask(s.region(), original.paths.size());
  double moved = 0;
  for (std::size_t p = 0; p < original.paths.size(); ++p) {
    if (!in[p]) EXPECT_EQ(s.document().paths[p].points, original.paths[p].points) << "path " << p;
    else moved = std::max(moved, testing::max_point_distance(Document{0, 0, {s.document().paths[p]}}, Document{0, 0, {original.paths[p]}}));
  }
  EXPECT_GT(moved, 1.0);
  // A group: one step, the binding stays ready, and it is saved with the document.
  ASSERT_TRUE(s.set_group({0, 1}, "stem", true).ok());
  EXPECT_EQ(s.bind_state(), BindState::kReady);
  EXPECT_EQ(s.document().paths[1].groups, std::vector<std::string>{"stem"});
  ASSERT_TRUE(s.begin_handle_drag(h));  // still draggable after the group change
  s.move_handle_drag({395, 125});
  ASSERT_TRUE(s.end_handle_drag());
  EXPECT_EQ(s.document().paths[1].groups, std::vector<std::string>{"stem"});
  // Undo: the drag, the group, the drag, then the region; the selection stays.
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.document().paths[1].groups.empty());
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.region().empty());
  EXPECT_EQ(s.selection(), (Selection{0, 1, 2, 3, 4, 7}));
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.region(), (Selection{0, 1, 2, 3, 4, 7}));
}

}  // namespace
}  // namespace dcshape
