// Path: a chain of m cubic segments with colour and blur stops along it (one <curve> of a file).
//
// Index: ColorStop, BlurStop · Path (points, stops, kept attributes) · segment access ·
// colour/blur at a position u · stop normalization.
//
// Positions along a path: u ∈ [0, m]; segment ⌊u⌋ (m−1 for u = m) at Bézier parameter u − ⌊u⌋.
// Colour and blur are functions of u, so they ride along with any change of the path's shape.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dcshape/model/cubic.h"
#include "dcshape/model/vec2.h"

namespace dcshape {

/// An RGB colour in true R, G, B order, each channel in [0, 255] (the files' integer scale;
/// kept as double so that integer values round-trip exactly).
struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
  bool operator==(const Rgb&) const = default;
};

/// "#rrggbb" (hexadecimal, either case) as an Rgb with integer channels; nullopt if `text` is
/// not exactly that.
std::optional<Rgb> parse_hex_rgb(std::string_view text);
/// "#rrggbb" (lower case) of `c`, each channel rounded and clamped to 0..255.
std::string hex_rgb(const Rgb& c);

struct ColorStop {
  double u = 0.0;  ///< position along the path, [0, m]
  Rgb color;
  bool operator==(const ColorStop&) const = default;
};

struct BlurStop {
  double u = 0.0;      ///< position along the path, [0, m]
  double sigma = 0.0;  ///< blur scale (the files' best_scale value); σ in canvas pixels
  bool operator==(const BlurStop&) const = default;
};

/// An XML attribute kept verbatim for a round trip (e.g. `lifetime`, `global_len`).
using KeptAttribute = std::pair<std::string, std::string>;

struct Path {
  /// 3m+1 control points, display pixels; segment s uses points 3s..3s+3.
  std::vector<Vec2> points;
  /// Stops sorted stably by u. A repeated u is a step: the later stop wins for u beyond it.
  std::vector<ColorStop> left;
  std::vector<ColorStop> right;
  std::vector<BlurStop> blur;
  /// Which side has colour values. A SceneXML colour set with boundary="Neumann" has none:
  /// the renderer imposes no value on that side.
  bool left_neumann = false;
  bool right_neumann = false;
  /// The named groups this path belongs to (a pepper's "stem", a face's "eyes"), so that a
  /// selection can be made again: saved as the <curve> attribute dcshape_groups="stem,eyes",
  /// which the original software ignores. Names are non-empty, without commas, trimmed, in
  /// the order first given, no repeats (set_groups makes them so).
  std::vector<std::string> groups;
  /// Unknown attributes of the <curve> element, in file order.
  std::vector<KeptAttribute> kept_attributes;
  /// Unknown child elements of the <curve> element (e.g. <weight_set>), serialized XML text.
  std::vector<std::string> kept_elements;

  /// m, the number of cubic segments; 0 if the path has fewer than 4 points.
  int segment_count() const { return points.size() >= 4 ? static_cast<int>((points.size() - 1) / 3) : 0; }
  /// Segment s ∈ [0, m).
  Cubic segment(int s) const;
  /// Point at position u ∈ [0, m] (clamped).
  Vec2 eval(double u) const;
  /// True when the first and last control points coincide within `tol` pixels.
  bool is_closed(double tol = 0.5) const;
  /// Left / right colour at u: linear in u between consecutive stops, constant beyond the first
  /// and last; black if the set is empty.
  Rgb left_color(double u) const;
  Rgb right_color(double u) const;
  /// Blur σ at u, interpolated like a colour; 0 if there are no blur stops.
  double blur_at(double u) const;
  /// Clamp every stop's u to [0, m] and sort each set stably by u.
  void normalize_stops();
  /// Bounding box of all control points.
  Box2 control_bounds() const;

  bool operator==(const Path&) const = default;
};

/// Linear interpolation of a sorted stop list at u (see Path::left_color).
Rgb interpolate_color(const std::vector<ColorStop>& stops, double u);
double interpolate_blur(const std::vector<BlurStop>& stops, double u);

}  // namespace dcshape
