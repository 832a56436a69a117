// Rig: the handles a user deforms a document with — point handles and/or a cage.
//
// Index: PointHandle (rest + similarity transform, or a pin) · Cage (rest and target polygons) ·
// Rig (with its region of interest) · region_mask / check_region.
//
// Everything is in display coordinates (x right, y down), canvas pixels. The rig's JSON file is
// read and written by dcshape/formats/rig_json.h; the weights that bind a rig to a document live
// in dcshape/weights/binding.h; the affine transforms its handles carry, in
// dcshape/deform/affine.h.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dcshape/model/vec2.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct Document;

/// A point handle: where it sits at rest and the similarity it applies,
/// T p = R(rotate)·scale·(p − rest) + rest + translate.
struct PointHandle {
  Vec2 rest;                ///< pixels
  Vec2 translate;           ///< pixels
  double rotate_deg = 0.0;  ///< degrees; positive turns clockwise on screen (y down)
  double scale = 1.0;       ///< uniform, > 0 is not required (a mirror is allowed)
  /// A pin (Puppet Warp's): a handle that never moves. It has weights like any handle and holds
  /// the curves around it in place while the others move; its transform is the identity
  /// (handle_transforms ignores translate, rotate and scale; the rig file refuses them).
  bool pin = false;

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
  /// Region of interest: the paths (indices into Document::paths) the rig binds and deforms.
  /// Empty: every path. The other paths are not bound and stay exactly where they are; where a
  /// deformed path meets one of them at a junction, its end stays fixed and, at a smooth
  /// junction, its handle too (so the tangent keeps its direction). Sorted, no repeats.
  std::vector<int> region;
  /// The whole file as read, so that unknown fields survive a round trip; write_rig
  /// (formats/rig_json.h) overwrites only "version", "handles" and "cage" in it.
  nlohmann::json extra = nlohmann::json::object();

  bool has_cage() const { return !cage.rest.empty(); }
  /// Number of weight functions: cage vertices + point handles.
  int handle_count() const { return int(cage.rest.size() + handles.size()); }
  /// Rest position of weight function i (cage vertices first, then point handles), pixels.
  Vec2 handle_rest(int i) const;
};

/// #paths flags: 1 for a path inside `region` (every path when `region` is empty), else 0.
/// Indices out of range are ignored (check_region refuses them).
std::vector<unsigned char> region_mask(const std::vector<int>& region, std::size_t path_count);

/// An Error naming `name` and the entry ("rig.json: region[2]: path 57 does not exist (the
/// document has 40 paths, numbered from 0)") unless every index of `region` names a path of
/// `doc` that has segments.
Status check_region(const std::vector<int>& region, const Document& doc, const std::string& name);

}  // namespace dcshape
