// dcshape rig init FILE (--points x,y ... | --cage x,y ... | --default-cage | --grid N | --ellipse-cage N)
//   [--pin x,y ...] [--region 0,3-7] [--margin PX] -o RIG.json
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "dcshape/command.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/mesh/domain.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/model/selection.h"

namespace dcshape::cli {

namespace {

bool parse_point(const std::string& s, Vec2& p) {
  char comma = 0;
  std::istringstream in(s);
  if (!(in >> p.x >> comma >> p.y) || comma != ',') return false;
  in >> std::ws;
  return in.eof() && is_finite(p);
}

}  // namespace

Runner add_rig_command(CLI::App& app) {
  auto* rig_cmd = app.add_subcommand("rig", "Make rig files (point handles or a cage)");
  rig_cmd->require_subcommand(1);
  auto* cmd = rig_cmd->add_subcommand("init", "Write a rig with point handles, a cage, or a default cage");
  struct Args {
    std::string file, output;
    std::vector<std::string> points, cage, pins;
    std::string region, group;
    bool default_cage = false;
    double margin = 10.0;
    int grid = 0, ellipse = 0, random = 0, cluster = 0;
    unsigned seed = 42;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "The document the rig is for")->required();
  auto* pts = cmd->add_option("--points", args->points, "Point handles x,y (pixels) ...");
  auto* cage = cmd->add_option("--cage", args->cage, "Cage vertices x,y (pixels) ..., in order");
  auto* def = cmd->add_flag("--default-cage", args->default_cage, "A rectangle around all paths");
  auto* grid = cmd->add_option("--grid", args->grid,
                               "N point handles on a jittered grid over the paths (deterministic, --seed)")
                   ->check(CLI::Range(1, 10000));
  auto* ell = cmd->add_option("--ellipse-cage", args->ellipse, "A cage of N vertices on an ellipse around the paths")
                  ->check(CLI::Range(3, 10000));
  auto* rnd = cmd->add_option("--random", args->random,
                              "N point handles uniform over the paths' box (deterministic, --seed)")
                  ->check(CLI::Range(1, 10000));
  auto* clu = cmd->add_option("--cluster", args->cluster,
                              "N point handles uniform over a box of a tenth of the paths' box's area, centred "
                              "(deterministic, --seed)")
                  ->check(CLI::Range(1, 10000));
  cmd->add_option("--pin", args->pins,
                  "Pins x,y (pixels) ...: handles that never move and hold the curves around them");
  auto* region = cmd->add_option("--region", args->region, "The paths the rig binds and deforms (indices from 0, e.g. 0,3-7)");
  cmd->add_option("--group", args->group, "The region is this group's paths (see `dcshape group`)")->excludes(region);
  cmd->add_option("--seed", args->seed, "Seed of --grid's jitter, --random and --cluster")->capture_default_str();
  cmd->add_option("--margin", args->margin, "Default cage: margin around the paths, pixels")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Rig file to write")->required();
  pts->excludes(cage)->excludes(def)->excludes(grid)->excludes(ell)->excludes(rnd)->excludes(clu);
  cage->excludes(def)->excludes(grid)->excludes(ell);
  def->excludes(grid)->excludes(ell);
  grid->excludes(ell)->excludes(rnd)->excludes(clu);
  rnd->excludes(clu);
  return [args]() -> int {
    if (args->points.empty() && args->cage.empty() && !args->default_cage && args->grid == 0 && args->ellipse == 0 &&
        args->random == 0 && args->cluster == 0) {
      std::fprintf(stderr,
                   "dcshape: error: rig init: give --points, --cage, --default-cage, --grid, --random, --cluster or "
                   "--ellipse-cage (and --pin for pins beside them)\n");
      return kExitUsage;
    }
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    const Document& doc = loaded->document;
    Rig rig;
    for (const std::string& s : args->points) {
      PointHandle h;
      if (!parse_point(s, h.rest)) {
        std::fprintf(stderr, "dcshape: error: --points: '%s' is not x,y\n", s.c_str());
        return kExitUsage;
      }
      rig.handles.push_back(h);
    }
    for (const std::string& s : args->cage) {
      Vec2 p;
      if (!parse_point(s, p)) {
        std::fprintf(stderr, "dcshape: error: --cage: '%s' is not x,y\n", s.c_str());
        return kExitUsage;
      }
      rig.cage.rest.push_back(p);
    }
    if (args->default_cage) {
      Box2 box = doc.control_bounds();
      if (box.empty()) {
        box.add(Vec2{0, 0});
        box.add(Vec2{double(doc.width), double(doc.height)});
      }
      const double g = args->margin;
      rig.cage.rest = {box.min - Vec2{g, g}, {box.max.x + g, box.min.y - g}, box.max + Vec2{g, g},
                       {box.min.x - g, box.max.y + g}};
    }
    if (args->grid > 0) rig.handles = grid_handles(doc, args->grid, args->seed).handles;
    if (args->random > 0) rig.handles = random_handles(doc, args->random, args->seed).handles;
    if (args->cluster > 0) rig.handles = cluster_handles(doc, args->cluster, args->seed).handles;
    if (args->ellipse > 0) rig.cage = ellipse_cage(doc, args->ellipse, args->margin).cage;
    for (const std::string& s : args->pins) {
      PointHandle h;
      h.pin = true;
      if (!parse_point(s, h.rest)) {
        std::fprintf(stderr, "dcshape: error: --pin: '%s' is not x,y\n", s.c_str());
        return kExitUsage;
      }
      rig.handles.push_back(h);
    }
    if (Status s = set_region(rig, args->region, doc, args->group); !s) return fail(args->file + ": " + s.error().message);
    rig.cage.target = rig.cage.rest;
    DomainOptions dopt;
    dopt.margin = args->margin;
    Result<Domain> dom = make_domain(doc, rig, dopt, args->output);
    if (!dom) return fail(dom.error());
    Status s = write_file_atomically(args->output, write_rig(rig));
    if (!s) return fail(s.error());
    const auto pins = std::count_if(rig.handles.begin(), rig.handles.end(), [](const PointHandle& h) { return h.pin; });
    std::printf("rig           %s: %zu point handles (%ld %s), %zu cage vertices%s%s\n", args->output.c_str(),
                rig.handles.size(), long(pins), pins == 1 ? "pin" : "pins", rig.cage.rest.size(), rig.region.empty() ? "" : ", region ",
                format_selection(rig.region).c_str());
    return 0;
  };
}

}  // namespace dcshape::cli
