// Binding (weights/binding.h: the paper's precomputation) and the global deformation
// (deform/deformer.h: handle transforms -> every control point).
//
// Index: BindOptions · Binding · bind (progress, cancel, the GIL) · load_or_bind / files ·
// Deformer (update, update_view, deform) · _bench.update.
//
// bind() and Deformer.update() run without the GIL; bind's progress callable is called with it
// (from a worker thread, never two at once). Deformer.update_view returns a read-only view of the
// deformer's own buffer of control points (no copy, no allocation), overwritten by the next
// update; update() returns a copy.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <map>

#include "common.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/weights/binding_cache.h"

namespace dcshape::py {

namespace {

// A read-only column-major Eigen matrix (rows x cols) as a numpy view owned by `owner`.
template <class Scalar>
pyb::array_t<Scalar> matrix_view(const Scalar* data, pyb::ssize_t rows, pyb::ssize_t cols,
                                 const std::shared_ptr<const Binding>& owner) {
  auto* keep = new std::shared_ptr<const Binding>(owner);
  pyb::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<const Binding>*>(p); });
  pyb::array_t<Scalar> a({rows, cols},
                         {pyb::ssize_t(sizeof(Scalar)), pyb::ssize_t(sizeof(Scalar)) * rows},
                         const_cast<Scalar*>(data), base);
  pyb::detail::array_proxy(a.ptr())->flags &= ~pyb::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

pyb::dict report_dict(const BindReport& r) {
  pyb::dict d;
  d["mesh_seconds"] = r.mesh_seconds;
  d["weights_seconds"] = r.weights_seconds;
  d["factor_seconds"] = r.factor_seconds;
  d["kkt_residual"] = r.kkt.max();
  d["max_row_sum_error"] = r.max_row_sum_error;
  d["joint_iterations"] = r.joint_iterations;
  d["min_weight"] = r.min_weight;
  d["max_weight"] = r.max_weight;
  d["sample_vertices"] = r.inserted_samples;
  d["active_set_iterations"] = r.iterations;
  d["coarse_vertices"] = r.coarse_vertices;
  d["fallback_handles"] = r.fallback_handles;
  return d;
}

// The progress callable as a BindProgress: called with the GIL; an exception it raises is kept
// in `raised` and cancels the bind (rethrown by the caller once bind has returned).
BindProgress bind_progress(const pyb::object& progress, std::exception_ptr& raised) {
  if (progress.is_none()) return {};
  return [&progress, &raised](const BindStage& s) -> bool {
    pyb::gil_scoped_acquire gil;
    try {
      pyb::object r = progress(std::string(s.stage), s.index, s.total);
      return r.is_none() || r.cast<bool>();
    } catch (...) {
      raised = std::current_exception();
      return false;
    }
  };
}

// Raises what the progress callable raised, else dcshape.Cancelled for a cancelled bind, else
// dcshape.Error.
template <class T>
T take_bind(Result<T>&& r, const std::exception_ptr& raised) {
  if (raised) std::rethrow_exception(raised);
  if (!r && r.error().message == "cancelled") {
    pyb::object cancelled = pyb::module_::import("dcshape._dcshape").attr("Cancelled");
    PyErr_SetString(cancelled.ptr(), "cancelled");
    throw pyb::error_already_set();
  }
  return take(std::move(r));
}

double median_seconds(std::vector<double> t) {
  if (t.empty()) return 0;
  std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
  return t[t.size() / 2];
}

}  // namespace

/// The Python Deformer: a C++ Deformer, its threads, and the buffer update_view returns.
struct PyDeformer {
  std::unique_ptr<Deformer> deformer;
  std::shared_ptr<ThreadPool> pool;
  std::shared_ptr<std::vector<Vec2>> points;  // point_count() entries, never reallocated
  std::vector<Affine2> transforms;            // scratch of update()

  // Converts and updates `points` (the GIL released for the update itself).
  void update(const pyb::handle& t) {
    to_affines(t, "transforms", transforms);
    Status s;
    {
      pyb::gil_scoped_release nogil;
      s = deformer->update(transforms, *points, pool.get());
    }
    check(s);
  }
};

