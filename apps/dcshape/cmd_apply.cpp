// dcshape apply FILE --ops OPS.json -o OUT.xml [--json]: run a batch of authoring operations
// (formats/ops_json.h: draw paths, colour them, split, merge, join, reverse, duplicate, delete)
// on a document and write the result; nothing is written if any op fails.
#include <cstdio>

#include "dcshape/command.h"
#include "dcshape/formats/ops_json.h"

namespace dcshape::cli {

Runner add_apply_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("apply", "Apply a batch of authoring operations (JSON) to a document and write it");
  struct Args {
    std::string file, ops, output;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "CurveSetXML or SceneXML file (dcshape new makes an empty one)")->required();
  cmd->add_option("--ops", args->ops, "The operations: {\"version\": 1, \"ops\": [...]} (docs/reference.md)")->required();
  cmd->add_option("-o,--output", args->output, "Write the CurveSetXML here (atomically)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout: what each op made");
  return [args]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    Document doc = loaded->document;
    Result<std::vector<AuthoringOp>> ops = read_ops(args->ops);
    if (!ops) return fail(ops.error());
    Result<nlohmann::json> report = apply_ops(doc, *ops, args->ops);
    if (!report) return fail(report.error());
    if (Status s = save_and_warn(doc, args->output); !s) return fail(s.error());
    if (args->json) {
      print_json({{"file", args->file}, {"ops", args->ops}, {"output", args->output}, {"applied", ops->size()},
                  {"paths", doc.paths.size()}, {"segments", doc.segment_count()}, {"results", *report}});
    } else {
      std::printf("applied       %zu ops from %s: %zu paths, %d segments\n", ops->size(), args->ops.c_str(),
                  doc.paths.size(), doc.segment_count());
      std::printf("wrote         %s\n", args->output.c_str());
    }
    return 0;
  };
}

}  // namespace dcshape::cli
