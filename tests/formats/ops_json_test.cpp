// The authoring batch reader and apply_ops: negative path indices count from the end, what each
// op made is reported, a failing op leaves the document as it was and is named, bad fields are
// refused naming the op and the field.
#include "dcshape/formats/ops_json.h"

#include <gtest/gtest.h>

namespace dcshape {
namespace {

TEST(OpsJson, AppliesInOrderWithIndicesFromTheEnd) {
  Result<std::vector<AuthoringOp>> ops = parse_ops(R"({"version": 1, "ops": [
    {"op": "add_path", "points": [[0, 0], [10, 0], [20, 0], [30, 0]], "left": "#ff0000", "right": [0, 0, 255]},
    {"op": "add_path", "points": [[0, 9], [10, 9], [20, 9], [30, 9]], "left": "#00ff00", "right": "#000000"},
    {"op": "split", "path": -2, "segment": 0, "t": 0.25},
    {"op": "add_color_stop", "path": -1, "side": "both", "u": 0.5, "color": "#808080"},
    {"op": "merge_joint", "path": 0, "joint": 1}]})",
                                                   "b.json");
  ASSERT_TRUE(ops.ok()) << ops.error().message;
  Document doc;
  doc.width = doc.height = 40;
  doc.junctions = JunctionStructure{};
  Result<nlohmann::json> r = apply_ops(doc, *ops, "b.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(doc.paths.size(), 2u);
  EXPECT_EQ(doc.paths[0].left[0].color, (Rgb{255, 0, 0}));
  EXPECT_EQ(doc.paths[0].segment_count(), 1);  // split, then merged back
  EXPECT_EQ((*r)[2]["path"], 0);                // −2 was path 0
  EXPECT_EQ(doc.paths[1].right.size(), 2u);     // −1 was path 1
  EXPECT_LT((*r)[4]["fit_error_px"].get<double>(), 1e-9);

  Result<std::vector<AuthoringOp>> bad = parse_ops(R"({"version": 1, "ops": [
    {"op": "reverse", "path": 1}, {"op": "delete_path", "path": 7}]})",
                                                   "c.json");
  ASSERT_TRUE(bad.ok());
  const Document before = doc;
  Result<nlohmann::json> failed = apply_ops(doc, *bad, "c.json");
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().message, "c.json: ops[1] (delete_path): delete path: path 7 does not exist (the document has 2)");
  EXPECT_EQ(doc, before);  // the reversal of the first op did not stay
}

TEST(OpsJson, BadFieldsAreRefusedNamingTheOp) {
  auto error = [](const std::string& text) {
    Result<std::vector<AuthoringOp>> r = parse_ops(text, "x.json");
    return r.ok() ? std::string("(accepted)") : r.error().message;
  };
  EXPECT_EQ(error(R"({"version": 2, "ops": []})"), "x.json: version: expected 1, found 2");
  EXPECT_EQ(error(R"({"version": 1})"), "x.json: ops: expected a list of ops");
  EXPECT_EQ(error(R"({"version": 1, "ops": [{"op": "split", "path": 0}]})"), "x.json: ops[0] (split).segment: missing");
  EXPECT_NE(error(R"({"version": 1, "ops": [{"op": "split", "path": 0.5, "segment": 0}]})").find("ops[0] (split).path: expected a whole number"),
            std::string::npos);
  EXPECT_NE(error(R"({"version": 1, "ops": [{"op": "set_color_stop", "path": 0, "side": "both", "index": 0, "color": "#000000"}]})")
                .find("ops[0] (set_color_stop).side: expected \"left\" or \"right\""),
            std::string::npos);
  EXPECT_NE(error(R"({"version": 1, "ops": [{"op": "join", "a": {"path": 0, "end": "middle"}, "b": {"path": 1, "end": "start"}}]})")
                .find("ops[0] (join).a.end: expected \"start\" or \"end\""),
            std::string::npos);
  EXPECT_NE(error(R"({"version": 1, "ops": [{"op": "add_path", "points": [[0, 0], [1e9, 0], [2, 0], [3, 0]], "left": "#000000", "right": "#000000"}]})")
                .find("points[1]: outside"),
            std::string::npos);
  EXPECT_NE(error(R"({"version": 1, "ops": [{"op": "add_blur_stop", "path": 0, "u": 0, "sigma": "big"}]})").find("sigma"),
            std::string::npos);
  EXPECT_NE(error(R"({"version": 1, "ops": [{"op": "add_path", "points": [], "left": "#12345", "right": "#000000"}]})")
                .find("left: expected \"#rrggbb\""),
            std::string::npos);
}

}  // namespace
}  // namespace dcshape
