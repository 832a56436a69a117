// The cage tool's state machine: place, ignore double clicks, close on the first vertex or by
// close(), remove the last vertex.
#include "dcshape/edit/cage_draft.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dcshape {
namespace {

TEST(CageDraft, PlacesAndClosesOnTheFirstVertex) {
  CageDraft d;
  EXPECT_EQ(d.click({10, 10}, 5), CageDraft::Click::kAdded);
  EXPECT_EQ(d.click({11, 11}, 5), CageDraft::Click::kIgnored);  // a double click
  EXPECT_EQ(d.click({100, 10}, 5), CageDraft::Click::kAdded);
  // Near the first vertex with only two placed: a new vertex, not a close.
  EXPECT_EQ(d.click({12, 40}, 5), CageDraft::Click::kAdded);
  EXPECT_EQ(d.click({100, 100}, 5), CageDraft::Click::kAdded);
  EXPECT_EQ(d.click({13, 12}, 5), CageDraft::Click::kClosed);
  EXPECT_TRUE(d.closed());
  ASSERT_EQ(d.polygon().size(), 4u);
  EXPECT_EQ(d.polygon()[2], (Vec2{12, 40}));
  EXPECT_EQ(d.click({1, std::nan("")}, 5), CageDraft::Click::kIgnored);
  // A click after closing starts again.
  EXPECT_EQ(d.click({300, 300}, 5), CageDraft::Click::kAdded);
  EXPECT_FALSE(d.closed());
  EXPECT_EQ(d.polygon().size(), 1u);
}

TEST(CageDraft, CloseNeedsThreeVerticesAndRemoveLastUndoesAClick) {
  CageDraft d;
  d.click({0, 0}, 1);
  d.click({50, 0}, 1);
  EXPECT_FALSE(d.close());
  d.click({50, 50}, 1);
  d.remove_last();
  EXPECT_EQ(d.polygon().size(), 2u);
  d.click({50, 50}, 1);
  EXPECT_TRUE(d.close());
  d.remove_last();  // reopens first
  EXPECT_FALSE(d.closed());
  EXPECT_EQ(d.polygon().size(), 3u);
  d.clear();
  EXPECT_TRUE(d.empty());
}

}  // namespace
}  // namespace dcshape
