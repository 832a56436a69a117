#include "dcshape/deform/affine.h"

#include <cmath>

namespace dcshape {

Affine2 Affine2::from_matrix(double m00, double m01, double m10, double m11, double tx, double ty) {
  // a·p + c·p̄ with p = x + iy: Re = (Re a + Re c)x + (Im c − Im a)y, Im = (Im a + Im c)x + (Re a − Re c)y.
  Affine2 t;
  t.a = Complex((m00 + m11) / 2, (m10 - m01) / 2);
  t.c = Complex((m00 - m11) / 2, (m10 + m01) / 2);
  t.b = Complex(tx, ty);
  return t;
}

Affine2 Affine2::similarity(Vec2 center, double degrees, double scale, Vec2 translate) {
  Affine2 t;
  if (degrees == 0.0) {
    t.a = Complex(scale, 0.0);  // exact for the common drag: no cos/sin rounding
  } else {
    const double r = degrees * M_PI / 180.0;
    t.a = scale * Complex(std::cos(r), std::sin(r));
  }
  const Complex z = to_complex(center);
  t.b = z + to_complex(translate) - t.a * z;
  if (t.a == Complex(1.0, 0.0)) t.b = to_complex(translate);  // a pure translation, exactly
  return t;
}

std::vector<Affine2> handle_transforms(const Rig& rig) {
  std::vector<Affine2> out;
  out.reserve(std::size_t(rig.handle_count()));
  for (std::size_t i = 0; i < rig.cage.rest.size(); ++i) {
    Affine2 t;
    if (!rig.cage.target.empty()) t.b = to_complex(rig.cage.target[i] - rig.cage.rest[i]);
    out.push_back(t);
  }
  for (const PointHandle& h : rig.handles)
    out.push_back(h.pin ? Affine2{} : Affine2::similarity(h.rest, h.rotate_deg, h.scale, h.translate));
  return out;
}

}  // namespace dcshape
