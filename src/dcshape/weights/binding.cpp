#include "dcshape/weights/binding.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/mesh/point_locator.h"

namespace dcshape {

namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void f64(double v) {
    if (v == 0.0) v = 0.0;  // −0 and +0 are the same geometry
    bytes(&v, sizeof v);
  }
  void vec(Vec2 p) {
    f64(p.x);
    f64(p.y);
  }
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

nlohmann::json options_json(const BindOptions& o) {
  return {{"samples_per_segment", o.mesh.samples_per_segment},
          {"merge_tolerance", o.mesh.merge_tolerance},
          {"merge_growth", o.mesh.merge_growth},
          {"merge_max", o.mesh.merge_max},
          {"min_angle_deg", o.mesh.min_angle_deg},
          {"max_edge", o.mesh.max_edge},
          {"margin", o.mesh.domain.margin},
          {"coincident_tolerance", o.mesh.domain.coincident_tolerance},
          {"max_iterations", o.solver.max_iterations},
          {"at_control_points", o.mesh.at_control_points},
          {"region_anchors", o.mesh.region_anchors},
          {"partition_of_unity", o.partition == PartitionOfUnity::kJoint ? "joint" : "normalize"}};
}

BindOptions options_from_json(const nlohmann::json& j) {
  BindOptions o;
  o.mesh.samples_per_segment = j.at("samples_per_segment").get<int>();
  o.mesh.merge_tolerance = j.at("merge_tolerance").get<double>();
  // Bindings written before the tolerance could grow (version 1 files without the keys).
  o.mesh.merge_growth = j.value("merge_growth", 0.0);
  o.mesh.merge_max = j.value("merge_max", 0.0);
  o.mesh.min_angle_deg = j.at("min_angle_deg").get<double>();
  o.mesh.max_edge = j.at("max_edge").get<double>();
  o.mesh.domain.margin = j.at("margin").get<double>();
  o.mesh.domain.coincident_tolerance = j.at("coincident_tolerance").get<double>();
  o.solver.max_iterations = j.at("max_iterations").get<int>();
  o.mesh.at_control_points = j.value("at_control_points", false);
  o.mesh.region_anchors = j.value("region_anchors", true);
  o.partition = j.value("partition_of_unity", std::string("normalize")) == "joint" ? PartitionOfUnity::kJoint
                                                                                   : PartitionOfUnity::kNormalize;
  return o;
}

template <class T>
void put(std::string& out, const T* data, std::size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

class Reader {
 public:
  Reader(const std::string& s, std::size_t pos) : s_(s), pos_(pos) {}
  template <class T>
  bool get(T* data, std::size_t count) {
    const std::size_t n = count * sizeof(T);
    if (count > s_.size() || n > s_.size() - pos_) return false;
    std::memcpy(static_cast<void*>(data), s_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  bool at_end() const { return pos_ == s_.size(); }

 private:
  const std::string& s_;
  std::size_t pos_;
};

constexpr char kMagic[8] = {'D', 'C', 'B', 'I', 'N', 'D', '0', '1'};

}  // namespace

std::uint64_t geometry_fingerprint(const Document& doc, const Rig& rig) {
  Fnv f;
  f.u64(std::uint64_t(doc.width));
  f.u64(std::uint64_t(doc.height));
  f.u64(doc.paths.size());
  for (const Path& p : doc.paths) {
    f.u64(p.points.size());
    for (Vec2 q : p.points) f.vec(q);
  }
  f.u64(rig.cage.rest.size());
  for (Vec2 q : rig.cage.rest) f.vec(q);
  f.u64(rig.handles.size());
  for (const PointHandle& h : rig.handles) f.vec(h.rest);
  if (!rig.region.empty()) {
    f.u64(0x5245'4749'4f4eull);  // "REGION"
    f.u64(rig.region.size());
    for (int p : rig.region) f.u64(std::uint64_t(p));
  }
  return f.h;
}

bool Binding::matches(const Document& doc, const Rig& rig) const {
  return fingerprint == geometry_fingerprint(doc, rig) && rig.handle_count() == handle_count();
}

std::vector<unsigned char> Binding::fixed_paths() const {
  if (region.empty()) return {};
  std::vector<unsigned char> fixed = region_mask(region, samples.segment_offset.size());
  for (unsigned char& f : fixed) f = !f;
  return fixed;
}

bool Binding::made_with(const BindOptions& o) const { return options_json(options) == options_json(o); }

namespace {

// The weights of `problem` (on `mesh`). Multilevel start: on a large mesh, first solve on a
// coarse one (the domain meshed without curve samples, build_mesh_only) and start every
// handle's active-set iterations from its weights interpolated; the optimum is the same,
// reached in fewer iterations.
Result<BbwSolution> solve_weights(const Document& doc, const Rig& rig, const BindMesh& mesh, const BbwProblem& problem,
                                  const BindOptions& options, const MeshOptions& level, const std::string& name,
                                  const CancelCheck& keep_going, const BindProgress& progress,
                                  const WeightsProgress& wp, int* coarse_vertices) {
  Eigen::MatrixXd guess;
  if (options.multilevel_above_vertices > 0 && mesh.V.rows() > options.multilevel_above_vertices) {
    // A much finer mesh than the default (the paper's, every sample a vertex) starts from the
    // default mesh, samples and all: its supports are closer to the fine ones than the
    // sample-free level's (poivron, every sample a vertex: 167 → 113 iterations at worst).
    const bool ladder = mesh.V.rows() > 8000;
    const MeshOptions coarse = ladder ? MeshOptions{} : level;
    Result<BindMesh> cm = build_mesh_only(doc, rig, coarse, name, keep_going, ladder);
    if (!cm) return cm.error();
    if (cm->V.rows() < mesh.V.rows() * 3 / 5) {
      if (coarse_vertices) *coarse_vertices = int(cm->V.rows());
      Result<BbwProblem> cp = make_bbw_problem(*cm);
      if (!cp) return cp.error();
      WeightsProgress cancel_only;
      if (progress) cancel_only = [&](int, int total) { return progress({"weights", 0, total}); };
      Result<BbwSolution> cs =
          solve_weights(doc, rig, *cm, *cp, options, coarse, name, keep_going, progress, cancel_only, nullptr);
      if (!cs) return cs.error();
      const PointLocator locate(cm->V, cm->F);
      // The coarse level may lack the anchors' function (it has no samples): no guess for it.
      const Eigen::Index shared = std::min<Eigen::Index>(cs->W.cols(), problem.handle_count);
      guess = Eigen::MatrixXd::Constant(Eigen::Index(problem.free.size()), problem.handle_count, std::nan(""));
      for (std::size_t k = 0; k < problem.free.size(); ++k) {
        const int v = problem.free[k];
        const PointLocator::Location at = locate.locate(Vec2{mesh.V(v, 0), mesh.V(v, 1)});
        guess.row(Eigen::Index(k)).head(shared).setZero();
        for (int c = 0; c < 3; ++c)
          guess.row(Eigen::Index(k)).head(shared) += at.bary[std::size_t(c)] * cs->W.row(cm->F(at.triangle, c)).head(shared);
      }
    }
  }
  return solve_bbw(problem, options.solver, wp, guess.size() ? &guess : nullptr);
}

}  // namespace

// #samples by #handles: row s = Σ_c bary(s, c) · W(vertex c of s's triangle), exact zeros
// dropped, built row by row (a dense product would hold #samples × #handles doubles: 640 MB
// for 2 million samples and 40 handles).
Eigen::SparseMatrix<double, Eigen::RowMajor> sample_weights_of(const SampleMap& map, const Eigen::MatrixXd& W) {
  const int S = map.size(), m = int(W.cols()), nv = int(W.rows());
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& B = map.matrix;
  // Each vertex's non-zero weights (most are zero away from a handle), then each sample's row
  // from its three vertices' lists: counted first, then written in place (no buffer grows).
  std::vector<int> vstart(static_cast<std::size_t>(nv) + 1, 0), vhandle;
  std::vector<double> vweight;
  for (int v = 0; v < nv; ++v) {
    for (int i = 0; i < m; ++i)
      if (W(v, i) != 0.0) {
        vhandle.push_back(i);
        vweight.push_back(W(v, i));
      }
    vstart[std::size_t(v) + 1] = int(vhandle.size());
  }
  std::vector<double> acc(static_cast<std::size_t>(m), 0.0);
  std::vector<int> mark(static_cast<std::size_t>(m), -1), cols;
  // Calls emit(column, value) for row s's non-zeros, in increasing column order.
  auto row_of = [&](int s, auto&& emit) {
    cols.clear();
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(B, s); it; ++it)
      for (int k = vstart[std::size_t(it.col())]; k < vstart[std::size_t(it.col()) + 1]; ++k) {
        const int i = vhandle[std::size_t(k)];
        if (mark[std::size_t(i)] != s) {
          mark[std::size_t(i)] = s;
          acc[std::size_t(i)] = 0.0;
          cols.push_back(i);
        }
        acc[std::size_t(i)] += it.value() * vweight[std::size_t(k)];
      }
    std::sort(cols.begin(), cols.end());
    for (int i : cols)
      if (acc[std::size_t(i)] != 0.0) emit(i, acc[std::size_t(i)]);
  };
  // Rows counted first, then written in place: the result is large (about 20 non-zeros a row
  // with 40 handles), so no buffer may grow or be sized by a bound.
  Eigen::SparseMatrix<double, Eigen::RowMajor> out(S, m);
  std::vector<int> counts(static_cast<std::size_t>(S) + 1, 0);
  for (int s = 0; s < S; ++s) {
    int c = 0;
    row_of(s, [&](int, double) { ++c; });
    counts[std::size_t(s) + 1] = counts[std::size_t(s)] + c;
  }
  std::fill(mark.begin(), mark.end(), -1);
  out.resizeNonZeros(counts[std::size_t(S)]);
  std::copy(counts.begin(), counts.end(), out.outerIndexPtr());
  int at = 0;
  for (int s = 0; s < S; ++s)
    row_of(s, [&](int i, double w) {
      out.innerIndexPtr()[at] = i;
      out.valuePtr()[at++] = w;
    });
  return out;
}

namespace {

// The guess for `problem` (#free by #handles, NaN columns for handles without one) from an
// earlier binding over the same domain: its weights before normalizing (or after, read from a
// file) interpolated at the new mesh's vertices,
// for every handle resting (within 1e-6 px) where one of the earlier handles rested. Empty
// when the domains differ or no handle matches.
Eigen::MatrixXd guess_from(const Binding& previous, const BindMesh& mesh, const BbwProblem& problem, int* matched) {
  *matched = 0;
  const Domain& a = previous.mesh.domain;
  const Domain& b = mesh.domain;
  if (a.is_cage != b.is_cage || (a.is_cage && a.boundary != b.boundary)) return {};
  const int m = int(mesh.handle_vertex.size()), mp = previous.handle_count();  // the anchors' function: no guess
  std::vector<int> from(static_cast<std::size_t>(m), -1);
  for (int i = 0; i < m; ++i) {
    const Eigen::RowVector2d p = mesh.V.row(mesh.handle_vertex[std::size_t(i)]);
    for (int j = 0; j < mp; ++j)
      if ((previous.mesh.V.row(previous.mesh.handle_vertex[std::size_t(j)]) - p).norm() <= 1e-6) {
        from[std::size_t(i)] = j;
        ++*matched;
        break;
      }
  }
  if (*matched == 0) return {};
  const PointLocator locate(previous.mesh.V, previous.mesh.F);
  const Eigen::MatrixXd& solved =
      previous.solved_weights.size() ? previous.solved_weights : previous.vertex_weights;
  Eigen::MatrixXd guess = Eigen::MatrixXd::Constant(Eigen::Index(problem.free.size()), problem.handle_count, std::nan(""));
  for (std::size_t k = 0; k < problem.free.size(); ++k) {
    const int v = problem.free[k];
    const PointLocator::Location at = locate.locate(Vec2{mesh.V(v, 0), mesh.V(v, 1)});
    for (int i = 0; i < m; ++i) {
      const int j = from[std::size_t(i)];
      if (j < 0) continue;
      double w = 0.0;
      for (int c = 0; c < 3; ++c) w += at.bary[std::size_t(c)] * solved(previous.mesh.F(at.triangle, c), j);
      guess(Eigen::Index(k), i) = w;
    }
  }
  return guess;
}

}  // namespace

void drop_fixed_rows(Eigen::SparseMatrix<double, Eigen::RowMajor>& weights, const SampleMap& map,
                     const std::vector<int>& region) {
  if (region.empty()) return;
  const std::vector<unsigned char> in = region_mask(region, map.segment_offset.size());
  std::vector<unsigned char> keep(std::size_t(map.size()), 0);
  const int n = map.intervals_per_segment;
  for (std::size_t p = 0; p < map.segment_offset.size(); ++p)
    if (in[p])
      for (int off : map.segment_offset[p]) std::fill(keep.begin() + off, keep.begin() + off + n + 1, 1);
  weights.prune([&](const Eigen::Index& row, const Eigen::Index&, const double&) { return keep[std::size_t(row)] != 0; });
}

Result<Binding> bind(const Document& doc, const Rig& rig, const BindOptions& options, BindReport* report,
                     const BindProgress& progress, const std::string& name, const Binding* previous) {
  if (Status s = check_region(rig.region, doc, name); !s) return s.error();
  BindReport rep;
  const auto t0 = std::chrono::steady_clock::now();
  if (progress && !progress({"meshing", 0, 0})) return Error{"cancelled"};
  CancelCheck keep_going;
  if (progress) keep_going = [&] { return progress({"meshing", 0, 0}); };
  Result<MeshResult> mesh = build_bind_mesh(doc, rig, options.mesh, name, keep_going);
  if (!mesh) return mesh.error();
  rep.mesh_seconds = seconds_since(t0);
  rep.inserted_samples = mesh->inserted_samples;

  const auto t1 = std::chrono::steady_clock::now();
  Result<BbwProblem> problem = make_bbw_problem(mesh->mesh);
  if (!problem) return problem.error();
  WeightsProgress wp;
  if (progress) wp = [&](int done, int total) { return progress({"weights", done, total}); };
  Eigen::MatrixXd warm;
  if (previous) warm = guess_from(*previous, mesh->mesh, *problem, &rep.warm_handles);
  Result<BbwSolution> sol =
      warm.size() ? solve_bbw(*problem, options.solver, wp, &warm)
                  : solve_weights(doc, rig, mesh->mesh, *problem, options, options.mesh, name, keep_going, progress,
                                  wp, &rep.coarse_vertices);
  if (!sol) return sol.error();
  rep.weights_seconds = seconds_since(t1);
  rep.factor_seconds = sol->factor_seconds;
  // The handles' figures (the anchors' function, when there is one, is the last).
  const std::size_t handles = mesh->mesh.handle_vertex.size();
  rep.iterations.assign(sol->iterations.begin(), sol->iterations.begin() + std::ptrdiff_t(std::min(handles, sol->iterations.size())));
  for (std::size_t i = 0; i < std::min(handles, sol->fallback.size()); ++i) rep.fallback_handles += sol->fallback[i];
  Eigen::MatrixXd W = std::move(sol->W);
  if (options.partition == PartitionOfUnity::kJoint) {
    // From the normalized per-handle weights, whose zeros are the first guess of the held pairs.
    Eigen::MatrixXd start = W;
    normalize_rows(start);
    WeightsProgress jp;
    if (progress) jp = [&](int, int total) { return progress({"weights", total, total}); };
    Result<BbwSolution> joint = solve_bbw_joint(*problem, start, jp);
    if (!joint) return joint.error();
    W = std::move(joint->W);
    rep.joint_iterations = joint->iterations.empty() ? 0 : joint->iterations[0];
    rep.weights_seconds = seconds_since(t1);
    rep.kkt = kkt_residual_joint(*problem, W);
  } else {
    rep.kkt = kkt_residual(*problem, W);
  }

  Binding b;
  b.mesh = std::move(mesh->mesh);
  b.samples = std::move(mesh->samples);
  // With anchors the last column is theirs: rows are normalized with it, then it is dropped
  // (its transform is always the identity; skinning adds the rest of each row at rest).
  const Eigen::Index m = Eigen::Index(b.mesh.handle_vertex.size());
  b.solved_weights = W.leftCols(m);
  rep.max_row_sum_error = normalize_rows(W);
  b.vertex_weights = W.leftCols(m);
  rep.min_weight = b.vertex_weights.minCoeff();
  rep.max_weight = b.vertex_weights.maxCoeff();
  b.sample_weights = sample_weights_of(b.samples, b.vertex_weights);
  b.region = rig.region;
  drop_fixed_rows(b.sample_weights, b.samples, b.region);
  b.options = options;
  b.fingerprint = geometry_fingerprint(doc, rig);
  if (report) *report = std::move(rep);
  return b;
}

Status save_binding(const Binding& b, const std::string& path) {
  const int nv = int(b.mesh.V.rows()), nf = int(b.mesh.F.rows()), m = b.handle_count();
  const int ns = b.samples.size();
  nlohmann::json h;
  h["version"] = 1;
  char fp[17];
  std::snprintf(fp, sizeof fp, "%016llx", static_cast<unsigned long long>(b.fingerprint));
  h["fingerprint"] = fp;
  h["options"] = options_json(b.options);
  h["vertices"] = nv;
  h["triangles"] = nf;
  h["handles"] = m;
  h["samples"] = ns;
  h["samples_per_segment"] = b.samples.intervals_per_segment;
  nlohmann::json counts = nlohmann::json::array();
  for (const auto& segs : b.samples.segment_offset) counts.push_back(segs.size());
  h["segment_counts"] = counts;
  nlohmann::json boundary = nlohmann::json::array();
  for (Vec2 p : b.mesh.domain.boundary) boundary.push_back({p.x, p.y});
  h["domain"] = {{"boundary", boundary}, {"is_cage", b.mesh.domain.is_cage}};
  if (!b.region.empty()) h["region"] = b.region;
  const std::string header = h.dump();

  std::string out(kMagic, 8);
  const std::uint64_t len = header.size();
  put(out, &len, 1);
  out += header;
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMat V = b.mesh.V;
  put(out, V.data(), std::size_t(V.size()));
  const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> F = b.mesh.F;
  put(out, F.data(), std::size_t(F.size()));
  put(out, b.mesh.kind.data(), b.mesh.kind.size());
  put(out, b.mesh.cage_edge.data(), b.mesh.cage_edge.size());
  put(out, b.mesh.cage_t.data(), b.mesh.cage_t.size());
  put(out, b.mesh.handle_vertex.data(), b.mesh.handle_vertex.size());
  const RowMat W = b.vertex_weights;
  put(out, W.data(), std::size_t(W.size()));
  put(out, b.samples.position.data(), b.samples.position.size());
  put(out, b.samples.triangle.data(), b.samples.triangle.size());
  put(out, b.samples.bary.data(), b.samples.bary.size());
  put(out, b.samples.outside.data(), b.samples.outside.size());
  return write_file_atomically(path, out);
}

Result<Binding> load_binding(const std::string& path) {
  Result<std::string> data = read_file(path);
  if (!data) return data.error();
  const std::string& s = *data;
  auto broken = [&](const std::string& what) { return Error{path + ": not a valid binding file: " + what}; };
  if (s.size() < 16 || std::memcmp(s.data(), kMagic, 8) != 0) return broken("missing the DCBIND01 signature");
  std::uint64_t len = 0;
  std::memcpy(&len, s.data() + 8, 8);
  if (len > s.size() - 16) return broken("header length beyond the end of the file");
  Binding b;
  int nv = 0, nf = 0, m = 0, ns = 0;
  try {
    const nlohmann::json h = nlohmann::json::parse(s.substr(16, std::size_t(len)));
    if (h.at("version").get<int>() != 1) return broken("version " + h.at("version").dump() + " (expected 1)");
    b.fingerprint = std::stoull(h.at("fingerprint").get<std::string>(), nullptr, 16);
    b.options = options_from_json(h.at("options"));
    nv = h.at("vertices").get<int>();
    nf = h.at("triangles").get<int>();
    m = h.at("handles").get<int>();
    ns = h.at("samples").get<int>();
    b.samples.intervals_per_segment = h.at("samples_per_segment").get<int>();
    if (nv < 0 || nf < 0 || m < 0 || ns < 0 || b.samples.intervals_per_segment < 1) return broken("negative sizes");
    int offset = 0;
    for (const auto& c : h.at("segment_counts")) {
      std::vector<int> segs;
      for (int k = 0, n = c.get<int>(); k < n; ++k, offset += b.samples.intervals_per_segment + 1) segs.push_back(offset);
      b.samples.segment_offset.push_back(std::move(segs));
    }
    if (offset != ns) return broken("segment counts do not match the sample count");
    for (const auto& p : h.at("domain").at("boundary")) b.mesh.domain.boundary.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
    b.mesh.domain.is_cage = h.at("domain").at("is_cage").get<bool>();
    if (h.contains("region")) {
      for (const auto& p : h.at("region")) {
        const int i = p.get<int>();
        if (i < 0 || std::size_t(i) >= b.samples.segment_offset.size()) return broken("region names path " + std::to_string(i));
        b.region.push_back(i);
      }
    }
  } catch (const std::exception& e) {
    return broken(std::string("header: ") + e.what());
  }
  Reader r(s, 16 + std::size_t(len));
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMat V(nv, 2), W(nv, m);
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> F(nf, 3);
  b.mesh.kind.resize(std::size_t(nv));
  b.mesh.cage_edge.resize(std::size_t(nv));
  b.mesh.cage_t.resize(std::size_t(nv));
  b.mesh.handle_vertex.resize(std::size_t(m));
  b.samples.position.resize(std::size_t(ns));
  b.samples.triangle.resize(std::size_t(ns));
  b.samples.bary.resize(std::size_t(ns));
  b.samples.outside.resize(std::size_t(ns));
  const bool ok = r.get(V.data(), std::size_t(V.size())) && r.get(F.data(), std::size_t(F.size())) &&
                  r.get(b.mesh.kind.data(), b.mesh.kind.size()) && r.get(b.mesh.cage_edge.data(), b.mesh.cage_edge.size()) &&
                  r.get(b.mesh.cage_t.data(), b.mesh.cage_t.size()) &&
                  r.get(b.mesh.handle_vertex.data(), b.mesh.handle_vertex.size()) && r.get(W.data(), std::size_t(W.size())) &&
                  r.get(b.samples.position.data(), b.samples.position.size()) &&
                  r.get(b.samples.triangle.data(), b.samples.triangle.size()) &&
                  r.get(b.samples.bary.data(), b.samples.bary.size()) &&
                  r.get(b.samples.outside.data(), b.samples.outside.size()) && r.at_end();
  if (!ok) return broken("truncated or too long");
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c)
      if (F(f, c) < 0 || F(f, c) >= nv) return broken("triangle " + std::to_string(f) + " has a bad vertex index");
  for (int hv : b.mesh.handle_vertex)
    if (hv < 0 || hv >= nv) return broken("bad handle vertex index");
  for (int t : b.samples.triangle)
    if (t < 0 || t >= nf) return broken("bad sample triangle index");
  b.mesh.V = V;
  b.mesh.F = F;
  b.vertex_weights = W;
  rebuild_sample_matrix(b.samples, nv, b.mesh.F);
  b.sample_weights = sample_weights_of(b.samples, b.vertex_weights);
  drop_fixed_rows(b.sample_weights, b.samples, b.region);
  return b;
}

}  // namespace dcshape
