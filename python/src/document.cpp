// Documents, paths and their stops, junctions; load / parse / save (formats/document_io.h).
//
// Index: array helpers · PathRef · Path · PathList · Document · junctions (Topology) · load/save.
//
// Memory: Path.points, Path.left_colors, Path.right_colors and Path.blur are views (no copy) of
// the C++ vectors (Vec2 is two doubles, ColorStop four, BlurStop two: static_asserts below);
// each view keeps its document alive. A view is valid while its path keeps that many points or
// stops: assigning an array of another length, or deleting the path, leaves it pointing at
// freed memory (docs/python.md lists what copies and what does not).
#include <cstring>

#include "common.h"
#include "dcshape/model/junctions.h"
#include "dcshape/model/path_ops.h"

namespace dcshape::py {

static_assert(sizeof(Vec2) == 2 * sizeof(double) && alignof(Vec2) == alignof(double));
static_assert(sizeof(ColorStop) == 4 * sizeof(double), "ColorStop must be u, r, g, b contiguous");
static_assert(sizeof(BlurStop) == 2 * sizeof(double), "BlurStop must be u, sigma contiguous");

Path& PathRef::get() const {
  if (index < 0 || std::size_t(index) >= box->doc.paths.size())
    throw pyb::index_error("path " + std::to_string(index) +
                           " no longer exists (the document has " +
                           std::to_string(box->doc.paths.size()) + " paths)");
  return box->doc.paths[std::size_t(index)];
}

namespace {

// A (rows, cols) C-contiguous float64 copy of any array-like; `what` names it in errors.
pyb::array_t<double, pyb::array::c_style> as_rows(const pyb::handle& obj, std::size_t cols,
                                                  const char* what) {
  auto a = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(obj);
  if (!a) throw pyb::type_error(std::string(what) + ": expected an array of numbers");
  if (a.size() == 0)
    return pyb::array_t<double, pyb::array::c_style>(
        std::vector<pyb::ssize_t>{0, pyb::ssize_t(cols)});
  if (a.ndim() != 2 || std::size_t(a.shape(1)) != cols)
    throw pyb::value_error(std::string(what) + ": expected shape (N, " + std::to_string(cols) +
                           ")");
  return a;
}

// What a view of a path's storage holds: the document, counted in its live_views while the view
// lives (created and destroyed with the GIL held, which guards the count).
struct CountedView {
  explicit CountedView(DocPtr b) : box(std::move(b)) { ++box->live_views; }
  ~CountedView() { --box->live_views; }
  CountedView(const CountedView&) = delete;
  CountedView& operator=(const CountedView&) = delete;
  DocPtr box;
};

// Elements of `v` (each `cols` doubles) as a view owned by `box`; an empty vector: an empty array.
template <class T>
pyb::array_t<double> vector_view(std::vector<T>& v, std::size_t cols, const DocPtr& box) {
  if (v.empty()) return pyb::array_t<double>(std::vector<pyb::ssize_t>{0, pyb::ssize_t(cols)});
  return rows_view(reinterpret_cast<double*>(v.data()), v.size(), cols, std::make_shared<CountedView>(box));
}


// After a path came, or a path's point count changed, from Python: the junction structure
// (which names paths, joints and ends by index) is found again from the geometry, and
// LocalEditors learn that their picker and history are stale.
void structure_changed(DocumentBox& box) {
  if (box.doc.junctions) box.doc.junctions = structure_of(find_topology(box.doc));
  ++box.structure;
}

// Assigns rows to `v`: in place (existing views see it) when the length is the same; a new
// length only while no view of the document is alive.
template <class T>
void assign_rows(DocumentBox& box, std::vector<T>& v, const pyb::handle& obj, std::size_t cols, const char* what,
                 bool structural) {
  auto a = as_rows(obj, cols, what);
  const std::size_t n = std::size_t(a.shape(0));
  if (n != v.size()) {
    refuse_with_live_views(box, std::string("change the length of ") + what);
    v.resize(n);
    if (structural) structure_changed(box);
  }
  // memmove: the source may be a view of this very storage (p.points = p.points[::-1] is a copy,
  // but p.points = p.points is not).
  if (n) std::memmove(static_cast<void*>(v.data()), a.data(), n * cols * sizeof(double));
}

PathRef new_path() { return PathRef{std::make_shared<DocumentBox>(), 0}; }

DocPtr box_of(LoadedDocument&& loaded) {
  auto box = std::make_shared<DocumentBox>();
  box->doc = std::move(loaded.document);
  box->warnings = std::move(loaded.warnings);
  box->format = format_name(loaded.format);
  box->junctions_stored = loaded.junctions_stored;
  return box;
}

pyb::object bounds_tuple(const Box2& b) {
  if (b.empty()) return pyb::none();
  return pyb::make_tuple(pyb::make_tuple(b.min.x, b.min.y), pyb::make_tuple(b.max.x, b.max.y));
}

int normalize_index(pyb::ssize_t i, std::size_t n) {
  if (i < 0) i += pyb::ssize_t(n);
  if (i < 0 || std::size_t(i) >= n) throw pyb::index_error("path index out of range");
  return int(i);
}

}  // namespace

// BufferError when a change would free storage that live numpy views point into.
void refuse_with_live_views(const DocumentBox& box, const std::string& change) {
  if (box.live_views > 0)
    throw pyb::buffer_error("cannot " + change + ": " + std::to_string(box.live_views) +
                            " numpy view(s) of this document's points or stops are alive and would point into "
                            "freed memory; delete them (or copy them with np.array(view)) first, or assign an "
                            "array of the same length, which writes in place");
}

DocPtr box_of_document(Document doc) {
  auto box = std::make_shared<DocumentBox>();
  box->doc = std::move(doc);
  return box;
}

Rgb to_rgb(const pyb::handle& colour, const char* what) {
  if (pyb::isinstance<pyb::str>(colour)) {
    const std::string text = colour.cast<std::string>();
    if (std::optional<Rgb> c = parse_hex_rgb(text)) return *c;
    throw pyb::value_error(std::string(what) + ": '" + text + "' is not a colour #rrggbb");
  }
  std::vector<double> v;
  try {
    v = colour.cast<std::vector<double>>();
  } catch (const pyb::cast_error&) {
    throw pyb::type_error(std::string(what) + ": expected (r, g, b), numbers 0..255, or '#rrggbb'");
  }
  if (v.size() != 3)
    throw pyb::value_error(std::string(what) + ": expected (r, g, b), three numbers 0..255, not " +
                           std::to_string(v.size()));
  for (double c : v)
    if (!(c >= 0.0 && c <= 255.0))
      throw pyb::value_error(std::string(what) + ": " + pyb::repr(colour).cast<std::string>() +
                             " has a channel outside 0..255");
  return Rgb{v[0], v[1], v[2]};
}

pyb::array_t<double> copy_vec2s(const std::vector<Vec2>& points) {
  pyb::array_t<double> a(std::vector<pyb::ssize_t>{pyb::ssize_t(points.size()), 2});
  if (!points.empty()) std::memcpy(a.mutable_data(), points.data(), points.size() * sizeof(Vec2));
  return a;
}

std::vector<Vec2> to_vec2s(const pyb::handle& points, const char* what) {
  auto a = as_rows(points, 2, what);
  std::vector<Vec2> out(std::size_t(a.shape(0)));
  if (!out.empty())
    std::memcpy(static_cast<void*>(out.data()), a.data(), out.size() * sizeof(Vec2));
  return out;
}

Vec2 to_vec2(const pyb::handle& point, const char* what) {
  auto a = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(point);
  if (!a || a.size() != 2) throw pyb::value_error(std::string(what) + ": expected (x, y)");
  return {a.data()[0], a.data()[1]};
}

void register_document(pyb::module_& m) {
  // --- Path ------------------------------------------------------------------------------
  pyb::class_<PathRef>(
      m, "Path",
      "A chain of m cubic Bézier segments (one <curve> of a file) with colour and blur stops.\n\n"
      "A Path taken from a document (doc.paths[i]) refers to that document's path: changes\n"
      "to it change the document. dcshape.Path() makes a free path; doc.paths.append copies it.")
      .def(pyb::init([](pyb::object points) {
             PathRef r = new_path();
             r.box->doc.paths.emplace_back();
             if (!points.is_none()) r.get().points = to_vec2s(points, "points");
             return r;
           }),
           pyb::arg("points") = pyb::none(),
           "A free path with these control points ((3m+1, 2) float64, pixels), no stops.")
      .def_property(
          "points", [](const PathRef& r) { return vector_view(r.get().points, 2, r.box); },
          [](const PathRef& r, pyb::object a) { assign_rows(*r.box, r.get().points, a, 2, "points", true); },
          "(3m+1, 2) float64 view of the control points, display pixels (x right, y down); segment "
          "s\n"
          "uses rows 3s..3s+3. Writes to the array change the path. Assigning an array of the "
          "same\n"
          "length writes in place; another length replaces the storage (earlier views become "
          "invalid).")
      .def_property(
          "left_colors", [](const PathRef& r) { return vector_view(r.get().left, 4, r.box); },
          [](const PathRef& r, pyb::object a) { assign_rows(*r.box, r.get().left, a, 4, "left_colors", false); },
          "(K, 4) float64 view of the left colour stops: u (position along the path, [0, m]), r, "
          "g, b\n"
          "(each [0, 255]). Keep rows sorted by u (normalize_stops sorts them).")
      .def_property(
          "right_colors", [](const PathRef& r) { return vector_view(r.get().right, 4, r.box); },
          [](const PathRef& r, pyb::object a) { assign_rows(*r.box, r.get().right, a, 4, "right_colors", false); },
          "(K, 4) float64 view of the right colour stops: u, r, g, b (as left_colors).")
      .def_property(
          "blur", [](const PathRef& r) { return vector_view(r.get().blur, 2, r.box); },
          [](const PathRef& r, pyb::object a) { assign_rows(*r.box, r.get().blur, a, 2, "blur", false); },
          "(K, 2) float64 view of the blur stops: u ([0, m]) and sigma (canvas pixels, >= 0).")
      .def_property(
          "left_neumann", [](const PathRef& r) { return r.get().left_neumann; },
          [](const PathRef& r, bool v) { r.get().left_neumann = v; },
          "True when the left side imposes no colour (a SceneXML Neumann colour set).")
      .def_property(
          "right_neumann", [](const PathRef& r) { return r.get().right_neumann; },
          [](const PathRef& r, bool v) { r.get().right_neumann = v; },
          "As left_neumann, for the right side.")
      .def_property(
          "groups", [](const PathRef& r) { return r.get().groups; },
          [](const PathRef& r, std::vector<std::string> g) { r.get().groups = std::move(g); },
          "Names of the groups this path belongs to (a copy; assign a list to change them).")
      .def_property_readonly(
          "segment_count", [](const PathRef& r) { return r.get().segment_count(); },
          "m, the number of cubic segments (0 with fewer than 4 points).")
      .def(
          "segment",
          [](const PathRef& r, int s) {
            const Path& p = r.get();
            if (s < 0 || s >= p.segment_count())
              throw pyb::index_error("segment index out of range");
            return copy_vec2s({p.points.begin() + 3 * s, p.points.begin() + 3 * s + 4});
          },
          pyb::arg("s"),
          "The four control points of segment s in [0, m) as a (4, 2) float64 copy, pixels.")
      .def(
          "eval",
          [](const PathRef& r, double u) {
            const Vec2 p = r.get().eval(u);
            return pyb::make_tuple(p.x, p.y);
          },
          pyb::arg("u"), "The point at position u in [0, m] (clamped), pixels.")
      .def(
          "is_closed", [](const PathRef& r, double tol) { return r.get().is_closed(tol); },
          pyb::arg("tol") = 0.5,
          "True when the first and last control points are within tol pixels.")
      .def(
          "left_color",
          [](const PathRef& r, double u) {
            Rgb c = r.get().left_color(u);
            return pyb::make_tuple(c.r, c.g, c.b);
          },
          pyb::arg("u"), "The left colour (r, g, b in [0, 255]) at u, linear between stops.")
      .def(
          "right_color",
          [](const PathRef& r, double u) {
            Rgb c = r.get().right_color(u);
            return pyb::make_tuple(c.r, c.g, c.b);
          },
          pyb::arg("u"), "The right colour (r, g, b in [0, 255]) at u.")
      .def(
          "blur_at", [](const PathRef& r, double u) { return r.get().blur_at(u); }, pyb::arg("u"),
          "The blur sigma (canvas pixels) at u; 0 without blur stops.")
      .def(
          "normalize_stops", [](const PathRef& r) { r.get().normalize_stops(); },
          "Clamps every stop's u to [0, m] and sorts each stop list stably by u (views stay "
          "valid).")
      .def(
          "copy",
          [](const PathRef& r) {
            PathRef c = new_path();
            c.box->doc.paths.push_back(r.get());
            return c;
          },
          "A free copy of this path.")
      .def("__eq__", [](const PathRef& a, const PathRef& b) { return a.get() == b.get(); })
      .def("__repr__", [](const PathRef& r) {
        const Path& p = r.get();
        return "<dcshape.Path " + std::to_string(p.segment_count()) + " segments, " +
               std::to_string(p.left.size() + p.right.size()) + " colour stops, " +
               std::to_string(p.blur.size()) + " blur stops>";
      });

  // --- PathList: doc.paths ----------------------------------------------------------------
  struct PathList {
    DocPtr box;
  };
  pyb::class_<PathList>(
      m, "PathList", "The paths of a document: a sequence of Path (each refers to the document).")
      .def("__len__", [](const PathList& l) { return l.box->doc.paths.size(); })
      .def("__getitem__",
           [](const PathList& l, pyb::ssize_t i) {
             return PathRef{l.box, normalize_index(i, l.box->doc.paths.size())};
           })
      .def(
          "__delitem__",
          [](const PathList& l, pyb::ssize_t i) {
            auto& v = l.box->doc.paths;
            const int k = normalize_index(i, v.size());
            refuse_with_live_views(*l.box, "delete path " + std::to_string(k));
            check(delete_path(l.box->doc, k));  // the junctions follow
            ++l.box->structure;
          },
          "Removes a path (the later paths' indices shift down, and the junctions follow; Path objects\n"
          "refer by index). BufferError while numpy views of the document are alive.")
      .def("__iter__",
           [](const PathList& l) {
             pyb::list out;
             for (std::size_t i = 0; i < l.box->doc.paths.size(); ++i)
               out.append(PathRef{l.box, int(i)});
             return pyb::iter(out);
           })
      .def(
          "append",
          [](const PathList& l, const PathRef& p) {
            Path copy = p.get();  // before the push: p may be a path of this very list
            l.box->doc.paths.push_back(std::move(copy));
            structure_changed(*l.box);
          },
          pyb::arg("path"),
          "Appends a copy of `path`; the junction structure is then found again from the geometry.");

  // --- junctions ----------------------------------------------------------------------------
  pyb::class_<Junction>(m, "Junction", "Path ends that coincide (a copy; see Document.junctions).")
      .def_property_readonly(
          "ends",
          [](const Junction& j) {
            std::vector<std::pair<int, bool>> out;
            for (const PathEnd& e : j.ends) out.emplace_back(e.path, e.at_end);
            return out;
          },
          "[(path index, at_end)]: at_end False is point 0 (u = 0), True the last point (u = m).")
      .def_property_readonly(
          "position", [](const Junction& j) { return pyb::make_tuple(j.position.x, j.position.y); },
          "Mean of the ends' positions, pixels.")
      .def_readonly("smooth_pairs", &Junction::smooth_pairs,
                    "Pairs of indices into ends meeting smoothly (G1).")
      .def_readonly("smooth", &Junction::smooth, "True when every end belongs to a smooth pair.")
      .def("__repr__", [](const Junction& j) {
        return "<dcshape.Junction " + std::to_string(j.ends.size()) + " ends" +
               (j.smooth ? ", smooth>" : ", corner>");
      });
  pyb::class_<Joint>(m, "Joint", "The point shared by segments index-1 and index of one path.")
      .def_readonly("path", &Joint::path)
      .def_readonly("index", &Joint::index, "Its point is points[3 * index].")
      .def_readonly("smooth", &Joint::smooth)
      .def("__repr__", [](const Joint& j) {
        return "<dcshape.Joint path " + std::to_string(j.path) + " index " +
               std::to_string(j.index) + (j.smooth ? " smooth>" : " corner>");
      });

  // --- Document -----------------------------------------------------------------------------
  pyb::class_<DocumentBox, DocPtr>(
      m, "Document", "A diffusion curve image: a canvas (width x height pixels) and its paths.")
      .def(pyb::init([](int width, int height) {
             auto box = std::make_shared<DocumentBox>();
             box->doc.width = width;
             box->doc.height = height;
             return box;
           }),
           pyb::arg("width") = 0, pyb::arg("height") = 0,
           "An empty document of width x height canvas pixels.")
      .def_property(
          "width", [](const DocumentBox& b) { return b.doc.width; },
          [](DocumentBox& b, int w) { b.doc.width = w; }, "Canvas columns, pixels.")
      .def_property(
          "height", [](const DocumentBox& b) { return b.doc.height; },
          [](DocumentBox& b, int h) { b.doc.height = h; }, "Canvas rows, pixels.")
      .def_property(
          "background",
          [](const DocumentBox& b) {
            return pyb::make_tuple(b.doc.background.r, b.doc.background.g, b.doc.background.b);
          },
          [](DocumentBox& b, pyb::object colour) {
            b.doc.background = to_rgb(colour, "background");
          },
          "(r, g, b) floats 0..255: the colour of a canvas no curve crosses (what an empty\n"
          "document renders as; a traced picture without edges is this alone). (0, 0, 0) unless\n"
          "set; set from three numbers 0..255 or '#rrggbb'. Saved in CurveSetXML as\n"
          "dcshape_background=\"#rrggbb\" (channels rounded), which .dvg and .mvg cannot hold\n"
          "(save() says so).")
      .def_property_readonly(
          "paths", [](const DocPtr& b) { return PathList{b}; },
          "The paths (a sequence of Path that refer to this document).")
      .def_readonly("warnings", &DocumentBox::warnings,
                    "What loading skipped or repaired, one sentence each.")
      .def_readonly(
          "format", &DocumentBox::format,
          "The format read: 'CurveSetXML', 'SceneXML', 'dvg' or 'mvg' ('CurveSetXML' when made in code).")
      .def_readonly("junctions_stored", &DocumentBox::junctions_stored,
                    "True when the junction structure came from the file, False when found from "
                    "the geometry.")
      .def_property_readonly(
          "junctions", [](const DocumentBox& b) { return topology_of(b.doc).junctions; },
          "The junctions (list of Junction, copies): the stored structure with today's positions, "
          "or\n"
          "found from the geometry for a document made in code.")
      .def_property_readonly(
          "joints", [](const DocumentBox& b) { return topology_of(b.doc).joints; },
          "Every joint of every path (list of Joint, copies), with whether it is smooth.")
      .def(
          "find_junctions",
          [](DocumentBox& b, double distance_tolerance, double angle_tolerance_deg) {
            b.doc.junctions =
                structure_of(find_topology(b.doc, {distance_tolerance, angle_tolerance_deg}));
          },
          pyb::arg("distance_tolerance") = 0.5, pyb::arg("angle_tolerance_deg") = 5.0,
          "Finds the junction structure again from the geometry (ends within distance_tolerance "
          "pixels\n"
          "meet; tangents within angle_tolerance_deg of collinear are smooth) and keeps it.")
      .def_property_readonly(
          "segment_count", [](const DocumentBox& b) { return b.doc.segment_count(); },
          "Segments over all paths.")
      .def_property_readonly(
          "point_count",
          [](const DocumentBox& b) {
            std::size_t n = 0;
            for (const Path& p : b.doc.paths) n += p.points.size();
            return n;
          },
          "Control points over all paths.")
      .def(
          "control_bounds",
          [](const DocumentBox& b) { return bounds_tuple(b.doc.control_bounds()); },
          "((min x, min y), (max x, max y)) of every control point, pixels; None without points.")
      .def(
          "all_points",
          [](const DocumentBox& b) {
            std::vector<Vec2> all;
            for (const Path& p : b.doc.paths)
              all.insert(all.end(), p.points.begin(), p.points.end());
            return copy_vec2s(all);
          },
          "Every control point, path by path, as one (P, 2) float64 copy (the order "
          "Deformer.update uses).")
      .def(
          "set_all_points",
          [](DocumentBox& b, pyb::object points) {
            auto a = as_rows(points, 2, "points");
            std::size_t total = 0;
            for (const Path& p : b.doc.paths) total += p.points.size();
            if (std::size_t(a.shape(0)) != total)
              throw pyb::value_error("points: expected " + std::to_string(total) +
                                     " rows (the document's control points), got " +
                                     std::to_string(a.shape(0)));
            const double* src = a.data();
            for (Path& p : b.doc.paths) {
              if (!p.points.empty())
                std::memmove(static_cast<void*>(p.points.data()), src,
                             p.points.size() * sizeof(Vec2));
              src += 2 * p.points.size();
            }
          },
          pyb::arg("points"),
          "Writes (P, 2) points (as all_points or Deformer.update return them) into the paths, in "
          "place.")
      .def(
          "path_offsets",
          [](const DocumentBox& b) {
            std::vector<long long> off{0};
            for (const Path& p : b.doc.paths)
              off.push_back(off.back() + (long long)p.points.size());
            return pyb::array_t<long long>(pyb::ssize_t(off.size()), off.data());
          },
          "(#paths + 1,) int64: path i's points are rows offsets[i]:offsets[i+1] of all_points().")
      .def(
          "copy", [](const DocumentBox& b) { return std::make_shared<DocumentBox>(b); },
          "A deep copy (paths, stops, junctions, warnings).")
      .def(
          "__eq__", [](const DocumentBox& a, const DocumentBox& b) { return a.doc == b.doc; },
          "True when canvases, paths (points, stops, attributes) and junction structures are "
          "equal.")
      .def("__repr__", [](const DocumentBox& b) {
        return "<dcshape.Document " + std::to_string(b.doc.width) + "x" +
               std::to_string(b.doc.height) + ", " + std::to_string(b.doc.paths.size()) +
               " paths, " + std::to_string(b.doc.segment_count()) + " segments>";
      });

  // --- files --------------------------------------------------------------------------------
  m.def(
      "load",
      [](const std::string& path) {
        Result<LoadedDocument> r;
        {
          pyb::gil_scoped_release nogil;
          r = load_document(path);
        }
        return box_of(take(std::move(r)));
      },
      pyb::arg("path"),
      "Reads a document (CurveSetXML, SceneXML, .dvg or .mvg, detected from its content). Raises "
      "dcshape.Error\n"
      "with a message naming the file and the place. Document.warnings lists what was skipped.");
  m.def(
      "parse",
      [](pyb::bytes data, const std::string& name) {
        std::string text = data;
        Result<LoadedDocument> r;
        {
          pyb::gil_scoped_release nogil;
          r = parse_document(text, name);
        }
        return box_of(take(std::move(r)));
      },
      pyb::arg("data"), pyb::arg("name") = "<bytes>",
      "load() on bytes in memory; `name` stands for the file in messages.");
  m.def(
      "save",
      [](const DocumentBox& b, const std::string& path) {
        Result<SavedDocument> saved;
        {
          pyb::gil_scoped_release nogil;
          Result<FileFormat> named = format_for_extension(path);
          if (named && *named != FileFormat::kCurveSetXml) {
            saved = save_document_as(b.doc, path);
          } else if (Status s = save_document(b.doc, path); !s) {
            saved = s.error();
          }
        }
        return take(std::move(saved)).lost;
      },
      pyb::arg("doc"), pyb::arg("path"),
      "Writes the document atomically (the old file stays whole on failure): .dvg and .mvg in\n"
      "those formats, any other name as CurveSetXML. Returns what the format could not hold, one\n"
      "sentence each (empty for CurveSetXML). Raises dcshape.Error if the document could not be\n"
      "read back (canvas not positive, a path without 3m+1 >= 4 points, a non-finite number, a\n"
      "colour outside 0..255, a negative blur).");
}

}  // namespace dcshape::py
