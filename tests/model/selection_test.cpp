// Selections: the "0,3-7" notation read and written, select connected, invert; region_mask.
#include "dcshape/model/selection.h"

#include <gtest/gtest.h>

#include "dcshape/model/rig.h"

namespace dcshape {
namespace {

// Three paths: 0 and 1 meet end to start, 2 stands alone.
Document three_paths() {
  Document d;
  d.width = d.height = 100;
  Path a, b, c;
  a.points = {{0, 0}, {10, 0}, {20, 0}, {30, 0}};
  b.points = {{30, 0}, {40, 10}, {50, 10}, {60, 0}};
  c.points = {{0, 50}, {10, 50}, {20, 50}, {30, 50}};
  d.paths = {a, b, c};
  return d;
}

TEST(Selection, ParsesIndicesAndRanges) {
  Result<Selection> s = parse_selection("0, 3-7,12,5", 20, "--region");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(*s, (Selection{0, 3, 4, 5, 6, 7, 12}));
  EXPECT_EQ(format_selection(*s), "0,3-7,12");
  EXPECT_EQ(format_selection({1, 2, 4, 5, 6}), "1,2,4-6");
  EXPECT_EQ(format_selection({}), "");
  Result<Selection> back = parse_selection(format_selection(*s), 20, "x");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, *s);
  Result<Selection> unbounded = parse_selection("100000", 0, "x");
  ASSERT_TRUE(unbounded.ok());
  EXPECT_EQ(*unbounded, Selection{100000});
}

TEST(Selection, BadTextIsRefusedNamingTheEntry) {
  auto err = [](const std::string& text) {
    Result<Selection> s = parse_selection(text, 8, "--region");
    return s.ok() ? std::string("ok") : s.error().message;
  };
  EXPECT_EQ(err("9"), "--region: '9' is not a path: the document has 8 paths, numbered from 0");
  EXPECT_EQ(err("2-9"), "--region: '2-9' is not a path: the document has 8 paths, numbered from 0");
  EXPECT_EQ(err("5-2"), "--region: the range '5-2' runs backwards");
  EXPECT_EQ(err("-1"), "--region: '-1' is not a path index or a range A-B (indices are whole numbers from 0)");
  EXPECT_EQ(err("a"), "--region: 'a' is not a path index or a range A-B (indices are whole numbers from 0)");
  EXPECT_EQ(err("1,,2"), "--region: an empty entry in '1,,2' (expected indices such as 0,3-7)");
  EXPECT_EQ(err("1,"), "--region: an empty entry in '1,' (expected indices such as 0,3-7)");
  EXPECT_EQ(err(" "), "--region: no paths given (expected indices such as 0,3-7)");
}

TEST(Selection, ConnectedFollowsJunctions) {
  const Document d = three_paths();
  EXPECT_EQ(connected_paths(d, {0}), (Selection{0, 1}));
  EXPECT_EQ(connected_paths(d, {1}), (Selection{0, 1}));
  EXPECT_EQ(connected_paths(d, {2}), (Selection{2}));
  EXPECT_EQ(connected_paths(d, {}), Selection{});
  EXPECT_EQ(invert_selection({0, 2}, 4), (Selection{1, 3}));
  EXPECT_EQ(invert_selection({}, 2), (Selection{0, 1}));
}

TEST(Selection, RegionMaskAndCheck) {
  EXPECT_EQ(region_mask({}, 3), (std::vector<unsigned char>{1, 1, 1}));
  EXPECT_EQ(region_mask({2, 7}, 3), (std::vector<unsigned char>{0, 0, 1}));
  Document d = three_paths();
  d.paths.push_back(Path{});  // no segments
  EXPECT_TRUE(check_region({0, 2}, d, "rig.json").ok());
  EXPECT_EQ(check_region({0, 4}, d, "rig.json").error().message,
            "rig.json: region[1]: path 4 does not exist (the document has 4 paths, numbered from 0)");
  EXPECT_EQ(check_region({3}, d, "rig.json").error().message,
            "rig.json: region[0]: path 3 has no segments: there is nothing to deform");
}

}  // namespace
}  // namespace dcshape
