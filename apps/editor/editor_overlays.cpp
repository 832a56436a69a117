// The editor's overlays over the image: paths, control points, junctions, handles, cage, triangulation and weights.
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

int EditorApp::selected_function() const {
  const int nc = int(session_->cage().rest.size());
  if (selected_cage_vertex_ >= 0 && selected_cage_vertex_ < nc) return selected_cage_vertex_;
  if (selected_handle_ >= 0 && selected_handle_ < int(session_->handles().size())) return nc + selected_handle_;
  return -1;
}

const Eigen::MatrixX2d& EditorApp::deformed_mesh(const Deformer& def) {
  if (mesh_dirty_ || mesh_vertices_.rows() != def.binding().mesh.V.rows()) {
    mesh_vertices_ = def.deform_vertices(session_->live_transforms());
    mesh_dirty_ = false;
  }
  return mesh_vertices_;
}

void EditorApp::update_weights_texture() {
  const Deformer* def = session_->deformer();
  const int fn = def ? selected_function() : -1;
  if (fn < 0 || fn >= def->handle_count()) {
    weights_function_ = -1;
    return;
  }
  if (!weights_dirty_ && fn == weights_function_) return;
  // Over the whole mesh (a cage reaches beyond the canvas), at most 1024 texels a side and half
  // the canvas resolution: the texture is filtered, the weights are smooth.
  const Eigen::MatrixX2d& V = deformed_mesh(*def);
  Box2 box;
  for (Eigen::Index v = 0; v < V.rows(); ++v) box.add(Vec2{V(v, 0), V(v, 1)});
  const double bw = std::max(1.0, box.max.x - box.min.x), bh = std::max(1.0, box.max.y - box.min.y);
  const double scale = std::min(0.5, 1024.0 / std::max(bw, bh));
  const int w = std::max(1, int(std::ceil(bw * scale))), h = std::max(1, int(std::ceil(bh * scale)));
  Eigen::MatrixX2d shifted = V;
  shifted.col(0).array() -= box.min.x;
  shifted.col(1).array() -= box.min.y;
  weights_box_ = {box.min, box.min + Vec2{w / scale, h / scale}};
  const Eigen::VectorXd f = def->binding().vertex_weights.col(fn);
  const std::vector<float> r = rasterize_scalar(shifted, def->binding().mesh.F, f, w, h, scale);
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4, 0);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!std::isnan(r[i])) weight_colour(r[i], &rgba[4 * i]);
  if (!weights_texture_) glGenTextures(1, &weights_texture_);
  glBindTexture(GL_TEXTURE_2D, weights_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  weights_function_ = fn;
  weights_dirty_ = false;
}

