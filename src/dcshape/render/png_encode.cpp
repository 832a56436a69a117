// encode_png: PNG bytes of an 8-bit image, compressed in parallel strips (zlib); the same
// encoding streamed (PngStreamWriter, png_stream.h) and as an animated PNG's frames
// (ApngWriter, apng_writer.h).
//
// Every row is filtered with PNG's "up" filter (the difference to the row above: diffusion
// curve images are smooth, and "up" alone compresses them within 2 % of libpng's adaptive
// choice of the five filters in half the time). The filtered rows are cut into strips of
// consecutive rows, and each strip is deflated on its own (no shared window, as pigz does):
// all strips but the last end with an empty stored block (Z_SYNC_FLUSH: byte-aligned, not
// final), so their raw deflate streams concatenate into one valid stream. The zlib header and
// the Adler-32 of the whole (combined from the strips' with adler32_combine) wrap it, and the
// stream is written as IDAT chunks. Any PNG reader decodes it; the pixels are the same for
// every strip count (the test decodes with libpng).
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dcshape/render/apng_writer.h"
#include "dcshape/render/image.h"
#include "dcshape/render/png_stream.h"

namespace dcshape {

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

void put_chunk(std::string& out, const char type[4], const char* data, std::size_t length) {
  put_u32(out, std::uint32_t(length));
  const std::size_t at = out.size();
  out.append(type, 4);
  out.append(data, length);
  uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + at), 4);
  // crc32 takes a uInt length: feed large chunks in pieces.
  for (std::size_t done = 0; done < length;) {
    const std::size_t piece = std::min<std::size_t>(length - done, std::size_t(1) << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data + done), uInt(piece));
    done += piece;
  }
  put_u32(out, std::uint32_t(crc));
}

struct Strip {
  int y0 = 0, y1 = 0;
  std::string deflated;
  uLong adler = 1;
  std::size_t raw_bytes = 0;
  bool ok = false;
};

// Filters rows [s.y0, s.y1) of `rows` (row y at rows + y · row_bytes; `above` is the row
// before row 0, nullptr for the image's first) with the "up" filter and deflates them (raw
// stream, level 3): the last strip of the image ends the stream, the others flush to a byte.
void deflate_strip(const std::uint8_t* rows, std::size_t row_bytes, const std::uint8_t* above0,
                   Strip& s, bool last) {
  z_stream z{};
  if (deflateInit2(&z, 3, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return;
  std::vector<std::uint8_t> filtered(row_bytes + 1);
  s.deflated.resize(deflateBound(&z, uLong((row_bytes + 1) * std::size_t(s.y1 - s.y0))) + 64);
  z.next_out = reinterpret_cast<Bytef*>(s.deflated.data());
  z.avail_out = uInt(s.deflated.size());
  bool ok = true;
  for (int y = s.y0; y < s.y1 && ok; ++y) {
    const std::uint8_t* row = rows + row_bytes * std::size_t(y);
    const std::uint8_t* above = y > 0 ? row - row_bytes : above0;
    filtered[0] = 2;  // filter type "up"
    for (std::size_t i = 0; i < row_bytes; ++i)
      filtered[i + 1] = std::uint8_t(row[i] - (above != nullptr ? above[i] : 0));
    s.adler = adler32(s.adler, filtered.data(), uInt(filtered.size()));
    s.raw_bytes += filtered.size();
    z.next_in = filtered.data();
    z.avail_in = uInt(filtered.size());
    const bool final_row = y + 1 == s.y1;
    const int flush = !final_row ? Z_NO_FLUSH : last ? Z_FINISH : Z_SYNC_FLUSH;
    const int rc = deflate(&z, flush);
    ok = (flush == Z_FINISH ? rc == Z_STREAM_END : rc == Z_OK) && z.avail_in == 0;
  }
  if (s.y0 == s.y1) ok = false;
  s.deflated.resize(s.deflated.size() - z.avail_out);
  deflateEnd(&z);
  s.ok = ok;
}

// Rows [0, n) of `rows` deflated in strips of at least 64 rows, one per thread of `pool`,
// appended to `stream`; `adler` is combined with theirs. `last`: these rows end the image.
bool deflate_rows(const std::uint8_t* rows, std::size_t row_bytes, int n, const std::uint8_t* above,
                  bool last, ThreadPool* pool, std::string& stream, uLong& adler) {
  const int threads = pool != nullptr ? pool->size() : 1;
  const int count = std::max(1, std::min(threads, n / 64));
  std::vector<Strip> strips(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    strips[std::size_t(k)].y0 = int(std::int64_t(n) * k / count);
    strips[std::size_t(k)].y1 = int(std::int64_t(n) * (k + 1) / count);
  }
  auto run = [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t k = a; k < b; ++k)
      deflate_strip(rows, row_bytes, above, strips[std::size_t(k)], last && k + 1 == count);
  };
  if (pool != nullptr && count > 1)
    pool->parallel_for(count, run);
  else
    run(0, count);
  for (const Strip& s : strips) {
    if (!s.ok) return false;
    stream += s.deflated;
    adler = adler32_combine(adler, s.adler, z_off_t(s.raw_bytes));
  }
  return true;
}

std::string png_header(int width, int height, int channels) {
  std::string out = {char(0x89), 'P', 'N', 'G', '\r', '\n', char(0x1a), '\n'};
  std::string ihdr;
  put_u32(ihdr, std::uint32_t(width));
  put_u32(ihdr, std::uint32_t(height));
  ihdr += {char(8), char(channels == 4 ? 6 : 2), char(0), char(0), char(0)};
  put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
  return out;
}

constexpr std::size_t kIdat = std::size_t(1) << 20;  // IDAT chunks of 1 MiB

void put_idat(std::string& out, const std::string& stream) {
  for (std::size_t at = 0; at < stream.size(); at += kIdat)
    put_chunk(out, "IDAT", stream.data() + at, std::min(kIdat, stream.size() - at));
}

}  // namespace

