#include "dcshape/mesh/sample_location.h"

#include <algorithm>
#include <cstdint>

#include "dcshape/mesh/domain.h"

namespace dcshape {

namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

}  // namespace

CageBoundaryLocator::CageBoundaryLocator(const BindMesh& mesh) : mesh_(mesh) {
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      if (mesh.cage_edge[std::size_t(a)] >= 0 && mesh.cage_edge[std::size_t(b)] >= 0)
        boundary_edge_triangle_[edge_key(a, b)] = f;
    }
  const int nc = int(mesh.domain.boundary.size());
  on_edge_.resize(std::size_t(nc));
  for (int v = 0; v < int(mesh.V.rows()); ++v)
    if (mesh.cage_edge[std::size_t(v)] >= 0)
      on_edge_[std::size_t(mesh.cage_edge[std::size_t(v)])].emplace_back(mesh.cage_t[std::size_t(v)], v);
  for (int e = 0; e < nc; ++e) {
    on_edge_[std::size_t(e)].emplace_back(1.0, mesh.handle_vertex[std::size_t((e + 1) % nc)]);
    std::sort(on_edge_[std::size_t(e)].begin(), on_edge_[std::size_t(e)].end());
  }
}

PointLocator::Location CageBoundaryLocator::locate(Vec2 p) const {
  const BoundaryPoint b = closest_on_boundary(mesh_.domain.boundary, p);
  const auto& list = on_edge_[std::size_t(b.edge)];
  std::size_t k = 1;
  while (k + 1 < list.size() && list[k].first < b.t) ++k;
  const auto [t0, v0] = list[k - 1];
  const auto [t1, v1] = list[k];
  PointLocator::Location out;
  out.triangle = boundary_edge_triangle_.at(edge_key(v0, v1));
  const double u = t1 > t0 ? std::clamp((b.t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
  for (int c = 0; c < 3; ++c) {
    const int v = mesh_.F(out.triangle, c);
    out.bary[std::size_t(c)] = v == v0 ? 1.0 - u : v == v1 ? u : 0.0;
  }
  return out;
}

MeshPointLocator::MeshPointLocator(const BindMesh& mesh) : mesh_(mesh), inside_(mesh.V, mesh.F) {
  if (mesh.domain.is_cage) cage_ = std::make_unique<CageBoundaryLocator>(mesh);
}

PointLocator::Location MeshPointLocator::locate(Vec2 p, bool* outside, int hint) const {
  const bool out = cage_ && !point_in_polygon(mesh_.domain.boundary, p);
  if (outside) *outside = out;
  return out ? cage_->locate(p) : inside_.locate(p, hint);
}

SampleMap locate_curve_samples(const Document& doc, int n, const BindMesh& mesh, ThreadPool* pool) {
  n = std::max(n, 1);
  SampleMap map;
  map.intervals_per_segment = n;
  map.segment_offset.resize(doc.paths.size());
  struct Segment {
    int path, segment;
  };
  std::vector<Segment> segments;
  for (std::size_t p = 0; p < doc.paths.size(); ++p)
    for (int s = 0; s < doc.paths[p].segment_count(); ++s) {
      map.segment_offset[p].push_back(int(segments.size()) * (n + 1));
      segments.push_back({int(p), s});
    }
  const std::size_t S = segments.size() * std::size_t(n + 1);
  map.position.resize(S);
  map.triangle.assign(S, -1);
  map.bary.assign(S, {0, 0, 0});
  map.outside.assign(S, 0);
  const MeshPointLocator locator(mesh);
  auto body = [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t j = b; j < e; ++j) {
      const Cubic c = doc.paths[std::size_t(segments[std::size_t(j)].path)].segment(segments[std::size_t(j)].segment);
      int hint = -1;
      for (int k = 0; k <= n; ++k) {
        const std::size_t s = std::size_t(j) * std::size_t(n + 1) + std::size_t(k);
        const Vec2 p = c.eval(double(k) / n);
        map.position[s] = p;
        bool outside = false;
        const PointLocator::Location at = locator.locate(p, &outside, hint);
        hint = at.triangle;
        map.outside[s] = outside;
        map.triangle[s] = at.triangle;
        map.bary[s] = at.bary;
      }
    }
  };
  if (pool)
    pool->parallel_for(std::int64_t(segments.size()), body, 16);
  else
    body(0, std::int64_t(segments.size()));
  rebuild_sample_matrix(map, int(mesh.V.rows()), mesh.F);
  return map;
}

}  // namespace dcshape
