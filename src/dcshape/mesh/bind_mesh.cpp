// build_bind_mesh: constrained points (handles, cage, merged curve samples) → CGAL constrained
// Delaunay triangulation → quality refinement → BindMesh + SampleMap.
#include "dcshape/mesh/bind_mesh.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace dcshape {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Mesher = CGAL::Delaunay_mesher_2<Cdt, Criteria>;
using Point = K::Point_2;

// Uniform grid of accepted points, cell = merge tolerance, for "is anything within tol" queries.
class PointGrid {
 public:
  PointGrid(Box2 box, double cell) : box_(box), cell_(std::max(cell, 1e-6)) {
    nx_ = std::max(1, int(std::ceil(box.width() / cell_)) + 1);
    ny_ = std::max(1, int(std::ceil(box.height() / cell_)) + 1);
    cells_.resize(std::size_t(nx_) * std::size_t(ny_));
  }
  bool near(Vec2 p, double tol) const {
    const int cx = cx_of(p.x), cy = cy_of(p.y);
    for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x)
        for (Vec2 q : cells_[std::size_t(y) * nx_ + x])
          if (squared_norm(q - p) < tol * tol) return true;
    return false;
  }
  void add(Vec2 p) { cells_[std::size_t(cy_of(p.y)) * nx_ + cx_of(p.x)].push_back(p); }

 private:
  int cx_of(double x) const { return std::clamp(int((x - box_.min.x) / cell_), 0, nx_ - 1); }
  int cy_of(double y) const { return std::clamp(int((y - box_.min.y) / cell_), 0, ny_ - 1); }
  Box2 box_;
  double cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<Vec2>> cells_;
};

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// Barycentric coordinates of p in triangle abc (non-degenerate).
std::array<double, 3> barycentric(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  const double d = cross(b - a, c - a);
  const double l1 = cross(c - b, p - b) / d, l2 = cross(a - c, p - c) / d;
  return {l1, l2, 1.0 - l1 - l2};
}

Error cancelled() { return Error{"cancelled"}; }

}  // namespace

void rebuild_sample_matrix(SampleMap& map, int vertex_count, const Eigen::MatrixX3i& F) {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(map.position.size() * 3);
  for (std::size_t s = 0; s < map.position.size(); ++s)
    for (int c = 0; c < 3; ++c)
      if (map.bary[s][c] != 0.0) trip.emplace_back(int(s), F(map.triangle[s], c), map.bary[s][c]);
  map.matrix.resize(int(map.position.size()), vertex_count);
  map.matrix.setFromTriplets(trip.begin(), trip.end());
}

