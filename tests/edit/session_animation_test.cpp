// EditorSession's timeline: keys set from drags, scrubbing that poses without a step and folds
// into the next one, undo of key edits, the pose at a key equal to `dcshape animate`'s frame
// (AnimationFrames) bit for bit, and posing refused once the rig or the curves changed.
#include <gtest/gtest.h>

#include "dcshape/animate/animation_frames.h"
#include "dcshape/edit/session.h"
#include "common/shapes.h"
#include "edit/edit_test_util.h"

namespace dcshape {
namespace {

SessionOptions fast_bind() {
  SessionOptions o;
  o.bind.mesh.samples_per_segment = 20;
  return o;
}

// poivron with two handles, bound.
std::unique_ptr<EditorSession> bound_poivron() {
  auto s = std::make_unique<EditorSession>(testing::load_example("poivron.xml"), fast_bind());
  s->add_handle({150, 150});
  s->add_handle({360, 370});
  s->start_bind();
  s->wait_for_bind();
  EXPECT_EQ(s->bind_state(), BindState::kReady) << s->bind_error();
  return s;
}

void drag(EditorSession& s, int h, Vec2 to, double rotate = 0, double scale = 1) {
  ASSERT_TRUE(s.begin_handle_drag(h));
  s.move_handle_drag(to, rotate, scale);
  ASSERT_TRUE(s.end_handle_drag());
}

TEST(SessionAnimation, KeysFromDragsPoseTheDocumentAsTheFramesDo) {
  auto s = bound_poivron();
  const Document rest = s->document();
  EXPECT_FALSE(s->can_pose());
  EXPECT_NE(s->pose_problem().find("no animation"), std::string::npos);
  ASSERT_TRUE(s->new_animation(24, 2));
  ASSERT_TRUE(s->can_pose()) << s->pose_problem();
  ASSERT_EQ(s->timeline()->animation.keys.size(), 1u);  // the rest pose at 0 s
  EXPECT_EQ(s->undo_label(), "new animation");

  drag(*s, 0, {190, 130}, 20, 1.2);
  Result<int> k1 = s->set_key(1.0, Interpolation::kLinear);
  ASSERT_TRUE(k1) << k1.error().message;
  EXPECT_EQ(*k1, 1);
  const Document at_key1 = s->document();
  drag(*s, 1, {330, 400});
  ASSERT_TRUE(s->set_key(2.0));
  const Document at_key2 = s->document();

  // Scrubbing: at a key the document is what the drags made, between keys it moves, at 0 the
  // rest document comes back; none of it is a step.
  const std::string label = s->undo_label();
  ASSERT_TRUE(s->set_time(1.0));
  EXPECT_EQ(s->document(), at_key1);
  ASSERT_TRUE(s->set_time(0.0));
  EXPECT_EQ(s->document(), rest);
  ASSERT_TRUE(s->set_time(0.5));
  EXPECT_GT(testing::max_point_distance(s->document(), rest), 1.0);
  EXPECT_TRUE(s->posed());
  EXPECT_EQ(s->undo_label(), label);
  ASSERT_TRUE(s->set_time(2.0));
  EXPECT_EQ(s->document(), at_key2);
  EXPECT_FALSE(s->posed());  // the pose the last step left: nothing to fold

  // Every frame's document is AnimationFrames' (what `dcshape animate --xml` writes), bit for bit.
  Animation anim = s->timeline()->animation;
  Result<AnimationFrames> frames =
      AnimationFrames::make(*s->timeline()->rest, anim, s->deformer()->shared_binding(), {}, 1);
  ASSERT_TRUE(frames) << frames.error().message;
  ASSERT_EQ(frames->frame_count(), 49);
  Document frame_doc;
  for (int f : {0, 7, 12, 24, 31, 48}) {
    ASSERT_TRUE(s->set_time(frame_time(anim, f)));
    ASSERT_TRUE(frames->document(f, frame_doc));
    EXPECT_EQ(s->document(), frame_doc) << "frame " << f;
  }
}

TEST(SessionAnimation, UndoCoversKeyEditsAndDropsAScrub) {
  auto s = bound_poivron();
  const Document rest = s->document();
  ASSERT_TRUE(s->new_animation(24, 3));
  drag(*s, 0, {200, 150});
  ASSERT_TRUE(s->set_key(1.0));
  const Document keyed = s->document();
  ASSERT_TRUE(s->set_time(0.25));  // scrub: a pose no step holds
  const Document scrubbed = s->document();
  EXPECT_TRUE(s->modified());
  // Undo drops the scrub first, then undoes the key.
  ASSERT_TRUE(s->undo());
  EXPECT_EQ(s->undo_label(), "move handle");
  EXPECT_EQ(s->timeline()->animation.keys.size(), 1u);
  EXPECT_EQ(s->document(), keyed);
  ASSERT_TRUE(s->redo());
  EXPECT_EQ(s->timeline()->animation.keys.size(), 2u);

  // A drag from a scrubbed pose folds the pose in: one undo goes back to before the scrub.
  ASSERT_TRUE(s->set_time(0.5));
  drag(*s, 1, {380, 380});
  ASSERT_TRUE(s->undo());
  EXPECT_EQ(s->document(), keyed);
  EXPECT_EQ(s->handles()[0].translate, Vec2(50, 0));

  // Move, interpolation, delete: each one step, each undone exactly.
  const std::vector<Keyframe> two = s->timeline()->animation.keys;
  Result<int> moved = s->move_key(1, 2.5);
  ASSERT_TRUE(moved);
  EXPECT_EQ(s->timeline()->animation.keys[1].time, 2.5);
  ASSERT_TRUE(s->set_key_interpolation(0, Interpolation::kConstant));
  ASSERT_TRUE(s->delete_key(1));
  EXPECT_EQ(s->timeline()->animation.keys.size(), 1u);
  const Keyframe copied = two[1];
  ASSERT_TRUE(s->paste_key(1.5, copied));
  EXPECT_EQ(s->timeline()->animation.keys[1].time, 1.5);
  EXPECT_EQ(s->timeline()->animation.keys[1].handles, copied.handles);
  for (const char* expected : {"paste pose", "delete key", "interpolation", "move key"}) {
    EXPECT_EQ(s->undo_label(), expected);
    ASSERT_TRUE(s->undo());
  }
  EXPECT_EQ(s->timeline()->animation.keys, two);
  // A move onto another key is refused, nothing changes.
  Result<int> clash = s->move_key(1, 0.01);
  ASSERT_FALSE(clash);
  EXPECT_NE(clash.error().message.find("key 0 is already at"), std::string::npos);
  EXPECT_EQ(s->timeline()->animation.keys, two);

  // Saving commits a scrubbed pose as its own step ("pose at 0.75 s"), so the file is a state.
  ASSERT_TRUE(s->set_time(0.75));
  s->mark_saved();
  EXPECT_FALSE(s->modified());
  EXPECT_EQ(s->undo_label(), "pose at 0.75 s");
  while (s->undo()) {
  }
  EXPECT_EQ(s->timeline(), nullptr);
  EXPECT_EQ(s->document(), rest);
}

TEST(SessionAnimation, PosingIsRefusedOnceTheRigOrTheCurvesChanged) {
  auto s = bound_poivron();
  ASSERT_TRUE(s->new_animation());
  drag(*s, 0, {170, 160});
  ASSERT_TRUE(s->set_key(1.0));
  s->add_handle({300, 300});  // a handle the keys do not know
  Status no = s->set_time(0.5);
  ASSERT_FALSE(no);
  EXPECT_NE(no.error().message.find("the rig or the curves changed since the animation began"), std::string::npos)
      << no.error().message;
  EXPECT_FALSE(s->set_key(2.0));
  // Key edits that need no pose still work; undoing the handle makes posing possible again
  // (the binding never stopped fitting the two handles: no rebind).
  ASSERT_TRUE(s->set_key_interpolation(1, Interpolation::kLinear));
  ASSERT_TRUE(s->undo());
  ASSERT_TRUE(s->undo());
  EXPECT_EQ(s->bind_state(), BindState::kReady);
  EXPECT_TRUE(s->can_pose()) << s->pose_problem();
  EXPECT_TRUE(s->set_time(0.5));
  // A rebind rests the handles where they are now (posed): the keys' rest is gone.
  s->start_bind();
  s->wait_for_bind();
  EXPECT_FALSE(s->can_pose());
}

// What the review found: a rebind, a save or a key edit while a pose of set_time is shown, a
// click that moves nothing, the last key, an identical key.
TEST(SessionAnimation, PosesFoldIntoRebindsSavesAndKeyEditsConsistently) {
  auto s = bound_poivron();
  const Document rest = s->document();
  ASSERT_TRUE(s->new_animation(24, 2));
  drag(*s, 0, {200, 150});
  ASSERT_TRUE(s->set_key(1.0));
  const Document keyed = s->document();
  // A rebind while posed: the pose becomes a step first, so undo goes back through it and the
  // binding state stays true to the handles (a drag that moves nothing changes nothing).
  ASSERT_TRUE(s->set_time(0.5));
  const Document half = s->document();
  s->start_bind();
  s->wait_for_bind();
  EXPECT_EQ(s->undo_label(), "pose at 0.50 s");
  EXPECT_EQ(s->document(), half);
  ASSERT_TRUE(s->undo());
  EXPECT_EQ(s->document(), keyed);
  s->start_bind();
  s->wait_for_bind();
  ASSERT_EQ(s->bind_state(), BindState::kReady);
  ASSERT_TRUE(s->begin_handle_drag(0));
  s->move_handle_drag(s->handle_position(0));
  EXPECT_FALSE(s->end_handle_drag());  // nothing moved: no step
  EXPECT_EQ(s->document(), keyed);

  // A save in the middle of a drag from a pose: the drag is cancelled, the pose is the step.
  auto t = bound_poivron();
  ASSERT_TRUE(t->new_animation(24, 2));
  drag(*t, 0, {200, 150});
  ASSERT_TRUE(t->set_key(1.0));
  ASSERT_TRUE(t->set_time(0.25));
  const Document quarter = t->document();
  ASSERT_TRUE(t->begin_handle_drag(1));
  t->move_handle_drag({300, 300});
  t->mark_saved();
  EXPECT_FALSE(t->dragging_handle());
  EXPECT_EQ(t->document(), quarter);
  EXPECT_FALSE(t->modified());
  ASSERT_TRUE(t->undo());
  ASSERT_TRUE(t->redo());
  EXPECT_EQ(t->document(), quarter);

  // The last key cannot go; the same key twice is one step; a failed load keeps the pose.
  auto u = bound_poivron();
  ASSERT_TRUE(u->new_animation(24, 2));
  Status last = u->delete_key(0);
  ASSERT_FALSE(last);
  EXPECT_NE(last.error().message.find("the last key cannot go"), std::string::npos);
  drag(*u, 0, {170, 150});
  ASSERT_TRUE(u->set_key(1.0));
  const std::string label = u->undo_label();
  ASSERT_TRUE(u->set_key(1.0));  // the same pose at the same time
  ASSERT_TRUE(u->undo());
  EXPECT_EQ(u->timeline()->animation.keys.size(), 1u) << "the second K made no step of its own (" << label << ")";
  ASSERT_TRUE(u->redo());
  ASSERT_TRUE(u->set_time(0.5));
  const Document posed = u->document();
  Animation bad = u->timeline()->animation;
  bad.keys[0].handles.pop_back();
  EXPECT_FALSE(u->load_animation(bad));
  EXPECT_EQ(u->document(), posed);
  EXPECT_TRUE(u->posed());
  // Timing that would make more than 10^7 frames is refused.
  EXPECT_FALSE(u->set_animation_timing(1000, 1e5));
  EXPECT_TRUE(u->set_animation_timing(30, 2));
  (void)rest;
}

TEST(SessionAnimation, LoadedAnimationPosesOnceItsRigIsBound) {
  EditorSession s(testing::load_example("poivron.xml"), fast_bind());
  const Document rest = s.document();
  Animation a;
  a.fps = 10;
  a.rig.handles = {PointHandle{{150, 150}, {5, 5}, 0, 1}, PointHandle{{360, 370}, {}, 0, 1}};  // transforms ignored
  a.keys = {Keyframe{0.0, Interpolation::kLinear, {HandlePose{}, HandlePose{}}, {}},
            Keyframe{1.0, Interpolation::kLinear, {HandlePose{{20, 0}, 0, 1}, HandlePose{}}, {}}};
  Animation bad = a;
  bad.keys[1].handles.pop_back();
  EXPECT_FALSE(s.load_animation(bad));
  ASSERT_TRUE(s.load_animation(a));
  EXPECT_EQ(s.handles()[0].rest + s.handles()[0].translate, Vec2(150, 150));
  EXPECT_NE(s.pose_problem().find("not bound"), std::string::npos) << s.pose_problem();
  s.start_bind();
  s.wait_for_bind();
  ASSERT_TRUE(s.can_pose()) << s.pose_problem();
  ASSERT_TRUE(s.set_time(0.0));
  EXPECT_EQ(s.document(), rest);
  ASSERT_TRUE(s.set_time(1.0));
  EXPECT_GT(testing::max_point_distance(s.document(), rest), 5.0);
  EXPECT_EQ(s.undo_label(), "load animation");
}

}  // namespace
}  // namespace dcshape

