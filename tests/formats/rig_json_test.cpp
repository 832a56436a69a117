// Rig JSON: round trip with unknown fields kept, messages that name the JSON path.
#include <gtest/gtest.h>

#include "dcshape/formats/rig_json.h"

namespace dcshape {
namespace {

TEST(RigJson, RoundTripKeepsUnknownFields) {
  const std::string text = R"({"version": 1, "author": "me",
    "handles": [{"rest": [10, 20], "translate": [1, 2], "rotate": 30, "scale": 2, "colour": "red"}],
    "cage": {"rest": [[0, 0], [100, 0], [50, 80]], "target": [[0, 0], [110, 0], [50, 90]], "locked": true}})";
  Result<Rig> r = parse_rig(text, "rig.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->handles.size(), 1u);
  EXPECT_EQ(r->handles[0].rest, Vec2(10, 20));
  EXPECT_EQ(r->handles[0].rotate_deg, 30);
  EXPECT_EQ(r->cage.rest.size(), 3u);
  EXPECT_EQ(r->handle_count(), 4);
  EXPECT_EQ(r->handle_rest(3), Vec2(10, 20));
  Result<Rig> again = parse_rig(write_rig(*r), "again.json");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->extra["author"], "me");
  EXPECT_EQ(again->extra["handles"][0]["colour"], "red");
  EXPECT_EQ(again->extra["cage"]["locked"], true);
  EXPECT_EQ(again->cage.target[1], Vec2(110, 0));
  EXPECT_EQ(again->handles[0].translate, Vec2(1, 2));
  EXPECT_EQ(again->handles[0].scale, 2);
}

TEST(RigJson, EmptyListsAndAbsentListsAreFine) {
  Result<Rig> r = parse_rig(R"({"version": 1})", "r.json");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->handle_count(), 0);
  r = parse_rig(R"({"version": 1, "handles": [], "cage": {"rest": []}})", "r.json");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->handle_count(), 0);
}

// The message parse_rig gives for `text` (as rig.json), or "ok".
std::string rig_error(const std::string& text) {
  Result<Rig> r = parse_rig(text, "rig.json");
  return r.ok() ? std::string("ok") : r.error().message;
}

TEST(RigJson, ErrorsNameTheFileAndTheJsonPath) {
  const auto err = rig_error;
  EXPECT_EQ(err(R"({"version": 1, "handles": [{"rest": [0, 0]}, {"rest": [1, 1]}, {"rest": [1]}]})"),
            "rig.json: handles[2].rest: expected [x, y] numbers");
  EXPECT_NE(err(R"({"version": 2})").find("version"), std::string::npos);
  EXPECT_NE(err(R"({"handles": []})").find("version"), std::string::npos);
  EXPECT_NE(err("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(err(R"({"version": 1, "handles": [{"rest": [1e999, 0]}]})"), "ok");
  EXPECT_NE(err(R"({"version": 1, "handles": [{"rest": [0, 0], "scale": "x"}]})").find("handles[0].scale"),
            std::string::npos);
  EXPECT_NE(err(R"({"version": 1, "cage": {"rest": [[0, 0], [1, 0], [0, 1]], "target": [[0, 0]]}})").find("cage.target"),
            std::string::npos);
  EXPECT_NE(err(R"({"version": 1, "cage": {"rest": [[0, 0], [1, "a"]]}})").find("cage.rest[1]"), std::string::npos);
  Result<Rig> missing = read_rig("/nonexistent/rig.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/rig.json"), std::string::npos);
}

TEST(RigJson, RegionAndPinsRoundTrip) {
  Result<Rig> r = parse_rig(R"({"version": 1, "region": [7, 3, 3, 0],
    "handles": [{"rest": [10, 20], "pin": true, "note": "hold"}, {"rest": [5, 5], "translate": [1, 0]}]})",
                            "rig.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->region, (std::vector<int>{0, 3, 7}));  // sorted, no repeats
  EXPECT_TRUE(r->handles[0].pin);
  EXPECT_FALSE(r->handles[1].pin);
  Result<Rig> again = parse_rig(write_rig(*r), "again.json");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->region, r->region);
  EXPECT_TRUE(again->handles[0].pin);
  EXPECT_FALSE(again->handles[1].pin);
  EXPECT_EQ(again->extra["handles"][0]["note"], "hold");
  EXPECT_FALSE(again->extra["handles"][1].contains("pin"));  // written only where true
  // A rig without a region writes none, and a pin turned off loses the key.
  again->region.clear();
  again->handles[0].pin = false;
  const std::string text = write_rig(*again);
  EXPECT_EQ(text.find("region"), std::string::npos);
  EXPECT_EQ(text.find("pin"), std::string::npos);
}

TEST(RigJson, PinsCannotMoveAndRegionsAreIndices) {
  const auto err = rig_error;
  EXPECT_EQ(err(R"({"version": 1, "handles": [{"rest": [0, 0], "pin": true, "translate": [3, 0]}]})"),
            "rig.json: handles[0]: a pin cannot move (translate [0, 0], rotate 0 and scale 1, or \"pin\": false)");
  EXPECT_EQ(err(R"({"version": 1, "handles": [{"rest": [0, 0], "pin": "yes"}]})"),
            "rig.json: handles[0].pin: expected true or false");
  EXPECT_EQ(err(R"({"version": 1, "region": [0, -2]})"),
            "rig.json: region[1]: expected a path index (an integer from 0), found -2");
  EXPECT_EQ(err(R"({"version": 1, "region": [0, 1.5]})"),
            "rig.json: region[1]: expected a path index (an integer from 0), found 1.5");
  EXPECT_EQ(err(R"({"version": 1, "region": "0-3"})"), "rig.json: region: expected a list of path indices");
}

}  // namespace
}  // namespace dcshape
