// dcshape group FILE (--add NAME | --remove NAME) --paths 0,3-7 -o OUT.xml: name groups of paths
// in a document (saved as each <curve>'s dcshape_groups), so that a region can be chosen again
// by name (deform --group NAME).
#include <cstdio>

#include "dcshape/command.h"
#include "dcshape/model/groups.h"

namespace dcshape::cli {

Runner add_group_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("group", "Add paths to a named group, or take them out, and write the document");
  struct Args {
    std::string file, output, add, remove, paths;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "CurveSetXML or SceneXML file")->required();
  auto* add = cmd->add_option("--add", args->add, "Put --paths into the group of this name (made if new)");
  auto* rem = cmd->add_option("--remove", args->remove, "Take --paths out of the group of this name");
  add->excludes(rem);
  cmd->add_option("--paths", args->paths, "The paths (indices from 0, e.g. 0,3-7)")->required();
  cmd->add_option("-o,--output", args->output, "Write the CurveSetXML here (atomically)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout");
  return [args]() -> int {
    if (args->add.empty() && args->remove.empty()) {
      std::fprintf(stderr, "dcshape: error: group: give --add NAME or --remove NAME\n");
      return kExitUsage;
    }
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    Document doc = loaded->document;
    Result<Selection> paths = parse_selection(args->paths, int(doc.paths.size()), "--paths");
    if (!paths) return fail(args->file + ": " + paths.error().message);
    const std::string name = args->add.empty() ? args->remove : args->add;
    if (!args->add.empty()) {
      if (Status s = add_to_group(doc, *paths, name); !s) return fail(args->file + ": " + s.error().message);
    } else {
      remove_from_group(doc, *paths, name);
    }
    if (Status s = save_and_warn(doc, args->output); !s) return fail(s.error());
    const Selection now = group_paths(doc, name);
    if (args->json) {
      print_json({{"file", args->file}, {"output", args->output}, {"group", name}, {"paths", now},
                  {"selection", format_selection(now)}});
    } else {
      std::printf("group         %s: paths %s\n", name.c_str(), now.empty() ? "(none)" : format_selection(now).c_str());
      std::printf("wrote         %s\n", args->output.c_str());
    }
    return 0;
  };
}

}  // namespace dcshape::cli
