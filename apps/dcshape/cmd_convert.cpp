// dcshape convert IN -o OUT: between the formats dcshape reads and writes. The input's format is
// told by its content (load_document), the output's by its extension (save_document_as): .xml
// CurveSetXML, .dvg, .mvg.
#include <filesystem>
#include <iostream>

#include "dcshape/command.h"

namespace dcshape::cli {

Runner add_convert_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "convert",
      "Convert between CurveSetXML, SceneXML (read only), .dvg and .mvg; the output's format is "
      "chosen by its extension (.xml, .dvg, .mvg)");
  struct Args {
    std::string in, out;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("IN", args->in,
                  "input file (CurveSetXML, SceneXML, .dvg or .mvg; told by its content)")
      ->required();
  cmd->add_option("-o,--output", args->out,
                  "output file, written atomically: .dvg, .mvg, or CurveSetXML for any other name (.xml)")
      ->required();
  cmd->add_flag("--json", args->json,
                "Print one JSON object on stdout: input, output, input_format, output_format, "
                "paths, segments, warnings (what reading skipped), lost (what the output format "
                "cannot hold)");
  return [args]() -> int {
    // .dvg and .mvg name those formats; any other name is CurveSetXML, as convert always wrote,
    // but an image's name is refused before the input is read (render makes images).
    if (is_image_name(args->out))
      return fail("cannot convert to '" + args->out + "': that is an image's name; dcshape render FILE -o OUT" +
                  std::filesystem::path(args->out).extension().string() +
                  " makes images (convert writes .xml, .dvg or .mvg)");
    Result<LoadedDocument> loaded = load_and_warn(args->in);
    if (!loaded) return fail(loaded.error());
    const bool named = format_for_extension(args->out).ok();
    Result<SavedDocument> saved = named ? save_document_as(loaded->document, args->out) : SavedDocument{};
    if (!saved) return fail(saved.error());
    if (!named)
      if (Status s = save_document(loaded->document, args->out); !s) return fail(s.error());
    if (args->json) {
      print_json({{"input", args->in},
                  {"output", args->out},
                  {"input_format", format_name(loaded->format)},
                  {"output_format", format_name(saved->format)},
                  {"paths", loaded->document.paths.size()},
                  {"segments", loaded->document.segment_count()},
                  {"warnings", loaded->warnings},
                  {"lost", saved->lost}});
    } else {
      for (const std::string& l : saved->lost) std::cerr << "dcshape: lost: " << l << "\n";
      std::cerr << "wrote " << args->out << " (" << format_name(saved->format) << ", "
                << loaded->document.paths.size() << " paths)\n";
    }
    return 0;
  };
}

}  // namespace dcshape::cli
