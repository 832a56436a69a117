#include "dcshape/mesh/mesh_io.h"

#include <cstdio>

namespace dcshape {

namespace {

void append(std::string& s, const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  s.append(buf, std::size_t(n));
}

}  // namespace

std::string mesh_to_obj(const BindMesh& mesh) {
  std::string s = "# dcshape binding mesh: display pixels, x right, y down\n";
  for (int v = 0; v < mesh.V.rows(); ++v) append(s, "v %.17g %.17g 0\n", mesh.V(v, 0), mesh.V(v, 1));
  for (int f = 0; f < mesh.F.rows(); ++f)
    append(s, "f %.0f %.0f %.0f\n", mesh.F(f, 0) + 1.0, mesh.F(f, 1) + 1.0, mesh.F(f, 2) + 1.0);
  return s;
}

std::string mesh_to_svg(const BindMesh& mesh) {
  Box2 box;
  for (Vec2 p : mesh.domain.boundary) box.add(p);
  const double pad = 0.02 * std::max(box.width(), box.height()) + 1.0;
  const double r = 0.004 * std::max(box.width(), box.height()) + 0.3;
  std::string s;
  append(s,
         "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"%.3f %.3f %.3f %.3f\">\n",
         box.min.x - pad, box.min.y - pad, box.width() + 2 * pad, box.height() + 2 * pad);
  append(s, "<g fill=\"none\" stroke=\"#999\" stroke-width=\"%.3f\">\n", r * 0.25);
  for (int f = 0; f < mesh.F.rows(); ++f) {
    s += "<path d=\"";
    for (int c = 0; c < 3; ++c) append(s, c ? "L%.3f %.3f " : "M%.3f %.3f ", mesh.V(mesh.F(f, c), 0), mesh.V(mesh.F(f, c), 1));
    s += "Z\"/>\n";
  }
  s += "</g>\n";
  s += "<path fill=\"none\" stroke=\"#2a2\" stroke-width=\"" + std::to_string(r * 0.6) + "\" d=\"";
  for (std::size_t i = 0; i < mesh.domain.boundary.size(); ++i)
    append(s, i ? "L%.3f %.3f " : "M%.3f %.3f ", mesh.domain.boundary[i].x, mesh.domain.boundary[i].y);
  s += "Z\"/>\n<g fill=\"#36c\">\n";
  for (int v = 0; v < mesh.V.rows(); ++v)
    if (mesh.kind[v] == VertexKind::kSample) append(s, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.3f\"/>\n", mesh.V(v, 0), mesh.V(v, 1), r * 0.5);
  s += "</g>\n<g fill=\"#2a2\">\n";
  for (int v = 0; v < mesh.V.rows(); ++v)
    if (mesh.kind[v] == VertexKind::kCage) append(s, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.3f\"/>\n", mesh.V(v, 0), mesh.V(v, 1), r * 0.6);
  s += "</g>\n<g fill=\"#d22\" font-size=\"" + std::to_string(r * 5) + "\">\n";
  for (std::size_t i = 0; i < mesh.handle_vertex.size(); ++i) {
    const int v = mesh.handle_vertex[i];
    append(s, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.3f\"/>", mesh.V(v, 0), mesh.V(v, 1), r * 2);
    append(s, "<text x=\"%.3f\" y=\"%.3f\">", mesh.V(v, 0) + r * 2.5, mesh.V(v, 1) - r * 2.5);
    s += std::to_string(i) + "</text>\n";
  }
  s += "</g>\n</svg>\n";
  return s;
}

}  // namespace dcshape
