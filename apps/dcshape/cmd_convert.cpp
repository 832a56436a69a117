// dcshape convert IN -o OUT: between the formats dcshape reads and writes.
#include <iostream>

#include "dcshape/command.h"

namespace dcshape::cli {

Runner add_convert_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "convert", "Convert a CurveSetXML or SceneXML file to CurveSetXML (the format dcshape writes)");
  struct Args {
    std::string in, out;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("IN", args->in, "input file (CurveSetXML or SceneXML)")->required();
  cmd->add_option("-o,--output", args->out, "output CurveSetXML file (written atomically)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout");
  return [args]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->in);
    if (!loaded) return fail(loaded.error());
    if (Status s = save_document(loaded->document, args->out); !s) return fail(s.error());
    if (args->json) {
      print_json({{"input", args->in},
                  {"output", args->out},
                  {"paths", loaded->document.paths.size()},
                  {"segments", loaded->document.segment_count()},
                  {"warnings", loaded->warnings}});
    } else {
      std::cerr << "wrote " << args->out << " (" << loaded->document.paths.size() << " paths)\n";
    }
    return 0;
  };
}

}  // namespace dcshape::cli
