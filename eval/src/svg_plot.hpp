// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Small self-contained SVG charts for the HTML report (no plotting library needed).
#pragma once

#include <string>
#include <vector>

namespace doaslam::eval::detail {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::string color;   // CSS colour
  bool dots = false;   // markers instead of a line
};

struct PlotSpec {
  std::string id;  // unique within the page (names the clip path)
  std::string title, x_label, y_label;
  int width_px = 560, height_px = 360;
  bool equal_aspect = false;    // same scale on both axes (top views)
  std::string background_png;   // base64 PNG stretched over the plot area (heat maps), or empty
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // fixed ranges when min < max
};

/// An <svg> element with axes, ticks, a legend and the series.
std::string PlotSvg(const PlotSpec& spec, const std::vector<Series>& series);

/// Base64 (RFC 4648) of raw bytes, for data: URIs.
std::string Base64(const std::vector<unsigned char>& bytes);

/// Escapes &, <, > and quotes for HTML text and attributes.
std::string HtmlEscape(const std::string& text);

/// A distinct colour per index (colour-blind-friendly palette).
std::string PaletteColor(std::size_t index);

}  // namespace doaslam::eval::detail
