// What every part of the Python module shares: the exception that carries a library Error, the
// document box Python objects share, and (N, 2) float64 views of std::vector<Vec2>-like storage.
//
// Index: ModuleError / raise / check · DocumentBox · PathRef · views (vec2_view, rows_view) and
// copies (to_vec2s) · to_rgb · rgb8_array · the registration functions of each part (module.cpp
// calls them).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcshape/deform/affine.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/document.h"
#include "dcshape/model/vec2.h"
#include "dcshape/render/image.h"
#include "dcshape/util/result.h"
#include "dcshape/weights/binding.h"

namespace dcshape::py {

namespace pyb = pybind11;

/// Thrown for a library Error; registered as dcshape.Error (a RuntimeError) with the message
/// verbatim.
struct ModuleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void raise(const Error& e) { throw ModuleError(e.message); }
inline void check(const Status& s) {
  if (!s) raise(s.error());
}
template <class T>
T take(Result<T>&& r) {
  if (!r) raise(r.error());
  return std::move(r).value();
}

/// What a Python Document owns: the C++ document and what loading it said. Paths, views and
/// local editors hold a shared_ptr to it, so it lives as long as any of them.
struct DocumentBox {
  Document doc;
  std::vector<std::string> warnings;
  std::string format = "CurveSetXML";
  bool junctions_stored = false;
  /// numpy views of this document's points and stops now alive (counted with the GIL held).
  /// While any is, nothing may free their storage: a length change or a path's deletion raises
  /// BufferError (as a bytearray with exported buffers does).
  int live_views = 0;
  /// Bumped by every change of which paths exist or how many points one has, so that a
  /// LocalEditor knows its picker and its history's indices are stale.
  std::uint64_t structure = 0;
};
using DocPtr = std::shared_ptr<DocumentBox>;

/// A Python Path: a path of a document by index. A Path made in Python (dcshape.Path()) owns a
/// document of its own with that one path.
struct PathRef {
  DocPtr box;
  int index = 0;
  Path& get() const;  // IndexError when the document no longer has that path
};

/// An (n, cols) float64 array over `data` (n·cols doubles, rows contiguous) kept alive by
/// `owner` (any shared_ptr), writable unless `readonly`.
template <class Owner>
pyb::array_t<double> rows_view(double* data, std::size_t n, std::size_t cols,
                               std::shared_ptr<Owner> owner, bool readonly = false) {
  auto* keep = new std::shared_ptr<Owner>(std::move(owner));
  pyb::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Owner>*>(p); });
  pyb::array_t<double> a({n, cols}, {cols * sizeof(double), sizeof(double)}, data, base);
  if (readonly)
    pyb::detail::array_proxy(a.ptr())->flags &= ~pyb::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A Python Binding: a binding and the report of the bind that made it.
struct PyBinding {
  std::shared_ptr<const Binding> binding;
  BindReport report;
  bool from_cache = false;
};

/// Raises BufferError when numpy views of `box`'s points or stops are alive: `change` (e.g.
/// "delete path 3") would free storage they point into.
void refuse_with_live_views(const DocumentBox& box, const std::string& change);

/// An (H, W, C) float32 array over `owner`'s pixels, keeping it alive; writable unless `readonly`.
pyb::array_t<float> image_view(const std::shared_ptr<Image>& owner, bool readonly);

/// An (H, W, C) uint8 array that owns `img`'s pixels (moved in, no copy).
pyb::array_t<std::uint8_t> rgb8_array(Image8&& img);

/// A new Python Document holding `doc` (format CurveSetXML, no warnings).
DocPtr box_of_document(Document doc);

/// A colour given as (r, g, b), numbers 0..255, or "#rrggbb" (as the CLI's --background); `what`
/// names the argument in errors (ValueError out of range, TypeError not a colour).
Rgb to_rgb(const pyb::handle& colour, const char* what);

/// Points as an (N, 2) float64 array (a copy) and back. `what` names the argument in errors.
pyb::array_t<double> copy_vec2s(const std::vector<Vec2>& points);
std::vector<Vec2> to_vec2s(const pyb::handle& points, const char* what);
Vec2 to_vec2(const pyb::handle& point, const char* what);

/// Per-handle affine transforms from an (H, 2, 3) or (H, 3, 3) array ([[m00, m01, tx], [m10, m11,
/// ty], ([0, 0, 1])]: (x, y) -> (m00 x + m01 y + tx, m10 x + m11 y + ty), pixels), and back as
/// (H, 2, 3).
std::vector<Affine2> to_affines(const pyb::handle& transforms, const char* what);
void to_affines(const pyb::handle& transforms, const char* what, std::vector<Affine2>& out);
pyb::array_t<double> affine_matrices(const std::vector<Affine2>& transforms);

void register_document(pyb::module_& m);
void register_render(pyb::module_& m);
void register_rig(pyb::module_& m);
void register_deform(pyb::module_& m);
void register_edit(pyb::module_& m);
void register_animate(pyb::module_& m);
void register_trace(pyb::module_& m);

}  // namespace dcshape::py
