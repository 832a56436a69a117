// Reads a video file back with FFmpeg's libraries (libavformat, libavcodec, libswscale), for the
// tests of dcshape's video output: every frame as 8-bit RGB.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>
}

namespace dcshape::testing {

struct DecodedVideo {
  bool ok = false;
  std::string error;
  int width = 0, height = 0;
  double fps = 0;
  std::vector<std::vector<std::uint8_t>> frames;  ///< RGB, width × height × 3 each
};

inline DecodedVideo decode_video(const std::string& path) {
  DecodedVideo out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) {
    out.error = "cannot open";
    return out;
  }
  avformat_find_stream_info(fmt, nullptr);
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (si < 0) {
    out.error = "no video stream";
    avformat_close_input(&fmt);
    return out;
  }
  AVStream* st = fmt->streams[si];
  const AVCodec* dec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, st->codecpar);
  avcodec_open2(ctx, dec, nullptr);
  out.width = ctx->width;
  out.height = ctx->height;
  out.fps = av_q2d(st->avg_frame_rate);
  SwsContext* sws = nullptr;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto take = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      if (!sws) {
        sws = sws_getContext(frame->width, frame->height, AVPixelFormat(frame->format), frame->width, frame->height,
                             AV_PIX_FMT_RGB24, SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
        const int* coef = sws_getCoefficients(SWS_CS_ITU601);
        sws_setColorspaceDetails(sws, coef, 0, coef, 1, 0, 1 << 16, 1 << 16);
      }
      std::vector<std::uint8_t> rgb(std::size_t(frame->width) * frame->height * 3);
      std::uint8_t* dst[1] = {rgb.data()};
      const int stride[1] = {frame->width * 3};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
      out.frames.push_back(std::move(rgb));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == si) {
      avcodec_send_packet(ctx, pkt);
      take();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  take();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  if (sws) sws_freeContext(sws);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  out.ok = true;
  return out;
}

/// PSNR (dB) of `a` (w × h RGB, row stride aw pixels) against `b` (row stride bw), over w × h.
inline double psnr_rgb(const std::uint8_t* a, int aw, const std::uint8_t* b, int bw, int w, int h) {
  double se = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w * 3; ++x) {
      const double d = double(a[std::size_t(y) * aw * 3 + x]) - double(b[std::size_t(y) * bw * 3 + x]);
      se += d * d;
    }
  const double mse = se / (double(w) * h * 3);
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace dcshape::testing
