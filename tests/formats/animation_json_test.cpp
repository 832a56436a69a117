// Animation files: a round trip that keeps unknown fields, a rig by file or inline, and
// messages that name the field.
#include "dcshape/formats/animation_json.h"

#include <gtest/gtest.h>

namespace dcshape {
namespace {

const char* kAnim = R"({"version": 1, "document": "poivron.xml", "author": "me",
  "rig": {"version": 1, "handles": [{"rest": [150, 150]}, {"rest": [360, 150]}]},
  "fps": 30, "duration": 2,
  "keys": [{"time": 0, "handles": [{}, {}], "mood": "calm"},
           {"time": 1.5, "interpolation": "linear",
            "handles": [{"translate": [10, 0], "rotate": 5, "scale": 1.2, "note": "x"}, {}]}]})";

TEST(AnimationJson, RoundTripKeepsUnknownFields) {
  Result<Animation> a = parse_animation(kAnim, "a.json", ".");
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->document, "poivron.xml");
  EXPECT_EQ(a->rig.handles.size(), 2u);
  EXPECT_EQ(a->fps, 30);
  EXPECT_EQ(a->duration, 2);
  ASSERT_EQ(a->keys.size(), 2u);
  EXPECT_EQ(a->keys[0].interpolation, Interpolation::kSmooth);  // the default
  EXPECT_EQ(a->keys[1].interpolation, Interpolation::kLinear);
  EXPECT_EQ(a->keys[1].handles[0].translate, Vec2(10, 0));
  EXPECT_EQ(a->keys[0].handles[1].scale, 1.0);
  Result<Animation> b = parse_animation(write_animation(*a), "b.json", ".");
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->keys, a->keys);
  EXPECT_EQ(b->extra["author"], "me");
  EXPECT_EQ(b->extra["keys"][0]["mood"], "calm");
  EXPECT_EQ(b->extra["keys"][1]["handles"][0]["note"], "x");
  EXPECT_EQ(b->rig.handles[1].rest, Vec2(360, 150));
  // A key's unknown fields go with it when the keys are reordered (the editor's move).
  ASSERT_TRUE(move_key(*b, 0, 1.8));
  Result<Animation> c = parse_animation(write_animation(*b), "c.json", ".");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->extra["keys"][1]["mood"], "calm");
  EXPECT_FALSE(c->extra["keys"][0].contains("mood"));
  EXPECT_EQ(c->extra["keys"][0]["handles"][0]["note"], "x");
}

TEST(AnimationJson, RigFromAFileBesideIt) {
  const std::string anim = R"({"version": 1, "document": "poivron.xml", "rig": "rigs/poivron_points.json",
    "keys": [{"time": 0, "handles": [{}, {}, {}, {}, {}, {}, {}, {}]}]})";
  Result<Animation> a = parse_animation(anim, "a.json", std::string(DCSHAPE_DATA_DIR) + "/examples");
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->rig.handles.size(), 8u);
  EXPECT_NE(write_animation(*a).find("\"rig\": \"rigs/poivron_points.json\""), std::string::npos);
  Result<Animation> missing = parse_animation(anim, "a.json", "/nonexistent");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("a.json: rig: cannot open '/nonexistent/rigs/poivron_points.json'"), std::string::npos)
      << missing.error().message;
}

TEST(AnimationJson, BadFilesAreRefusedNamingTheField) {
  auto err = [](const std::string& keys, const std::string& more = "") {
    const std::string text = R"({"version": 1, "document": "d.xml", "rig": {"version": 1, "handles": [{"rest": [0, 0]}]})" +
                             more + R"(, "keys": )" + keys + "}";
    Result<Animation> a = parse_animation(text, "a.json", ".");
    return a.ok() ? std::string("ok") : a.error().message;
  };
  EXPECT_EQ(err(R"([{"time": 0, "handles": [{}]}])"), "ok");
  EXPECT_EQ(err("[]"), "a.json: keys: expected a list of at least one key");
  EXPECT_EQ(err(R"([{"time": 1, "handles": [{}]}, {"time": 1, "handles": [{}]}])"),
            "a.json: keys[1].time: must be later than the key before (1.000000 s)");
  EXPECT_EQ(err(R"([{"time": 0, "handles": [{}, {}]}])"),
            "a.json: keys[0].handles: expected 1 handle poses (the rig's point handles), found 2");
  EXPECT_EQ(err(R"([{"time": 0, "handles": [{"scale": 0}]}])"),
            "a.json: keys[0].handles[0].scale: must be > 0 (it is interpolated geometrically)");
  EXPECT_EQ(err(R"([{"time": 0, "interpolation": "cubic", "handles": [{}]}])"),
            "a.json: keys[0].interpolation: expected \"constant\", \"linear\" or \"smooth\", found \"cubic\"");
  EXPECT_EQ(err(R"([{"handles": [{}]}])"), "a.json: keys[0].time: missing");
  EXPECT_EQ(err(R"([{"time": 0, "handles": [{}]}])", R"(, "fps": 0)"), "a.json: fps: must be in (0, 1000]");
  EXPECT_EQ(err(R"([{"time": 0, "handles": [{"scale": 1e-7}]}])"), "a.json: keys[0].handles[0].scale: must be in [10^-6, 10^6]");
  EXPECT_EQ(err(R"([{"time": 0, "handles": [{}]}])", R"(, "fps": 1000, "duration": 100000)"),
            "a.json: duration: the animation would have more than 10000000 frames at 1000.000000 fps");
  EXPECT_EQ(err(R"([{"time": 0, "handles": [{"translate": [1, "a"]}]}])"),
            "a.json: keys[0].handles[0].translate: expected [x, y] numbers");
  Result<Animation> v = parse_animation(R"({"version": 2})", "a.json", ".");
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message, "a.json: version: expected 1, found 2");
}

}  // namespace
}  // namespace dcshape
