// Shared helpers of the edit tests: documents built in code, the bundled files.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dcshape/formats/document_io.h"
#include "dcshape/model/document.h"

namespace dcshape::testing {

inline Document load_example(const std::string& name) {
  Result<LoadedDocument> r = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/" + name);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? r->document : Document{};
}

/// Angle in radians from direction a to direction b, (−π, π].
inline double angle_between(Vec2 a, Vec2 b) { return std::atan2(cross(a, b), dot(a, b)); }

/// 0 when the two handles at a point are exactly opposite (G1), radians.
inline double opposition(Vec2 a, Vec2 b) { return std::atan2(std::abs(cross(a, b)), -dot(a, b)); }

/// A small scene with every kind of meeting: path 0 is an open 3-segment path with a smooth
/// joint (k = 1) and a corner joint (k = 2); path 1 starts where path 0 ends, smoothly; path 2
/// starts there too at a corner (a 3-end junction); path 3 is a lone straight line.
inline Document edit_scene() {
  Document doc;
  doc.width = 400;
  doc.height = 300;
  Path p0;
  p0.points = {{20, 100},  {40, 60},  {80, 60},  {100, 100},  // segment 0
               {120, 140}, {160, 140}, {180, 100},            // smooth joint at 100,100
               {200, 90},  {220, 60},  {250, 50}};            // corner at 180,100; ends at 250,50
  Path p1;
  p1.points = {{250, 50}, {280, 40}, {300, 60}, {320, 90}};  // smooth continuation of p0's end
  Path p2;
  p2.points = {{250, 50}, {250, 20}, {270, 10}, {300, 10}};  // corner at the same junction
  Path p3;
  p3.points = {{20, 250}, {120, 250}, {220, 250}, {320, 250}};
  for (Path* p : {&p0, &p1, &p2, &p3}) {
    p->left = {{0.0, Rgb{255, 0, 0}}};
    p->right = {{0.0, Rgb{0, 0, 255}}};
    doc.paths.push_back(*p);
  }
  return doc;
}

}  // namespace dcshape::testing
