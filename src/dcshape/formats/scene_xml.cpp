// SceneXML reading: the shared <curve> reader with SceneXML's layout and conventions, plus a
// report of the parts of a scene that the document model cannot hold.
#include "dcshape/formats/scene_xml.h"

#include <string>

namespace dcshape {

namespace {

// "skipped 12 Poisson curves (not supported)"; nothing for an empty set.
void report(SceneReadReport& out, const detail::SkippedElement& e) {
  auto counted = [&](const char* one, const char* many) {
    if (e.children == 0) return;
    out.skipped.push_back("skipped " + std::to_string(e.children) + " " +
                          (e.children == 1 ? one : many) + " (not supported)");
  };
  if (e.name == "poisson_curve_set") {
    counted("Poisson curve", "Poisson curves");
  } else if (e.name == "mesh_set") {
    counted("gradient mesh", "gradient meshes");
  } else {
    out.skipped.push_back("skipped <" + e.name + "> at line " + std::to_string(e.line) +
                          " (unknown element)");
  }
}

}  // namespace

Result<SceneDocument> parse_scene_xml(std::string_view text, const std::string& name,
                                      const ReadLimits& limits) {
  detail::CurveFileLayout layout;
  layout.format = "SceneXML";
  layout.root = "scene";
  layout.curve_set = "curve_set";
  // x is the column, colours are in true order, and a set named left is on the viewer's right
  // when walking along the path on a y-down screen.
  layout.conventions = {.x_is_row = false, .red_blue_swapped = false, .left_right_swapped = true};

  Result<detail::CurveFile> file = detail::parse_curve_file(text, name, limits, layout);
  if (!file) return file.error();
  SceneDocument out;
  out.document = std::move(file->document);
  for (const detail::SkippedElement& e : file->skipped) report(out.report, e);
  return out;
}

}  // namespace dcshape
