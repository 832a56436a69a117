// Writing a BindMesh for inspection: Wavefront OBJ (z = 0) and SVG (triangles, constrained
// vertices, handles). Both return text; the caller writes it (write_file_atomically).
#pragma once

#include <string>

#include "dcshape/mesh/bind_mesh.h"

namespace dcshape {

/// "v x y 0" per vertex, "f a b c" (1-based) per triangle, display pixels (y down, as in the
/// document; a viewer with y up shows it mirrored).
std::string mesh_to_obj(const BindMesh& mesh);

/// An SVG over the domain's bounding box: triangles in grey, curve-sample vertices in blue,
/// cage vertices / boundary in green, handles as red discs with their index.
std::string mesh_to_svg(const BindMesh& mesh);

}  // namespace dcshape
