// dcshape: the command-line tool. Each subcommand lives in its own file (cmd_*.cpp).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>

#include "dcshape/command.h"
#include "dcshape/util/big_buffer.h"

namespace dcshape::cli {

int fail(const Error& error) { return fail(error.message); }

int fail(const std::string& message) {
  std::cerr << "dcshape: error: " << message << "\n";
  return kExitFailure;
}

ReadLimits& read_limits() {
  static ReadLimits limits;
  return limits;
}

Result<LoadedDocument> load_and_warn(const std::string& path) {
  Result<LoadedDocument> doc = load_document(path, read_limits());
  if (doc)
    for (const std::string& w : doc->warnings) std::cerr << "dcshape: warning: " << w << "\n";
  return doc;
}

Status save_and_warn(const Document& doc, const std::string& path) {
  Result<FileFormat> named = format_for_extension(path);
  if (!named || *named == FileFormat::kCurveSetXml) return save_document(doc, path);
  Result<SavedDocument> saved = save_document_as(doc, path);
  if (!saved) return saved.error();
  for (const std::string& l : saved->lost) std::cerr << "dcshape: warning: " << path << ": " << l << "\n";
  return {};
}

Status check_output_folder(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return Error{path + ": the folder " + folder.string() + " does not exist"};
  if (::access(folder.c_str(), W_OK) != 0)
    return Error{path + ": the folder " + folder.string() + " cannot be written (" + std::strerror(errno) + ")"};
  if (fs::is_directory(path, ec)) return Error{path + ": is a folder"};
  return {};
}

void print_json(const nlohmann::json& object) { std::cout << object.dump(2) << "\n"; }

}  // namespace dcshape::cli

int main(int argc, char** argv) {
  using namespace dcshape::cli;
  // Every command does one job and exits: freed buffers are worth keeping for the next ones.
  dcshape::reuse_freed_memory();
  CLI::App app{"dcshape: reshape diffusion curve images (global deformation and local editing)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dcshape 0.1.0");
  // The limits that keep hostile files from exhausting memory (dcshape::ReadLimits), for every
  // command; given before or after the command's name.
  dcshape::ReadLimits& lim = read_limits();
  app.fallthrough();
  app.add_option("--max-canvas-side", lim.max_canvas_side, "Largest canvas width or height accepted, pixels")
      ->check(CLI::Range(1, 1 << 30))->capture_default_str();
  app.add_option("--max-canvas-pixels", lim.max_canvas_pixels, "Largest canvas width x height accepted")
      ->check(CLI::Range(1LL, 1LL << 40))->capture_default_str();
  app.add_option("--max-control-points", lim.max_control_points, "Most control points accepted over all paths")
      ->capture_default_str();
  app.add_option("--max-stops", lim.max_stops, "Most colour and blur stops accepted over all paths")->capture_default_str();
  app.add_option("--max-abs-coordinate", lim.max_abs_coordinate, "Largest |x| or |y| of a control point accepted, pixels")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-file-bytes", lim.max_file_bytes, "Largest file read, bytes")->capture_default_str();
  std::map<std::string, Runner> runners;
  runners["info"] = add_info_command(app);
  runners["convert"] = add_convert_command(app);
  runners["render"] = add_render_command(app);
  runners["edit"] = add_edit_command(app);
  runners["bind"] = add_bind_command(app);
  runners["rig"] = add_rig_command(app);
  runners["deform"] = add_deform_command(app);
  runners["bench"] = add_bench_command(app);
  runners["assemble"] = add_assemble_command(app);
  runners["group"] = add_group_command(app);
  runners["animate"] = add_animate_command(app);
  runners["new"] = add_new_command(app);
  runners["apply"] = add_apply_command(app);
  runners["trace"] = add_trace_command(app);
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
