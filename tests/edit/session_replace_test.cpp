// EditorSession::replace_whole_document (the editor's "Use this document" after a trace): a
// document of another canvas size and number of paths replaces everything as one step, the rig,
// animation and selection of the document before going with it; undo and redo bring each back
// whole, and step_applied follows them.
#include <gtest/gtest.h>

#include "dcshape/edit/session.h"
#include "edit/edit_test_util.h"

namespace dcshape {
namespace {

// poivron (512², 30-odd paths) with two handles, bound, an animation, a selection; saved.
std::unique_ptr<EditorSession> animated_poivron_for_replace() {
  SessionOptions o;
  o.bind.mesh.samples_per_segment = 20;  // a quicker bind; the logic is the same
  auto s = std::make_unique<EditorSession>(testing::load_example("poivron.xml"), o);
  s->add_handle({150, 150});
  s->add_handle({360, 370});
  s->start_bind();
  s->wait_for_bind();
  EXPECT_EQ(s->bind_state(), BindState::kReady) << s->bind_error();
  EXPECT_TRUE(s->new_animation().ok());
  s->set_selection({0, 2});
  s->mark_saved();
  return s;
}

TEST(SessionReplace, AWholeDocumentReplacesEverythingAsOneStep) {
  auto s = animated_poivron_for_replace();
  const Document before = s->document();
  const Document other = testing::load_example("lady_bug.xml");
  ASSERT_NE(other.width * 10000 + int(other.paths.size()), before.width * 10000 + int(before.paths.size()));

  const std::uint64_t step = s->replace_whole_document(other, "use the trace of lady_bug.png");
  EXPECT_TRUE(s->document() == other);
  EXPECT_TRUE(s->handles().empty());
  EXPECT_FALSE(s->has_cage());
  EXPECT_TRUE(s->region().empty());
  EXPECT_TRUE(s->selection().empty());
  EXPECT_EQ(s->timeline(), nullptr);
  EXPECT_EQ(s->bind_state(), BindState::kNoHandles);
  EXPECT_TRUE(s->modified());
  EXPECT_TRUE(s->step_applied(step));
  EXPECT_EQ(s->undo_label(), "use the trace of lady_bug.png");

  // Undo: the document before, its handles, binding and animation, as saved.
  ASSERT_TRUE(s->undo());
  EXPECT_TRUE(s->document() == before);
  EXPECT_EQ(s->handles().size(), 2u);
  ASSERT_NE(s->timeline(), nullptr);
  EXPECT_EQ(s->bind_state(), BindState::kReady) << "the binding of the document before fits it again";
  EXPECT_TRUE(s->can_pose()) << s->pose_problem();
  EXPECT_FALSE(s->modified());
  EXPECT_FALSE(s->step_applied(step));

  // Redo: the replacement again.
  ASSERT_TRUE(s->redo());
  EXPECT_TRUE(s->document() == other);
  EXPECT_TRUE(s->handles().empty());
  EXPECT_EQ(s->timeline(), nullptr);
  EXPECT_TRUE(s->step_applied(step));

  // Edits go on over the new document; undone past the step and replaced by a new one, the step
  // is gone for good.
  s->add_handle({100, 100});
  EXPECT_TRUE(s->step_applied(step));
  ASSERT_TRUE(s->undo());
  ASSERT_TRUE(s->undo());
  EXPECT_TRUE(s->document() == before);
  s->add_handle({200, 200});
  EXPECT_FALSE(s->can_redo());
  EXPECT_FALSE(s->step_applied(step));
  EXPECT_FALSE(s->step_applied(0));
}

// A pose of the time cursor (no step yet) is made a step of its own first: undoing the
// replacement shows the pose, one more undo the rest pose.
TEST(SessionReplace, APoseBecomesAStepFirst) {
  auto s = animated_poivron_for_replace();
  ASSERT_TRUE(s->begin_handle_drag(0));
  s->move_handle_drag({170, 140});
  ASSERT_TRUE(s->end_handle_drag());
  ASSERT_TRUE(s->set_key(1.0).ok());
  ASSERT_TRUE(s->set_time(0.5).ok());
  ASSERT_TRUE(s->posed());
  const Document posed = s->document();
  s->replace_whole_document(testing::load_example("lady_bug.xml"), "use the trace");
  EXPECT_FALSE(s->posed());
  ASSERT_TRUE(s->undo());
  EXPECT_TRUE(s->document() == posed);
  EXPECT_EQ(s->undo_label(), "pose at 0.50 s");
}

}  // namespace
}  // namespace dcshape
