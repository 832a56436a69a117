// dcshape animate FILE --animation ANIM.json -o OUT [--frames A-B] [--fps F] [--xml PATTERN]
//   [--width W --height H | --scale S] [--binding PATH | --no-cache] [bind options] [--json]:
// render an animation's frames to numbered PNGs or one animated PNG (and their documents).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "dcshape/animate/animation_frames.h"
#include "dcshape/animate/frame_sink.h"
#include "dcshape/command.h"
#include "dcshape/formats/animation_json.h"
#include "dcshape/render/video_writer.h"
#include "dcshape/util/measure.h"
#include "dcshape/weights/binding_cache.h"

namespace dcshape::cli {

Runner add_animate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("animate", "Render an animation (keyframed handle poses) to numbered PNG frames");
  struct Args {
    std::string file, animation, output, frames, binding, xml;
    int width = 0, height = 0, threads = 0;
    double scale = 1.0, fps = 0.0;
    bool json = false, no_cache = false;
    BindOptions options;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "The document animated (CurveSetXML or SceneXML)")->required();
  cmd->add_option("--animation", args->animation, "Animation file (JSON: the rig and its keyframes)")->required();
  cmd->add_option("-o,--output", args->output,
                  "A folder (frames go in it as 0000.png, 0001.png, …), a pattern such as frames/%04d.png, "
                  "OUT.png: one animated PNG (APNG), or a video: OUT.mp4 (H.264) or OUT.webm (VP9)")
      ->required();
  cmd->add_option("--fps", args->fps, "Frames per second to sample the animation at (default: the file's)")
      ->check(CLI::Range(0.001, 1000.0));
  cmd->add_option("--frames", args->frames,
                  "Render frames A to B only (A-B, numbered from 0; the files are the ones a whole run writes)");
  auto* w = cmd->add_option("--width", args->width, "Frame width, pixels (0: the canvas's × --scale)");
  cmd->add_option("--height", args->height, "Frame height, pixels (0: the canvas's × --scale, or kept aspect)");
  cmd->add_option("--scale", args->scale, "Frame size as a multiple of the canvas")
      ->capture_default_str()->check(CLI::PositiveNumber)->excludes(w);
  cmd->add_option("--xml", args->xml,
                  "Also write each frame's deformed document (CurveSetXML) to this pattern, e.g. frames/%04d.xml");
  cmd->add_option("--binding", args->binding, "Binding cache file (default: the animation's path with .dcbind)");
  cmd->add_flag("--no-cache", args->no_cache, "Neither read nor write a cached binding");
  add_bind_options(cmd, args->options);
  cmd->add_flag("--json", args->json, "Print one JSON object with the figures on stdout");
  return [args]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    const Document& doc = loaded->document;
    Result<Animation> anim = read_animation(args->animation);
    if (!anim) return fail(anim.error());
    // OUT.png without a %: one animated PNG; OUT.mp4 / OUT.webm: a video; else numbered frames.
    // Checked before binding (FrameSink::open checks the same once the size is known).
    std::string ext = std::filesystem::path(args->output).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const bool single = (args->output.find('%') == std::string::npos && ext == ".png") ||
                        !video_container_of(args->output).empty();
    if (!single)
      if (Result<std::string> p = frame_pattern(args->output, ".png"); !p) return fail(p.error());
    if (args->fps > 0) {
      anim->fps = args->fps;
      if (anim->length() * anim->fps >= double(kMaxAnimationFrames))
        return fail("--fps: " + args->animation + " would have more than " + std::to_string(kMaxAnimationFrames) + " frames");
    }
    std::string xml_pattern;
    if (!args->xml.empty()) {
      Result<std::string> p = frame_pattern(args->xml, ".xml");
      if (!p) return fail(p.error());
      xml_pattern = *p;
    }

