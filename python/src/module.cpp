// The dcshape Python module (_dcshape, wrapped by the package dcshape/__init__.py): the
// library's documents, rendering, rigs, binding, deformation, local editing, authoring ops,
// keyframe animations and tracing.
//
// Errors: every library Error (a Result or Status that failed) is raised as dcshape.Error, a
// RuntimeError whose message is the library's verbatim ("poivron.xml:12: curve 3: ...");
// a bind or trace cancelled by its progress callable raises dcshape.Cancelled, a subclass. Bad
// arguments (wrong array shapes) raise ValueError or TypeError; an index out of range IndexError.
#include "common.h"

PYBIND11_MODULE(_dcshape, m) {
  namespace py = dcshape::py;
  m.doc() =
      "dcshape: diffusion curve images, reshaped by bounded biharmonic weights (C++ library "
      "bindings).";
  auto& error = pybind11::register_exception<py::ModuleError>(m, "Error", PyExc_RuntimeError);
  error.attr("__doc__") =
      "A failure reported by the dcshape library; str(e) is its message verbatim.";
  pybind11::object cancelled =
      pybind11::reinterpret_steal<pybind11::object>(PyErr_NewExceptionWithDoc(
          "dcshape._dcshape.Cancelled", "A bind or trace cancelled by its progress callable.",
          error.ptr(), nullptr));
  m.attr("Cancelled") = cancelled;
  m.def_submodule("_bench",
                  "C++ loops over the module's calls, the baselines of bench/python_overhead.py.");
  py::register_document(m);
  py::register_render(m);
  py::register_rig(m);
  py::register_deform(m);
  py::register_edit(m);
  py::register_animate(m);
  py::register_trace(m);
}
