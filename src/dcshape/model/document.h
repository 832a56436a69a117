// Document: a diffusion curve image — a canvas and its paths. The single source of truth that
// the renderer, the rig and the editor read.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dcshape/model/junction_structure.h"
#include "dcshape/model/path.h"

namespace dcshape {

struct Document {
  int width = 0;   ///< canvas columns (display x extent), pixels
  int height = 0;  ///< canvas rows (display y extent), pixels
  std::vector<Path> paths;
  /// Unknown attributes of the root / <curve_set> element, kept for a round trip.
  std::vector<KeptAttribute> kept_attributes;
  /// The junction structure: set on load (from the file when dcshape wrote it, else found
  /// from the geometry) and kept by every deformation and edit, so that the document saved
  /// has the junctions it was opened with (model/junction_structure.h). Empty for a document
  /// made in code: topology_of then finds it from the geometry.
  std::optional<JunctionStructure> junctions;
  /// The colour of a canvas that no curve crosses: what an empty document (or one whose curves
  /// all lie off the canvas) renders as. Where any curve crosses the canvas, every region takes
  /// its colours from the curves and this is not seen. Black unless set (so files without it
  /// render as before); saved as the <curve_set> attribute dcshape_background="#rrggbb" (true
  /// R, G, B order; the original software ignores it). A traced flat picture is this alone.
  Rgb background;

  int segment_count() const;
  int closed_path_count(double tol = 0.5) const;
  std::size_t color_stop_count() const;  ///< left + right, all paths
  std::size_t blur_stop_count() const;
  /// Bounding box of every control point of every path (may exceed the canvas).
  Box2 control_bounds() const;

  bool operator==(const Document&) const = default;
};

}  // namespace dcshape