void EditorApp::draw_mesh_overlay(ImDrawList* dl) {
  const Deformer* def = session_->deformer();
  if (!def) return;
  if (edges_of_ != def) {
    // Each edge once: (a, b) with a < b, from every triangle.
    const Eigen::MatrixX3i& F = def->binding().mesh.F;
    mesh_edges_.clear();
    mesh_edges_.reserve(std::size_t(F.rows()) * 3);
    for (Eigen::Index t = 0; t < F.rows(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = F(t, k), b = F(t, (k + 1) % 3);
        mesh_edges_.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(mesh_edges_.begin(), mesh_edges_.end());
    mesh_edges_.erase(std::unique(mesh_edges_.begin(), mesh_edges_.end()), mesh_edges_.end());
    edges_of_ = def;
    mesh_dirty_ = true;
  }
  const Eigen::MatrixX2d& V = deformed_mesh(*def);
  // Thousands of thin lines: without anti-aliasing they cost a third as much to draw (roses'
  // 10,000 edges, T and W on while dragging: 31 → 33 FPS under xvfb).
  const ImDrawListFlags flags = dl->Flags;
  if (mesh_edges_.size() > 2000) dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;
  for (const auto& [a, b] : mesh_edges_)
    dl->AddLine(iv(view_.to_window({V(a, 0), V(a, 1)})), iv(view_.to_window({V(b, 0), V(b, 1)})),
                IM_COL32(255, 255, 255, 90));
  dl->Flags = flags;
}

void EditorApp::draw_cage_overlay(ImDrawList* dl) {
  const ImU32 dark = IM_COL32(0, 0, 0, 220), light = IM_COL32(120, 230, 255, 255);
  auto square = [&](ImVec2 q, bool selected) {
    dl->AddRectFilled(ImVec2(q.x - kCageVertex - 1.5f, q.y - kCageVertex - 1.5f),
                      ImVec2(q.x + kCageVertex + 1.5f, q.y + kCageVertex + 1.5f), dark);
    dl->AddRectFilled(ImVec2(q.x - kCageVertex, q.y - kCageVertex), ImVec2(q.x + kCageVertex, q.y + kCageVertex),
                      selected ? IM_COL32(255, 210, 40, 255) : light);
  };
  if (session_->has_cage()) {
    std::vector<ImVec2> pts;
    for (const Vec2& v : session_->cage().target) pts.push_back(iv(view_.to_window(v)));
    // A dark line under a light one: readable on any colour.
    dl->AddPolyline(pts.data(), int(pts.size()), dark, ImDrawFlags_Closed, 3.5f);
    dl->AddPolyline(pts.data(), int(pts.size()), light, ImDrawFlags_Closed, 1.5f);
    for (int v = 0; v < int(pts.size()); ++v) square(pts[std::size_t(v)], v == selected_cage_vertex_);
  }
  if (!draft_.empty()) {
    std::vector<ImVec2> pts;
    for (const Vec2& v : draft_.polygon()) pts.push_back(iv(view_.to_window(v)));
    const ImGuiIO& io = ImGui::GetIO();
    if (!draft_.closed()) pts.push_back(io.MousePos);  // the rubber band to the cursor
    dl->AddPolyline(pts.data(), int(pts.size()), dark, draft_.closed() ? ImDrawFlags_Closed : 0, 3.0f);
    dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(255, 160, 60, 255), draft_.closed() ? ImDrawFlags_Closed : 0, 1.5f);
    for (std::size_t v = 0; v < draft_.polygon().size(); ++v) square(pts[v], v == 0);
  }
}

void EditorApp::window_polyline(const Path& path, double piece_px, int max_pieces, std::vector<ImVec2>& out) const {
  out.clear();
  for (int s = 0; s < path.segment_count(); ++s) {
    const Cubic c = path.segment(s);
    // As many pieces as the control polygon is long on screen / piece_px, 1 to max_pieces.
    const double len = (distance(c.p[0], c.p[1]) + distance(c.p[1], c.p[2]) + distance(c.p[2], c.p[3])) * view_.zoom;
    const int n = std::clamp(int(std::ceil(len / piece_px)), 1, max_pieces);
    for (int k = (s == 0 ? 0 : 1); k <= n; ++k) out.push_back(iv(view_.to_window(c.eval(double(k) / n))));
  }
}

void EditorApp::draw_overlays() {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const Document& d = session_->document();
  if (show_mesh_) draw_mesh_overlay(dl);
  // Thousands of curves: thin lines without anti-aliasing cost a third as much to draw.
  const ImDrawListFlags flags = dl->Flags;
  if (d.segment_count() > 1000) dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;
  if (show_paths_) {
    std::vector<ImVec2> pts;
    for (const Path& p : d.paths) {
      window_polyline(p, 6.0, 12, pts);
      if (pts.size() >= 2) dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(20, 20, 20, 110), 0, 1.0f);
    }
  }
  if (show_points_) {
    for (const Path& p : d.paths)
      for (int s = 0; s < p.segment_count(); ++s) {
        const Cubic c = p.segment(s);
        dl->AddLine(iv(view_.to_window(c.p[0])), iv(view_.to_window(c.p[1])), IM_COL32(40, 90, 220, 200));
        dl->AddLine(iv(view_.to_window(c.p[3])), iv(view_.to_window(c.p[2])), IM_COL32(40, 90, 220, 200));
        for (int k = 0; k < 4; ++k) {
          const ImVec2 q = iv(view_.to_window(c.p[std::size_t(k)]));
          dl->AddRectFilled(ImVec2(q.x - 2, q.y - 2), ImVec2(q.x + 2, q.y + 2),
                            k == 0 || k == 3 ? IM_COL32(255, 255, 255, 230) : IM_COL32(40, 90, 220, 230));
        }
      }
  }
  if (show_junctions_) {
    for (const Junction& j : topology_.junctions) {
      const ImVec2 q = iv(view_.to_window(j.position));
      if (j.smooth)
        dl->AddCircle(q, 4.0f, IM_COL32(30, 200, 90, 230), 12, 2.0f);
      else
        dl->AddRect(ImVec2(q.x - 4, q.y - 4), ImVec2(q.x + 4, q.y + 4), IM_COL32(240, 140, 20, 230), 0, 0, 2.0f);
    }
  }
  draw_selection(dl);
  draw_author_overlay(dl);
  if (show_handles_) draw_handles(dl);
  if (show_handles_ || tool_ == Tool::kCage) draw_cage_overlay(dl);
  draw_hover(dl);
  if (show_weights_ && weights_function_ >= 0) draw_weights_legend(dl);
  dl->Flags = flags;
}

