// dcshape edit FILE --drag X0,Y0:X1,Y1 ... -o OUT.xml: local shape editing from the command line.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "dcshape/command.h"
#include "dcshape/edit/local_edit.h"
#include "dcshape/render/renderer.h"

namespace dcshape::cli {

namespace {

struct Drag {
  Vec2 from, to;
};

// "X0,Y0:X1,Y1" (display pixels, x right, y down); nullopt when malformed.
std::optional<Drag> parse_drag(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) return std::nullopt;
  auto point = [](const std::string& s) -> std::optional<Vec2> {
    const std::size_t comma = s.find(',');
    if (comma == std::string::npos) return std::nullopt;
    auto number = [](const std::string& n) -> std::optional<double> {
      if (n.empty()) return std::nullopt;
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(n.c_str(), &end);
      if (end != n.c_str() + n.size() || errno != 0 || !std::isfinite(v)) return std::nullopt;
      return v;
    };
    const auto x = number(s.substr(0, comma)), y = number(s.substr(comma + 1));
    if (!x || !y) return std::nullopt;
    return Vec2{*x, *y};
  };
  const auto a = point(text.substr(0, colon)), b = point(text.substr(colon + 1));
  if (!a || !b) return std::nullopt;
  return Drag{*a, *b};
}

nlohmann::json pick_json(const Drag& d, const Pick& p) {
  nlohmann::json j{{"from", {d.from.x, d.from.y}}, {"to", {d.to.x, d.to.y}}, {"picked", std::string(to_string(p.kind))}};
  if (!p.found()) {
    for (const char* k : {"path", "segment", "t", "point", "junction", "position", "distance"}) j[k] = nullptr;
    return j;
  }
  j["path"] = p.path;
  j["segment"] = p.segment;
  j["t"] = p.t;
  j["point"] = p.point >= 0 ? nlohmann::json(p.point) : nlohmann::json(nullptr);
  j["junction"] = p.junction >= 0 ? nlohmann::json(p.junction) : nlohmann::json(nullptr);
  j["position"] = {p.position.x, p.position.y};
  j["distance"] = p.distance;
  return j;
}

std::string describe(const Pick& p) {
  if (!p.found()) return "nothing";
  char buf[160];
  if (p.point >= 0)
    std::snprintf(buf, sizeof buf, "%s, path %d, segment %d, t %.4f, control point %d",
                  std::string(to_string(p.kind)).c_str(), p.path, p.segment, p.t, p.point);
  else
    std::snprintf(buf, sizeof buf, "%s, path %d, segment %d, t %.4f",
                  std::string(to_string(p.kind)).c_str(), p.path, p.segment, p.t);
  return buf;
}

}  // namespace

Runner add_edit_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("edit", "Local shape editing: drag points of the curves (paper Section III-B)");
  struct Args {
    std::string file, out, png, mode = "follow";
    std::vector<std::string> drags;
    double radius = 8.0;
    bool json = false, allow_miss = false, break_smooth = false;
  };
  auto args = std::make_shared<Args>();
  const CLI::Validator drag_syntax(
      [](std::string& s) -> std::string {
        return parse_drag(s) ? std::string() : "'" + s + "' is not X0,Y0:X1,Y1 (four finite numbers, pixels)";
      },
      "X0,Y0:X1,Y1");
  cmd->add_option("FILE", args->file, "CurveSetXML or SceneXML file")->required();
  cmd->add_option("--drag", args->drags,
                  "drag from X0,Y0 to X1,Y1 (canvas pixels, x right, y down); repeat for several, applied in order")
      ->required()
      ->check(drag_syntax)
      ->type_name("X0,Y0:X1,Y1");
  cmd->add_option("--mode", args->mode, "follow: the grabbed curve point follows the cursor; paper: the drag moves the control point of the nearest simulation point")
      ->capture_default_str()
      ->check(CLI::IsMember({"follow", "paper"}));
  cmd->add_option("--radius", args->radius, "pick radius, canvas pixels")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("-o,--output", args->out, "output CurveSetXML (written atomically)")->required();
  cmd->add_option("--png", args->png, "also render the edited document to this PNG");
  cmd->add_flag("--allow-miss", args->allow_miss, "skip a drag that picks nothing instead of failing");
  cmd->add_flag("--break-smooth", args->break_smooth, "let edits next to a smooth joint or junction break its smoothness");
  cmd->add_flag("--json", args->json, "Print one JSON object with what each drag picked on stdout");
  return [args]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    Document& doc = loaded->document;
    History history;
    LocalEditor::Options options;
    options.pick.mode = args->mode == "paper" ? EditMode::kPaper : EditMode::kFollow;
    options.pick.radius = args->radius;
    options.drag.keep_smooth = !args->break_smooth;
    LocalEditor editor(doc, history, options);

    nlohmann::json drags = nlohmann::json::array();
    int missed = 0;
    for (std::size_t i = 0; i < args->drags.size(); ++i) {
      const Drag d = *parse_drag(args->drags[i]);  // validated by the option's check
      const Pick p = editor.begin_drag(d.from);
      if (!p.found()) {
        ++missed;
        char buf[200];
        std::snprintf(buf, sizeof buf, "drag %zu (%g,%g:%g,%g): nothing within %g px of %g,%g", i + 1,
                      d.from.x, d.from.y, d.to.x, d.to.y, args->radius, d.from.x, d.from.y);
        if (!args->allow_miss) return fail(std::string(buf) + " (nothing written; --allow-miss skips such drags)");
        std::fprintf(stderr, "dcshape: warning: %s; skipped\n", buf);
      } else {
        editor.move_drag(d.to);
        editor.end_drag();
      }
      drags.push_back(pick_json(d, p));
      if (!args->json) std::printf("drag %zu: %s\n", i + 1, describe(p).c_str());
    }

    if (Status st = save_and_warn(doc, args->out); !st) return fail(st.error());
    if (!args->png.empty()) {
      Renderer renderer;
      RenderOptions ro;
      ro.keep_work_memory = false;  // one image
      Result<Image> img = renderer.render(doc, ro);
      if (!img) return fail(args->out + ": " + img.error().message);
      if (Status st = write_png(to_rgb8(*img, &renderer.pool()), args->png, &renderer.pool()); !st) return fail(st.error());
    }
    if (args->json) {
      print_json({{"file", args->file},
                  {"output", args->out},
                  {"png", args->png.empty() ? nlohmann::json(nullptr) : nlohmann::json(args->png)},
                  {"mode", args->mode},
                  {"radius", args->radius},
                  {"missed", missed},
                  {"drags", drags}});
    } else {
      std::fprintf(stderr, "wrote %s%s%s\n", args->out.c_str(), args->png.empty() ? "" : " and ",
                   args->png.c_str());
    }
    return 0;
  };
}

}  // namespace dcshape::cli
