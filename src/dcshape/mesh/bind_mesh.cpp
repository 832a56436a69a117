// build_bind_mesh: constrained points (handles, cage, merged curve samples) → CGAL constrained
// Delaunay triangulation → quality refinement → BindMesh + SampleMap.
#include "dcshape/mesh/bind_mesh.h"

#include "dcshape/model/junctions.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "dcshape/mesh/sample_location.h"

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

// Barycentric coordinates of p in triangle abc (non-degenerate).
std::array<double, 3> barycentric(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  const double d = cross(b - a, c - a);
  const double l1 = cross(c - b, p - b) / d, l2 = cross(a - c, p - c) / d;
  return {l1, l2, 1.0 - l1 - l2};
}

Error cancelled() { return Error{"cancelled"}; }

}  // namespace

void rebuild_sample_matrix(SampleMap& map, int vertex_count, const Eigen::MatrixX3i& F) {
  // Row s holds at most three entries: written straight into compressed rows, columns sorted.
  const std::size_t S = map.position.size();
  std::size_t nnz = 0;
  for (std::size_t s = 0; s < S; ++s)
    for (int c = 0; c < 3; ++c) nnz += map.bary[s][c] != 0.0;
  Eigen::SparseMatrix<double, Eigen::RowMajor>& M = map.matrix;
  M.resize(Eigen::Index(S), vertex_count);
  M.resizeNonZeros(Eigen::Index(nnz));
  int* outer = M.outerIndexPtr();
  int* inner = M.innerIndexPtr();
  double* value = M.valuePtr();
  int at = 0;
  outer[0] = 0;
  for (std::size_t s = 0; s < S; ++s) {
    std::array<std::pair<int, double>, 3> e;
    int k = 0;
    for (int c = 0; c < 3; ++c)
      if (map.bary[s][c] != 0.0) e[std::size_t(k++)] = {F(map.triangle[s], c), map.bary[s][c]};
    for (int i = 1; i < k; ++i)  // at most three: insertion sort by column
      for (int j = i; j > 0 && e[std::size_t(j)].first < e[std::size_t(j - 1)].first; --j)
        std::swap(e[std::size_t(j)], e[std::size_t(j - 1)]);
    for (int c = 0; c < k; ++c, ++at) {
      inner[at] = e[std::size_t(c)].first;
      value[at] = e[std::size_t(c)].second;
    }
    outer[s + 1] = at;
  }
}

namespace {

// The triangulation under construction and what the steps below share.
struct Builder {
  const Document& doc;
  const Rig& rig;
  const MeshOptions& opt;
  const std::function<bool()>& stop;
  MeshResult out;
  Cdt cdt;
  double diag = 0, max_edge = 0, tol_cap = 0;
  Box2 box;
  std::vector<Cdt::Vertex_handle> handle_vh, sample_vh;
  std::unordered_map<const void*, int> findex;  // CGAL face → row of F
  std::vector<int> sample_vid;                  // #S: the vertex a sample became, −1 if merged
  std::vector<unsigned char> fixed_sample;      // #S: 1 for a sample of a path outside the region
  std::vector<unsigned char> anchor_sample;     // #S: a fixed sample near the region's samples
  std::string error;                            // map_samples' internal error, if any

  Builder(const Document& d, const Rig& r, const MeshOptions& o, const std::function<bool()>& s)
      : doc(d), rig(r), opt(o), stop(s) {}

  const std::vector<Vec2>& boundary() const { return out.mesh.domain.boundary; }

  // The merge tolerance at p: merge_tolerance + merge_growth · (distance to the nearest
  // handle or cage vertex), at most tol_cap.
  double tolerance_at(Vec2 p) const {
    if (opt.merge_growth <= 0) return opt.merge_tolerance;
    double d2 = 1e300;
    for (int i = 0; i < rig.handle_count(); ++i) d2 = std::min(d2, squared_norm(p - rig.handle_rest(i)));
    return std::min(tol_cap, opt.merge_tolerance + opt.merge_growth * std::sqrt(d2));
  }

