// dcshape trace PICTURE -o OUT.xml: a PNG or JPEG traced into a diffusion curve image.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "curve_overlay.h"
#include "dcshape/command.h"
#include "dcshape/formats/picture.h"
#include "dcshape/trace/tracer.h"

namespace dcshape::cli {

namespace {

bool ends_with_png(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

}  // namespace

Runner add_trace_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "trace", "Trace a picture (PNG or JPEG) into a diffusion curve image: curves on its edges, their colours fitted");
  struct Args {
    std::string file, out, png, overlay, background = "#ffffff";
    int max_segments = 0, threads = 0;
    double detail = kAutoDetail;
    long long max_pixels = 16LL * 1024 * 1024;
    bool no_blur = false, json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("PICTURE", args->file, "the picture: a PNG (any bit depth, grey, palette, alpha) or a JPEG")->required();
  cmd->add_option("-o,--output", args->out,
                  "the document to write: .xml (CurveSetXML), .dvg or .mvg by its extension; written atomically")
      ->required();
  auto* budget = cmd->add_option("--max-segments", args->max_segments,
                                 "at most this many cubic segments in all, at least 1 (left out: as many as --detail finds)");
  cmd->add_option("--detail", args->detail,
                  "how much to keep, 0 (strong edges, loose curves) to 1 (faint edges, tight curves); "
                  "default 0.5, or 1 with --max-segments")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--no-blur", args->no_blur, "sharp curves: no blur stops");
  cmd->add_option("--png", args->png, "also write the traced document's render here (PNG)");
  cmd->add_option("--overlay", args->overlay, "also write the curves drawn over the (faded) picture here (PNG)");
  cmd->add_option("--background", args->background,
                  "what transparent pixels are traced over, #rrggbb")->capture_default_str();
  cmd->add_option("--max-pixels", args->max_pixels,
                  "largest picture (width x height) accepted, refused from its header before decoding")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", args->json, "Print one JSON object (the report: sizes, PSNR, SSIM, time by stage) on stdout");
  return [args, budget]() -> int {
    // Every argument and the output names checked before any work.
    if (budget->count() > 0 && args->max_segments < 1)
      return fail("--max-segments " + std::to_string(args->max_segments) +
                  ": a budget of at least 1 segment (leave the option out for no limit)");
    const std::optional<Rgb> background = parse_hex_rgb(args->background);
    if (!background) return fail("--background '" + args->background + "': expected a colour #rrggbb");
    if (is_image_name(args->out))
      return fail(args->out + ": -o names a picture; a traced document is written as .xml, .dvg or .mvg (the render: --png)");
    for (const auto& [flag, name] : {std::pair{"--png", args->png}, std::pair{"--overlay", args->overlay}}) {
      if (name.empty()) continue;
      if (!ends_with_png(name)) return fail(name + ": " + flag + " writes a PNG (a name ending in .png)");
      if (Status s = check_output_folder(name); !s) return fail(s.error());
    }
    if (Status s = check_output_folder(args->out); !s) return fail(s.error());

    PictureLimits limits;
    limits.max_pixels = args->max_pixels;
    Result<Picture> picture = read_picture(args->file, limits);
    if (!picture) return fail(picture.error());
    if (picture->width < 2 || picture->height < 2)
      return fail(args->file + ": a picture of " + std::to_string(picture->width) + " × " + std::to_string(picture->height) +
                  " pixels is too small to trace (at least 2 × 2)");

    TraceOptions o;
    o.max_segments = args->max_segments;
    o.detail = args->detail;
    o.blur = !args->no_blur;
    o.threads = args->threads;
    o.background = *background;
    // A progress line on stderr once the trace has taken more than a second.
    const auto start = std::chrono::steady_clock::now();
    bool shown = false;
    double last = 0.0;
    o.progress = [&](const std::string& stage, double done) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (s < 1.0 || (s - last < 0.25 && done < 1.0)) return;
      shown = true;
      last = s;
      std::fprintf(stderr, "\rtracing: %-8s %3d %%, %.1f s   ", stage.c_str(), int(std::lround(100 * done)), s);
      std::fflush(stderr);
    };
    Result<TraceResult> r = trace(*picture, o);
    if (shown) std::fprintf(stderr, "\n");
    if (!r) return fail(args->file + ": " + r.error().message);
    if (Status s = save_and_warn(r->document, args->out); !s) return fail(s.error());
    if (!args->png.empty())
      if (Status s = write_png(to_rgb8(r->render), args->png); !s) return fail(s.error());
    if (!args->overlay.empty()) {
      Image flat(picture->width, picture->height, 3);
      Picture composited = *picture;
      flatten_alpha(composited, {float(background->r / 255), float(background->g / 255), float(background->b / 255)});
      flat.data = std::move(composited.rgb);
      if (Status s = write_png(curve_overlay(flat, r->document), args->overlay); !s) return fail(s.error());
    }

    const TraceReport& rep = r->report;
    if (args->json) {
      nlohmann::json times = nlohmann::json::object();
      for (const TraceStageTime& t : rep.times) times[t.stage] = t.ms;
      nlohmann::json j = {{"input", args->file},
                          {"output", args->out},
                          {"input_format", picture->format},
                          {"bit_depth", picture->bit_depth},
                          {"colour_type", picture->colour_type},
                          {"width", rep.width},
                          {"height", rep.height},
                          {"detail", rep.detail},
                          {"max_segments", args->max_segments},
                          {"blur", !args->no_blur},
                          {"paths", rep.paths},
                          {"segments", rep.segments},
                          {"closed_paths", rep.closed_paths},
                          {"junctions", rep.junctions},
                          {"color_stops", rep.color_stops},
                          {"blur_stops", rep.blur_stops},
                          {"edge_pixels", rep.edge_pixels},
                          {"chains", rep.chains},
                          {"chains_kept", rep.chains_kept},
                          {"fit_iterations", rep.fit_iterations},
                          {"psnr", std::isfinite(rep.psnr) ? nlohmann::json(rep.psnr) : nlohmann::json("inf")},
                          {"ssim", rep.ssim},
                          {"times_ms", times},
                          {"total_ms", rep.total_ms}};
      if (!args->png.empty()) j["png"] = args->png;
      if (!args->overlay.empty()) j["overlay"] = args->overlay;
      print_json(j);
    } else {
      std::printf("traced        %s (%s %d x %d)\n", args->file.c_str(), picture->format.c_str(), rep.width, rep.height);
      std::printf("wrote         %s: %d paths, %d segments, %d junctions, %zu colour stops, %zu blur stops\n",
                  args->out.c_str(), rep.paths, rep.segments, rep.junctions, rep.color_stops, rep.blur_stops);
      if (!args->png.empty()) std::printf("wrote         %s (its render)\n", args->png.c_str());
      if (!args->overlay.empty()) std::printf("wrote         %s (the curves over the picture)\n", args->overlay.c_str());
      std::printf("fidelity      PSNR %.2f dB, SSIM %.3f against the picture\n", rep.psnr, rep.ssim);
      std::printf("time          %.2f s\n", rep.total_ms / 1000.0);
    }
    return 0;
  };
}

}  // namespace dcshape::cli
