// dcshape render FILE -o OUT.png: diffuse the curves' colours and write a PNG.
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <iostream>

#include "dcshape/command.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/svg_export.h"
#include "dcshape/render/renderer.h"
#include "dcshape/render/tiled_render.h"

namespace dcshape::cli {

namespace {

// "X,Y,W,H" in canvas pixels → the pixels of the output image they cover (corners rounded to
// the nearest pixel edge).
Result<PixelRect> window_pixels(const Document& doc, const RenderOptions& ro, const std::string& text) {
  double v[4];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4)
    return Error{"expected X,Y,W,H (four numbers separated by commas)"};
  for (double d : v)
    if (!std::isfinite(d)) return Error{"the numbers must be finite"};
  if (v[2] <= 0 || v[3] <= 0) return Error{"the width and height must be positive"};
  if (v[0] < 0 || v[1] < 0 || v[0] + v[2] > doc.width + 1e-9 || v[1] + v[3] > doc.height + 1e-9)
    return Error{"the window must lie inside the " + std::to_string(doc.width) + " × " +
                 std::to_string(doc.height) + " canvas"};
  Result<std::pair<int, int>> size = whole_image_size(doc, ro);
  if (!size) return size.error();
  const double sx = double(size->first) / std::max(1, doc.width), sy = double(size->second) / std::max(1, doc.height);
  const int x0 = int(std::lround(v[0] * sx)), y0 = int(std::lround(v[1] * sy));
  const int x1 = std::min(size->first, int(std::lround((v[0] + v[2]) * sx)));
  const int y1 = std::min(size->second, int(std::lround((v[1] + v[3]) * sy)));
  if (x1 <= x0 || y1 <= y0) return Error{"the window covers no whole pixel at this scale"};
  return PixelRect{x0, y0, x1 - x0, y1 - y0};
}

// OUT.svg (any case) is an SVG export; anything else a PNG.
bool is_svg_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".svg";
}

