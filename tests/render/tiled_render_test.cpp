// Tiled renders and streamed PNGs: the poster equals the one-piece render; parts assemble into it.
#include "dcshape/render/tiled_render.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "dcshape/formats/document_io.h"
#include "dcshape/render/png_stream.h"

namespace dcshape {
namespace {

// The sanitizer build runs the same checks on a smaller image (10× slower code).
#if defined(__SANITIZE_ADDRESS__)
constexpr double kPosterScale = 4.0;  // 2048²
#else
constexpr double kPosterScale = 8.0;  // 4096²
#endif

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("dcshape_tiles_" + std::to_string(::getpid()) + "_" + name)).string();
}

int largest_difference(const Image8& a, const Image8& b) {
  int worst = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) worst = std::max(worst, std::abs(int(a.data[i]) - int(b.data[i])));
  return worst;
}

// The tiled poster (tiles of 1024 px, each a window render) equals the one-piece render: at 8
// bits no value differs by more than 1 (their float values within 1/255).
TEST(TiledRender, PosterEqualsTheOnePieceRender) {
  Result<LoadedDocument> loaded = load_document(DCSHAPE_DATA_DIR "/examples/poivron.xml");
  ASSERT_TRUE(loaded.ok());
  RenderOptions o;
  o.scale = kPosterScale;
  Renderer renderer;
  Result<Image> whole = renderer.render(loaded->document, o);
  ASSERT_TRUE(whole.ok()) << whole.error().message;
  const Image8 one_piece = to_rgb8(*whole);
  Image8 poster = one_piece;
  std::fill(poster.data.begin(), poster.data.end(), 0);
  int rows = 0;
  Renderer tiles;
  Status s = render_in_tiles(loaded->document, o, 1024, 0, tile_band_count(one_piece.height, 1024), tiles,
                             [&](int first, const Image8& band) {
                               EXPECT_EQ(first, rows);
                               std::copy(band.data.begin(), band.data.end(),
                                         poster.data.begin() + std::ptrdiff_t(first) * poster.width * 3);
                               rows += band.height;
                               return Status::success();
                             });
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(rows, one_piece.height);
  const int d = largest_difference(one_piece, poster);
  std::printf("poivron %d² in tiles of 1024: largest difference %d/255\n", one_piece.width, d);
  EXPECT_LE(d, 1);
}

// A PNG streamed in uneven bands decodes to the same pixels as the one-shot encoder's; an
// unfinished stream leaves no file.
TEST(PngStreamWriter, BandsDecodeToTheImage) {
  Image8 img;
  img.width = 301;
  img.height = 517;
  img.channels = 3;
  img.data.resize(std::size_t(img.width) * img.height * 3);
  for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = std::uint8_t((i * 2654435761u) >> 13);
  const std::string path = temp_path("stream.png");
  ThreadPool pool(2);
  {
    Result<std::unique_ptr<PngStreamWriter>> w = PngStreamWriter::open(path, img.width, img.height, {{"k", "v"}});
    ASSERT_TRUE(w.ok());
    for (int y = 0, h = 1; y < img.height; y += h, h = h * 3 + 7) {
      Image8 band;
      band.width = img.width;
      band.channels = 3;
      band.height = std::min(h, img.height - y);
      band.data.assign(img.data.begin() + std::ptrdiff_t(y) * img.width * 3,
                       img.data.begin() + std::ptrdiff_t(y + band.height) * img.width * 3);
      ASSERT_TRUE((*w)->write_rows(band, &pool).ok());
    }
    ASSERT_TRUE((*w)->finish().ok());
  }
  Result<Image8> back = read_png(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->data, img.data);
  std::filesystem::remove(path);
  {
    Result<std::unique_ptr<PngStreamWriter>> w = PngStreamWriter::open(path, img.width, img.height);
    ASSERT_TRUE(w.ok());
    Image8 band = img;
    band.height = 10;
    band.data.resize(std::size_t(img.width) * 10 * 3);
    ASSERT_TRUE((*w)->write_rows(band).ok());
    const Status s = (*w)->finish();
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("rows"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

// Parts written by bands, given in any order, assemble to the whole; a missing part is named.
TEST(AssembleParts, PartsInAnyOrderMakeTheImage) {
  Result<LoadedDocument> loaded = load_document(DCSHAPE_DATA_DIR "/examples/lady_bug.xml");
  ASSERT_TRUE(loaded.ok());
  RenderOptions o;
  o.scale = 2.0;
  Renderer r;
  const int W = loaded->document.width * 2, H = loaded->document.height * 2, tile = 128;
  const int bands = tile_band_count(H, tile);
  std::vector<std::string> parts;
  Image8 whole;
  whole.width = W;
  whole.height = H;
  whole.channels = 3;
  whole.data.resize(std::size_t(W) * H * 3);
  for (int k = 0; k < 3; ++k) {
    const int b0 = bands * k / 3, b1 = bands * (k + 1) / 3;
    const int y0 = b0 * tile, y1 = std::min(H, b1 * tile);
    parts.push_back(temp_path("part" + std::to_string(k) + ".png"));
    auto w = PngStreamWriter::open(parts.back(), W, y1 - y0,
                                   {{kPartTextKey, std::to_string(y0) + " " + std::to_string(y1 - y0) + " " +
                                                       std::to_string(W) + " " + std::to_string(H)}});
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(render_in_tiles(loaded->document, o, tile, b0, b1, r, [&](int first, const Image8& band) {
                  std::copy(band.data.begin(), band.data.end(), whole.data.begin() + std::ptrdiff_t(first) * W * 3);
                  return (*w)->write_rows(band);
                }).ok());
    ASSERT_TRUE((*w)->finish().ok());
  }
  const std::string out = temp_path("assembled.png");
  ASSERT_TRUE(assemble_parts({parts[2], parts[0], parts[1]}, out).ok());
  Result<Image8> back = read_png(out);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->data, whole.data);
  std::filesystem::remove(out);
  const Status missing = assemble_parts({parts[0], parts[2]}, out);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("in no part"), std::string::npos) << missing.error().message;
  EXPECT_FALSE(std::filesystem::exists(out));
  for (const std::string& p : parts) std::filesystem::remove(p);
}

}  // namespace
}  // namespace dcshape