namespace {

// Text with a dark outline: readable on any colour.
void outlined_text(ImDrawList* dl, ImVec2 at, const char* text) {
  for (const ImVec2 d : {ImVec2(-1, 0), ImVec2(1, 0), ImVec2(0, -1), ImVec2(0, 1)})
    dl->AddText(ImVec2(at.x + d.x, at.y + d.y), IM_COL32(0, 0, 0, 255), text);
  dl->AddText(at, IM_COL32(255, 255, 255, 255), text);
}

// A ring drawn dark under light, readable on any colour.
void two_tone_circle(ImDrawList* dl, ImVec2 c, float r, ImU32 light, float width) {
  dl->AddCircle(c, r, IM_COL32(0, 0, 0, 230), 48, width + 2.0f);
  dl->AddCircle(c, r, light, 48, width);
}

}  // namespace

void EditorApp::draw_handles(ImDrawList* dl) {
  const ImU32 dark = IM_COL32(0, 0, 0, 230), light = IM_COL32(255, 255, 255, 255);
  const ImU32 accent = IM_COL32(40, 200, 255, 255);  // the selection: cyan rings, never a fill alone
  const ImGuiIO& io = ImGui::GetIO();
  const Gizmo hovered = gizmo_ == Gizmo::kNone ? gizmo_part_at({io.MousePos.x, io.MousePos.y}) : gizmo_;
  for (int i = 0; i < int(session_->handles().size()); ++i) {
    const ImVec2 q = iv(view_.to_window(session_->handle_position(i)));
    const bool sel = i == selected_handle_;
    if (session_->handles()[std::size_t(i)].pin) {
      // A pin: a red square in a dark frame (a handle is a round disc), no direction, no gizmo.
      const float r = kHandleRadius - 1.0f;
      if (sel) two_tone_circle(dl, q, kHandleRadius + 4.5f, accent, 2.5f);
      dl->AddRectFilled(ImVec2(q.x - r - 2, q.y - r - 2), ImVec2(q.x + r + 2, q.y + r + 2), dark);
      dl->AddRectFilled(ImVec2(q.x - r, q.y - r), ImVec2(q.x + r, q.y + r), IM_COL32(225, 40, 40, 255));
      dl->AddRectFilled(ImVec2(q.x - 1.5f, q.y - 1.5f), ImVec2(q.x + 1.5f, q.y + 1.5f), light);
      if (show_numbers_) outlined_text(dl, ImVec2(q.x + kHandleRadius + 4, q.y - kHandleRadius - 10), std::to_string(i).c_str());
      continue;
    }
    const bool waiting = !session_->can_drag_handle(i);  // not bound yet: drawn hollow
    // A light disc in a dark ring, readable on any colour; the selected one has a wide cyan
    // ring around that, and a hollow disc waits for the binding.
    if (sel) two_tone_circle(dl, q, kHandleRadius + 4.5f, accent, 2.5f);
    dl->AddCircleFilled(q, kHandleRadius + 2, dark, 20);
    if (waiting) dl->AddCircle(q, kHandleRadius - 1.0f, light, 20, 2.0f);
    else dl->AddCircleFilled(q, kHandleRadius, light, 20);
    const PointHandle& h = session_->handles()[std::size_t(i)];
    const double a = h.rotate_deg * M_PI / 180.0;
    dl->AddLine(q, ImVec2(q.x + float(kHandleRadius * std::cos(a)), q.y + float(kHandleRadius * std::sin(a))), dark,
                2.0f);
    if (show_numbers_) outlined_text(dl, ImVec2(q.x + kHandleRadius + 4, q.y - kHandleRadius - 10), std::to_string(i).c_str());
    if (sel && session_->can_drag_handle(i)) {
      // The gizmo: the ring turns the handle, the square on it (at the handle's angle) scales it.
      two_tone_circle(dl, q, kGizmoRadius, hovered == Gizmo::kRotate ? accent : light, 1.5f);
      const ImVec2 sq(q.x + float(kGizmoRadius * std::cos(a)), q.y + float(kGizmoRadius * std::sin(a)));
      const float r = hovered == Gizmo::kScale ? 6.0f : 5.0f;
      dl->AddRectFilled(ImVec2(sq.x - r - 1.5f, sq.y - r - 1.5f), ImVec2(sq.x + r + 1.5f, sq.y + r + 1.5f), dark);
      dl->AddRectFilled(ImVec2(sq.x - r, sq.y - r), ImVec2(sq.x + r, sq.y + r), hovered == Gizmo::kScale ? accent : light);
      if (gizmo_ == Gizmo::kRotate || gizmo_ == Gizmo::kScale) {
        char label[48];
        if (gizmo_ == Gizmo::kRotate) std::snprintf(label, sizeof label, "%.1f°", h.rotate_deg);
        else std::snprintf(label, sizeof label, "× %.3f", h.scale);
        outlined_text(dl, ImVec2(q.x + kGizmoRadius + 8, q.y - 8), label);
      }
    }
  }
  if (show_numbers_ && session_->has_cage())
    for (int v = 0; v < int(session_->cage().target.size()); ++v) {
      const ImVec2 q = iv(view_.to_window(session_->cage_vertex(v)));
      outlined_text(dl, ImVec2(q.x + kCageVertex + 4, q.y - kCageVertex - 12), std::to_string(v).c_str());
    }
}