  void sample_curves();
  void choose_anchors();
  void place_handles_and_boundary(PointGrid& grid);
  bool insert_samples(PointGrid& grid);
  bool refine();
  void extract_mesh();
  bool map_samples();
};

// Samples, numbered path by path, segment by segment (a joint appears twice).
void Builder::sample_curves() {
  SampleMap& map = out.samples;
  const int n = opt.at_control_points ? 3 : opt.samples_per_segment;
  map.intervals_per_segment = n;
  map.segment_offset.resize(doc.paths.size());
  std::size_t total = 0;
  for (const Path& path : doc.paths) total += std::size_t(path.segment_count()) * std::size_t(n + 1);
  map.position.reserve(total);
  for (std::size_t p = 0; p < doc.paths.size(); ++p) {
    const Path& path = doc.paths[p];
    for (int s = 0; s < path.segment_count(); ++s) {
      map.segment_offset[p].push_back(int(map.position.size()));
      if (opt.at_control_points) {
        for (int k = 0; k < 4; ++k) map.position.push_back(path.points[std::size_t(3 * s + k)]);
      } else {
        const Cubic c = path.segment(s);
        for (int k = 0; k <= n; ++k) map.position.push_back(c.eval(double(k) / n));
      }
    }
  }
  const std::size_t S = map.position.size();
  // A rig with a region of interest meshes only its paths' samples; the others are still
  // placed in the mesh (SampleMap keeps every path), but make no vertices.
  if (!rig.region.empty()) {
    const std::vector<unsigned char> in = region_mask(rig.region, doc.paths.size());
    fixed_sample.assign(S, 0);
    for (std::size_t p = 0; p < doc.paths.size(); ++p)
      if (!in[p])
        for (int off : map.segment_offset[p])
          std::fill(fixed_sample.begin() + off, fixed_sample.begin() + off + (n + 1), 1);
  }
  map.triangle.assign(S, -1);
  map.bary.assign(S, {0, 0, 0});
  map.outside.assign(S, 0);
}

// With a region: where a region path meets a fixed one at a junction (the region's border),
// the fixed paths' samples within kAnchorReachEdges longest edges of that junction become
// anchors (vertices where every handle's weight is 0), so that the region's curves there move
// as little as the held junction does and the rest of the region follows the handles. Fixed
// curves that do not touch the region do not enter the mesh (binding a region costs less, and
// a background curve next to the region does not hold it).
void Builder::choose_anchors() {
  if (fixed_sample.empty() || !opt.region_anchors) return;
  const SampleMap& map = out.samples;
  const std::vector<unsigned char> in = region_mask(rig.region, doc.paths.size());
  const double reach = kAnchorReachEdges * max_edge;
  PointGrid border(box, reach);
  std::vector<unsigned char> touching(doc.paths.size(), 0);  // fixed paths meeting the region
  bool any = false;
  for (const Junction& j : topology_of(doc).junctions) {
    bool region_end = false, fixed_end = false;
    for (const PathEnd& e : j.ends) (in[std::size_t(e.path)] ? region_end : fixed_end) = true;
    if (!region_end || !fixed_end) continue;
    border.add(j.position);
    any = true;
    for (const PathEnd& e : j.ends)
      if (!in[std::size_t(e.path)]) touching[std::size_t(e.path)] = 1;
  }
  if (!any) return;
  anchor_sample.assign(map.position.size(), 0);
  for (std::size_t p = 0; p < doc.paths.size(); ++p) {
    if (!touching[p]) continue;
    for (int off : map.segment_offset[p])
      for (int k = 0; k <= map.intervals_per_segment; ++k)
        if (border.near(map.position[std::size_t(off + k)], reach)) anchor_sample[std::size_t(off + k)] = 1;
  }
}

// Handles and cage vertices exactly; for point handles, the rectangle's corners and its edges
// as constraints; for a cage, its edges.
void Builder::place_handles_and_boundary(PointGrid& grid) {
  const int m = rig.handle_count();
  handle_vh.resize(std::size_t(m));
  for (int i = 0; i < m; ++i) {
    const Vec2 p = rig.handle_rest(i);
    handle_vh[std::size_t(i)] = cdt.insert(Point(p.x, p.y));
    grid.add(p);
  }
  std::vector<Cdt::Vertex_handle> corner_vh;
  if (out.mesh.domain.is_cage) {
    corner_vh.assign(handle_vh.begin(), handle_vh.begin() + std::ptrdiff_t(rig.cage.rest.size()));
  } else {
    for (Vec2 p : boundary()) {
      corner_vh.push_back(cdt.insert(Point(p.x, p.y)));
      grid.add(p);
    }
  }
  for (std::size_t i = 0; i < corner_vh.size(); ++i)
    cdt.insert_constraint(corner_vh[i], corner_vh[(i + 1) % corner_vh.size()]);
}

// Every sample inside the domain, farther than its merge tolerance from the boundary and from
// every point placed before it, becomes a vertex. False: cancelled.
bool Builder::insert_samples(PointGrid& grid) {
  SampleMap& map = out.samples;
  const std::size_t S = map.position.size();
  sample_vh.assign(S, Cdt::Vertex_handle());
  const bool check_inside = out.mesh.domain.is_cage;
  const double tol_min = opt.merge_tolerance;
  // Anchors first (a region's end at a junction with a fixed path merges into the anchor
  // there), then the region's samples (every sample without a region).
  for (int pass = anchor_sample.empty() ? 1 : 0; pass < 2; ++pass) {
    for (std::size_t s = 0; s < S; ++s) {
      if ((s & 4095) == 0 && stop()) return false;
      if (pass == 0 ? !anchor_sample[s] : !fixed_sample.empty() && fixed_sample[s]) continue;
      const Vec2 p = map.position[s];
      if (check_inside && !point_in_polygon(boundary(), p)) {
        map.outside[s] = 1;
        continue;
      }
      // Most samples lie within the smallest tolerance of the one before: no distance to the
      // handles needed for them.
      if (grid.near(p, tol_min)) continue;
      const double tol = tolerance_at(p);
      if (grid.near(p, tol) || distance_to_boundary(boundary(), p) <= std::max(tol, 1e-9 * diag)) continue;
      const std::size_t before = cdt.number_of_vertices();
      sample_vh[s] = cdt.insert(Point(p.x, p.y));
      grid.add(p);
      // A joint's second sample (or any repeated point) lands on the vertex already there.
      if (cdt.number_of_vertices() > before) ++out.inserted_samples;
    }
  }
  return true;
}

// Quality refinement (B = sin² of the minimum angle, edge length bound), step by step so that
// a cancel takes effect within a few hundred insertions. False: cancelled.
bool Builder::refine() {
  const double sa = std::sin(opt.min_angle_deg * M_PI / 180.0);
  Mesher mesher(cdt, Criteria(sa * sa, max_edge));
  mesher.init();
  for (long k = 1; mesher.step_by_step_refine_mesh(); ++k)
    if ((k & 255) == 0 && stop()) return false;
  return !stop();
}

// Vertices and triangles of the domain; vertex kinds, cage edges and handle vertices.
void Builder::extract_mesh() {
  BindMesh& mesh = out.mesh;
  std::unordered_map<const void*, int> vindex;
  std::vector<Vec2> verts;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    vindex.emplace(&*v, int(verts.size()));
    verts.emplace_back(v->point().x(), v->point().y());
  }
  std::vector<std::array<int, 3>> tris;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    findex.emplace(&*f, int(tris.size()));
    tris.push_back({vindex.at(&*f->vertex(0)), vindex.at(&*f->vertex(1)), vindex.at(&*f->vertex(2))});
  }
  // Drop vertices outside the domain (none are expected: every inserted point is inside).
  std::vector<int> used(verts.size(), 0);
  for (const auto& t : tris)
    for (int c : t) used[std::size_t(c)] = 1;
  std::vector<int> remap(verts.size(), -1);
  int nv = 0;
  for (std::size_t i = 0; i < verts.size(); ++i)
    if (used[i]) remap[i] = nv++;
  mesh.V.resize(nv, 2);
  for (std::size_t i = 0; i < verts.size(); ++i)
    if (remap[i] >= 0) mesh.V.row(remap[i]) << verts[i].x, verts[i].y;
  mesh.F.resize(int(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int c = 0; c < 3; ++c) mesh.F(int(f), c) = remap[std::size_t(tris[f][std::size_t(c)])];
  auto vid = [&](Cdt::Vertex_handle vh) { return remap[std::size_t(vindex.at(&*vh))]; };

  mesh.kind.assign(std::size_t(nv), VertexKind::kSteiner);
  mesh.cage_edge.assign(std::size_t(nv), -1);
  mesh.cage_t.assign(std::size_t(nv), 0.0);
  sample_vid.assign(sample_vh.size(), -1);
  for (std::size_t s = 0; s < sample_vh.size(); ++s)
    if (sample_vh[s] != Cdt::Vertex_handle()) {
      sample_vid[s] = vid(sample_vh[s]);
      mesh.kind[std::size_t(sample_vid[s])] = VertexKind::kSample;
    }
  for (std::size_t s = 0; s < anchor_sample.size(); ++s)
    if (anchor_sample[s] && sample_vid[s] >= 0) mesh.kind[std::size_t(sample_vid[s])] = VertexKind::kAnchor;
  // Vertices on the boundary: the cage's edges constrain the weights there.
  const std::vector<Vec2>& b = boundary();
  const double on_tol = 1e-9 * diag;
  for (int v = 0; v < nv; ++v) {
    const Vec2 p{mesh.V(v, 0), mesh.V(v, 1)};
    const BoundaryPoint bp = closest_on_boundary(b, p);
    if (distance(bp.point, p) > on_tol) continue;
    mesh.kind[std::size_t(v)] = mesh.domain.is_cage ? VertexKind::kCage : VertexKind::kBoundary;
    if (mesh.domain.is_cage) {
      mesh.cage_edge[std::size_t(v)] = bp.t >= 1.0 ? (bp.edge + 1) % int(b.size()) : bp.edge;
      mesh.cage_t[std::size_t(v)] = bp.t >= 1.0 ? 0.0 : bp.t;
    }
  }
  const int m = rig.handle_count();
  mesh.handle_vertex.resize(std::size_t(m));
  for (int i = 0; i < m; ++i) {
    const int v = vid(handle_vh[std::size_t(i)]);
    mesh.handle_vertex[std::size_t(i)] = v;
    mesh.kind[std::size_t(v)] = VertexKind::kHandle;
    if (mesh.domain.is_cage && i < int(rig.cage.rest.size())) {
      mesh.cage_edge[std::size_t(v)] = i;
      mesh.cage_t[std::size_t(v)] = 0.0;
    }
  }
}

