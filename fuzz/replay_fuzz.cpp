// libFuzzer target: the editor's replay file reader (parse_replay). Whatever the bytes, reading
// returns a replay or an error that names the file; a replay that was read has its events in
// frame order with valid fields, and is written and read back unchanged.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "dcshape/edit/replay.h"
#include "fuzz_check.h"

using namespace dcshape;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<Replay> r = parse_replay(text, "fuzz.json");
  if (!r) {
    fuzz::check_message(r.error(), "fuzz.json");
    return 0;
  }
  DCSHAPE_FUZZ_CHECK(r->width >= 64 && r->height >= 64 && r->width <= 8192 && r->height <= 8192, "window size");
  int last = 0;
  for (const ReplayEvent& e : r->events) {
    DCSHAPE_FUZZ_CHECK(e.frame >= last, "events out of frame order");
    last = e.frame;
    DCSHAPE_FUZZ_CHECK(e.button >= 0 && e.button < 3, "button");
    DCSHAPE_FUZZ_CHECK(!e.has_pos || is_finite(e.pos), "non-finite position");
    DCSHAPE_FUZZ_CHECK(std::isfinite(e.delta), "non-finite delta");
    DCSHAPE_FUZZ_CHECK(e.type != ReplayEvent::Type::kKey || !e.key.empty(), "key event without a key");
    DCSHAPE_FUZZ_CHECK(e.type != ReplayEvent::Type::kMouseMove || e.has_pos, "mouse_move without a position");
  }
  const std::string written = write_replay(*r);
  const Result<Replay> again = parse_replay(written, "written.json");
  DCSHAPE_FUZZ_CHECK(again.ok(), again.ok() ? std::string() : again.error().message + "\n" + written);
  DCSHAPE_FUZZ_CHECK(again->events.size() == r->events.size(), "event count changed");
  DCSHAPE_FUZZ_CHECK(write_replay(*again) == written, "writing the replay again changed the text");
  return 0;
}
