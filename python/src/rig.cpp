// Rigs (model/rig.h): point handles, pins, cages, regions; the rig file (formats/rig_json.h); the
// preset rigs of `dcshape rig init` (model/rig_presets.h); the handles' affine transforms.
//
// Index: transforms <-> arrays · PointHandle · Cage · Rig · files · presets and checks.
//
// Rig, PointHandle and Cage are values: rig.handles and rig.cage return copies; change one and
// assign it back (rig.handles = hs), or use set_handle.
#include "common.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/mesh/domain.h"
#include "dcshape/model/rig_presets.h"

namespace dcshape::py {

void to_affines(const pyb::handle& transforms, const char* what, std::vector<Affine2>& out) {
  auto a = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(transforms);
  if (!a || a.ndim() != 3 || a.shape(2) != 3 || (a.shape(1) != 2 && a.shape(1) != 3))
    throw pyb::value_error(std::string(what) +
                           ": expected an (H, 2, 3) or (H, 3, 3) array of affine matrices");
  const pyb::ssize_t h = a.shape(0), rows = a.shape(1);
  const double* m = a.data();
  out.resize(std::size_t(h));
  for (pyb::ssize_t i = 0; i < h; ++i, m += rows * 3) {
    if (rows == 3 && (m[6] != 0.0 || m[7] != 0.0 || m[8] != 1.0))
      throw pyb::value_error(std::string(what) + "[" + std::to_string(i) +
                             "]: the last row of a 3 x 3 affine matrix must be (0, 0, 1)");
    out[std::size_t(i)] = Affine2::from_matrix(m[0], m[1], m[3], m[4], m[2], m[5]);
  }
}

std::vector<Affine2> to_affines(const pyb::handle& transforms, const char* what) {
  std::vector<Affine2> out;
  to_affines(transforms, what, out);
  return out;
}

pyb::array_t<double> affine_matrices(const std::vector<Affine2>& transforms) {
  pyb::array_t<double> out(std::vector<pyb::ssize_t>{pyb::ssize_t(transforms.size()), 2, 3});
  double* m = out.mutable_data();
  for (const Affine2& t : transforms) {
    // Re(a p + c conj p) = (Re a + Re c) x + (Im c - Im a) y; Im = (Im a + Im c) x + (Re a - Re c)
    // y.
    m[0] = t.a.real() + t.c.real();
    m[1] = t.c.imag() - t.a.imag();
    m[2] = t.b.real();
    m[3] = t.a.imag() + t.c.imag();
    m[4] = t.a.real() - t.c.real();
    m[5] = t.b.imag();
    m += 6;
  }
  return out;
}

namespace {

pyb::tuple xy(Vec2 p) { return pyb::make_tuple(p.x, p.y); }

}  // namespace

void register_rig(pyb::module_& m) {
  pyb::class_<PointHandle>(
      m, "PointHandle",
      "A point handle: T p = R(rotate_deg) * scale * (p - rest) + rest + translate (pixels);\n"
      "a pin never moves (its transform is the identity).")
      .def(pyb::init([](pyb::object rest, pyb::object translate, double rotate_deg, double scale,
                        bool pin) {
             PointHandle h;
             h.rest = to_vec2(rest, "rest");
             h.translate = to_vec2(translate, "translate");
             h.rotate_deg = rotate_deg;
             h.scale = scale;
             h.pin = pin;
             return h;
           }),
           pyb::arg("rest"), pyb::arg("translate") = pyb::make_tuple(0.0, 0.0),
           pyb::arg("rotate_deg") = 0.0, pyb::arg("scale") = 1.0, pyb::arg("pin") = false,
           "rest (x, y) and translate (dx, dy), pixels; rotate_deg, degrees; scale > 0; pin: never moves.")
      .def_property(
          "rest", [](const PointHandle& h) { return xy(h.rest); },
          [](PointHandle& h, pyb::object p) { h.rest = to_vec2(p, "rest"); },
          "(x, y) at rest, pixels.")
      .def_property(
          "translate", [](const PointHandle& h) { return xy(h.translate); },
          [](PointHandle& h, pyb::object p) { h.translate = to_vec2(p, "translate"); },
          "(dx, dy), pixels.")
      .def_readwrite("rotate_deg", &PointHandle::rotate_deg,
                     "Degrees; positive turns clockwise on screen (y down).")
      .def_readwrite("scale", &PointHandle::scale, "Uniform scale about rest.")
      .def_readwrite("pin", &PointHandle::pin, "A pin: a handle that never moves.")
      .def(
          "apply", [](const PointHandle& h, pyb::object p) { return xy(h.apply(to_vec2(p, "p"))); },
          pyb::arg("p"), "T p for a point (x, y), pixels.")
      .def("__repr__", [](const PointHandle& h) {
        return "<dcshape.PointHandle rest (" + std::to_string(h.rest.x) + ", " +
               std::to_string(h.rest.y) + ")" + (h.pin ? " pin>" : ">");
      });

  pyb::class_<Cage>(m, "Cage",
                    "A closed polygon (vertex i joined to i+1, the last to the first), pixels.")
      .def(pyb::init([](pyb::object rest, pyb::object target) {
             Cage c;
             c.rest = to_vec2s(rest, "rest");
             if (!target.is_none()) c.target = to_vec2s(target, "target");
             return c;
           }),
           pyb::arg("rest"), pyb::arg("target") = pyb::none(),
           "rest: (C, 2) vertices, pixels, in order; target: (C, 2) posed vertices (None: at rest).")
      .def_property(
          "rest", [](const Cage& c) { return copy_vec2s(c.rest); },
          [](Cage& c, pyb::object a) { c.rest = to_vec2s(a, "rest"); },
          "(C, 2) float64 copy of the rest vertices.")
      .def_property(
          "target", [](const Cage& c) { return copy_vec2s(c.target); },
          [](Cage& c, pyb::object a) { c.target = to_vec2s(a, "target"); },
          "(C, 2) float64 copy of the deformed vertices ((0, 2): the same as rest).");

  pyb::class_<Rig>(
      m, "Rig",
      "Point handles and/or a cage, and the region of paths they bind. Weight functions are\n"
      "ordered cage vertices first, then point handles (handle_count of them).")
      .def(pyb::init(
               [](std::vector<PointHandle> handles, pyb::object cage, std::vector<int> region) {
                 Rig r;
                 r.handles = std::move(handles);
                 if (!cage.is_none()) r.cage = cage.cast<Cage>();
                 r.region = std::move(region);
                 return r;
               }),
           pyb::arg("handles") = std::vector<PointHandle>{}, pyb::arg("cage") = pyb::none(),
           pyb::arg("region") = std::vector<int>{})
      .def_readwrite("handles", &Rig::handles,
                     "The point handles (a list of copies: change one, then assign the list back).")
      .def_readwrite("cage", &Rig::cage, "The cage (a copy; empty rest: no cage).")
      .def_readwrite("region", &Rig::region,
                     "Indices of the paths the rig binds and deforms; empty: every path.")
      .def(
          "set_handle",
          [](Rig& r, int i, pyb::object translate, pyb::object rotate_deg, pyb::object scale) {
            if (i < 0 || std::size_t(i) >= r.handles.size())
              throw pyb::index_error("handle index out of range");
            PointHandle& h = r.handles[std::size_t(i)];
            if (!translate.is_none()) h.translate = to_vec2(translate, "translate");
            if (!rotate_deg.is_none()) h.rotate_deg = rotate_deg.cast<double>();
            if (!scale.is_none()) h.scale = scale.cast<double>();
          },
          pyb::arg("i"), pyb::kw_only(), pyb::arg("translate") = pyb::none(),
          pyb::arg("rotate_deg") = pyb::none(), pyb::arg("scale") = pyb::none(),
          "Poses point handle i in place (the arguments given).")
      .def_property_readonly("handle_count", &Rig::handle_count,
                             "Weight functions: cage vertices + point handles.")
      .def_property_readonly("has_cage", &Rig::has_cage, "True when the rig has a cage (its vertices are weight functions 0..).")
      .def(
          "handle_rest",
          [](const Rig& r, int i) {
            if (i < 0 || i >= r.handle_count()) throw pyb::index_error("handle index out of range");
            return xy(r.handle_rest(i));
          },
          pyb::arg("i"), "Rest position of weight function i (cage vertices first), pixels.")
      .def(
          "transforms", [](const Rig& r) { return affine_matrices(handle_transforms(r)); },
          "(handle_count, 2, 3) float64: each weight function's affine map [[m00, m01, tx], [m10, "
          "m11, ty]]\n"
          "(pixels) as posed: a cage vertex translates by target - rest, a point handle applies "
          "its\n"
          "rotate/scale about rest and its translate, a pin the identity. Deformer.update takes "
          "it.")
      .def(
          "to_json", [](const Rig& r) { return write_rig(r); },
          "The rig file's JSON text (unknown fields kept).")
      .def("__repr__", [](const Rig& r) {
        return "<dcshape.Rig " + std::to_string(r.handles.size()) + " point handles, " +
               std::to_string(r.cage.rest.size()) + " cage vertices>";
      });

  m.def(
      "load_rig", [](const std::string& path) { return take(read_rig(path)); }, pyb::arg("path"),
      "Reads a rig file (JSON, display pixels). Raises dcshape.Error naming the file and the "
      "field\n"
      "(\"rig.json: handles[2].rest: expected [x, y] numbers\").");
  m.def(
      "parse_rig",
      [](const std::string& text, const std::string& name) { return take(parse_rig(text, name)); },
      pyb::arg("text"), pyb::arg("name") = "rig",
      "Parses a rig file's text; `name` is used in messages.");
  m.def(
      "save_rig",
      [](const Rig& rig, const std::string& path) {
        check(write_file_atomically(path, write_rig(rig)));
      },
      pyb::arg("rig"), pyb::arg("path"), "Writes the rig file atomically.");
  m.def(
      "check_rig",
      [](const DocumentBox& doc, const Rig& rig, double margin, const std::string& name) {
        DomainOptions o;
        o.margin = margin;
        check(check_region(rig.region, doc.doc, name));
        take(make_domain(doc.doc, rig, o, name));
      },
      pyb::arg("doc"), pyb::arg("rig"), pyb::arg("margin") = 10.0, pyb::arg("name") = "rig",
      "Raises dcshape.Error unless the rig can be bound to doc (what `dcshape rig init` checks): "
      "a\n"
      "valid region, a simple cage of >= 3 vertices, handles inside the domain (the cage, or the\n"
      "canvas and paths' box plus `margin` pixels), no two handles within 0.001 px.");
  m.def(
      "grid_handles",
      [](const DocumentBox& d, int n, unsigned seed) { return grid_handles(d.doc, n, seed); },
      pyb::arg("doc"), pyb::arg("m"), pyb::arg("seed") = 42u,
      "m point handles on a jittered grid over the control points' box shrunk by 10 % a side\n"
      "(`dcshape rig init --grid`; deterministic for a seed).");
  m.def(
      "random_handles",
      [](const DocumentBox& d, int n, unsigned seed) { return random_handles(d.doc, n, seed); },
      pyb::arg("doc"), pyb::arg("m"), pyb::arg("seed") = 42u,
      "m point handles uniform over the control points' box.");
  m.def(
      "cluster_handles",
      [](const DocumentBox& d, int n, unsigned seed) { return cluster_handles(d.doc, n, seed); },
      pyb::arg("doc"), pyb::arg("m"), pyb::arg("seed") = 42u,
      "m point handles uniform over a centred box of a tenth of the control points' box's area.");
  m.def(
      "ellipse_cage",
      [](const DocumentBox& d, int n, double margin) { return ellipse_cage(d.doc, n, margin); },
      pyb::arg("doc"), pyb::arg("n"), pyb::arg("margin") = 10.0,
      "A cage of n >= 3 vertices on an ellipse around the paths (`dcshape rig init "
      "--ellipse-cage`).");
  m.def(
      "default_cage",
      [](const DocumentBox& d, double g) {
        Box2 box = d.doc.control_bounds();
        if (box.empty()) {
          box.add(Vec2{0, 0});
          box.add(Vec2{double(d.doc.width), double(d.doc.height)});
        }
        Rig rig;
        rig.cage.rest = {box.min - Vec2{g, g},
                         {box.max.x + g, box.min.y - g},
                         box.max + Vec2{g, g},
                         {box.min.x - g, box.max.y + g}};
        rig.cage.target = rig.cage.rest;
        return rig;
      },
      pyb::arg("doc"), pyb::arg("margin") = 10.0,
      "A rig of one rectangular cage around all paths plus `margin` pixels (`dcshape rig init "
      "--default-cage`).");
}

}  // namespace dcshape::py