void register_deform(pyb::module_& m) {
  pyb::class_<BindOptions>(
      m, "BindOptions",
      "Meshing and weight options of bind (the flags of `dcshape bind`), with their defaults.")
      .def(pyb::init<>())
      .def_property(
          "samples_per_segment", [](const BindOptions& o) { return o.mesh.samples_per_segment; },
          [](BindOptions& o, int v) { o.mesh.samples_per_segment = v; },
          "n in 1..100000: each segment is sampled at t = k/n, k = 0..n (--samples; 100).")
      .def_property(
          "merge_tolerance", [](const BindOptions& o) { return o.mesh.merge_tolerance; },
          [](BindOptions& o, double v) { o.mesh.merge_tolerance = v; },
          "Pixels: a sample this close to a placed vertex is interpolated, not meshed (2). Note:\n"
          "the CLI's --merge-tolerance also sets merge_growth to 0.")
      .def_property(
          "merge_growth", [](const BindOptions& o) { return o.mesh.merge_growth; },
          [](BindOptions& o, double v) { o.mesh.merge_growth = v; },
          "Pixels of tolerance per pixel of distance to the nearest handle (0.2; 0: uniform).")
      .def_property(
          "merge_max", [](const BindOptions& o) { return o.mesh.merge_max; },
          [](BindOptions& o, double v) { o.mesh.merge_max = v; },
          "Largest merge tolerance, pixels (0: max_edge / 2).")
      .def_property(
          "min_angle_deg", [](const BindOptions& o) { return o.mesh.min_angle_deg; },
          [](BindOptions& o, double v) { o.mesh.min_angle_deg = v; },
          "Minimum triangle angle, degrees, <= 30 (20).")
      .def_property(
          "max_edge", [](const BindOptions& o) { return o.mesh.max_edge; },
          [](BindOptions& o, double v) { o.mesh.max_edge = v; },
          "Longest edge, pixels (0: domain diagonal / 20).")
      .def_property(
          "margin", [](const BindOptions& o) { return o.mesh.domain.margin; },
          [](BindOptions& o, double v) { o.mesh.domain.margin = v; },
          "Point handles: margin around the paths, pixels (10).")
      .def_property(
          "at_control_points", [](const BindOptions& o) { return o.mesh.at_control_points; },
          [](BindOptions& o, bool v) { o.mesh.at_control_points = v; },
          "Bind the control points instead of curve samples (the paper's Fig. 8; no refit).")
      .def_property(
          "region_anchors", [](const BindOptions& o) { return o.mesh.region_anchors; },
          [](BindOptions& o, bool v) { o.mesh.region_anchors = v; },
          "With a region: anchors on the fixed paths that meet it (True).")
      .def_property(
          "threads", [](const BindOptions& o) { return o.solver.threads; },
          [](BindOptions& o, int v) { o.solver.threads = v; }, "Handles solved in parallel (2).")
      .def_property(
          "partition",
          [](const BindOptions& o) {
            return o.partition == PartitionOfUnity::kJoint ? "joint" : "normalize";
          },
          [](BindOptions& o, const std::string& v) {
            if (v != "joint" && v != "normalize")
              throw pyb::value_error("partition: 'normalize' or 'joint'");
            o.partition = v == "joint" ? PartitionOfUnity::kJoint : PartitionOfUnity::kNormalize;
          },
          "'normalize' (each handle's QP alone, rows scaled; default) or 'joint' (one QP, "
          "slower).");

  pyb::class_<PyBinding>(
      m, "Binding",
      "A rig bound to a document: the mesh, every vertex's and sample's bounded biharmonic\n"
      "weights (Jacobson et al. 2011). Arrays are read-only views kept alive by the binding.")
      .def_property_readonly(
          "handle_count", [](const PyBinding& b) { return b.binding->handle_count(); },
          "The rig's weight functions (cage vertices + point handles): the weights' columns.")
      .def_property_readonly(
          "vertices",
          [](const PyBinding& b) {
            const auto& V = b.binding->mesh.V;
            return matrix_view(V.data(), V.rows(), 2, b.binding);
          },
          "(#V, 2) float64 mesh vertices, pixels (a read-only view).")
      .def_property_readonly(
          "triangles",
          [](const PyBinding& b) {
            const auto& F = b.binding->mesh.F;
            return matrix_view(F.data(), F.rows(), 3, b.binding);
          },
          "(#F, 3) int32 vertex indices (a read-only view).")
      .def_property_readonly(
          "weights",
          [](const PyBinding& b) {
            const auto& W = b.binding->vertex_weights;
            return matrix_view(W.data(), W.rows(), W.cols(), b.binding);
          },
          "(#V, handle_count) float64 weights in [0, 1], rows summing to one (a read-only view).")
      .def_property_readonly(
          "handle_vertices", [](const PyBinding& b) { return b.binding->mesh.handle_vertex; },
          "The vertex at each handle (rig order: cage first).")
      .def_property_readonly(
          "sample_count", [](const PyBinding& b) { return b.binding->samples.size(); },
          "The curve samples bound (constrained vertices of the mesh, or points located in it).")
      .def_property_readonly(
          "region", [](const PyBinding& b) { return b.binding->region; },
          "The path indices bound (the rig's region); empty: every path.")
      .def_property_readonly(
          "from_cache", [](const PyBinding& b) { return b.from_cache; },
          "True when load_or_bind read it from its cache file.")
      .def_property_readonly(
          "report", [](const PyBinding& b) { return report_dict(b.report); },
          "Figures of the bind: mesh_seconds, weights_seconds, kkt_residual, ... (zeros if read).")
      .def(
          "matches",
          [](const PyBinding& b, const DocumentBox& d, const Rig& r) {
            return b.binding->matches(d.doc, r);
          },
          pyb::arg("doc"), pyb::arg("rig"),
          "True when made for this document's geometry and these rest positions.")
      .def(
          "save",
          [](const PyBinding& b, const std::string& path) {
            pyb::gil_scoped_release nogil;
            check(save_binding(*b.binding, path));
          },
          pyb::arg("path"), "Writes the .dcbind file (atomically).");

  m.def(
      "bind",
      [](const DocumentBox& doc, const Rig& rig, pyb::object options, pyb::object progress,
         const std::string& name) {
        const BindOptions o = options.is_none() ? BindOptions{} : options.cast<BindOptions>();
        std::exception_ptr raised;
        const BindProgress p = bind_progress(progress, raised);
        PyBinding out;
        Result<Binding> r;
        {
          pyb::gil_scoped_release nogil;
          r = bind(doc.doc, rig, o, &out.report, p, name);
        }
        out.binding = std::make_shared<const Binding>(take_bind(std::move(r), raised));
        return out;
      },
      pyb::arg("doc"), pyb::arg("rig"), pyb::kw_only(), pyb::arg("options") = pyb::none(),
      pyb::arg("progress") = pyb::none(), pyb::arg("name") = "rig",
      "Meshes the rig's domain and computes its bounded biharmonic weights (the paper's\n"
      "precomputation; `dcshape bind`). progress(stage, done, total) is called with stage\n"
      "'meshing' (0, 0) and 'weights' (done of total handles): return False, or raise, to cancel;\n"
      "a cancel raises dcshape.Cancelled (or what progress raised). `name` (the rig file) "
      "prefixes\n"
      "input errors. The GIL is released during the computation. Raises dcshape.Error.");
  m.def(
      "load_or_bind",
      [](const DocumentBox& doc, const Rig& rig, const std::string& cache_path, pyb::object options,
         pyb::object progress, const std::string& name) {
        const BindOptions o = options.is_none() ? BindOptions{} : options.cast<BindOptions>();
        std::exception_ptr raised;
        const BindProgress p = bind_progress(progress, raised);
        Result<CachedBinding> r;
        {
          pyb::gil_scoped_release nogil;
          r = load_or_bind(doc.doc, rig, o, cache_path, p, name);
        }
        CachedBinding cb = take_bind(std::move(r), raised);
        return PyBinding{cb.binding, cb.report, cb.from_cache};
      },
      pyb::arg("doc"), pyb::arg("rig"), pyb::arg("cache_path"), pyb::kw_only(),
      pyb::arg("options") = pyb::none(), pyb::arg("progress") = pyb::none(),
      pyb::arg("name") = "rig",
      "The binding in cache_path (.dcbind) if it matches doc, rig and options, else bind() and\n"
      "write it there (as `dcshape deform` does). A stale or unreadable cache is not an error.");
  m.def(
      "load_binding",
      [](const std::string& path) {
        Result<Binding> r;
        {
          pyb::gil_scoped_release nogil;
          r = load_binding(path);
        }
        return PyBinding{std::make_shared<const Binding>(take(std::move(r))), {}, true};
      },
      pyb::arg("path"), "Reads a .dcbind file. Raises dcshape.Error.");
  m.def("default_binding_path", &default_binding_path, pyb::arg("rig_path"),
        "The cache file of a rig: its path with the extension replaced by .dcbind.");

  pyb::class_<PyDeformer>(
      m, "Deformer",
      "The global deformation precomputed as one linear map: handle transforms -> every\n"
      "control point (skinning and refit, paper Eq. 1-5), a sparse product per update.")
      .def(pyb::init([](const DocumentBox& doc, const PyBinding& binding, bool snap, int threads) {
             auto out = std::make_unique<PyDeformer>();
             out->pool = std::make_shared<ThreadPool>(threads);
             DeformOptions o;
             o.refit.snap = snap;
             Result<Deformer> d = Error{""};
             {
               pyb::gil_scoped_release nogil;
               d = Deformer::build(doc.doc, binding.binding, o, out->pool.get());
             }
             out->deformer = std::make_unique<Deformer>(take(std::move(d)));
             out->points =
                 std::make_shared<std::vector<Vec2>>(std::size_t(out->deformer->point_count()));
             return out;
           }),
           pyb::arg("doc"), pyb::arg("binding"), pyb::kw_only(), pyb::arg("snap") = false,
           pyb::arg("threads") = 2,
           "Precomputes the map for doc (the rest document) bound by binding (which must match "
           "it).\n"
           "snap: close sub-pixel junction gaps and make near-smooth joints exactly smooth "
           "(--snap).\n"
           "threads: the update's and precomputation's threads (`dcshape deform` uses 2).\n"
           "Raises dcshape.Error (a binding for another document, a singular refit).")
      .def_property_readonly(
          "handle_count", [](const PyDeformer& d) { return d.deformer->handle_count(); },
          "H: the transforms update takes, (H, 2, 3) or (H, 3, 3).")
      .def_property_readonly(
          "point_count", [](const PyDeformer& d) { return d.deformer->point_count(); },
          "P, the control points of every path (the rows update returns).")
      .def(
          "update",
          [](PyDeformer& d, pyb::object transforms) {
            d.update(transforms);
            return copy_vec2s(*d.points);
          },
          pyb::arg("transforms"),
          "All control points for per-handle transforms, as a (P, 2) float64 copy, pixels, path "
          "by\n"
          "path (Document.path_offsets splits them; Document.set_all_points writes them).\n"
          "transforms: (H, 2, 3) or (H, 3, 3) affine matrices [[m00, m01, tx], [m10, m11, ty]], "
          "one per\n"
          "weight function in rig order (Rig.transforms()). Raises dcshape.Error for a wrong count "
          "or a\n"
          "non-finite transform. The GIL is released during the update.")
      .def(
          "update_view",
          [](PyDeformer& d, pyb::object transforms) {
            d.update(transforms);
            return rows_view(reinterpret_cast<double*>(d.points->data()), d.points->size(), 2,
                             d.points, true);
          },
          pyb::arg("transforms"),
          "update() without the copy: a read-only (P, 2) view of the deformer's own buffer, which "
          "the\n"
          "next update overwrites (take .copy() to keep a frame).")
      .def(
          "deform",
          [](PyDeformer& d, pyb::object transforms) {
            const std::vector<Affine2> t = to_affines(transforms, "transforms");
            auto box = std::make_shared<DocumentBox>();
            {
              pyb::gil_scoped_release nogil;
              box->doc = take(d.deformer->deform(t, d.pool.get()));
            }
            return box;
          },
          pyb::arg("transforms"),
          "The rest document with its control points deformed (what `dcshape deform` writes); a "
          "new\n"
          "Document (colours, blur, junctions unchanged).")
      .def(
          "apply",
          [](const PyDeformer& d, pyb::object points, DocumentBox& doc) {
            const std::vector<Vec2> p = to_vec2s(points, "points");
            if (int(p.size()) != d.deformer->point_count())
              throw pyb::value_error("points: expected point_count rows");
            std::size_t n = 0;
            for (const Path& path : doc.doc.paths) n += path.points.size();
            if (n != p.size())
              throw pyb::value_error("doc: not the deformer's rest document's structure");
            d.deformer->apply(p, doc.doc);
          },
          pyb::arg("points"), pyb::arg("doc"),
          "Writes (P, 2) points (from update) into doc, which must have the rest document's "
          "structure.")
      .def(
          "deform_samples",
          [](const PyDeformer& d, pyb::object transforms) {
            const std::vector<Affine2> t = to_affines(transforms, "transforms");
            check(check_transforms(t, d.deformer->handle_count(), "transforms"));
            return copy_vec2s(d.deformer->deform_samples(t, d.pool.get()));
          },
          pyb::arg("transforms"),
          "Linear blend skinning of every binding sample, p' = sum_i w_i T_i p: (#samples, 2) "
          "pixels.")
      .def(
          "accuracy",
          [](const PyDeformer& d, const DocumentBox& deformed, pyb::object transforms) {
            const std::vector<Affine2> t = to_affines(transforms, "transforms");
            check(check_transforms(t, d.deformer->handle_count(), "transforms"));
            RefitAccuracy a;
            {
              pyb::gil_scoped_release nogil;
              a = d.deformer->accuracy(deformed.doc, t, d.pool.get());
            }
            pyb::dict out;
            out["max_refit_error_px"] = a.max_refit_error_px;
            out["max_sample_error_px"] = a.max_sample_error_px;
            out["per_segment"] = a.per_segment;
            return out;
          },
          pyb::arg("deformed"), pyb::arg("transforms"),
          "How far deformed (deform(transforms)) is from the skinned curves: max_refit_error_px\n"
          "(two-sided, dense), max_sample_error_px (at the fitting samples), per_segment (pixels).")
      .def(
          "stats",
          [](const PyDeformer& d) {
            const DeformerStats& s = d.deformer->stats();
            pyb::dict out;
            out["refit_build_seconds"] = s.refit_build_seconds;
            out["map_seconds"] = s.map_seconds;
            out["points"] = s.points;
            out["blocks"] = s.blocks;
            out["at_control_points"] = s.at_control_points;
            out["c0_constraints"] = s.refit.c0_constraints;
            out["c1_constraints"] = s.refit.c1_constraints;
            return out;
          },
          "Precomputation figures: refit_build_seconds, map_seconds, points, blocks, "
          "c0/c1_constraints.");

  pyb::module_ bench = m.attr("_bench");
  bench.def(
      "update",
      [](PyDeformer& d, pyb::object transforms, int n) {
        if (n < 1) throw pyb::value_error("n >= 1");
        const std::vector<Affine2> t = to_affines(transforms, "transforms");
        std::vector<double> times;
        pyb::gil_scoped_release nogil;
        for (int i = 0; i < n; ++i) {
          const auto t0 = std::chrono::steady_clock::now();
          check(d.deformer->update(t, *d.points, d.pool.get()));
          times.push_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        return median_seconds(times);
      },
      pyb::arg("deformer"), pyb::arg("transforms"), pyb::arg("n"),
      "The C++ baseline of Deformer.update_view: n updates in a C++ loop; the median seconds of "
      "one.");
}

}  // namespace dcshape::py