    // Bind (or read the cache), then the frames.
    const std::string cache =
        args->no_cache ? "" : (args->binding.empty() ? default_binding_path(args->animation) : args->binding);
    const double t_bind = now_ms();
    Result<CachedBinding> cb = load_or_bind(doc, anim->rig, args->options, cache, {}, args->animation + ": rig");
    if (!cb) return fail(cb.error());
    const double bind_seconds = (now_ms() - t_bind) / 1000.0;
    if (!cb->note.empty()) std::fprintf(stderr, "dcshape: note: %s\n", cb->note.c_str());
    Result<AnimationFrames> frames = AnimationFrames::make(doc, *anim, cb->binding, {}, args->options.solver.threads);
    if (!frames) return fail(args->animation + ": " + frames.error().message);
    const int n = frames->frame_count();
    int first = 0, last = n - 1;
    if (!args->frames.empty()) {
      // A-B: two whole numbers (at most 9 digits each) and a dash.
      const std::string& t = args->frames;
      const std::size_t dash = t.find('-');
      auto whole = [](const std::string& d) {
        return !d.empty() && d.size() <= 9 && std::all_of(d.begin(), d.end(), [](unsigned char c) { return std::isdigit(c); })
                   ? std::atoi(d.c_str())
                   : -1;
      };
      const int a = dash == std::string::npos ? -1 : whole(t.substr(0, dash));
      const int b = dash == std::string::npos ? -1 : whole(t.substr(dash + 1));
      if (a < 0 || b < a) return fail("--frames: '" + args->frames + "' is not A-B (0 ≤ A ≤ B)");
      if (b >= n)
        return fail("--frames: '" + args->frames + "': the animation has " + std::to_string(n) + " frames, 0-" +
                    std::to_string(n - 1));
      first = a;
      last = b;
    }
    if (!xml_pattern.empty()) {
      const std::filesystem::path folder = std::filesystem::path(frame_path(xml_pattern, 0)).parent_path();
      std::error_code ec;
      if (!folder.empty()) std::filesystem::create_directories(folder, ec);
      if (ec) return fail(folder.string() + ": cannot make the folder (" + ec.message() + ")");
    }
    Document frame_doc;

    RenderOptions ro;
    ro.width = args->width;
    ro.height = args->height;
    ro.scale = args->scale;
    ThreadPool pool(args->options.solver.threads);
    Result<std::pair<int, int>> size = output_size(doc, ro);
    if (!size) return fail(args->file + ": " + size.error().message);
    Result<std::unique_ptr<FrameSink>> sink = FrameSink::open(args->output, size->first, size->second, first, last, anim->fps);
    if (!sink) return fail(sink.error());
    std::vector<double> update_ms, render_ms, encode_ms;
    const bool progress = !args->json && ::isatty(2);
    const double t0 = now_ms();
    std::string xml_error;
    const Status done = render_frames(*frames, first, last, ro, **sink, &pool, [&](const FrameTimes& t) {
      update_ms.push_back(t.update_ms);
      render_ms.push_back(t.render_ms);
      encode_ms.push_back(t.encode_ms);
      if (!xml_pattern.empty()) {
        Status s = frames->document(t.frame, frame_doc);
        // The first frame says what a .dvg or .mvg pattern cannot hold; the others are alike.
        if (s) s = t.frame == first ? save_and_warn(frame_doc, frame_path(xml_pattern, t.frame))
                                    : save_document(frame_doc, frame_path(xml_pattern, t.frame));
        if (!s) {
          xml_error = s.error().message;
          return false;
        }
      }
      if (progress) {
        const int n_done = t.frame - first + 1, total = last - first + 1;
        const double secs = (now_ms() - t0) / 1000.0, rate = n_done / std::max(secs, 1e-9);
        std::fprintf(stderr, "\rframe %d/%d (%d %%) · %.1f frames/s · %.1f s left   ", n_done, total, 100 * n_done / total,
                     rate, (total - n_done) / rate);
        std::fflush(stderr);
      }
      return true;
    });
    if (progress) std::fprintf(stderr, "\n");
    if (!xml_error.empty()) return fail(xml_error);
    if (!done) return fail(done.error().message.rfind("frame ", 0) == 0 ? args->animation + ": " + done.error().message
                                                                      : done.error().message);
    const double seconds = (now_ms() - t0) / 1000.0;
    const int written = last - first + 1;
    if (args->json) {
      nlohmann::json j;
      j["file"] = args->file;
      j["animation"] = args->animation;
      j["output"] = (*sink)->target();
      j["format"] = (*sink)->format();
      j["xml"] = xml_pattern.empty() ? nlohmann::json(nullptr) : nlohmann::json(xml_pattern);
      j["frames"] = written;
      j["first"] = first;
      j["last"] = last;
      j["animation_frames"] = n;
      j["fps"] = anim->fps;
      j["width"] = size->first;
      j["height"] = size->second;
      j["bind_seconds"] = bind_seconds;
      j["binding_cached"] = cb->from_cache;
      j["seconds"] = seconds;
      j["frames_per_second"] = written / std::max(seconds, 1e-9);
      j["update_ms"] = median(update_ms);
      j["render_ms"] = median(render_ms);
      j["encode_ms"] = median(encode_ms);
      print_json(j);
      return 0;
    }
    std::printf("animation     %s: %d frames at %g fps (%.2f s), %d × %d\n", args->animation.c_str(), n, anim->fps,
                anim->length(), size->first, size->second);
    std::printf("wrote         frames %d-%d to %s in %.2f s: %.1f frames/s (median update %.3f ms, render %.1f ms, "
                "PNG %.1f ms)\n",
                first, last, (*sink)->target().c_str(), seconds, written / std::max(seconds, 1e-9), median(update_ms),
                median(render_ms), median(encode_ms));
    return 0;
  };
}

}  // namespace dcshape::cli
