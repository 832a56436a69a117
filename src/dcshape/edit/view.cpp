#include "dcshape/edit/view.h"

#include <algorithm>
#include <cmath>

namespace dcshape {

void View::zoom_about(Vec2 window_point, double factor) {
  if (!(factor > 0)) return;
  const Vec2 c = to_canvas(window_point);
  zoom = std::clamp(zoom * factor, kMinZoom, kMaxZoom);
  offset = window_point - c * zoom;
}

void View::fit(double w, double h, double ww, double wh, double margin) {
  Box2 b;
  b.add(Vec2{0, 0});
  b.add(Vec2{w, h});
  fit_box(b, ww, wh, margin);
}

void View::fit_box(const Box2& box, double ww, double wh, double margin) {
  const double w = box.max.x - box.min.x, h = box.max.y - box.min.y;
  if (!(w > 0) || !(h > 0)) return;
  const double aw = std::max(1.0, ww - 2 * margin), ah = std::max(1.0, wh - 2 * margin);
  zoom = std::clamp(std::min(aw / w, ah / h), kMinZoom, kMaxZoom);
  offset = Vec2{(ww - w * zoom) / 2, (wh - h * zoom) / 2} - box.min * zoom;
}

void View::actual_size(double w, double h, double ww, double wh) {
  zoom = 1.0;
  offset = Vec2{std::floor((ww - w) / 2), std::floor((wh - h) / 2)};
}

double drag_preview_scale(int canvas_width, int canvas_height) {
  const double pixels = std::max(1.0, double(canvas_width) * double(canvas_height));
  return std::min(0.5, std::sqrt(65536.0 / pixels));
}

}  // namespace dcshape
