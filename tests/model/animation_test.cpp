// Animation: poses between keys — constant, linear (mean half-way, geometric scale), smooth
// (through every key, C1 in time) — held before and after, pins never move; frame counts.
#include "dcshape/model/animation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dcshape {
namespace {

Animation three_keys(Interpolation ip) {
  Animation a;
  a.rig.handles = {PointHandle{{100, 100}, {}, 0, 1}, PointHandle{{200, 100}, {}, 0, 1}};
  a.rig.handles[1].pin = true;
  a.rig.cage.rest = {{0, 0}, {300, 0}, {150, 250}};
  a.keys = {Keyframe{0.0, ip, {HandlePose{{0, 0}, 0, 1}, HandlePose{}}, {{0, 0}, {0, 0}, {0, 0}}},
            Keyframe{1.0, ip, {HandlePose{{20, -10}, 30, 2}, HandlePose{{9, 9}, 5, 3}}, {{4, 0}, {0, 0}, {0, 8}}},
            Keyframe{3.0, ip, {HandlePose{{-10, 40}, -15, 0.5}, HandlePose{}}, {{0, 0}, {2, 2}, {0, 0}}}};
  return a;
}

TEST(Animation, LinearHalfWayIsTheMeanAndScaleIsGeometric) {
  const Animation a = three_keys(Interpolation::kLinear);
  const Rig r = pose_at(a, 0.5);
  EXPECT_NEAR(r.handles[0].translate.x, 10, 1e-12);
  EXPECT_NEAR(r.handles[0].translate.y, -5, 1e-12);
  EXPECT_NEAR(r.handles[0].rotate_deg, 15, 1e-12);
  EXPECT_NEAR(r.handles[0].scale, std::sqrt(2.0), 1e-12);  // the geometric mean of 1 and 2
  EXPECT_NEAR(r.cage.target[0].x, 2, 1e-12);
  EXPECT_NEAR(r.cage.target[2].y, 250 + 4, 1e-12);
  // The pin keeps the identity whatever its key says.
  EXPECT_EQ(r.handles[1].translate, Vec2(0, 0));
  EXPECT_EQ(r.handles[1].scale, 1.0);
  EXPECT_EQ(r.handles[1].rotate_deg, 0.0);
  // Before the first key and after the last: held.
  EXPECT_EQ(pose_at(a, -1.0).handles[0].translate, Vec2(0, 0));
  EXPECT_EQ(pose_at(a, 10.0).handles[0].translate, Vec2(-10, 40));
}

TEST(Animation, ConstantHoldsUntilTheNextKey) {
  const Animation a = three_keys(Interpolation::kConstant);
  EXPECT_EQ(pose_at(a, 0.999).handles[0].translate, Vec2(0, 0));
  EXPECT_EQ(pose_at(a, 1.0).handles[0].translate, Vec2(20, -10));
  EXPECT_EQ(pose_at(a, 2.5).handles[0].rotate_deg, 30.0);
}

TEST(Animation, SmoothPassesThroughEveryKeyAndIsC1) {
  const Animation a = three_keys(Interpolation::kSmooth);
  for (const Keyframe& k : a.keys) {
    const Rig r = pose_at(a, k.time);
    EXPECT_NEAR(r.handles[0].translate.x, k.handles[0].translate.x, 1e-12) << k.time;
    EXPECT_NEAR(r.handles[0].translate.y, k.handles[0].translate.y, 1e-12) << k.time;
    EXPECT_NEAR(r.handles[0].rotate_deg, k.handles[0].rotate_deg, 1e-12) << k.time;
    EXPECT_NEAR(r.handles[0].scale, k.handles[0].scale, 1e-12) << k.time;
  }
  // C1 at the inner key: the one-sided derivatives (finite differences) agree, and they are the
  // Catmull–Rom tangent (p2 − p0) / (t2 − t0) = (−10 − 0) / 3.
  const double h = 1e-6;
  auto x = [&](double t) { return pose_at(a, t).handles[0].translate.x; };
  const double left = (x(1.0) - x(1.0 - h)) / h, right = (x(1.0 + h) - x(1.0)) / h;
  EXPECT_NEAR(left, right, 1e-4);
  EXPECT_NEAR(right, -10.0 / 3.0, 1e-4);
  // Continuous everywhere inside: no jump between close times.
  for (double t = 0.0; t < 3.0; t += 0.01) EXPECT_LT(std::fabs(x(t + 1e-7) - x(t)), 1e-4) << t;
}

TEST(Animation, FramesCoverTheLength) {
  Animation a = three_keys(Interpolation::kSmooth);
  a.fps = 24;
  EXPECT_DOUBLE_EQ(a.length(), 3.0);
  EXPECT_EQ(frame_count(a), 73);  // 0 … 72, the last at t = 3
  a.duration = 2.0;
  EXPECT_EQ(frame_count(a), 49);
  EXPECT_DOUBLE_EQ(frame_time(a, 48), 2.0);
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

TEST(AnimationKeys, PutReplacesWithinHalfAFrameElseInsertsInOrder) {
  Animation a = three_keys(Interpolation::kLinear);
  a.fps = 10;  // half a frame: 0.05 s
  Keyframe k = a.keys[1];
  k.time = 2.0;
  k.handles[0].translate = {1, 2};
  Result<int> at = put_key(a, k);
  ASSERT_TRUE(at);
  EXPECT_EQ(*at, 2);
  ASSERT_EQ(a.keys.size(), 4u);
  EXPECT_EQ(a.keys[2].handles[0].translate, Vec2(1, 2));
  k.time = 2.04;  // replaces the key at 2.0
  k.handles[0].translate = {3, 4};
  at = put_key(a, k);
  ASSERT_TRUE(at);
  EXPECT_EQ(*at, 2);
  ASSERT_EQ(a.keys.size(), 4u);
  EXPECT_EQ(a.keys[2].time, 2.04);
  EXPECT_EQ(a.keys[2].handles[0].translate, Vec2(3, 4));
  for (std::size_t i = 1; i < a.keys.size(); ++i) EXPECT_LT(a.keys[i - 1].time, a.keys[i].time);
  // Refused, nothing changes: a wrong count, a bad scale, a bad time.
  const Animation before = a;
  Keyframe bad = k;
  bad.handles.pop_back();
  EXPECT_NE(put_key(a, bad).error().message.find("1 handles, the rig has 2"), std::string::npos);
  bad = k;
  bad.handles[1].scale = 0;
  EXPECT_NE(put_key(a, bad).error().message.find("handles[1].scale"), std::string::npos);
  bad = k;
  bad.time = std::nan("");
  EXPECT_FALSE(put_key(a, bad));
  EXPECT_EQ(a.keys, before.keys);
}

TEST(AnimationKeys, MoveKeepsOrderAndRefusesACollision) {
  Animation a = three_keys(Interpolation::kLinear);  // keys at 0, 1, 3
  Result<int> at = move_key(a, 0, 2.0);              // passes the key at 1
  ASSERT_TRUE(at);
  EXPECT_EQ(*at, 1);
  EXPECT_EQ(a.keys[0].time, 1.0);
  EXPECT_EQ(a.keys[1].time, 2.0);
  EXPECT_EQ(a.keys[1].handles[0].translate, Vec2(0, 0));  // it carried its pose
  const Animation before = a;
  Result<int> clash = move_key(a, 0, 3.0 + 0.01);
  ASSERT_FALSE(clash);
  EXPECT_NE(clash.error().message.find("key 2 is already at"), std::string::npos);
  EXPECT_FALSE(move_key(a, 7, 1.0));
  EXPECT_EQ(a.keys, before.keys);
  ASSERT_TRUE(remove_key(a, 1));
  EXPECT_EQ(a.keys.size(), 2u);
  EXPECT_FALSE(remove_key(a, 2));
}

TEST(AnimationKeys, KeyOfAPosedRigPosesItBack) {
  const Animation a = three_keys(Interpolation::kSmooth);
  for (double t : {0.0, 0.4, 1.0, 2.2, 3.0}) {
    const Rig posed = pose_at(a, t);
    const Keyframe k = key_of_rig(posed, t);
    const Keyframe direct = pose_key_at(a, t);
    EXPECT_EQ(k.handles, direct.handles) << t;
    for (std::size_t v = 0; v < k.cage.size(); ++v) {
      EXPECT_NEAR(k.cage[v].x, direct.cage[v].x, 1e-12);
      EXPECT_NEAR(k.cage[v].y, direct.cage[v].y, 1e-12);
    }
  }
  // At a key's time the key comes back exactly (the pin: the identity).
  Keyframe k1 = key_of_rig(pose_at(a, 1.0), 1.0);
  EXPECT_EQ(k1.handles[0], a.keys[1].handles[0]);
  EXPECT_EQ(k1.handles[1], HandlePose{});
  EXPECT_EQ(key_near(a, 1.01, 0.02), 1);
  EXPECT_EQ(key_near(a, 1.5, 0.02), -1);
}

}  // namespace
}  // namespace dcshape
