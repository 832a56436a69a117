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
  /// One sentence per skipped element, in file order, e.g. "skipped 12 Poisson curves (not
  /// supported)", "skipped 1 gradient mesh (not supported)". Empty sets are not mentioned.
  std::vector<std::string> skipped;
};

struct SceneDocument {
  Document document;
  SceneReadReport report;
};

/// Parses SceneXML text into the document model (display coordinates, true RGB, viewer's
/// left/right, stops clamped and sorted as for CurveSetXML). `name` is used in messages, which
/// have the same form as parse_curveset_xml's.
Result<SceneDocument> parse_scene_xml(std::string_view text, const std::string& name,
                                      const ReadLimits& limits = {});

}  // namespace dcshape
