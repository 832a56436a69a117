// libFuzzer target: the rig file reader (parse_rig). Whatever the bytes, reading returns a rig
// or an error that names the file; a rig that was read is used as bind and deform use it
// (handle order, rest positions, transforms) and written and read back unchanged, unknown
// fields included.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dcshape/formats/rig_json.h"
#include "fuzz_check.h"

namespace {

using namespace dcshape;

void check_same_rig(const Rig& a, const Rig& b) {
  DCSHAPE_FUZZ_CHECK(a.handles.size() == b.handles.size(), "handle count changed");
  for (std::size_t i = 0; i < a.handles.size(); ++i) {
    const PointHandle& p = a.handles[i];
    const PointHandle& q = b.handles[i];
    DCSHAPE_FUZZ_CHECK(p.rest == q.rest && p.translate == q.translate &&
                           p.rotate_deg == q.rotate_deg && p.scale == q.scale && p.pin == q.pin,
                       "handle " + std::to_string(i) + " changed");
  }
  DCSHAPE_FUZZ_CHECK(a.cage.rest == b.cage.rest, "cage rest changed");
  DCSHAPE_FUZZ_CHECK(a.cage.target == b.cage.target, "cage target changed");
  DCSHAPE_FUZZ_CHECK(a.region == b.region, "region changed");
  // Unknown top-level fields survive (the known ones are rewritten from the rig).
  for (auto it = a.extra.begin(); it != a.extra.end(); ++it) {
    if (it.key() == "version" || it.key() == "handles" || it.key() == "cage" || it.key() == "region") continue;
    DCSHAPE_FUZZ_CHECK(b.extra.contains(it.key()) && b.extra.at(it.key()) == it.value(),
                       "unknown field '" + it.key() + "' lost");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<Rig> rig = parse_rig(text, "fuzz.json");
  if (!rig) {
    fuzz::check_message(rig.error(), "fuzz.json");
    return 0;
  }
  const int n = rig->handle_count();
  DCSHAPE_FUZZ_CHECK(n == int(rig->cage.rest.size() + rig->handles.size()), "handle count");
  for (int i = 0; i < n; ++i) (void)rig->handle_rest(i);
  for (const PointHandle& h : rig->handles) (void)h.apply(h.rest + Vec2{1.0, -1.0});
  DCSHAPE_FUZZ_CHECK(rig->cage.target.empty() || rig->cage.target.size() == rig->cage.rest.size(),
                     "cage target and rest differ in length");

  const std::string written = write_rig(*rig);
  const Result<Rig> again = parse_rig(written, "written.json");
  DCSHAPE_FUZZ_CHECK(again.ok(),
                     again.ok() ? std::string() : again.error().message + "\n" + written);
  check_same_rig(*rig, *again);
  DCSHAPE_FUZZ_CHECK(write_rig(*again) == written, "writing the rig again changed the text");
  return 0;
}
