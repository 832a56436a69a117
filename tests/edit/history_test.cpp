// History: steps made by any tool, undo and redo exactly.
#include "dcshape/edit/history.h"

#include <gtest/gtest.h>

#include "edit/edit_test_util.h"

namespace dcshape {
namespace {

TEST(History, MakeStepKeepsOnlyChangedPaths) {
  const Document a = testing::edit_scene();
  Document b = a;
  b.paths[2].points[1].x += 1e-13;
  b.paths[0].left[0].color.g = 12;
  const EditStep s = make_step(a, b, "deform");
  ASSERT_EQ(s.changes.size(), 2u);
  EXPECT_EQ(s.changes[0].path, 0);
  EXPECT_EQ(s.changes[1].path, 2);
  EXPECT_EQ(s.label, "deform");
  EXPECT_TRUE(make_step(a, a, "none").empty());
}

TEST(History, UndoRedoRestoreExactlyAndANewStepForgetsRedo) {
  Document doc = testing::edit_scene();
  const Document s0 = doc;
  History h;
  EXPECT_FALSE(h.undo(doc));
  EXPECT_FALSE(h.redo(doc));
  Document next = doc;
  next.paths[1].points[2] = {1.0 / 3.0, -0.0};
  EXPECT_TRUE(h.push(make_step(doc, next, "a")));
  doc = next;
  const Document s1 = doc;
  for (Path& p : next.paths) p.points[0] += Vec2{0.1, 0.2};  // a global edit: every path
  EXPECT_TRUE(h.push(make_step(doc, next, "b")));
  doc = next;
  const Document s2 = doc;
  EXPECT_FALSE(h.push(make_step(doc, doc, "nothing")));
  EXPECT_EQ(h.undo_count(), 2u);
  EXPECT_EQ(h.undo_label(), "b");
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, s1);
  EXPECT_EQ(h.redo_label(), "b");
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, s0);
  EXPECT_FALSE(h.can_undo());
  ASSERT_TRUE(h.redo(doc));
  ASSERT_TRUE(h.redo(doc));
  EXPECT_EQ(doc, s2);
  EXPECT_TRUE(std::signbit(doc.paths[1].points[2].y));  // bit for bit, −0 included
  ASSERT_TRUE(h.undo(doc));
  Document other = doc;
  other.paths[3].points[3].x = 5;
  h.push(make_step(doc, other, "c"));
  EXPECT_FALSE(h.can_redo());
  EXPECT_EQ(h.undo_count(), 2u);
  h.clear();
  EXPECT_FALSE(h.can_undo());
}

}  // namespace
}  // namespace dcshape
