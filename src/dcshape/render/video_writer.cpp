#include "dcshape/render/video_writer.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace dcshape {

namespace {

std::string av_message(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

std::string video_container_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".mp4") return "mp4";
  if (ext == ".webm") return "webm";
  return "";
}

struct VideoWriter::State {
  std::string path, temp;
  int width = 0, height = 0;    // of the frames given
  int cw = 0, ch = 0;           // coded (even)
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::int64_t next_pts = 0;
  bool header_written = false, finished = false;
  std::vector<std::uint8_t> padded;  // the frame with even sides, RGB

  ~State() {
    if (packet) av_packet_free(&packet);
    if (frame) av_frame_free(&frame);
    if (sws) sws_freeContext(sws);
    if (codec) avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished && !temp.empty()) std::remove(temp.c_str());
  }

  Error fail(const std::string& what, int code) const {
    return Error{path + ": " + what + (code < 0 ? " (" + av_message(code) + ")" : "")};
  }

  // Sends `f` (null: flush) and writes every packet the encoder gives back.
  Status encode(AVFrame* f) {
    int r = avcodec_send_frame(codec, f);
    if (r < 0) return fail("the video encoder refused a frame", r);
    for (;;) {
      r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return {};
      if (r < 0) return fail("the video encoder failed", r);
      if (packet->duration == 0) packet->duration = 1;  // one frame (MP4's last sample needs it)
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      r = av_interleaved_write_frame(format, packet);
      if (r < 0) return fail("writing the video failed", r);
    }
  }
};

VideoWriter::VideoWriter() : s_(std::make_unique<State>()) {}
VideoWriter::~VideoWriter() = default;
int VideoWriter::coded_width() const { return s_->cw; }
int VideoWriter::coded_height() const { return s_->ch; }

Result<std::unique_ptr<VideoWriter>> VideoWriter::open(const std::string& path, int width, int height, double fps) {
  const std::string container = video_container_of(path);
  if (container.empty()) return Error{path + ": a video must end in .mp4 (H.264) or .webm (VP9)"};
  if (width < 2 || height < 2 || width > 16384 || height > 16384)
    return Error{path + ": cannot encode " + std::to_string(width) + " × " + std::to_string(height) + " frames as video"};
  if (!(fps > 0 && fps <= 1000)) return Error{path + ": a video's frame rate must be in (0, 1000]"};
  std::unique_ptr<VideoWriter> w(new VideoWriter);
  State& s = *w->s_;
  s.path = path;
  s.width = width;
  s.height = height;
  s.cw = width + (width & 1);
  s.ch = height + (height & 1);
  static std::atomic<int> counter{0};
  const std::filesystem::path target(path);
  // The temporary file: ".NAME.tmp-PID-N.EXT" beside the target (the extension tells
  // libavformat nothing; the container is named below).
  std::string temp_name(".");
  temp_name += target.filename().string();
  temp_name += ".tmp-";
  temp_name += std::to_string(::getpid());
  temp_name += '-';
  temp_name += std::to_string(counter++);
  temp_name += '.';
  temp_name += container;
  s.temp = (target.parent_path() / temp_name).string();

  av_log_set_level(AV_LOG_ERROR);
  int r = avformat_alloc_output_context2(&s.format, nullptr, container.c_str(), s.temp.c_str());
  if (r < 0 || !s.format) return s.fail("cannot make a " + container + " file", r);
  const bool h264 = container == "mp4";
  // libx264 and libvpx-vp9 by name: their options (crf, preset, deadline) are what is set below.
  const AVCodec* enc = avcodec_find_encoder_by_name(h264 ? "libx264" : "libvpx-vp9");
  if (!enc) return s.fail(std::string("this FFmpeg has no ") + (h264 ? "H.264 (libx264)" : "VP9 (libvpx)") + " encoder", 0);
  s.stream = avformat_new_stream(s.format, nullptr);
  s.codec = avcodec_alloc_context3(enc);
  if (!s.stream || !s.codec) return s.fail("out of memory", 0);
  const AVRational rate = av_d2q(fps, 100000);
  s.codec->width = s.cw;
  s.codec->height = s.ch;
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  s.codec->time_base = av_inv_q(rate);
  s.codec->framerate = rate;
  s.codec->gop_size = std::max(1, int(std::lround(fps)));
  s.codec->color_range = AVCOL_RANGE_MPEG;
  s.codec->colorspace = AVCOL_SPC_SMPTE170M;
  s.codec->color_primaries = AVCOL_PRI_SMPTE170M;
  s.codec->color_trc = AVCOL_TRC_SMPTE170M;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  const std::vector<std::pair<const char*, const char*>> settings =
      h264 ? std::vector<std::pair<const char*, const char*>>{{"crf", "18"}, {"preset", "medium"}}
           : std::vector<std::pair<const char*, const char*>>{{"crf", "24"}, {"deadline", "good"}, {"cpu-used", "4"}};
  for (const auto& [key, value] : settings)
    if (int e = av_opt_set(s.codec->priv_data, key, value, 0); e < 0)
      return s.fail(std::string("the encoder refused ") + key + " = " + value, e);
  if (!h264) s.codec->bit_rate = 0;  // constant quality
  r = avcodec_open2(s.codec, enc, nullptr);
  if (r < 0) return s.fail("cannot open the video encoder", r);
  r = avcodec_parameters_from_context(s.stream->codecpar, s.codec);
  if (r < 0) return s.fail("cannot set the video stream up", r);
  s.stream->time_base = s.codec->time_base;
  s.stream->avg_frame_rate = rate;
  r = avio_open(&s.format->pb, s.temp.c_str(), AVIO_FLAG_WRITE);
  if (r < 0) return s.fail("cannot write in its folder", r);
  r = avformat_write_header(s.format, nullptr);
  if (r < 0) return s.fail("cannot write the video's header", r);
  s.header_written = true;
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (!s.frame || !s.packet) return s.fail("out of memory", 0);
  s.frame->format = AV_PIX_FMT_YUV420P;
  s.frame->width = s.cw;
  s.frame->height = s.ch;
  r = av_frame_get_buffer(s.frame, 0);
  if (r < 0) return s.fail("out of memory", r);
  s.sws = sws_getContext(s.cw, s.ch, AV_PIX_FMT_RGB24, s.cw, s.ch, AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND,
                         nullptr, nullptr, nullptr);
  if (!s.sws) return s.fail("cannot convert RGB to YUV", 0);
  // BT.601 coefficients, limited range (what an untagged player assumes for this size).
  const int* coef = sws_getCoefficients(SWS_CS_ITU601);
  sws_setColorspaceDetails(s.sws, coef, 1, coef, 0, 0, 1 << 16, 1 << 16);
  return w;
}

