// dcshape bench table1 [--data DIR ...] [--only NAME ...] [--frames N] [--threads N]
// [--all-samples-max-segments N] [--max-refit-error PX] [--markdown F] [--csv F] [--plot F.png] [--json]: the paper's
// Table 1 on this machine, by a fixed protocol (table1.h).
#include <cstdio>
#include <iostream>

#include "dcshape/command.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/util/measure.h"
#include "plot_png.h"
#include "bench_trace.h"
#include "table1.h"

namespace dcshape::cli {

Runner add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Benchmarks that reproduce the paper's figures");
  bench->require_subcommand(1);
  auto* cmd = bench->add_subcommand("table1", "The paper's Table 1 (binding, update, rendering) measured here");
  struct Args {
    std::vector<std::string> data, only;
    std::string markdown, csv, plot;
    bool json = false;
    Table1Protocol protocol;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--data", args->data, "Also measure every .xml in this folder (20 handles each)");
  cmd->add_option("--only", args->only, "Measure only these datasets (names as in the table)");
  cmd->add_option("--frames", args->protocol.frames, "Frames of the scripted drag")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", args->protocol.threads, "Threads for binding, update and rendering")
      ->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--all-samples-max-segments", args->protocol.all_samples_max_segments,
                  "Also bind with every sample a mesh vertex (--merge-tolerance 0) the datasets of at most this many "
                  "segments (0: none)")
      ->capture_default_str()->check(CLI::Range(0, 100000000));
  cmd->add_option("--max-refit-error", args->protocol.adaptive_max_error_px,
                  "Also refit the drag's last frame with deform --max-refit-error PX and report its error, segments "
                  "added and time (0: not measured)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--markdown", args->markdown, "Write the Markdown tables here");
  cmd->add_option("--csv", args->csv, "Write the rows as CSV here");
  cmd->add_option("--plot", args->plot, "Write a PNG plot of update and render time against segments");
  cmd->add_flag("--json", args->json, "Print one JSON object (machine, protocol, rows, paper) instead of Markdown");

  auto* tcmd = bench->add_subcommand(
      "trace", "The tracer against its targets: the original software's documents, photographs, sizes 256² to 2048²");
  auto targs = std::make_shared<BenchTraceArgs>();
  tcmd->add_option("--data", targs->data, "Also measure every .xml in this folder whose .png beside it is its canvas's render");
  tcmd->add_option("--photos", targs->photos, "The photographs' folder (default: the bundled data/photos)");
  tcmd->add_option("--budgets", targs->budgets, "Segment budgets for the photographs")->delimiter(',')->capture_default_str();
  tcmd->add_option("--sizes", targs->sizes, "Picture sizes (square) for time and memory")->delimiter(',')->capture_default_str();
  tcmd->add_option("--threads", targs->threads, "Worker threads (0: all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  tcmd->add_flag("--skip-originals", targs->skip_originals, "Leave out the original software's documents");
  tcmd->add_flag("--skip-photos", targs->skip_photos, "Leave out the photographs");
  tcmd->add_flag("--skip-sizes", targs->skip_scaling, "Leave out time and memory by size");
  tcmd->add_flag("--ablations", targs->ablations, "Also trace six cases with each variant of the tracer's design (docs/tracing.md)");
  tcmd->add_option("--markdown", targs->markdown, "Write the Markdown tables here");
  tcmd->add_flag("--json", targs->json, "Print one JSON object instead of Markdown");
  return [args, tcmd, targs]() -> int {
    if (tcmd->parsed()) return run_bench_trace(*targs);
    std::vector<Table1Case> cases = table1_cases(std::string(DCSHAPE_DATA_DIR) + "/examples", args->data);
    if (!args->only.empty()) {
      std::vector<Table1Case> kept;
      for (const Table1Case& c : cases)
        if (std::find(args->only.begin(), args->only.end(), c.dataset) != args->only.end()) kept.push_back(c);
      if (kept.empty()) return fail("bench table1: --only matches no dataset");
      cases = kept;
    }
    const std::string machine = machine_name();
    std::vector<Table1Row> rows;
    for (const Table1Case& c : cases) {
      std::fprintf(stderr, "table1: %s (%d handles)...\n", c.dataset.c_str(), c.handles);
      std::optional<Table1Row> r = run_in_child<Table1Row>([&] { return measure_table1_row(c, args->protocol); });
      Table1Row row;
      if (r) {
        row = *r;
      } else {
        std::snprintf(row.dataset, sizeof row.dataset, "%s", c.dataset.c_str());
        std::snprintf(row.error, sizeof row.error, "the measuring process died");
      }
      if (!row.ok) std::fprintf(stderr, "dcshape: warning: %s: %s\n", row.dataset, row.error);
      if (row.ok && row.segments <= args->protocol.all_samples_max_segments) {
        std::fprintf(stderr, "table1: %s with every sample a vertex...\n", c.dataset.c_str());
        std::optional<Table1AllSamples> a =
            run_in_child<Table1AllSamples>([&] { return measure_table1_all_samples(c, args->protocol); });
        if (a) {
          row.all_samples = *a;
        } else {
          row.all_samples.measured = true;
          std::snprintf(row.all_samples.error, sizeof row.all_samples.error, "the measuring process died");
        }
        if (!row.all_samples.ok)
          std::fprintf(stderr, "dcshape: warning: %s, every sample a vertex: %s\n", row.dataset, row.all_samples.error);
      }
      rows.push_back(row);
    }
    const std::string md = table1_markdown(rows, args->protocol, machine, kBuildType);
    if (!args->markdown.empty())
      if (Status s = write_file_atomically(args->markdown, md); !s) return fail(s.error());
    if (!args->csv.empty())
      if (Status s = write_file_atomically(args->csv, table1_csv(rows)); !s) return fail(s.error());
    if (!args->plot.empty()) {
      PlotSeries upd{"update (all handles -> control points)", {40, 90, 200}, {}};
      PlotSeries ren{"render, full size (warm)", {200, 50, 40}, {}};
      PlotSeries pre{"render, preview (half size)", {240, 150, 40}, {}};
      for (const Table1Row& r : rows)
        if (r.ok) {
          upd.points.emplace_back(r.segments, r.update_ms);
          ren.points.emplace_back(r.segments, r.render_ms);
          pre.points.emplace_back(r.segments, r.preview_render_ms);
        }
      if (Status s = write_loglog_plot(args->plot, "dcshape table 1: time per frame against size (" + machine + ")",
                                       "segments", "ms per frame", {ren, pre, upd});
          !s)
        return fail(s.error());
    }
    if (args->json)
      print_json(table1_json(rows, args->protocol, machine, kBuildType));
    else
      std::cout << md;
    // A binding with every sample a vertex that fails is reported in its row (all_samples_error)
    // and on stderr; the exit status is that of the rows.
    for (const Table1Row& r : rows)
      if (!r.ok) return kExitFailure;
    return 0;
  };
}

}  // namespace dcshape::cli