Result<std::string> encode_png(const Image8& image, ThreadPool* pool) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 3 && image.channels != 4))
    return Error{"cannot encode an empty image as PNG"};
  if (image.data.size() != std::size_t(image.width) * image.height * image.channels)
    return Error{"cannot encode an image whose pixel buffer does not match its size"};
  std::string stream = {char(0x78), char(0x01)};  // zlib header: deflate, 32 KiB window
  uLong adler = 1;
  if (!deflate_rows(image.data.data(), std::size_t(image.width) * image.channels, image.height, nullptr, true,
                    pool, stream, adler))
    return Error{"zlib failed while compressing the PNG"};
  put_u32(stream, std::uint32_t(adler));
  std::string out = png_header(image.width, image.height, image.channels);
  out.reserve(stream.size() + 128);
  put_idat(out, stream);
  put_chunk(out, "IEND", "", 0);
  return out;
}

Result<std::unique_ptr<PngStreamWriter>> PngStreamWriter::open(const std::string& path, int width, int height,
                                                               const std::vector<std::pair<std::string, std::string>>& text) {
  if (width <= 0 || height <= 0 || width > (1 << 24) || height > (1 << 24))
    return Error{path + ": cannot write a " + std::to_string(width) + " × " + std::to_string(height) + " PNG"};
  Result<std::unique_ptr<AtomicFileWriter>> file = AtomicFileWriter::open(path);
  if (!file) return file.error();
  std::unique_ptr<PngStreamWriter> w(new PngStreamWriter);
  w->file_ = std::move(*file);
  w->path_ = path;
  w->width_ = width;
  w->height_ = height;
  std::string head = png_header(width, height, 3);
  for (const auto& [key, value] : text) {
    const std::string body = key + std::string(1, '\0') + value;
    put_chunk(head, "tEXt", body.data(), body.size());
  }
  if (Status s = w->file_->append(head); !s) return s.error();
  return w;
}

PngStreamWriter::~PngStreamWriter() = default;

Status PngStreamWriter::write_rows(const Image8& rows, ThreadPool* pool) {
  if (rows.width != width_ || rows.channels != 3 || rows.height <= 0 ||
      rows.data.size() != std::size_t(rows.width) * rows.height * 3)
    return Error{path_ + ": a band of rows must be " + std::to_string(width_) + " RGB pixels wide"};
  if (rows_done_ + rows.height > height_)
    return Error{path_ + ": more rows than the image's " + std::to_string(height_)};
  const std::size_t row_bytes = std::size_t(width_) * 3;
  const bool last = rows_done_ + rows.height == height_;
  std::string stream;
  if (rows_done_ == 0) stream = {char(0x78), char(0x01)};
  if (!deflate_rows(rows.data.data(), row_bytes, rows.height, rows_done_ > 0 ? above_.data() : nullptr, last, pool,
                    stream, adler_))
    return Error{path_ + ": zlib failed while compressing the PNG"};
  if (last) put_u32(stream, std::uint32_t(adler_));
  above_.assign(rows.data.end() - std::ptrdiff_t(row_bytes), rows.data.end());
  rows_done_ += rows.height;
  std::string chunks;
  put_idat(chunks, stream);
  return file_->append(chunks);
}

Status PngStreamWriter::finish() {
  if (rows_done_ != height_)
    return Error{path_ + ": only " + std::to_string(rows_done_) + " of " + std::to_string(height_) +
                 " rows were made; the file was not written"};
  std::string end;
  put_chunk(end, "IEND", "", 0);
  if (Status s = file_->append(end); !s) return s;
  return file_->commit();
}

