// Replay files: the recorder turns input states into the events a user made, and
// write_replay / parse_replay round-trip them.
#include "dcshape/edit/replay.h"

#include <gtest/gtest.h>

namespace dcshape {
namespace {

TEST(ReplayRecorder, RecordsWhatChangedFrameByFrame) {
  ReplayRecorder rec(1000, 700);
  InputFrame in;
  in.mouse = {100, 200};
  rec.frame(in);  // frame 0: the mouse appears
  rec.frame(in);  // frame 1: nothing
  in.down[0] = true;
  rec.frame(in);  // frame 2: press
  in.mouse = {110, 205};
  rec.frame(in);  // frame 3: drag
  in.down[0] = false;
  in.alt = true;
  in.wheel = -2;
  rec.frame(in);  // frame 4: release, Alt + wheel
  in.wheel = 0;
  in.alt = false;
  in.ctrl = true;
  in.keys = {"Z"};
  rec.frame(in);  // frame 5: Ctrl+Z
  const Replay& r = rec.replay();
  ASSERT_EQ(r.events.size(), 6u);
  using T = ReplayEvent::Type;
  EXPECT_EQ(r.events[0].type, T::kMouseMove);
  EXPECT_EQ(r.events[0].frame, 0);
  EXPECT_EQ(r.events[1].type, T::kMouseDown);
  EXPECT_EQ(r.events[1].frame, 2);
  EXPECT_EQ(r.events[2].type, T::kMouseMove);
  EXPECT_EQ(r.events[2].pos, (Vec2{110, 205}));
  EXPECT_EQ(r.events[3].type, T::kMouseUp);
  EXPECT_EQ(r.events[4].type, T::kScroll);
  EXPECT_EQ(r.events[4].delta, -2);
  EXPECT_TRUE(r.events[4].alt);
  EXPECT_EQ(r.events[5].type, T::kKey);
  EXPECT_EQ(r.events[5].key, "Z");
  EXPECT_TRUE(r.events[5].ctrl);
  EXPECT_EQ(rec.frames(), 6);

  // The written file parses back to the same events.
  Result<Replay> back = parse_replay(write_replay(r), "rec.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->width, 1000);
  EXPECT_EQ(back->height, 700);
  ASSERT_EQ(back->events.size(), r.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    const ReplayEvent &a = r.events[i], &b = back->events[i];
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.has_pos, b.has_pos);
    EXPECT_EQ(a.pos, b.pos);
    EXPECT_EQ(a.button, b.button);
    EXPECT_EQ(a.delta, b.delta);
    EXPECT_EQ(a.key, b.key);
    EXPECT_EQ(a.ctrl, b.ctrl);
    EXPECT_EQ(a.alt, b.alt);
    EXPECT_EQ(a.shift, b.shift);
  }
}

TEST(Replay, CanvasPositionsRoundTripAndBadFilesNameThePlace) {
  const std::string text = R"({"version": 1, "window": [800, 600], "events": [
    {"frame": 3, "type": "mouse_move", "canvas": [12.5, 7]},
    {"frame": 4, "type": "mouse_down", "button": "right"},
    {"frame": 5, "type": "key", "key": "S", "mods": ["ctrl", "shift"]}]})";
  Result<Replay> r = parse_replay(text, "a.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  Result<Replay> again = parse_replay(write_replay(*r), "b.json");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(write_replay(*again), write_replay(*r));
  EXPECT_TRUE(again->events[0].canvas);
  EXPECT_EQ(again->events[1].button, 1);
  EXPECT_TRUE(again->events[2].shift);
  Result<Replay> bad = parse_replay(R"({"version": 1, "events": [{"frame": 1, "type": "jump"}]})", "c.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("c.json: events[0].type"), std::string::npos) << bad.error().message;
}

// Typed text and waits for the editor to be idle (issue 33's trace replay types the picture's
// path and the segment budget, then waits for the trace): parsed, written back unchanged, and
// recorded; a wait without "seconds" waits at most kDefaultWaitSeconds; bad ones name the place.
TEST(Replay, TextAndWaitEventsRoundTripAndAreChecked) {
  const std::string text = R"({"version": 1, "events": [
    {"frame": 2, "type": "text", "text": "/tmp/café 1.png"},
    {"frame": 3, "type": "wait"},
    {"frame": 4, "type": "wait", "seconds": 120.5},
    {"frame": 5, "type": "key", "key": "Enter"}]})";
  Result<Replay> r = parse_replay(text, "t.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  using T = ReplayEvent::Type;
  ASSERT_EQ(r->events.size(), 4u);
  EXPECT_EQ(r->events[0].type, T::kText);
  EXPECT_EQ(r->events[0].text, "/tmp/café 1.png");
  EXPECT_EQ(r->events[1].type, T::kWait);
  EXPECT_EQ(r->events[1].seconds, kDefaultWaitSeconds);
  EXPECT_EQ(r->events[2].seconds, 120.5);
  Result<Replay> again = parse_replay(write_replay(*r), "u.json");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(write_replay(*again), write_replay(*r));
  EXPECT_EQ(again->events[0].text, "/tmp/café 1.png");
  EXPECT_EQ(again->events[2].seconds, 120.5);

  ReplayRecorder rec(800, 600);
  InputFrame in;
  in.text = "300";
  rec.frame(in);
  ASSERT_EQ(rec.replay().events.size(), 2u);  // the mouse's first position, then the text
  EXPECT_EQ(rec.replay().events[1].type, T::kText);
  EXPECT_EQ(rec.replay().events[1].text, "300");

  for (const char* bad : {R"({"frame": 1, "type": "text"})", R"({"frame": 1, "type": "text", "text": ""})",
                          R"({"frame": 1, "type": "text", "text": 3})", R"({"frame": 1, "type": "wait", "seconds": -1})",
                          R"({"frame": 1, "type": "wait", "seconds": 601})"}) {
    Result<Replay> b = parse_replay(std::string(R"({"version": 1, "events": [)") + bad + "]}", "b.json");
    ASSERT_FALSE(b.ok()) << bad;
    EXPECT_NE(b.error().message.find("b.json: events[0]."), std::string::npos) << b.error().message;
  }
}

TEST(Replay, DeeplyNestedFileIsRefusedBeforeParsing) {
  // Found by reasoning from the rig reader's fuzzing: nlohmann::json prints and copies
  // recursively, so 10^5 nested arrays in an unknown field would overflow the stack later.
  std::string deep = R"({"version": 1, "events": [], "x": )";
  for (int i = 0; i < 100000; ++i) deep += "[";
  for (int i = 0; i < 100000; ++i) deep += "]";
  deep += "}";
  Result<Replay> r = parse_replay(deep, "deep.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("deep.json: arrays and objects nested deeper than 64"), std::string::npos)
      << r.error().message;
}

TEST(Replay, FuzzRegressions) {
  // A "type" that is an array (fuzz/replay_fuzz.cpp found it: json::value threw out of the reader).
  Result<Replay> r = read_replay(std::string(DCSHAPE_TEST_SOURCE_DIR) + "/edit/fuzz_regressions/replay_type_not_a_string.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(".type: expected mouse_move"), std::string::npos) << r.error().message;
  // Window sides beyond int: refused, not wrapped into range.
  r = parse_replay(R"({"version": 1, "window": [4294967360, 700], "events": []})", "w.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("w.json: window"), std::string::npos) << r.error().message;
  r = parse_replay(R"({"version": 4294967297, "events": []})", "v.json");
  EXPECT_FALSE(r.ok());
}

}  // namespace
}  // namespace dcshape