void EditorApp::draw_selection(ImDrawList* dl) {
  // The selected paths in cyan (the selection's colour, as for handles) over a dark line, and
  // the box or lasso being drawn.
  const Document& d = session_->document();
  const ImU32 dark = IM_COL32(0, 0, 0, 200), accent = IM_COL32(40, 200, 255, 255);
  std::vector<ImVec2> pts;
  for (int p : session_->selection()) {
    if (p < 0 || p >= int(d.paths.size())) continue;
    window_polyline(d.paths[std::size_t(p)], 4.0, 24, pts);
    if (pts.size() < 2) continue;
    dl->AddPolyline(pts.data(), int(pts.size()), dark, 0, 4.0f);
    dl->AddPolyline(pts.data(), int(pts.size()), accent, 0, 2.0f);
  }
  if (area_ == Area::kBox) {
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 a = iv(view_.to_window(area_start_)), b = io.MousePos;
    dl->AddRectFilled(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)),
                      IM_COL32(40, 200, 255, 40));
    dl->AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)), accent, 0, 0, 1.5f);
  } else if (area_ == Area::kLasso && lasso_.size() >= 2) {
    pts.clear();
    for (Vec2 q : lasso_) pts.push_back(iv(view_.to_window(q)));
    dl->AddPolyline(pts.data(), int(pts.size()), accent, ImDrawFlags_Closed, 1.5f);
  }
}

