// dcshape info FILE [--json]: what a document holds.
#include <cstdio>
#include <iostream>

#include "dcshape/command.h"
#include "dcshape/model/groups.h"
#include "dcshape/model/junctions.h"

namespace dcshape::cli {

Runner add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print a document's canvas, paths, segments, junctions and stops");
  struct Args {
    std::string file;
    bool json = false;
    double junction_tolerance = 0.5;
    double angle_tolerance = 5.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "CurveSetXML or SceneXML file")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout");
  // Given, they find the junctions from the geometry again; otherwise the document's own
  // structure is reported (stored in a file dcshape wrote, else found on load).
  auto* jt = cmd->add_option("--junction-tolerance", args->junction_tolerance,
                             "Find junctions again from the geometry: endpoints closer than this (pixels) meet")
                 ->capture_default_str();
  auto* at = cmd->add_option("--angle-tolerance", args->angle_tolerance,
                             "Find junctions again from the geometry: tangents within this angle (degrees) of "
                             "collinear are smooth")
                 ->capture_default_str();
  return [args, jt, at]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    const Document& doc = loaded->document;
    JunctionOptions jo;
    jo.distance_tolerance = args->junction_tolerance;
    jo.angle_tolerance_deg = args->angle_tolerance;
    const bool redetect = jt->count() > 0 || at->count() > 0;
    const Topology topo = redetect ? find_topology(doc, jo) : topology_of(doc, jo);
    const char* junctions_from = redetect ? "geometry" : loaded->junctions_stored ? "file" : "geometry on load";
    std::size_t left = 0, right = 0;
    for (const Path& p : doc.paths) {
      left += p.left.size();
      right += p.right.size();
    }
    const Box2 box = doc.control_bounds();
    const int closed = doc.closed_path_count(jo.distance_tolerance);
    const char* format = format_name(loaded->format);
    if (args->json) {
      nlohmann::json j;
      j["file"] = args->file;
      j["format"] = format;
      j["width"] = doc.width;
      j["height"] = doc.height;
      j["paths"] = doc.paths.size();
      j["segments"] = doc.segment_count();
      j["closed_paths"] = closed;
      j["junctions"] = topo.junctions.size();
      j["smooth_junctions"] = topo.smooth_junction_count();
      j["corner_junctions"] = topo.corner_junction_count();
      j["joints"] = topo.joints.size();
      j["smooth_joints"] = topo.smooth_joint_count();
      j["junctions_from"] = junctions_from;
      j["color_stops"] = left + right;
      j["left_color_stops"] = left;
      j["right_color_stops"] = right;
      j["blur_stops"] = doc.blur_stop_count();
      if (box.empty()) {
        j["bounds"] = nullptr;
      } else {
        j["bounds"] = {{"min", {box.min.x, box.min.y}}, {"max", {box.max.x, box.max.y}}};
      }
      nlohmann::json groups = nlohmann::json::array();
      for (const std::string& g : group_names(doc)) {
        const Selection paths = group_paths(doc, g);
        groups.push_back({{"name", g}, {"paths", paths}, {"selection", format_selection(paths)}});
      }
      j["groups"] = groups;
      j["warnings"] = loaded->warnings;
      print_json(j);
      return 0;
    }
    std::printf("file          %s (%s)\n", args->file.c_str(), format);
    std::printf("canvas        %d x %d px\n", doc.width, doc.height);
    std::printf("paths         %zu (%d closed)\n", doc.paths.size(), closed);
    std::printf("segments      %d\n", doc.segment_count());
    std::printf("junctions     %zu (%d smooth, %d corner; from the %s)\n", topo.junctions.size(),
                topo.smooth_junction_count(), topo.corner_junction_count(), junctions_from);
    std::printf("joints        %zu (%d smooth, %zu corner)\n", topo.joints.size(),
                topo.smooth_joint_count(), topo.joints.size() - std::size_t(topo.smooth_joint_count()));
    std::printf("colour stops  %zu (%zu left, %zu right)\n", left + right, left, right);
    std::printf("blur stops    %zu\n", doc.blur_stop_count());
    for (const std::string& g : group_names(doc))
      std::printf("group         %s: paths %s\n", g.c_str(), format_selection(group_paths(doc, g)).c_str());
    if (!box.empty())
      std::printf("bounds        x %.2f .. %.2f, y %.2f .. %.2f (control points, display px)\n",
                  box.min.x, box.max.x, box.min.y, box.max.y);
    return 0;
  };
}

}  // namespace dcshape::cli
