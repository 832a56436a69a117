// SceneXML (small-usvg, Tian & Günther 2025): <scene image_width image_height> holding a
// <curve_set> of the same <curve> elements as CurveSetXML but with x = column, y = row, true
// RGB order, and left = the viewer's right on a y-down screen (so left/right are swapped on
// read). A colour set may carry boundary="Neumann" (no value on that side).
// <poisson_curve_set> and <mesh_set> are not supported: they are skipped and reported.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dcshape/formats/curveset_xml.h"

namespace dcshape {

struct SceneReadReport {
  std::vector<std::string> skipped;  ///< one line per skipped element kind, e.g. "3 Poisson curves"
};

struct SceneDocument {
  Document document;
  SceneReadReport report;
};

Result<SceneDocument> parse_scene_xml(std::string_view text, const std::string& name,
                                      const ReadLimits& limits = {});

}  // namespace dcshape
