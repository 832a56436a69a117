#include "dcshape/formats/svg_export.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <system_error>

namespace dcshape {

namespace {

// Shortest text reading back as `v`, rounded to 1/1000 px (far below what a display shows)
// so that a large document's SVG stays compact.
void append_svg_number(std::string& out, double v) {
  v = std::round(v * 1000.0) / 1000.0;
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (r.ec != std::errc()) r = std::to_chars(buf, buf + sizeof buf, v);  // |v| beyond 1e60: exponent form
  out.append(buf, r.ptr);
}

// Text for an attribute value between double quotes.
std::string svg_escaped(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void append_path_data(std::string& out, const Path& path) {
  if (path.points.empty()) return;
  out += "M ";
  append_svg_number(out, path.points[0].x);
  out += ' ';
  append_svg_number(out, path.points[0].y);
  for (std::size_t i = 1; i + 2 < path.points.size(); i += 3) {
    out += " C";
    for (std::size_t k = i; k < i + 3; ++k) {
      out += ' ';
      append_svg_number(out, path.points[k].x);
      out += ' ';
      append_svg_number(out, path.points[k].y);
    }
  }
}

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const unsigned v = (unsigned(std::uint8_t(bytes[i])) << 16) | (unsigned(std::uint8_t(bytes[i + 1])) << 8) |
                       unsigned(std::uint8_t(bytes[i + 2]));
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    unsigned v = unsigned(std::uint8_t(bytes[i])) << 16;
    if (rest == 2) v |= unsigned(std::uint8_t(bytes[i + 1])) << 8;
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += rest == 2 ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string svg_document(const Document& doc, std::string_view png, const SvgOptions& options) {
  const std::string w = std::to_string(doc.width), h = std::to_string(doc.height);
  std::string out;
  out.reserve(png.size() * 4 / 3 + 1024 + doc.paths.size() * 128);
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<!-- A diffusion curve image written by dcshape: the rendered picture (PNG) under its curves. -->\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\"\n"
         "     xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"\n"
         "     xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\"\n";
  out += "     width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  out += "  <g id=\"diffusion-image\" inkscape:groupmode=\"layer\" inkscape:label=\"Diffusion image\" "
         "sodipodi:insensitive=\"true\">\n";
  out += "    <image x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h +
         "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64,";
  out += base64(png);
  out += "\"/>\n  </g>\n";
  if (options.curves != SvgCurves::kNone) {
    out += "  <g id=\"diffusion-curves\" inkscape:groupmode=\"layer\" inkscape:label=\"Diffusion curves\" fill=\"none\" stroke=\"";
    out += svg_escaped(options.stroke);
    out += "\" stroke-width=\"";
    append_svg_number(out, options.stroke_width);
    out += "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    if (options.curves == SvgCurves::kHidden) out += " style=\"display:none\"";
    out += ">\n";
    for (std::size_t p = 0; p < doc.paths.size(); ++p) {
      out += "    <path id=\"path-" + std::to_string(p) + "\" vector-effect=\"non-scaling-stroke\" d=\"";
      append_path_data(out, doc.paths[p]);
      out += "\"/>\n";
    }
    out += "  </g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace dcshape
