// The image under the overlays: rendered when the document changes (a preview while dragging) and uploaded as a texture.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/mesh/scalar_raster.h"
#include "editor_app.h"
#include "editor_common.h"

namespace dcshape::editor {

EditorApp::ViewRender EditorApp::view_render(double scale) const {
  const Document& d = session_->document();
  ViewRender v;
  v.scale = scale;
  v.full_w = std::max(1, int(std::lround(d.width * scale)));
  v.full_h = std::max(1, int(std::lround(d.height * scale)));
  const double sx = double(v.full_w) / std::max(1, d.width), sy = double(v.full_h) / std::max(1, d.height);
  // The canvas under the window, in the whole image's pixels, a pixel more on each side (the
  // texture's bilinear filter reads it), inside the image.
  const Vec2 c0 = view_.to_canvas({0, 0}), c1 = view_.to_canvas({double(win_w_), double(win_h_)});
  const int x0 = std::clamp(int(std::floor(c0.x * sx)) - 1, 0, v.full_w);
  const int y0 = std::clamp(int(std::floor(c0.y * sy)) - 1, 0, v.full_h);
  const int x1 = std::clamp(int(std::ceil(c1.x * sx)) + 1, 0, v.full_w);
  const int y1 = std::clamp(int(std::ceil(c1.y * sy)) + 1, 0, v.full_h);
  v.window = PixelRect{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  return v;
}

void EditorApp::update_image() {
  upload_ms_ = 0;
  // Playback shows its frames like a drag (the junction markers follow, a preview when needed).
  const bool dragging = session_->dragging_handle() || session_->dragging_local() || playing_;
  // The end of a drag or a play: the image it left was warm-started; the view is rendered again
  // from scratch (a preview's end does so anyway: its size changes).
  if (was_dragging_ && !dragging && !image_preview_) {
    renderer_ = std::make_unique<Renderer>(render_pool_);
    image_dirty_ = true;
  }
  was_dragging_ = dragging;
  const Document& d = session_->document();
  if (d.width <= 0 || d.height <= 0 || d.paths.empty()) {
    image_dirty_ = false;
    return;
  }
  // The view at the screen's resolution: the zoom is the scale (1/16× to 64×).
  const ViewRender full = view_render(std::clamp(view_.zoom, kMinViewScale, kMaxViewScale));
  if (full.window.empty()) {  // the canvas is off screen
    image_dirty_ = false;
    return;
  }
  // While dragging: the full resolution when the last full-resolution frame of a drag fit the
  // budget (or --preview-scale 1), else a preview of about 256² pixels (or --preview-scale).
  bool use_preview = false;
  double preview_factor = 1.0;
  if (dragging) {
    const double view_pixels = double(full.window.width) * full.window.height;
    preview_factor = preview_scale_ > 0 ? preview_scale_ : std::min(0.5, std::sqrt(65536.0 / view_pixels));
    // Automatic: the full resolution while the full-resolution frames' render time (a running
    // average) stays within the budget; while previewing, every 15th frame tries the full
    // resolution again, so that one slow frame does not end it for the rest of the drag.
    use_preview = preview_scale_ > 0 ? preview_scale_ < 1.0
                                     : drag_full_ms_ > kDragBudgetMs && ++preview_frames_ % 15 != 0;
    // Playback: one resolution for the whole play (a change of size renders cold), lowered
    // only when its frames do not fit the animation's frame time (see play_factor_).
    if (playing_ && preview_scale_ <= 0) {
      use_preview = play_factor_ < 1.0;
      preview_factor = play_factor_;
    }
  }
  const ViewRender want = use_preview ? view_render(full.scale * preview_factor) : full;
  const bool view_changed = !(want.window == shown_.window && want.full_w == shown_.full_w && want.full_h == shown_.full_h);
  // A zoom or pan: the image on screen is stretched (the coarse frame) until the view has been
  // still for a moment; then the view is rendered.
  if (view_changed && !image_dirty_ && !dragging) {
    if (last_view_change_ < 0 || view_changed_to_.window != want.window || view_changed_to_.scale != want.scale) {
      view_changed_to_ = want;
      last_view_change_ = clock();
    }
    if (clock() - last_view_change_ < kViewSettleSeconds) return;
  }
  if (!view_changed) last_view_change_ = -1;  // back where it was before it settled: nothing to wait for
  if (!image_dirty_ && !view_changed && !(image_preview_ && !dragging)) return;
  last_view_change_ = -1;
  // The junction overlay follows the document's own structure (kept by every edit): during a
  // drag its markers only move with their ends.
  if (image_dirty_) {
    if (dragging && !topology_.junctions.empty() && topology_paths_ == d.paths.size()) {
      for (Junction& j : topology_.junctions) {
        Vec2 sum{0, 0};
        for (const PathEnd& e : j.ends) {
          const std::vector<Vec2>& pts = d.paths[std::size_t(e.path)].points;
          sum += e.at_end ? pts.back() : pts.front();
        }
        j.position = sum / double(j.ends.size());
      }
    } else {
      topology_ = topology_of(d);
      topology_paths_ = d.paths.size();
    }
    mesh_dirty_ = weights_dirty_ = true;  // and so do the mesh and weights overlays
  }
  RenderOptions ro;
  ro.width = want.full_w;
  ro.height = want.full_h;
  // The whole image when the view shows all of it; else the window (window_renderer.h).
  const bool whole = want.window == PixelRect{0, 0, want.full_w, want.full_h};
  if (!whole) ro.window = want.window;
  // Only the view moved: the coarsest level of the window's render still holds.
  ro.window_reuse_base = !image_dirty_ && rendered_generation_ == session_->generation();
  const double t0 = now_s();
  Status s = renderer_->render_into(d, ro, image_);
  render_ms_ = (now_s() - t0) * 1000.0;
  if (!s) {
    say_error(s.error().message);
  } else {
    upload_texture();
    shown_ = want;
    rendered_generation_ = session_->generation();
    const double sx = double(want.full_w) / d.width, sy = double(want.full_h) / d.height;
    tex_box_ = {Vec2{want.window.x / sx, want.window.y / sy},
                Vec2{(want.window.x + want.window.width) / sx, (want.window.y + want.window.height) / sy}};
    if (dragging && !use_preview && !playing_)
      drag_full_ms_ = drag_full_ms_ < 0 ? render_ms_ : 0.7 * drag_full_ms_ + 0.3 * render_ms_;
    if (playing_) play_ms_ = play_renders_++ == 0 ? render_ms_ : 0.7 * play_ms_ + 0.3 * render_ms_;
  }
  if (!dragging) {
    drag_full_ms_ = -1;  // the next drag tries the full resolution first
    preview_frames_ = 0;
  }
  image_dirty_ = false;
  image_preview_ = use_preview;
}

// The image as 8-bit RGB into the texture: the same storage every frame (glTexSubImage2D) while
// the size stays; a new size allocates the texture again.
void EditorApp::upload_texture() {
  const double t0 = now_s();
  to_rgb8_into(image_, upload_rgb_, &renderer_->pool());
  const bool fresh = !texture_;
  if (fresh) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (fresh || tex_w_ != image_.width || tex_h_ != image_.height) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, image_.width, image_.height, 0, GL_RGB, GL_UNSIGNED_BYTE, upload_rgb_.data());
    tex_w_ = image_.width;
    tex_h_ = image_.height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image_.width, image_.height, GL_RGB, GL_UNSIGNED_BYTE, upload_rgb_.data());
  }
  upload_ms_ = (now_s() - t0) * 1000.0;
}

}  // namespace dcshape::editor
