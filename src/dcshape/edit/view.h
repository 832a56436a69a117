// View: how the canvas sits in a window — zoom about a point, pan, fit, 100 % — and the
// mapping between window pixels and canvas pixels. What the editor's input and overlays use.
#pragma once

#include "dcshape/model/vec2.h"

namespace dcshape {

/// window = canvas · zoom + offset (both in pixels, y down).
struct View {
  double zoom = 1.0;  ///< window pixels per canvas pixel
  Vec2 offset;        ///< window position of the canvas origin

  Vec2 to_window(Vec2 canvas) const { return canvas * zoom + offset; }
  Vec2 to_canvas(Vec2 window) const { return (window - offset) / zoom; }

  /// Zooms by `factor` keeping the canvas point under `window_point` where it is. The zoom is
  /// kept within [kMinZoom, kMaxZoom].
  void zoom_about(Vec2 window_point, double factor);
  /// Moves the canvas by `delta` window pixels.
  void pan(Vec2 delta) { offset += delta; }
  /// The whole canvas (w × h canvas pixels) centred in a window of ww × wh pixels with
  /// `margin` window pixels around it.
  void fit(double w, double h, double ww, double wh, double margin = 20.0);
  /// The same for any box of canvas pixels (the canvas and a cage that reaches beyond it).
  void fit_box(const Box2& box, double ww, double wh, double margin = 20.0);
  /// 100 %: one canvas pixel per window pixel, the canvas centre at the window centre rounded
  /// down to whole window pixels (so that the image is drawn pixel for pixel, unfiltered).
  void actual_size(double w, double h, double ww, double wh);

  static constexpr double kMinZoom = 1.0 / 64.0;
  static constexpr double kMaxZoom = 256.0;
};

/// The scale at which the editor renders while something is dragged: about 256² pixels
/// (min(0.5, √(65536 / (width · height)))), half size for a 512² canvas. Canvas size in pixels.
double drag_preview_scale(int canvas_width, int canvas_height);

}  // namespace dcshape
