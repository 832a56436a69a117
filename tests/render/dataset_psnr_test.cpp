// Real data: rendered images against the reference PNGs of the original software.
// The references come from an unconverged solver with greyer backgrounds, so the thresholds are
// modest; a swapped axis, colour or side scores far lower.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "dcshape/formats/document_io.h"
#include "dcshape/render/renderer.h"

namespace dcshape {
namespace {

double psnr_of(const std::string& xml, const std::string& png) {
  Result<LoadedDocument> doc = load_document(xml);
  EXPECT_TRUE(doc.ok()) << (doc.ok() ? "" : doc.error().message);
  if (!doc) return 0.0;
  Result<Image8> ref = read_png(png);
  EXPECT_TRUE(ref.ok()) << (ref.ok() ? "" : ref.error().message);
  if (!ref) return 0.0;
  Renderer r(2);
  Result<Image> img = r.render(doc->document, {});
  EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().message);
  if (!img) return 0.0;
  return psnr_rgb(to_rgb8(*img), *ref);
}

TEST(DatasetPsnr, BundledExamplesReachTheirThresholds) {
  const std::string dir = DCSHAPE_DATA_DIR "/examples/";
  struct Case {
    const char* name;
    double min_db;
  };
  for (const Case c : {Case{"poivron", 22.0}, Case{"lady_bug", 27.0}, Case{"flower", 30.0}}) {
    const double db = psnr_of(dir + c.name + ".xml", dir + c.name + ".png");
    std::printf("PSNR %-10s %.2f dB (threshold %.0f)\n", c.name, db, c.min_db);
    EXPECT_GE(db, c.min_db) << c.name;
  }
}

// Prints the PSNR of every 512 × 512 file of the Orzan pack (where the references line up pixel
// for pixel): the seven bundled in tests/data/orzan beside the three of data/examples, and the
// shared datasets' copies too when they sit beside the checkout. Each must at least be
// recognizably the same picture.
TEST(DatasetPsnr, EveryOrzanPackFileOfThe512Canvas) {
  namespace fs = std::filesystem;
  int n = 0;
  auto check_folder = [&](const fs::path& root) {
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.path().extension() != ".xml") continue;
      fs::path png = e.path();
      png.replace_extension(".png");
      if (!fs::exists(png)) continue;
      Result<LoadedDocument> doc = load_document(e.path().string());
      ASSERT_TRUE(doc.ok()) << doc.error().message;
      if (doc->document.width != 512 || doc->document.height != 512) continue;
      const double db = psnr_of(e.path().string(), png.string());
      std::printf("PSNR %-40s %.2f dB\n", e.path().lexically_relative(root.parent_path()).c_str(), db);
      EXPECT_GE(db, 16.0) << e.path();
      ++n;
    }
  };
  check_folder(DCSHAPE_TEST_SOURCE_DIR "/data/orzan");
  EXPECT_EQ(n, 7);
  const fs::path shared = DCSHAPE_SHARED_DATASETS;
  if (fs::is_directory(shared))
    for (const auto& group : fs::directory_iterator(shared))
      if (group.path().filename().string().rfind("orzan2008-pack", 0) == 0) check_folder(group.path());
}

}  // namespace
}  // namespace dcshape
