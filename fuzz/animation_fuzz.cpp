// libFuzzer target: the animation file reader (parse_animation). Whatever the bytes, reading
// returns an animation or an error that names the file; an animation that was read gives a pose
// at any time (finite for finite keys), and is written and read back unchanged. Rig files named
// by the input are looked for in a folder that does not exist (only inline rigs are read).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "dcshape/formats/animation_json.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dcshape;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<Animation> anim = parse_animation(text, "fuzz.json", "/nonexistent-dcshape-fuzz");
  if (!anim) {
    fuzz::check_message(anim.error(), "fuzz.json");
    return 0;
  }
  DCSHAPE_FUZZ_CHECK(!anim->keys.empty(), "an animation without keys was read");
  for (double t : {-1.0, 0.0, 0.37, anim->keys.back().time, anim->keys.back().time + 1.0}) {
    const Rig r = pose_at(*anim, t);
    DCSHAPE_FUZZ_CHECK(r.handles.size() == anim->rig.handles.size(), "pose changed the handle count");
    for (const PointHandle& h : r.handles)
      DCSHAPE_FUZZ_CHECK(std::isfinite(h.scale) && h.scale > 0, "a pose's scale is not a positive number");
  }
  (void)frame_count(*anim);
  const std::string written = write_animation(*anim);
  const Result<Animation> again = parse_animation(written, "written.json", "/nonexistent-dcshape-fuzz");
  DCSHAPE_FUZZ_CHECK(again.ok(), again.ok() ? std::string() : again.error().message + "\n" + written);
  DCSHAPE_FUZZ_CHECK(again->keys == anim->keys, "keys changed on a round trip");
  DCSHAPE_FUZZ_CHECK(write_animation(*again) == written, "writing the animation again changed the text");
  return 0;
}
