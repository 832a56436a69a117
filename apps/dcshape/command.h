// The pieces every dcshape subcommand shares: registration, error reporting, JSON output.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <functional>
#include <string>

#include "dcshape/formats/document_io.h"
#include "dcshape/util/result.h"
#include "dcshape/weights/binding.h"

namespace dcshape::cli {

/// Exit statuses: 0 success, 1 a failure of the work (bad input file, I/O, solver), 2 a usage
/// error (unknown flag, missing argument).
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

/// A subcommand adds itself to the app and returns the function to run when it is chosen.
using Runner = std::function<int()>;
Runner add_info_command(CLI::App& app);
Runner add_convert_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_edit_command(CLI::App& app);
Runner add_bind_command(CLI::App& app);
Runner add_rig_command(CLI::App& app);
Runner add_deform_command(CLI::App& app);
Runner add_bench_command(CLI::App& app);
Runner add_assemble_command(CLI::App& app);
Runner add_new_command(CLI::App& app);
Runner add_apply_command(CLI::App& app);
Runner add_group_command(CLI::App& app);
Runner add_animate_command(CLI::App& app);
Runner add_trace_command(CLI::App& app);

/// The meshing and weight options shared by `bind` and `deform` (--samples, --merge-tolerance,
/// --min-angle, --max-edge, --margin, --threads, --at-control-points).
void add_bind_options(CLI::App* cmd, BindOptions& options);

/// `--region TEXT` of `bind`, `deform` and `rig init`: the paths (0,3-7) the rig binds, checked
/// against `doc`, replacing the rig file's "region". Empty text: the rig's own region stays.
/// With `group` non-empty (`--group NAME`), the region is that group's paths (an Error if no
/// path is in it); --region and --group together are refused by the commands.
Status set_region(Rig& rig, const std::string& text, const Document& doc, const std::string& group = "");

/// Prints "dcshape: error: MESSAGE" to stderr and returns kExitFailure.
int fail(const Error& error);
int fail(const std::string& message);

/// The read limits of every command (dcshape's global --max-* options).
ReadLimits& read_limits();

/// Loads a document with read_limits() and prints its warnings to stderr.
Result<LoadedDocument> load_and_warn(const std::string& path);

/// save_document, and for a .dvg or .mvg output each thing that format could not hold printed
/// on stderr as a warning ("dcshape: warning: out.mvg: ..."), so that nothing is lost unsaid.
Status save_and_warn(const Document& doc, const std::string& path);

/// An Error unless the folder `path` would be written in exists and can be written: so that a
/// command refuses an output it cannot write before doing any work.
Status check_output_folder(const std::string& path);

/// Prints one JSON object on stdout (what --json promises scripts).
void print_json(const nlohmann::json& object);

}  // namespace dcshape::cli
