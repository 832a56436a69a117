// SVG export: base64 against RFC 4648's vectors and an independent decoder; the SVG's size,
// viewBox, layers and path data read back as the document's canvas and control points.
#include "dcshape/formats/svg_export.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <regex>
#include <string>

#include "common/shapes.h"
#include "dcshape/formats/document_io.h"

namespace {

using dcshape::base64;

// The oracle: a plain decoder written from the RFC's table.
std::string svg_test_unbase64(const std::string& s) {
  auto digit = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  unsigned acc = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    acc = (acc << 6) | unsigned(digit(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += char((acc >> bits) & 255);
    }
  }
  return out;
}

TEST(SvgExport, Base64MatchesTheRfcVectorsAndRoundTrips) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  std::mt19937 rng(7);
  for (int n = 0; n < 64; ++n) {
    std::string bytes(n * 7 + n % 3, '\0');
    for (char& c : bytes) c = char(rng() & 255);
    const std::string enc = base64(bytes);
    EXPECT_EQ(enc.size() % 4, 0u);
    EXPECT_EQ(svg_test_unbase64(enc), bytes);
  }
}

TEST(SvgExport, CanvasLayersAndPathDataAreTheDocuments) {
  dcshape::Result<dcshape::LoadedDocument> loaded =
      dcshape::load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const dcshape::Document& doc = loaded->document;
  const std::string png = "\x89PNG\r\n\x1a\n-not-really-a-png";
  dcshape::SvgOptions o;
  o.curves = dcshape::SvgCurves::kShown;
  const std::string svg = dcshape::svg_document(doc, png, o);
  const std::string w = std::to_string(doc.width), h = std::to_string(doc.height);
  EXPECT_NE(svg.find("width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\""), std::string::npos);
  EXPECT_NE(svg.find("<image x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\""), std::string::npos);

  // The embedded bytes are the PNG's.
  const std::smatch m = [&] {
    std::smatch mm;
    std::regex_search(svg, mm, std::regex("data:image/png;base64,([A-Za-z0-9+/=]*)\""));
    return mm;
  }();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(svg_test_unbase64(m[1].str()), png);

  // One <path> per path, in order, whose numbers are the control points to 1/1000 px.
  const std::regex path_re("<path id=\"path-([0-9]+)\"[^>]*d=\"([^\"]*)\"");
  std::size_t count = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path_re); it != std::sregex_iterator(); ++it, ++count) {
    ASSERT_EQ(std::stoul((*it)[1].str()), count);
    const std::string d = (*it)[2].str();
    std::vector<double> numbers;
    std::string letters;
    for (std::size_t i = 0; i < d.size();) {
      if (d[i] == 'M' || d[i] == 'C') {
        letters += d[i++];
      } else if (d[i] == ' ') {
        ++i;
      } else {
        char* end = nullptr;
        numbers.push_back(std::strtod(d.c_str() + i, &end));
        i = std::size_t(end - d.c_str());
      }
    }
    const dcshape::Path& p = doc.paths[count];
    ASSERT_EQ(numbers.size(), 2 * p.points.size());
    EXPECT_EQ(letters, "M" + std::string((p.points.size() - 1) / 3, 'C'));
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      EXPECT_NEAR(numbers[2 * k], p.points[k].x, 5.001e-4);
      EXPECT_NEAR(numbers[2 * k + 1], p.points[k].y, 5.001e-4);
    }
  }
  EXPECT_EQ(count, doc.paths.size());

  // Hidden: the layer is there with display:none; none: no curve at all.
  o.curves = dcshape::SvgCurves::kHidden;
  const std::string hidden = dcshape::svg_document(doc, png, o);
  EXPECT_NE(hidden.find("inkscape:label=\"Diffusion curves\""), std::string::npos);
  EXPECT_NE(hidden.find("style=\"display:none\""), std::string::npos);
  o.curves = dcshape::SvgCurves::kNone;
  EXPECT_EQ(dcshape::svg_document(doc, png, o).find("<path"), std::string::npos);
}

}  // namespace