#include "dcshape/model/junctions.h"
#include "dcshape/model/path_ops.h"
#include "dcshape/model/segment_split.h"

namespace dcshape {
namespace {

// Merges joint 1 of the path split just before (path 0, now two segments at least).
Status status_of_merge(Document& d) {
  Result<double> e = merge_joint(d, 0, 1);
  if (!e) return e.error();
  return {};
}

// author(): path edits as steps — added paths undone bit for bit, merged colour drags one step,
// the binding made again on the new shape, the region cleared when paths come or go.
TEST(SessionAuthoring, EditsOfThePathsAreStepsAndMergeByKey) {
  EditorSession s(testing::load_example("poivron.xml"), fast_bind());
  const Document original = s.document();
  const std::size_t n = original.paths.size();
  ASSERT_TRUE(s.author(
      [](Document& d) -> Status {
        Result<int> p = add_path(d, {{10, 10}, {60, 10}, {60, 60}, {10, 60}}, {255, 0, 0}, {0, 0, 255});
        if (!p) return p.error();
        return {};
      },
      "draw path"));
  ASSERT_EQ(s.document().paths.size(), n + 1);
  EXPECT_EQ(s.undo_label(), "draw path");
  // Three colour changes with one key: one step, whose undo is the colour before the first.
  for (double r : {10.0, 20.0, 30.0})
    ASSERT_TRUE(s.author([&](Document& d) { return set_color_stop(d, int(n), Side::kLeft, 0, {r, 0, 0}); }, "colour",
                         "colour path " + std::to_string(n)));
  EXPECT_EQ(s.document().paths[n].left[0].color, (Rgb{30, 0, 0}));
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document().paths[n].left[0].color, (Rgb{255, 0, 0}));
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.document().paths[n].left[0].color, (Rgb{30, 0, 0}));
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), original);
  // An op that fails changes nothing and makes no step.
  EXPECT_FALSE(s.author([](Document& d) { return delete_path(d, 9999); }, "delete path"));
  EXPECT_FALSE(s.can_undo());
  // With handles: an edit of the paths makes the binding stale; a deletion clears the region.
  s.add_handle({150, 150});
  ASSERT_TRUE(s.set_region({0, 1, 2}));
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady);
  ASSERT_TRUE(s.author([](Document& d) { return delete_path(d, 5); }, "delete path"));
  EXPECT_TRUE(s.region().empty());
  EXPECT_NE(s.bind_state(), BindState::kReady);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.region(), (Selection{0, 1, 2}));
  EXPECT_EQ(s.document(), original);
  // Ops that change the junctions (split, merge, reverse) are undone with them: the structure
  // fits the paths again, and the document is the original's, junctions included.
  ASSERT_TRUE(s.author([](Document& d) { return split_segment(d, 0, 0, 0.5); }, "split"));
  ASSERT_TRUE(s.author([](Document& d) { return reverse_path(d, 3); }, "reverse"));
  ASSERT_TRUE(s.author([](Document& d) { return status_of_merge(d); }, "merge"));
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), original);
  ASSERT_TRUE(check_structure(s.document(), *s.document().junctions, 0.51));  // poivron: ends within 0.5 px
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(s.redo());
  ASSERT_TRUE(check_structure(s.document(), *s.document().junctions, 0.51));  // poivron: ends within 0.5 px
  // A colour edit keeps the binding (nothing of the shape changed).
  s.start_bind();
  s.wait_for_bind();
  ASSERT_EQ(s.bind_state(), BindState::kReady);
  ASSERT_TRUE(s.author([](Document& d) { return set_color_stop(d, 0, Side::kLeft, 0, {1, 2, 3}); }, "colour"));
  EXPECT_EQ(s.bind_state(), BindState::kReady);
}

TEST(SessionAuthoring, AnEditWhileScrubbedStartsFromTheCommittedPose) {
  auto s = bound_poivron();
  ASSERT_TRUE(s->new_animation(24, 2));
  drag(*s, 0, {200, 150});
  ASSERT_TRUE(s->set_key(1.0));
  ASSERT_TRUE(s->set_time(0.5));
  const Document half = s->document();
  ASSERT_TRUE(s->author([](Document& d) { return delete_path(d, 2); }, "delete path"));
  ASSERT_TRUE(s->undo());
  EXPECT_EQ(s->document(), half);  // the pose was a step of its own
  ASSERT_TRUE(s->redo());
  EXPECT_EQ(s->document().paths.size(), half.paths.size() - 1);
}

}  // namespace
}  // namespace dcshape
