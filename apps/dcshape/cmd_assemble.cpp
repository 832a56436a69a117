// dcshape assemble PART... -o OUT.png: one PNG from the parts `dcshape render --tiles K/N` made.
#include <iostream>

#include "dcshape/command.h"
#include "dcshape/render/tiled_render.h"

namespace dcshape::cli {

Runner add_assemble_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("assemble", "Join the part PNGs of `dcshape render --tiles K/N` into one PNG");
  struct Args {
    std::vector<std::string> parts;
    std::string out;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("PART", args->parts, "part PNGs, in any order (all N shares of one render)")->required();
  cmd->add_option("-o,--output", args->out, "output PNG (written atomically, row by row)")->required();
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  return [args]() -> int {
    ThreadPool pool(args->threads);
    if (Status s = assemble_parts(args->parts, args->out, &pool); !s) return fail(s.error().message + " (" + args->out + " was not written)");
    std::cerr << "wrote " << args->out << " from " << args->parts.size() << " parts\n";
    return 0;
  };
}

}  // namespace dcshape::cli
