#include "dcshape/animate/frame_sink.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "dcshape/render/apng_writer.h"
#include "dcshape/render/video_writer.h"
#include "dcshape/util/measure.h"

namespace dcshape {

Result<std::string> frame_pattern(const std::string& out, const std::string& kind) {
  const std::size_t pct = out.find('%');
  if (pct == std::string::npos) {
    const std::string ext = std::filesystem::path(out).extension().string();
    if (!ext.empty())
      return Error{out + ": give a folder (frames go in it as 0000" + kind + ", 0001" + kind +
                   ", …), a pattern such as frames/%04d" + kind +
                   (kind == ".png" ? ", one animated PNG (OUT.png) or a video (OUT.mp4, OUT.webm)" : "") + "; " + ext +
                   " output is not supported"};
    return (std::filesystem::path(out) / ("%04d" + kind)).string();
  }
  // One conversion: %, an optional 0 and width, d; no other %.
  std::size_t i = pct + 1;
  if (i < out.size() && out[i] == '0') ++i;
  while (i < out.size() && std::isdigit(static_cast<unsigned char>(out[i]))) ++i;
  if (i >= out.size() || out[i] != 'd' || out.find('%', i) != std::string::npos || i - pct > 4)
    return Error{out + ": the pattern must hold one %d (or %04d) and no other %"};
  if (std::filesystem::path(out).extension() != kind) return Error{out + ": the pattern must end in " + kind};
  return out;
}

std::string frame_path(const std::string& pattern, int frame) {
  const int n = std::snprintf(nullptr, 0, pattern.c_str(), frame);
  std::string out(std::size_t(std::max(n, 0)) + 1, '\0');
  std::snprintf(out.data(), out.size(), pattern.c_str(), frame);
  out.resize(std::size_t(std::max(n, 0)));
  return out;
}

FrameSink::~FrameSink() = default;

Result<std::unique_ptr<FrameSink>> FrameSink::open(const std::string& out, int width, int height, int first, int last,
                                                   double fps) {
  std::unique_ptr<FrameSink> sink(new FrameSink());
  std::string ext = std::filesystem::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  sink->container_ = video_container_of(out);
  if (out.find('%') == std::string::npos && ext == ".png") {
    sink->kind_ = Kind::kApng;
    sink->target_ = out;
    Result<std::unique_ptr<ApngWriter>> w = ApngWriter::open(out, width, height, last - first + 1, fps);
    if (!w) return w.error();
    sink->apng_ = std::move(*w);
  } else if (!sink->container_.empty()) {
    sink->kind_ = Kind::kVideo;
    sink->target_ = out;
    Result<std::unique_ptr<VideoWriter>> w = VideoWriter::open(out, width, height, fps);
    if (!w) return w.error();
    sink->video_ = std::move(*w);
  } else {
    Result<std::string> pattern = frame_pattern(out, ".png");
    if (!pattern) return pattern.error();
    sink->target_ = *pattern;
    const std::filesystem::path folder = std::filesystem::path(frame_path(*pattern, first)).parent_path();
    std::error_code ec;
    if (!folder.empty()) std::filesystem::create_directories(folder, ec);
    if (ec) return Error{folder.string() + ": cannot make the folder (" + ec.message() + ")"};
  }
  return sink;
}

std::string FrameSink::format() const {
  switch (kind_) {
    case Kind::kPngFrames: return "png frames";
    case Kind::kApng: return "apng";
    case Kind::kVideo: return container_;
  }
  return "";
}

Status FrameSink::add(int frame, const Image8& image, ThreadPool* pool) {
  if (apng_) return apng_->add_frame(image, pool);
  if (video_) return video_->add_frame(image);
  return write_png(image, frame_path(target_, frame), pool);
}

Status FrameSink::finish() {
  if (apng_) return apng_->finish();
  if (video_) return video_->finish();
  return {};
}

Status render_frames(AnimationFrames& frames, int first, int last, const RenderOptions& options, FrameSink& sink,
                     ThreadPool* pool, const std::function<bool(const FrameTimes&)>& on_frame) {
  Image image;
  for (int f = first; f <= last; ++f) {
    if (Status s = frames.render(f, options, image); !s) return Error{"frame " + std::to_string(f) + ": " + s.error().message};
    FrameTimes t{f, frames.last_update_ms(), frames.last_render_ms(), 0};
    const double te = now_ms();
    if (Status s = sink.add(f, to_rgb8(image, pool), pool); !s) return s;
    t.encode_ms = now_ms() - te;
    if (on_frame && !on_frame(t)) return Error{"cancelled"};
  }
  return sink.finish();
}

}  // namespace dcshape