// Every sample gets a triangle and barycentric coordinates. Samples that were merged are
// interpolated linearly in the triangle that contains them: the weights are smooth (biharmonic
// away from the handles), so moving a sample's "vertex" by ≤ the merge tolerance changes its
// weights by O(tol·|∇w|) ≈ tol / (distance between handles): the growth with the distance to
// the handles keeps that ratio bounded. False: cancelled; an Error: a sample outside the mesh.
bool Builder::map_samples() {
  BindMesh& mesh = out.mesh;
  SampleMap& map = out.samples;
  const std::size_t S = map.position.size();
  const int nv = int(mesh.V.rows());

  // Samples outside the cage: the nearest boundary point's triangle and coordinates.
  std::unique_ptr<CageBoundaryLocator> cage;
  if (mesh.domain.is_cage) cage = std::make_unique<CageBoundaryLocator>(mesh);

  Cdt::Face_handle hint;
  for (std::size_t s = 0; s < S; ++s) {
    if ((s & 4095) == 0 && stop()) return false;
    const Vec2 p = map.position[s];
    // A fixed sample (outside the region) that insert_samples did not look at: it is placed
    // too, so that the sample map is whole (its weights are dropped: drop_fixed_rows).
    if (!fixed_sample.empty() && fixed_sample[s] && mesh.domain.is_cage && !point_in_polygon(boundary(), p))
      map.outside[s] = 1;
    if (map.outside[s]) {
      // Outside the cage: the weights of the nearest boundary point (constant along the
      // normal), which the cage-edge constraints make linear in the cage vertices.
      const PointLocator::Location at = cage->locate(p);
      map.triangle[s] = at.triangle;
      map.bary[s] = at.bary;
      continue;
    }
    if (sample_vid[s] >= 0) {
      const int v = sample_vid[s];
      // Any triangle of the domain incident to the vertex.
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
      for (int c = 0; c < 3; ++c) map.bary[s][std::size_t(c)] = mesh.F(f, c) == v ? 1.0 : 0.0;
      continue;
    }
    // Consecutive samples of a segment are close: walk from the last one's face.
    Cdt::Face_handle fh = cdt.locate(Point(p.x, p.y), hint);
    hint = fh;
    auto it = cdt.is_infinite(fh) ? findex.end() : findex.find(&*fh);
    if (it == findex.end()) {
      // On the boundary of the domain, seen from outside: take a domain neighbour.
      for (int c = 0; c < 3 && it == findex.end(); ++c) {
        Cdt::Face_handle nb = fh->neighbor(c);
        if (!cdt.is_infinite(nb)) it = findex.find(&*nb);
      }
      if (it == findex.end()) {
        error = "sample " + std::to_string(s) + " lies outside the mesh (internal error)";
        return false;
      }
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
  return true;
}

}  // namespace

namespace {

// build_bind_mesh and build_mesh_only: the checks, then the steps up to the triangulation;
// `with_samples` adds the sample map.
Result<MeshResult> build(const Document& doc, const Rig& rig, const MeshOptions& opt, const std::string& name,
                         const CancelCheck& keep_going, bool with_samples, bool with_map) {
  if (opt.samples_per_segment < 1 || opt.samples_per_segment > 100000)
    return Error{name + ": samples per segment: n must be in 1..100000 (t = k/n, n + 1 samples), got " +
                 std::to_string(opt.samples_per_segment)};
  if (!(opt.merge_tolerance >= 0) || !std::isfinite(opt.merge_tolerance))
    return Error{name + ": merge tolerance must be a finite number ≥ 0"};
  if (!(opt.merge_growth >= 0) || !std::isfinite(opt.merge_growth))
    return Error{name + ": merge growth must be a finite number ≥ 0"};
  if (!(opt.merge_max >= 0) || !std::isfinite(opt.merge_max))
    return Error{name + ": largest merge tolerance must be a finite number ≥ 0 (0: half the longest edge)"};
  if (!(opt.min_angle_deg >= 0 && opt.min_angle_deg <= 30))
    return Error{name + ": minimum angle must be in [0, 30] degrees (refinement may not end beyond)"};
  if (!(opt.max_edge >= 0) || !std::isfinite(opt.max_edge))
    return Error{name + ": longest edge must be a finite number ≥ 0 (0: the domain's diagonal / 20)"};
  Result<Domain> dom = make_domain(doc, rig, opt.domain, name);
  if (!dom) return dom.error();
  const std::function<bool()> stop = [&] { return keep_going && !keep_going(); };

  Builder b(doc, rig, opt, stop);
  b.out.mesh.domain = *dom;
  for (Vec2 p : b.boundary()) b.box.add(p);
  b.diag = std::hypot(b.box.width(), b.box.height());
  b.max_edge = opt.max_edge > 0 ? opt.max_edge : b.diag / 20.0;
  b.tol_cap = std::max(opt.merge_tolerance, opt.merge_max > 0 ? opt.merge_max : b.max_edge / 2.0);

  // The mesh-only level (a coarse start for the solver) is made without curve samples: the
  // weights' resolution comes from the handles and the refinement, and sampling and merging
  // two million samples cost more than the level saved (the generated 20k document).
  if (with_samples) b.sample_curves();
  if (stop()) return cancelled();
  // A grid of accepted points for "anything within the tolerance" queries; its cells are at
  // least the largest tolerance, so that a query looks at 3 × 3 cells.
  PointGrid grid(b.box, std::max(opt.merge_growth > 0 ? b.tol_cap : opt.merge_tolerance, b.diag / 512.0));
  b.place_handles_and_boundary(grid);
  if (with_samples) b.choose_anchors();
  if (!b.insert_samples(grid) || !b.refine()) return cancelled();
  b.extract_mesh();
  if (stop()) return cancelled();
  if (with_map && !b.map_samples()) {
    if (!b.error.empty()) return Error{name + ": " + b.error};
    return cancelled();
  }
  if (!with_map) b.out.samples = SampleMap{};
  return std::move(b.out);
}

}  // namespace

Result<MeshResult> build_bind_mesh(const Document& doc, const Rig& rig, const MeshOptions& opt,
                                   const std::string& name, const CancelCheck& keep_going) {
  return build(doc, rig, opt, name, keep_going, true, true);
}

Result<BindMesh> build_mesh_only(const Document& doc, const Rig& rig, const MeshOptions& opt,
                                 const std::string& name, const CancelCheck& keep_going, bool with_samples) {
  Result<MeshResult> r = build(doc, rig, opt, name, keep_going, with_samples, false);
  if (!r) return r.error();
  return std::move(r->mesh);
}

}  // namespace dcshape