Result<MeshResult> build_bind_mesh(const Document& doc, const Rig& rig, const MeshOptions& opt,
                                   const std::string& name, const CancelCheck& keep_going) {
  if (opt.samples_per_segment < 1 || opt.samples_per_segment > 100000)
    return Error{name + ": samples per segment must be in 1..100000, got " + std::to_string(opt.samples_per_segment)};
  if (!(opt.merge_tolerance >= 0) || !std::isfinite(opt.merge_tolerance))
    return Error{name + ": merge tolerance must be a finite number ≥ 0"};
  if (!(opt.min_angle_deg >= 0 && opt.min_angle_deg <= 30))
    return Error{name + ": minimum angle must be in [0, 30] degrees (refinement may not end beyond)"};
  Result<Domain> dom = make_domain(doc, rig, opt.domain, name);
  if (!dom) return dom.error();
  auto stop = [&] { return keep_going && !keep_going(); };

  MeshResult out;
  BindMesh& mesh = out.mesh;
  SampleMap& map = out.samples;
  mesh.domain = *dom;
  const std::vector<Vec2>& boundary = mesh.domain.boundary;
  Box2 box;
  for (Vec2 p : boundary) box.add(p);
  const double diag = std::hypot(box.width(), box.height());
  const double max_edge = opt.max_edge > 0 ? opt.max_edge : diag / 20.0;
  const double tol = opt.merge_tolerance;

  // Samples, numbered path by path, segment by segment.
  const int n = opt.at_control_points ? 3 : opt.samples_per_segment;
  map.samples_per_segment = n;
  map.segment_offset.resize(doc.paths.size());
  for (std::size_t p = 0; p < doc.paths.size(); ++p) {
    const Path& path = doc.paths[p];
    for (int s = 0; s < path.segment_count(); ++s) {
      map.segment_offset[p].push_back(int(map.position.size()));
      if (opt.at_control_points) {
        for (int k = 0; k < 4; ++k) map.position.push_back(path.points[std::size_t(3 * s + k)]);
      } else {
        for (Vec2 q : path.segment(s).sample(n)) map.position.push_back(q);
      }
    }
  }
  const std::size_t S = map.position.size();
  map.triangle.assign(S, -1);
  map.bary.assign(S, {0, 0, 0});
  map.outside.assign(S, 0);
  if (stop()) return cancelled();

  // Constrained points: handles and cage vertices exactly, then every sample that is inside the
  // domain, not within `tol` of its boundary and not within `tol` of a point already placed.
  Cdt cdt;
  PointGrid grid(box, std::max(tol, diag * 1e-4));
  const int m = rig.handle_count();
  std::vector<Cdt::Vertex_handle> handle_vh(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    const Vec2 p = rig.handle_rest(i);
    handle_vh[i] = cdt.insert(Point(p.x, p.y));
    grid.add(p);
  }
  std::vector<Cdt::Vertex_handle> corner_vh;
  if (mesh.domain.is_cage) {
    corner_vh.assign(handle_vh.begin(), handle_vh.begin() + std::ptrdiff_t(rig.cage.rest.size()));
  } else {
    for (Vec2 p : boundary) {
      corner_vh.push_back(cdt.insert(Point(p.x, p.y)));
      grid.add(p);
    }
  }
  for (std::size_t i = 0; i < corner_vh.size(); ++i)
    cdt.insert_constraint(corner_vh[i], corner_vh[(i + 1) % corner_vh.size()]);

  std::vector<Cdt::Vertex_handle> sample_vh(S);
  const bool check_inside = mesh.domain.is_cage;
  for (std::size_t s = 0; s < S; ++s) {
    if ((s & 4095) == 0 && stop()) return cancelled();
    const Vec2 p = map.position[s];
    if (check_inside && !point_in_polygon(boundary, p)) {
      map.outside[s] = 1;
      continue;
    }
    if (grid.near(p, tol) || distance_to_boundary(boundary, p) <= std::max(tol, 1e-9 * diag)) continue;
    sample_vh[s] = cdt.insert(Point(p.x, p.y));
    grid.add(p);
    ++out.inserted_samples;
  }
  if (stop()) return cancelled();

  // Quality refinement (B = sin² of the minimum angle, edge length bound).
  const double sa = std::sin(opt.min_angle_deg * M_PI / 180.0);
  Mesher mesher(cdt, Criteria(sa * sa, max_edge));
  // Step by step, so that a cancel takes effect within a few hundred insertions.
  mesher.init();
  for (long k = 1; mesher.step_by_step_refine_mesh(); ++k)
    if ((k & 255) == 0 && stop()) return cancelled();
  if (stop()) return cancelled();

  // Vertices and triangles of the domain.
  std::unordered_map<const void*, int> vindex;
  std::vector<Vec2> verts;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    vindex.emplace(&*v, int(verts.size()));
    verts.emplace_back(v->point().x(), v->point().y());
  }
  std::unordered_map<const void*, int> findex;
  std::vector<std::array<int, 3>> tris;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    findex.emplace(&*f, int(tris.size()));
    tris.push_back({vindex.at(&*f->vertex(0)), vindex.at(&*f->vertex(1)), vindex.at(&*f->vertex(2))});
  }
  // Drop vertices outside the domain (none are expected: every inserted point is inside).
  std::vector<int> used(verts.size(), 0);
  for (const auto& t : tris)
    for (int c : t) used[c] = 1;
  std::vector<int> remap(verts.size(), -1);
  int nv = 0;
  for (std::size_t i = 0; i < verts.size(); ++i)
    if (used[i]) remap[i] = nv++;
  mesh.V.resize(nv, 2);
  for (std::size_t i = 0; i < verts.size(); ++i)
    if (remap[i] >= 0) mesh.V.row(remap[i]) << verts[i].x, verts[i].y;
  mesh.F.resize(int(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int c = 0; c < 3; ++c) mesh.F(int(f), c) = remap[tris[f][c]];
  auto vid = [&](Cdt::Vertex_handle vh) { return remap[vindex.at(&*vh)]; };

  mesh.kind.assign(std::size_t(nv), VertexKind::kSteiner);
  mesh.cage_edge.assign(std::size_t(nv), -1);
  mesh.cage_t.assign(std::size_t(nv), 0.0);
  for (std::size_t s = 0; s < S; ++s)
    if (sample_vh[s] != Cdt::Vertex_handle()) mesh.kind[vid(sample_vh[s])] = VertexKind::kSample;
  // Vertices on the boundary: the cage's edges constrain the weights there.
  const double on_tol = 1e-9 * diag;
  for (int v = 0; v < nv; ++v) {
    const Vec2 p{mesh.V(v, 0), mesh.V(v, 1)};
    const BoundaryPoint b = closest_on_boundary(boundary, p);
    if (distance(b.point, p) > on_tol) continue;
    mesh.kind[v] = mesh.domain.is_cage ? VertexKind::kCage : VertexKind::kBoundary;
    if (mesh.domain.is_cage) {
      mesh.cage_edge[v] = b.t >= 1.0 ? (b.edge + 1) % int(boundary.size()) : b.edge;
      mesh.cage_t[v] = b.t >= 1.0 ? 0.0 : b.t;
    }
  }
  mesh.handle_vertex.resize(std::size_t(m));
  for (int i = 0; i < m; ++i) {
    const int v = vid(handle_vh[i]);
    mesh.handle_vertex[i] = v;
    mesh.kind[v] = VertexKind::kHandle;
    if (mesh.domain.is_cage && i < int(rig.cage.rest.size())) {
      mesh.cage_edge[v] = i;
      mesh.cage_t[v] = 0.0;
    }
  }
  if (stop()) return cancelled();

  // Boundary edges of the mesh, by the cage edge they lie on, for samples outside the cage.
  std::unordered_map<std::uint64_t, int> boundary_edge_tri;
  std::vector<std::vector<std::pair<double, int>>> on_edge;  // [cage edge] (t, vertex), sorted
  if (mesh.domain.is_cage) {
    for (int f = 0; f < mesh.F.rows(); ++f)
      for (int c = 0; c < 3; ++c) {
        const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
        if (mesh.cage_edge[a] >= 0 && mesh.cage_edge[b] >= 0) boundary_edge_tri[edge_key(a, b)] = f;
      }
    const int nc = int(boundary.size());
    on_edge.resize(std::size_t(nc));
    for (int v = 0; v < nv; ++v)
      if (mesh.cage_edge[v] >= 0) on_edge[mesh.cage_edge[v]].emplace_back(mesh.cage_t[v], v);
    for (int e = 0; e < nc; ++e) {
      on_edge[e].emplace_back(1.0, mesh.handle_vertex[(e + 1) % nc]);
      std::sort(on_edge[e].begin(), on_edge[e].end());
    }
  }

  // Every sample gets a triangle and barycentric coordinates. Samples that were merged are
  // interpolated linearly in the triangle that contains them: the weights are smooth (biharmonic
  // away from the handles), so moving a sample's "vertex" by ≤ the merge tolerance (≈ a pixel)
  // changes its weights by O(tol·|∇w|) ≈ tol / (distance between handles), far below what the
  // refit tolerance of the deformation can see.
  for (std::size_t s = 0; s < S; ++s) {
    if ((s & 4095) == 0 && stop()) return cancelled();
    const Vec2 p = map.position[s];
    if (map.outside[s]) {
      // Outside the cage: the weights of the nearest boundary point (constant along the
      // normal), which the cage-edge constraints make linear in the cage vertices.
      const BoundaryPoint b = closest_on_boundary(boundary, p);
      const auto& list = on_edge[b.edge];
      std::size_t k = 1;
      while (k + 1 < list.size() && list[k].first < b.t) ++k;
      const auto [t0, v0] = list[k - 1];
      const auto [t1, v1] = list[k];
      const int f = boundary_edge_tri.at(edge_key(v0, v1));
      const double u = t1 > t0 ? std::clamp((b.t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
      map.triangle[s] = f;
      for (int c = 0; c < 3; ++c) {
        const int v = mesh.F(f, c);
        map.bary[s][c] = v == v0 ? 1.0 - u : v == v1 ? u : 0.0;
      }
      continue;
    }
    if (sample_vh[s] != Cdt::Vertex_handle()) {
      const int v = vid(sample_vh[s]);
      // Any triangle incident to the vertex.
      Cdt::Face_handle fh = sample_vh[s]->face();
      auto circ = cdt.incident_faces(sample_vh[s]), end = circ;
      do {
        if (!cdt.is_infinite(circ) && circ->is_in_domain()) {
          fh = circ;
          break;
        }
      } while (++circ != end);
      const int f = findex.at(&*fh);
      map.triangle[s] = f;
      for (int c = 0; c < 3; ++c) map.bary[s][c] = mesh.F(f, c) == v ? 1.0 : 0.0;
      continue;
    }
    Cdt::Face_handle fh = cdt.locate(Point(p.x, p.y));
    auto it = cdt.is_infinite(fh) ? findex.end() : findex.find(&*fh);
    if (it == findex.end()) {
      // On the boundary of the domain, seen from outside: take a domain neighbour.
      for (int c = 0; c < 3 && it == findex.end(); ++c) {
        Cdt::Face_handle nb = fh->neighbor(c);
        if (!cdt.is_infinite(nb)) it = findex.find(&*nb);
      }
      if (it == findex.end())
        return Error{name + ": sample " + std::to_string(s) + " lies outside the mesh (internal error)"};
    }
    const int f = it->second;
    const Vec2 a{mesh.V(mesh.F(f, 0), 0), mesh.V(mesh.F(f, 0), 1)};
    const Vec2 b{mesh.V(mesh.F(f, 1), 0), mesh.V(mesh.F(f, 1), 1)};
    const Vec2 c{mesh.V(mesh.F(f, 2), 0), mesh.V(mesh.F(f, 2), 1)};
    std::array<double, 3> l = barycentric(a, b, c, p);
    // Points on an edge may come back with −1e-17; clamp and renormalize.
    for (double& x : l) x = std::max(0.0, x);
    const double sum = l[0] + l[1] + l[2];
    for (double& x : l) x /= sum;
    map.triangle[s] = f;
    map.bary[s] = l;
  }
  rebuild_sample_matrix(map, nv, mesh.F);
  return out;
}

}  // namespace dcshape