Result<std::unique_ptr<ApngWriter>> ApngWriter::open(const std::string& path, int width, int height, int frames,
                                                     double fps) {
  if (width <= 0 || height <= 0 || width > (1 << 24) || height > (1 << 24) || frames <= 0)
    return Error{path + ": cannot write " + std::to_string(frames) + " frames of " + std::to_string(width) + " × " +
                 std::to_string(height) + " pixels as an animated PNG"};
  if (!(fps > 0 && fps <= 1000)) return Error{path + ": an animated PNG's frame rate must be in (0, 1000]"};
  Result<std::unique_ptr<AtomicFileWriter>> file = AtomicFileWriter::open(path);
  if (!file) return file.error();
  std::unique_ptr<ApngWriter> w(new ApngWriter);
  w->file_ = std::move(*file);
  w->path_ = path;
  w->width_ = width;
  w->height_ = height;
  w->frames_ = frames;
  // The delay of a frame, num / den seconds (16 bits each): the fraction nearest 1 / fps
  // (continued fractions: 29.97 gives 100/2997, 23.976 gives 125/2997).
  {
    const double target = 1.0 / fps;
    unsigned long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
    double x = target;
    for (int k = 0; k < 40; ++k) {
      const double a = std::floor(x);
      const unsigned long p2 = (unsigned long)(a) * p1 + p0, q2 = (unsigned long)(a) * q1 + q0;
      if (a > 1e9 || p2 > 65535 || q2 > 65535) break;
      p0 = p1, q0 = q1, p1 = p2, q1 = q2;
      if (x - a < 1e-12) break;
      x = 1.0 / (x - a);
    }
    if (q1 == 0 || p1 == 0) p1 = std::min<unsigned long>(65535, std::max<unsigned long>(1, (unsigned long)std::lround(target))), q1 = 1;
    w->delay_num_ = unsigned(p1);
    w->delay_den_ = unsigned(q1);
  }
  std::string head = png_header(width, height, 3);
  std::string actl;
  put_u32(actl, std::uint32_t(frames));
  put_u32(actl, 0);  // plays: 0, forever
  put_chunk(head, "acTL", actl.data(), actl.size());
  if (Status s = w->file_->append(head); !s) return s.error();
  return w;
}

ApngWriter::~ApngWriter() = default;

Status ApngWriter::add_frame(const Image8& frame, ThreadPool* pool) {
  if (frame.width != width_ || frame.height != height_ || frame.channels != 3 ||
      frame.data.size() != std::size_t(width_) * height_ * 3)
    return Error{path_ + ": every frame must be " + std::to_string(width_) + " × " + std::to_string(height_) + " RGB"};
  if (added_ >= frames_) return Error{path_ + ": more frames than the " + std::to_string(frames_) + " announced"};
  std::string stream = {char(0x78), char(0x01)};
  uLong adler = 1;
  if (!deflate_rows(frame.data.data(), std::size_t(width_) * 3, height_, nullptr, true, pool, stream, adler))
    return Error{path_ + ": zlib failed while compressing frame " + std::to_string(added_)};
  put_u32(stream, std::uint32_t(adler));
  std::string chunks, fctl;
  put_u32(fctl, sequence_++);
  put_u32(fctl, std::uint32_t(width_));
  put_u32(fctl, std::uint32_t(height_));
  put_u32(fctl, 0);  // x offset
  put_u32(fctl, 0);  // y offset
  fctl += {char(delay_num_ >> 8), char(delay_num_), char(delay_den_ >> 8), char(delay_den_)};
  fctl += {char(0), char(0)};  // dispose: none; blend: source (every frame is whole)
  put_chunk(chunks, "fcTL", fctl.data(), fctl.size());
  if (added_ == 0) {
    put_idat(chunks, stream);  // the first frame is the PNG's own image
  } else {
    for (std::size_t at = 0; at < stream.size(); at += kIdat) {
      std::string fdat;
      put_u32(fdat, sequence_++);
      fdat.append(stream, at, std::min(kIdat, stream.size() - at));
      put_chunk(chunks, "fdAT", fdat.data(), fdat.size());
    }
  }
  ++added_;
  return file_->append(chunks);
}

Status ApngWriter::finish() {
  if (added_ != frames_)
    return Error{path_ + ": only " + std::to_string(added_) + " of " + std::to_string(frames_) +
                 " frames were made; the file was not written"};
  std::string end;
  put_chunk(end, "IEND", "", 0);
  if (Status s = file_->append(end); !s) return s;
  return file_->commit();
}

}  // namespace dcshape
