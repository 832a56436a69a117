// Affine2: a 2D affine transform in complex notation, and the transforms a rig's handles carry.
//
// Index: Affine2 (p ↦ a·p + c·conj(p) + b) · from_matrix / similarity · handle_transforms (one
// per weight function of a rig, cage vertices first).
//
// A point (x, y) is the complex number x + iy (display coordinates: x right, y down, pixels).
// Every real affine map of the plane is p ↦ a·p + c·p̄ + b with complex a, c, b; a similarity
// (rotation, uniform scale, translation) has c = 0. Writing it this way makes the whole
// deformation complex-linear in (a, c, b), which deform/deformer.h relies on.
#pragma once

#include <complex>
#include <vector>

#include "dcshape/model/rig.h"
#include "dcshape/model/vec2.h"

namespace dcshape {

using Complex = std::complex<double>;

inline Complex to_complex(Vec2 p) { return {p.x, p.y}; }
inline Vec2 to_vec2(Complex z) { return {z.real(), z.imag()}; }

struct Affine2 {
  Complex a{1.0, 0.0};  ///< the similarity part (rotation·scale)
  Complex c{0.0, 0.0};  ///< the anti-similarity part (shear, non-uniform scale, mirror)
  Complex b{0.0, 0.0};  ///< translation, pixels

  /// T p, pixels.
  Vec2 apply(Vec2 p) const { return to_vec2(a * to_complex(p) + c * std::conj(to_complex(p)) + b); }
  bool is_identity() const { return a == Complex(1.0, 0.0) && c == Complex(0.0, 0.0) && b == Complex(0.0, 0.0); }
  bool is_translation() const { return a == Complex(1.0, 0.0) && c == Complex(0.0, 0.0); }

  /// The map (x, y) ↦ (m00·x + m01·y + tx, m10·x + m11·y + ty).
  static Affine2 from_matrix(double m00, double m01, double m10, double m11, double tx, double ty);
  /// Rotation by `degrees` (R(θ) = [[cos θ, −sin θ], [sin θ, cos θ]] on (x, y): clockwise on
  /// screen for positive θ since y points down) and uniform `scale` about `center`, then a
  /// translation by `translate`: T p = R·scale·(p − center) + center + translate.
  static Affine2 similarity(Vec2 center, double degrees, double scale, Vec2 translate);
};

/// One transform per weight function of `rig`, in its order (rig.h: cage vertices first, then
/// point handles): a cage vertex translates by target − rest (identity when the cage has no
/// target), a point handle applies its rotate/scale about its rest position and its translate, a
/// pin the identity.
std::vector<Affine2> handle_transforms(const Rig& rig);

}  // namespace dcshape
