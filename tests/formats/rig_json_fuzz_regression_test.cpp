// Rig JSON inputs found with the fuzz target fuzz/rig_fuzz.cpp, reduced to what triggered each
// failure. Each test failed (crashed) before its fix.
#include <gtest/gtest.h>

#include <string>

#include "dcshape/formats/rig_json.h"

namespace dcshape {
namespace {

std::string nested_arrays(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// nlohmann::json prints and copies recursively: a bad "version" nested 10^5 deep overflowed the
// stack while its error message was being written, and an unknown field as deep did so in
// write_rig. Such files are refused up front.
TEST(RigFuzzRegression, DeeplyNestedFileIsRefusedNotACrash) {
  for (const std::string& text : {"{\"version\": " + nested_arrays(200'000) + "}",
                                  "{\"version\": 1, \"notes\": " + nested_arrays(200'000) + "}",
                                  "{\"version\": 1, \"handles\": " + nested_arrays(100) + "}"}) {
    const Result<Rig> r = parse_rig(text, "deep.json");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("deep.json: arrays and objects nested deeper than 64 levels"),
              std::string::npos)
        << r.error().message;
  }
}

// Up to the limit, unknown fields nest as they like and survive a round trip; brackets inside
// strings do not count.
TEST(RigFuzzRegression, NestingUpToTheLimitIsKept) {
  const std::string text = "{\"version\": 1, \"notes\": " + nested_arrays(63) + ", \"label\": \"[[[[" +
                           std::string(100, '[') + "\\\"\"}";
  const Result<Rig> r = parse_rig(text, "ok.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Result<Rig> again = parse_rig(write_rig(*r), "again.json");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->extra["notes"], r->extra["notes"]);
  EXPECT_EQ(again->extra["label"], r->extra["label"]);
}

}  // namespace
}  // namespace dcshape
