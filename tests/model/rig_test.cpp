// Rig: a point handle's similarity and the handle order of the weights (cage vertices first).
#include <gtest/gtest.h>

#include "dcshape/model/rig.h"

namespace dcshape {
namespace {

TEST(Rig, TransformIsASimilarityAboutTheRest) {
  PointHandle h;
  h.rest = {10, 10};
  h.translate = {5, 0};
  h.rotate_deg = 90;
  h.scale = 2;
  const Vec2 q = h.apply({11, 10});
  EXPECT_NEAR(q.x, 15, 1e-12);
  EXPECT_NEAR(q.y, 12, 1e-12);
  EXPECT_EQ(h.apply(h.rest), h.rest + h.translate);
}

TEST(Rig, HandleOrderIsCageVerticesThenPointHandles) {
  Rig rig;
  rig.cage.rest = {{0, 0}, {100, 0}, {50, 80}};
  rig.handles.push_back(PointHandle{{10, 20}, {}, 0.0, 1.0});
  rig.handles.push_back(PointHandle{{30, 40}, {}, 0.0, 1.0});
  EXPECT_TRUE(rig.has_cage());
  EXPECT_EQ(rig.handle_count(), 5);
  EXPECT_EQ(rig.handle_rest(0), Vec2(0, 0));
  EXPECT_EQ(rig.handle_rest(2), Vec2(50, 80));
  EXPECT_EQ(rig.handle_rest(3), Vec2(10, 20));
  EXPECT_EQ(rig.handle_rest(4), Vec2(30, 40));
  EXPECT_FALSE(Rig{}.has_cage());
  EXPECT_EQ(Rig{}.handle_count(), 0);
}

}  // namespace
}  // namespace dcshape
