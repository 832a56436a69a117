// Rig: the handles a user deforms a document with — point handles and/or a cage.
//
// Index: PointHandle (rest + similarity transform) · Cage (rest and target polygons) · Rig.
//
// Everything is in display coordinates (x right, y down), canvas pixels. The rig's JSON file is
// read and written by dcshape/formats/rig_json.h; the weights that bind a rig to a document live
// in dcshape/weights/binding.h; the affine transforms its handles carry, in
// dcshape/deform/affine.h.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "dcshape/model/vec2.h"

namespace dcshape {

/// A point handle: where it sits at rest and the similarity it applies,
/// T p = R(rotate)·scale·(p − rest) + rest + translate.
struct PointHandle {
  Vec2 rest;                ///< pixels
  Vec2 translate;           ///< pixels
  double rotate_deg = 0.0;  ///< degrees; positive turns clockwise on screen (y down)
  double scale = 1.0;       ///< uniform, > 0 is not required (a mirror is allowed)

  /// T p, pixels.
  Vec2 apply(Vec2 p) const;
};

/// A cage: a closed polygon, vertex i joined to i+1 and the last to the first. Either
/// orientation is accepted; the vertex order of the file is kept (it is the handle order).
struct Cage {
  std::vector<Vec2> rest;    ///< #C vertices at rest, pixels
  std::vector<Vec2> target;  ///< #C deformed vertices (empty: the same as rest), pixels
};

/// Point handles and/or a cage. Handle order for the weights: the cage vertices first (in file
/// order), then the point handles.
struct Rig {
  std::vector<PointHandle> handles;
  Cage cage;
  /// The whole file as read, so that unknown fields survive a round trip; write_rig
  /// (formats/rig_json.h) overwrites only "version", "handles" and "cage" in it.
  nlohmann::json extra = nlohmann::json::object();

  bool has_cage() const { return !cage.rest.empty(); }
  /// Number of weight functions: cage vertices + point handles.
  int handle_count() const { return int(cage.rest.size() + handles.size()); }
  /// Rest position of weight function i (cage vertices first, then point handles), pixels.
  Vec2 handle_rest(int i) const;
};

}  // namespace dcshape
