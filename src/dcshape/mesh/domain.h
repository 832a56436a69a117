// Domain: the region the binding's weights are computed on, as a simple polygon, and the checks
// a rig must pass before it is bound.
//
// Index: Domain · make_domain (canvas-and-paths rectangle for point handles, the cage itself for
// a cage) · polygon predicates (signed_area, is_simple, point_in_polygon, closest_on_boundary).
//
// Display coordinates (x right, y down), pixels.
#pragma once

#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/model/rig.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct DomainOptions {
  /// Point handles: the canvas rectangle is grown to contain every control point plus this
  /// margin, pixels (real files run past the canvas).
  double margin = 10.0;
  /// Two handles closer than this are coincident (an error), pixels.
  double coincident_tolerance = 1e-3;
};

struct Domain {
  /// #B polygon vertices, pixels, in the rig's order for a cage (either orientation), counter-
  /// clockwise in numbers (positive signed area, clockwise on screen) for the rectangle.
  std::vector<Vec2> boundary;
  bool is_cage = false;  ///< true: boundary is the cage and its edges constrain the weights
};

/// The domain of `rig` over `doc`. Errors (messages start with `name`): no handle at all, a cage
/// with fewer than 3 vertices, zero area or crossing edges (named), a point handle outside the
/// domain, two handles within `coincident_tolerance`.
Result<Domain> make_domain(const Document& doc, const Rig& rig, const DomainOptions& options = {},
                           const std::string& name = "rig");

/// A cage polygon (#V vertices, pixels, either orientation) usable as a domain: at least 3
/// vertices, all finite, non-zero area (relative to its size), and simple (no two edges
/// cross). Errors start with `where` ("rig: cage.rest", "cage") and name the crossing edges.
/// The one check behind make_domain, the editor's cage tool and rigs loaded into the editor.
Status check_cage(const std::vector<Vec2>& polygon, const std::string& where);

/// Twice-signed area / 2 of a polygon, pixels²: positive when counter-clockwise in numbers.
double signed_area(const std::vector<Vec2>& polygon);
/// True when no two non-adjacent edges meet and no adjacent edges overlap (O(n²)). On false,
/// *edge_a, *edge_b (if given) are the first two edges found to cross.
bool is_simple(const std::vector<Vec2>& polygon, int* edge_a = nullptr, int* edge_b = nullptr);
/// Even-odd test; points on the boundary count as inside.
bool point_in_polygon(const std::vector<Vec2>& polygon, Vec2 p);
/// Distance from p to the polygon's boundary, pixels.
double distance_to_boundary(const std::vector<Vec2>& polygon, Vec2 p);

/// The point of the boundary nearest p: edge e (from vertex e to e+1 mod n) at parameter t ∈ [0, 1].
struct BoundaryPoint {
  int edge = 0;
  double t = 0.0;
  Vec2 point;
};
BoundaryPoint closest_on_boundary(const std::vector<Vec2>& polygon, Vec2 p);

}  // namespace dcshape
