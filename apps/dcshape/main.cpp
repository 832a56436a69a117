// dcshape: the command-line tool. Each subcommand lives in its own file (cmd_*.cpp).
#include <iostream>
#include <map>

#include "dcshape/command.h"

namespace dcshape::cli {

int fail(const Error& error) { return fail(error.message); }

int fail(const std::string& message) {
  std::cerr << "dcshape: error: " << message << "\n";
  return kExitFailure;
}

Result<LoadedDocument> load_and_warn(const std::string& path) {
  Result<LoadedDocument> doc = load_document(path);
  if (doc)
    for (const std::string& w : doc->warnings) std::cerr << "dcshape: warning: " << w << "\n";
  return doc;
}

void print_json(const nlohmann::json& object) { std::cout << object.dump(2) << "\n"; }

}  // namespace dcshape::cli

int main(int argc, char** argv) {
  using namespace dcshape::cli;
  CLI::App app{"dcshape: reshape diffusion curve images (global deformation and local editing)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dcshape 0.1.0");
  std::map<std::string, Runner> runners;
  runners["info"] = add_info_command(app);
  runners["convert"] = add_convert_command(app);
  runners["render"] = add_render_command(app);
  runners["edit"] = add_edit_command(app);
  runners["bind"] = add_bind_command(app);
  runners["rig"] = add_rig_command(app);
  runners["deform"] = add_deform_command(app);
  runners["bench"] = add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  for (CLI::App* sub : app.get_subcommands()) return runners.at(sub->get_name())();
  return kExitUsage;
}