Status VideoWriter::add_frame(const Image8& image) {
  State& s = *s_;
  if (image.width != s.width || image.height != s.height || image.channels != 3 ||
      image.data.size() != std::size_t(s.width) * s.height * 3)
    return Error{s.path + ": every frame must be " + std::to_string(s.width) + " × " + std::to_string(s.height) + " RGB"};
  const std::uint8_t* rgb = image.data.data();
  if (s.cw != s.width || s.ch != s.height) {
    // Pad to even sides by repeating the last column and row.
    s.padded.resize(std::size_t(s.cw) * s.ch * 3);
    for (int y = 0; y < s.ch; ++y) {
      const std::uint8_t* src = rgb + std::size_t(std::min(y, s.height - 1)) * s.width * 3;
      std::uint8_t* dst = s.padded.data() + std::size_t(y) * s.cw * 3;
      std::copy(src, src + std::size_t(s.width) * 3, dst);
      if (s.cw != s.width) std::copy(src + std::size_t(s.width - 1) * 3, src + std::size_t(s.width) * 3, dst + std::size_t(s.width) * 3);
    }
    rgb = s.padded.data();
  }
  int r = av_frame_make_writable(s.frame);
  if (r < 0) return s.fail("out of memory", r);
  const std::uint8_t* src[1] = {rgb};
  const int stride[1] = {s.cw * 3};
  sws_scale(s.sws, src, stride, 0, s.ch, s.frame->data, s.frame->linesize);
  s.frame->pts = s.next_pts++;
  return s.encode(s.frame);
}

Status VideoWriter::finish() {
  State& s = *s_;
  if (Status st = s.encode(nullptr); !st) return st;
  int r = av_write_trailer(s.format);
  if (r < 0) return s.fail("cannot finish the video", r);
  r = avio_closep(&s.format->pb);
  if (r < 0) return s.fail("cannot close the video", r);
  std::error_code ec;
  std::filesystem::rename(s.temp, s.path, ec);
  if (ec) return Error{s.path + ": cannot put the video in place (" + ec.message() + ")"};
  s.finished = true;
  return {};
}

}  // namespace dcshape