void EditorApp::draw_hover(ImDrawList* dl) {
  if (!hover_.found() || tool_ != Tool::kLocal) return;
  const Document& d = session_->document();
  if (hover_.path < 0 || hover_.path >= int(d.paths.size())) return;
  const Path& path = d.paths[std::size_t(hover_.path)];
  if (hover_.segment < 0 || hover_.segment >= path.segment_count()) return;
  // The segment that would move, outlined, and what would be grabbed: a square for a joint,
  // junction or end, a circle for a curve point, a diamond for a simulation point.
  const Cubic c = path.segment(hover_.segment);
  std::vector<ImVec2> pts;
  for (int k = 0; k <= 24; ++k) pts.push_back(iv(view_.to_window(c.eval(k / 24.0))));
  dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(0, 0, 0, 200), 0, 4.0f);
  dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(40, 200, 255, 255), 0, 2.0f);
  const ImVec2 q = iv(view_.to_window(hover_.position));
  const ImU32 dark = IM_COL32(0, 0, 0, 255), light = IM_COL32(255, 255, 255, 255);
  if (hover_.is_endpoint()) {
    dl->AddRectFilled(ImVec2(q.x - 6, q.y - 6), ImVec2(q.x + 6, q.y + 6), dark);
    dl->AddRectFilled(ImVec2(q.x - 4, q.y - 4), ImVec2(q.x + 4, q.y + 4), light);
  } else if (hover_.kind == PickKind::kSimulationPoint) {
    dl->AddQuadFilled(ImVec2(q.x, q.y - 7), ImVec2(q.x + 7, q.y), ImVec2(q.x, q.y + 7), ImVec2(q.x - 7, q.y), dark);
    dl->AddQuadFilled(ImVec2(q.x, q.y - 5), ImVec2(q.x + 5, q.y), ImVec2(q.x, q.y + 5), ImVec2(q.x - 5, q.y), light);
  } else {
    dl->AddCircleFilled(q, 6.0f, dark, 16);
    dl->AddCircleFilled(q, 4.0f, light, 16);
  }
}

void EditorApp::draw_weights_legend(ImDrawList* dl) {
  // The colour map of the weights overlay, with its scale, above the status bar.
  const float x0 = 14, w = 220, h = 12, y0 = float(win_h_) - 26 - 44;
  dl->AddRectFilled(ImVec2(x0 - 8, y0 - 22), ImVec2(x0 + w + 8, y0 + h + 20), IM_COL32(20, 20, 24, 210), 4.0f);
  const int n = 32;
  for (int k = 0; k < n; ++k) {
    std::uint8_t a[4], b[4];
    weight_colour(float(k) / n, a);
    weight_colour(float(k + 1) / n, b);
    dl->AddRectFilledMultiColor(ImVec2(x0 + w * k / n, y0), ImVec2(x0 + w * (k + 1) / n, y0 + h),
                                IM_COL32(a[0], a[1], a[2], 255), IM_COL32(b[0], b[1], b[2], 255),
                                IM_COL32(b[0], b[1], b[2], 255), IM_COL32(a[0], a[1], a[2], 255));
  }
  const int nc = int(session_->cage().rest.size());
  const std::string title = weights_function_ < nc ? "weights of cage vertex " + std::to_string(weights_function_)
                                                   : "weights of handle " + std::to_string(weights_function_ - nc);
  dl->AddText(ImVec2(x0, y0 - 18), IM_COL32(255, 255, 255, 255), title.c_str());
  for (const auto& [t, label] : {std::pair<float, const char*>{0.0f, "0"}, {0.5f, "0.5"}, {1.0f, "1"}}) {
    const float x = x0 + w * t;
    dl->AddLine(ImVec2(x, y0 + h), ImVec2(x, y0 + h + 3), IM_COL32(255, 255, 255, 255));
    dl->AddText(ImVec2(x - ImGui::CalcTextSize(label).x * 0.5f, y0 + h + 3), IM_COL32(255, 255, 255, 255), label);
  }
}

}  // namespace dcshape::editor
