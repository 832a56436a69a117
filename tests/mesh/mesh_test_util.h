// A small binding mesh shared by the mesh tests: one S-shaped segment on a 200 × 120 canvas,
// two point handles, 41 samples per segment (t = k/40). Its domain is the vertices' bounding
// rectangle.
#pragma once

#include <gtest/gtest.h>

#include "dcshape/mesh/bind_mesh.h"

namespace dcshape::testing {

inline MeshResult small_test_mesh() {
  Document d;
  d.width = 200;
  d.height = 120;
  Path p;
  p.points = {{20, 60}, {60, 10}, {140, 110}, {180, 60}};
  d.paths = {p};
  Rig rig;
  rig.handles = {PointHandle{{50, 50}, {}, 0, 1}, PointHandle{{150, 70}, {}, 0, 1}};
  MeshOptions o;
  o.samples_per_segment = 40;
  Result<MeshResult> m = build_bind_mesh(d, rig, o);
  EXPECT_TRUE(m.ok()) << m.error().message;
  return m.ok() ? *m : MeshResult{};
}

}  // namespace dcshape::testing
