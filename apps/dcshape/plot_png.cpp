#include "plot_png.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "dcshape/render/image.h"

namespace dcshape::cli {

namespace {

class Canvas {
 public:
  Canvas(int w, int h) : img_{w, h, 3, std::vector<std::uint8_t>(std::size_t(w) * h * 3, 255)} {}
  void set(int x, int y, const unsigned char* c) {
    if (x < 0 || y < 0 || x >= img_.width || y >= img_.height) return;
    std::memcpy(&img_.data[(std::size_t(y) * img_.width + x) * 3], c, 3);
  }
  void rect(int x0, int y0, int x1, int y1, const unsigned char* c) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) set(x, y, c);
  }
  // A line of the given thickness (a square brush along a DDA walk).
  void line(double x0, double y0, double x1, double y1, int thick, const unsigned char* c) {
    const int n = int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n;
      const int x = int(std::lround(x0 + t * (x1 - x0))), y = int(std::lround(y0 + t * (y1 - y0)));
      rect(x - thick / 2, y - thick / 2, x + (thick - 1) / 2, y + (thick - 1) / 2, c);
    }
  }
  // Text at (x, y) (top-left), `scale` pixels per font unit.
  void text(double x, double y, const std::string& s, int scale, const unsigned char* c) {
    static char buffer[99999];
    unsigned char col[4] = {c[0], c[1], c[2], 255};
    std::string t = s;
    const int quads = stb_easy_font_print(0, 0, t.data(), col, buffer, sizeof buffer);
    for (int q = 0; q < quads; ++q) {
      const float* v = reinterpret_cast<const float*>(buffer + q * 64);
      // Vertex k at v + 4k: x, y, z, colour.
      const float qx0 = v[0], qy0 = v[1], qx1 = v[8], qy1 = v[9];
      rect(int(x + qx0 * scale), int(y + qy0 * scale), int(x + qx1 * scale) - 1, int(y + qy1 * scale) - 1, c);
    }
  }
  static int text_width(const std::string& s, int scale) {
    std::string t = s;
    return stb_easy_font_width(t.data()) * scale;
  }
  const Image8& image() const { return img_; }

 private:
  Image8 img_;
};

std::string decade_label(int e) {
  if (e >= 0 && e <= 5) return std::to_string(int(std::lround(std::pow(10.0, e))));
  char b[32];
  std::snprintf(b, sizeof b, "%g", std::pow(10.0, e));
  return b;
}

}  // namespace

Status write_loglog_plot(const std::string& path, const std::string& title, const std::string& x_label,
                         const std::string& y_label, const std::vector<PlotSeries>& series, int width, int height) {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const PlotSeries& s : series)
    for (auto [x, y] : s.points)
      if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)) {
        xmin = std::min(xmin, x);
        xmax = std::max(xmax, x);
        ymin = std::min(ymin, y);
        ymax = std::max(ymax, y);
      }
  if (!(xmin <= xmax)) return Error{path + ": nothing to plot"};
  const int ex0 = int(std::floor(std::log10(xmin))), ex1 = std::max(ex0 + 1, int(std::ceil(std::log10(xmax))));
  const int ey0 = int(std::floor(std::log10(ymin))), ey1 = std::max(ey0 + 1, int(std::ceil(std::log10(ymax))));
  const int left = 90, right = 30, top = 60, bottom = 70;
  const double pw = width - left - right, ph = height - top - bottom;
  auto px = [&](double x) { return left + (std::log10(x) - ex0) / (ex1 - ex0) * pw; };
  auto py = [&](double y) { return top + ph - (std::log10(y) - ey0) / (ey1 - ey0) * ph; };

  Canvas c(width, height);
  const unsigned char black[3] = {0, 0, 0}, grid[3] = {225, 225, 225}, grey[3] = {90, 90, 90}, white[3] = {255, 255, 255};
  for (int e = ex0; e <= ex1; ++e) {
    for (int k = 1; k < 10 && e < ex1; ++k) c.line(px(k * std::pow(10.0, e)), top, px(k * std::pow(10.0, e)), top + ph, 1, grid);
    const double x = px(std::pow(10.0, e));
    c.line(x, top, x, top + ph + 6, 1, e == ex0 ? black : grey);
    const std::string l = decade_label(e);
    c.text(x - Canvas::text_width(l, 2) / 2.0, top + ph + 12, l, 2, black);
  }
  for (int e = ey0; e <= ey1; ++e) {
    for (int k = 1; k < 10 && e < ey1; ++k) c.line(left, py(k * std::pow(10.0, e)), left + pw, py(k * std::pow(10.0, e)), 1, grid);
    const double y = py(std::pow(10.0, e));
    c.line(left - 6, y, left + pw, y, 1, e == ey0 ? black : grey);
    const std::string l = decade_label(e);
    c.text(left - 10 - Canvas::text_width(l, 2), y - 7, l, 2, black);
  }
  c.line(left, top, left, top + ph, 2, black);
  c.line(left, top + ph, left + pw, top + ph, 2, black);
  const int ts = Canvas::text_width(title, 2) + 20 < width ? 2 : 1;  // a long title in small type
  c.text((width - Canvas::text_width(title, ts)) / 2.0, 18, title, ts, black);
  c.text(left + (pw - Canvas::text_width(x_label, 2)) / 2.0, height - 32, x_label, 2, black);
  c.text(8, top - 26, y_label, 2, black);

  for (const PlotSeries& s : series) {
    std::vector<std::pair<double, double>> pts;
    for (auto [x, y] : s.points)
      if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)) pts.emplace_back(x, y);
    std::sort(pts.begin(), pts.end());
    for (std::size_t i = 1; i < pts.size(); ++i)
      c.line(px(pts[i - 1].first), py(pts[i - 1].second), px(pts[i].first), py(pts[i].second), 2, s.rgb);
    for (auto [x, y] : pts) c.rect(int(px(x)) - 4, int(py(y)) - 4, int(px(x)) + 4, int(py(y)) + 4, s.rgb);
  }
  // The legend on a white box, over everything.
  int legend_w = 0;
  for (const PlotSeries& s : series) legend_w = std::max(legend_w, Canvas::text_width(s.label, 2));
  // Bottom right: times per frame grow with size, so that corner is the emptiest.
  const int lx = int(left + pw) - 60 - legend_w, ly = int(top + ph) - 16 - 22 * int(series.size());
  c.rect(lx, ly, lx + 52 + legend_w, ly + 8 + 22 * int(series.size()), white);
  int legend_y = ly + 6;
  for (const PlotSeries& s : series) {
    c.rect(lx + 8, legend_y + 2, lx + 28, legend_y + 10, s.rgb);
    c.text(lx + 36, legend_y, s.label, 2, black);
    legend_y += 22;
  }
  return write_png(c.image(), path);
}

}  // namespace dcshape::cli
