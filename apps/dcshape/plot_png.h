// A log–log line plot written as a PNG: what `dcshape bench table1 --plot` draws (update and
// render time against segment count). Text with stb_easy_font, no other dependency.
#pragma once

#include <string>
#include <vector>

#include "dcshape/util/result.h"

namespace dcshape::cli {

struct PlotSeries {
  std::string label;
  unsigned char rgb[3] = {0, 0, 0};
  std::vector<std::pair<double, double>> points;  ///< (x, y), both > 0 (others are skipped)
};

/// Draws the series on log–log axes (decade ticks and labels) with a title and a legend, and
/// writes a width × height PNG atomically.
Status write_loglog_plot(const std::string& path, const std::string& title, const std::string& x_label,
                         const std::string& y_label, const std::vector<PlotSeries>& series, int width = 900,
                         int height = 560);

}  // namespace dcshape::cli
