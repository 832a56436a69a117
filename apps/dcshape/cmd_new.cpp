// dcshape new --width W --height H -o FILE.xml: an empty document (a canvas, no paths) to draw
// on with `dcshape apply` or the editor.
#include <cstdio>

#include "dcshape/command.h"

namespace dcshape::cli {

Runner add_new_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("new", "Write an empty document: a canvas of W x H pixels and no paths");
  struct Args {
    std::string output;
    int width = 512, height = 512;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--width", args->width, "Canvas width, pixels")->capture_default_str()->check(CLI::Range(1, 65536));
  cmd->add_option("--height", args->height, "Canvas height, pixels")->capture_default_str()->check(CLI::Range(1, 65536));
  cmd->add_option("-o,--output", args->output, "The CurveSetXML file to write (atomically)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout");
  return [args]() -> int {
    Document doc;
    doc.width = args->width;
    doc.height = args->height;
    doc.junctions = JunctionStructure{};  // the paths drawn on it meet where the ops join them
    if (Status s = save_and_warn(doc, args->output); !s) return fail(s.error());
    if (args->json)
      print_json({{"output", args->output}, {"width", doc.width}, {"height", doc.height}});
    else
      std::printf("wrote         %s (%d x %d, no paths)\n", args->output.c_str(), doc.width, doc.height);
    return 0;
  };
}

}  // namespace dcshape::cli
