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

void EditorApp::update_image() {
  const bool dragging = session_->dragging_handle() || session_->dragging_local();
  // While dragging: a half-size preview every frame; on release: full size.
  if (!image_dirty_ && !(image_preview_ && !dragging)) return;
  const Document& d = session_->document();
  if (d.width <= 0 || d.height <= 0 || d.paths.empty()) {
    image_dirty_ = false;
    return;
  }
  // The junction overlay follows the document's own structure (kept by every edit): during a
  // drag its markers only move with their ends.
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
  RenderOptions ro;
  // The preview: about 256² pixels (half size for poivron's 512²), unless set.
  ro.scale = dragging ? (preview_scale_ > 0 ? preview_scale_ : drag_preview_scale(d.width, d.height)) : 1.0;
  const double t0 = now_s();
  Status s = renderer_.render_into(d, ro, image_);
  render_ms_ = (now_s() - t0) * 1000.0;
  if (!s) {
    say_error(s.error().message);
  } else {
    upload_texture();
  }
  image_dirty_ = false;
  image_preview_ = dragging;
}

void EditorApp::upload_texture() {
  const Image8 rgb = to_rgb8(image_);
  if (!texture_) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, rgb.width, rgb.height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data.data());
  tex_w_ = rgb.width;
  tex_h_ = rgb.height;
}

}  // namespace dcshape::editor