// Renders the image in tiles, band by band into a streamed PNG: the whole image, or share
// `share` of `shares` of the bands as a part PNG (with its place in a tEXt chunk).
template <class Args>
int render_tiled(const Args& args, const Document& doc, RenderOptions ro, int W, int H, int share, int shares) {
  const auto start = std::chrono::steady_clock::now();
  const int bands = tile_band_count(H, args.tile);
  const int b0 = shares > 0 ? int(std::int64_t(bands) * (share - 1) / shares) : 0;
  const int b1 = shares > 0 ? int(std::int64_t(bands) * share / shares) : bands;
  const int y0 = std::min(H, b0 * args.tile), y1 = std::min(H, b1 * args.tile);
  if (y1 <= y0)
    return fail(args.file + ": --tiles " + args.tiles + ": the image has only " + std::to_string(bands) +
                " bands of tiles, so this share is empty");
  ro.max_pixels = std::max<long long>(ro.max_pixels, 64LL << 20);  // a tile with its margins
  std::vector<std::pair<std::string, std::string>> text;
  if (shares > 0)
    text.push_back({kPartTextKey, std::to_string(y0) + " " + std::to_string(y1 - y0) + " " + std::to_string(W) + " " +
                                      std::to_string(H)});
  Renderer renderer(args.threads);
  int tiles = 0;
  Status st = write_png_in_tiles(doc, ro, args.tile, b0, b1, renderer, args.out, text, [&](int first, int rows) {
    tiles += (W + args.tile - 1) / args.tile;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\rrendering: rows %d–%d of %d in tiles, %.1f s   ", first, first + rows - 1, H, s);
    std::fflush(stderr);
  });
  std::fprintf(stderr, "\n");
  if (!st) return fail(args.file + ": " + st.error().message + " (" + args.out + " was not written)");
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (args.json) {
    print_json({{"file", args.file}, {"output", args.out}, {"width", W}, {"height", H}, {"first_row", y0},
                {"rows", y1 - y0}, {"tile", args.tile}, {"tiles", tiles}, {"total_ms", ms}});
  } else {
    std::fprintf(stderr, "wrote %s (%s%d x %d in %d tiles of %d px, %.1f s)\n", args.out.c_str(),
                 shares > 0 ? ("rows " + std::to_string(y0) + "–" + std::to_string(y1 - 1) + " of ").c_str() : "", W, H,
                 tiles, args.tile, ms / 1000.0);
  }
  return 0;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "Render a document to PNG (converged Laplace solve, blur), or to SVG: the picture under its curves");
  struct Args {
    std::string file, out, window, tiles, svg_curves = "hidden", svg_stroke = "#1a73e8";
    int width = 0, height = 0, threads = 0, tile = 1536;
    double scale = 1.0;
    long long max_pixels = 1LL << 30, tile_above = 1LL << 22;
    bool no_blur = false, no_aa = false, json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "CurveSetXML or SceneXML file")->required();
  cmd->add_option("-o,--output", args->out,
                  "output PNG, or SVG when it ends in .svg (the PNG embedded under the curves); written atomically")
      ->required();
  cmd->add_option("--svg-curves", args->svg_curves,
                  "SVG only: the curve layer shown over the picture, hidden (Inkscape's Layers panel shows it), "
                  "or none")
      ->capture_default_str()->check(CLI::IsMember({"shown", "hidden", "none"}));
  cmd->add_option("--svg-stroke", args->svg_stroke, "SVG only: the curves' stroke colour")->capture_default_str();
  auto* w = cmd->add_option("--width", args->width, "output width in pixels (height follows the aspect unless given)");
  auto* h = cmd->add_option("--height", args->height, "output height in pixels");
  auto* s = cmd->add_option("--scale", args->scale, "output size as a multiple of the canvas")->capture_default_str();
  s->excludes(w)->excludes(h);
  w->check(CLI::PositiveNumber);
  h->check(CLI::PositiveNumber);
  s->check(CLI::PositiveNumber);
  cmd->add_option("--window", args->window,
                  "render only this part of the canvas: X,Y,W,H in canvas pixels, at --scale (or --width/--height)");
  cmd->add_option("--tile", args->tile,
                  "tile size in pixels for an image over --tile-above (rendered in tiles, streamed to the PNG)")
      ->capture_default_str()->check(CLI::Range(16, 1 << 16));
  cmd->add_option("--tile-above", args->tile_above,
                  "an image of more pixels than this is rendered in tiles and streamed (bounded memory)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--tiles", args->tiles,
                  "K/N: render only share K of N of the bands of tiles, as a part PNG for dcshape assemble");
  cmd->add_flag("--no-blur", args->no_blur, "skip the blur stops");
  cmd->add_flag("--no-antialias", args->no_aa, "hard curve edges");
  cmd->add_option("--max-pixels", args->max_pixels, "largest output width x height accepted (a guard against typos)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", args->json, "Print one JSON object with the timings on stdout");
  return [args]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    RenderOptions ro;
    ro.width = args->width;
    ro.height = args->height;
    ro.scale = args->scale;
    ro.blur = !args->no_blur;
    ro.antialias = !args->no_aa;
    ro.max_pixels = args->max_pixels;
    ro.keep_work_memory = false;  // one image: scratch is freed as soon as it is done with
    if (!args->window.empty()) {
      Result<PixelRect> win = window_pixels(loaded->document, ro, args->window);
      if (!win) return fail(args->file + ": --window " + args->window + ": " + win.error().message);
      ro.window = *win;
    }
    const bool svg = is_svg_path(args->out);
    if (svg && (!args->window.empty() || !args->tiles.empty()))
      return fail(args->file + ": an SVG export is of the whole canvas: --window and --tiles write PNGs only");
    if (svg && (args->svg_stroke.empty() || args->svg_stroke.find_first_of("\"<>&;") != std::string::npos))
      return fail(args->file + ": --svg-stroke '" + args->svg_stroke +
                  "': expected an SVG colour such as #1a73e8 or black");
    int share = 0, shares = 0;
    if (!args->tiles.empty()) {
      char tail = 0;
      if (std::sscanf(args->tiles.c_str(), "%d/%d%c", &share, &shares, &tail) != 2 || shares < 1 || share < 1 ||
          share > shares)
        return fail(args->file + ": --tiles " + args->tiles + ": expected K/N with 1 ≤ K ≤ N");
      if (!args->window.empty()) return fail(args->file + ": --tiles and --window cannot be combined");
    }
    if (args->window.empty()) {
      Result<std::pair<int, int>> size = output_size(loaded->document, ro);
      if (!size) return fail(args->file + ": " + size.error().message);
      const double pixels = double(size->first) * size->second;
      if (svg && pixels > double(args->tile_above))
        return fail(args->file + ": an SVG embeds its picture, encoded in memory: at most --tile-above " +
                    std::to_string(args->tile_above) + " pixels, and " + std::to_string(size->first) + " × " +
                    std::to_string(size->second) + " is more (lower --scale, or raise --tile-above)");
      if (shares > 0 || pixels > double(args->tile_above))
        return render_tiled(*args, loaded->document, ro, size->first, size->second, share, shares);
    }
    // A progress line on stderr once a render has taken more than a second.
    const auto start = std::chrono::steady_clock::now();
    bool progress_shown = false;
    ro.solver.on_iteration = [&](int it, f4 change) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (s < 1.0) return;
      progress_shown = true;
      std::fprintf(stderr, "\rrendering: solve iteration %d, largest change %.3f/255, %.1f s   ", it,
                   double(change[0]) * 255.0, s);
      std::fflush(stderr);
    };
    Renderer renderer(args->threads);
    Result<Image> img = renderer.render(loaded->document, ro);
    if (progress_shown) std::fprintf(stderr, "\n");
    if (!img) return fail(args->file + ": " + img.error().message);
    if (svg) {
      Result<std::string> png = encode_png(to_rgb8(*img, &renderer.pool()), &renderer.pool());
      if (!png) return fail(args->file + ": " + png.error().message);
      SvgOptions so;
      so.curves = args->svg_curves == "shown"  ? SvgCurves::kShown
                  : args->svg_curves == "none" ? SvgCurves::kNone
                                               : SvgCurves::kHidden;
      so.stroke = args->svg_stroke;
      if (Status st = write_file_atomically(args->out, svg_document(loaded->document, *png, so)); !st)
        return fail(st.error());
    } else if (Status st = write_png(to_rgb8(*img, &renderer.pool()), args->out, &renderer.pool()); !st) {
      return fail(st.error());
    }
    const RenderStats& rs = renderer.stats();
    if (args->json) {
      print_json({{"file", args->file},
                  {"output", args->out},
                  {"width", img->width},
                  {"height", img->height},
                  {"iterations", rs.solve.iterations},
                  {"levels", rs.solve.levels},
                  {"crossings", rs.crossings},
                  {"raster_ms", rs.raster_ms},
                  {"setup_ms", rs.setup_ms},
                  {"solve_ms", rs.solve_ms},
                  {"finish_ms", rs.finish_ms},
                  {"total_ms", rs.total_ms}});
    } else {
      std::fprintf(stderr, "wrote %s (%d x %d, %d iterations, %.1f ms)\n", args->out.c_str(), img->width,
                   img->height, rs.solve.iterations, rs.total_ms);
    }
    return 0;
  };
}

}  // namespace dcshape::cli
