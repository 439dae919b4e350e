// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace doaslam::eval::detail {

namespace {

constexpr int kLeft = 60, kRight = 130, kTop = 30, kBottom = 45;

std::string F(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", v);
  return b;
}

std::string Tick(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return b;
}

// a "nice" tick step (1, 2 or 5 times a power of ten) giving about 5 ticks over span
double NiceStep(double span) {
  const double raw = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

void Range(const std::vector<Series>& series, bool use_x, double* lo, double* hi) {
  *lo = 1e300;
  *hi = -1e300;
  for (const auto& s : series) {
    for (double v : use_x ? s.x : s.y) {
      if (!std::isfinite(v)) continue;
      *lo = std::min(*lo, v);
      *hi = std::max(*hi, v);
    }
  }
  if (*lo > *hi) *lo = 0.0, *hi = 1.0;
  if (*hi - *lo < 1e-9) *lo -= 0.5, *hi += 0.5;
}

}  // namespace

std::string PlotSvg(const PlotSpec& spec, const std::vector<Series>& series) {
  double x0, x1, y0, y1;
  Range(series, true, &x0, &x1);
  Range(series, false, &y0, &y1);
  if (spec.x_min < spec.x_max) x0 = spec.x_min, x1 = spec.x_max;
  if (spec.y_min < spec.y_max) y0 = spec.y_min, y1 = spec.y_max;
  const double pw = spec.width_px - kLeft - kRight, ph = spec.height_px - kTop - kBottom;
  if (spec.equal_aspect) {
    // widen the narrower range so one metre is the same length on both axes
    const double scale = std::max((x1 - x0) / pw, (y1 - y0) / ph);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * scale * pw, x1 = cx + 0.5 * scale * pw;
    y0 = cy - 0.5 * scale * ph, y1 = cy + 0.5 * scale * ph;
  }
  const auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * pw; };
  const auto py = [&](double y) { return kTop + ph - (y - y0) / (y1 - y0) * ph; };

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
                    std::to_string(spec.width_px) + "\" height=\"" + std::to_string(spec.height_px) +
                    "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<text x=\"" + F(kLeft + pw / 2) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">" +
         HtmlEscape(spec.title) + "</text>\n";
  if (!spec.background_png.empty()) {
    svg += "<image x=\"" + F(kLeft) + "\" y=\"" + F(kTop) + "\" width=\"" + F(pw) + "\" height=\"" +
           F(ph) + "\" preserveAspectRatio=\"none\" href=\"data:image/png;base64," +
           spec.background_png + "\"/>\n";
  }
  svg += "<rect x=\"" + F(kLeft) + "\" y=\"" + F(kTop) + "\" width=\"" + F(pw) + "\" height=\"" + F(ph) +
         "\" fill=\"none\" stroke=\"#444\"/>\n";
  // ticks and grid
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis ? y0 : x0, hi = axis ? y1 : x1;
    const double step = NiceStep(hi - lo);
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) {
      if (axis == 0) {
        svg += "<line x1=\"" + F(px(v)) + "\" y1=\"" + F(kTop) + "\" x2=\"" + F(px(v)) + "\" y2=\"" +
               F(kTop + ph) + "\" stroke=\"#ddd\"/><text x=\"" + F(px(v)) + "\" y=\"" +
               F(kTop + ph + 14) + "\" text-anchor=\"middle\">" + Tick(v) + "</text>\n";
      } else {
        svg += "<line x1=\"" + F(kLeft) + "\" y1=\"" + F(py(v)) + "\" x2=\"" + F(kLeft + pw) + "\" y2=\"" +
               F(py(v)) + "\" stroke=\"#ddd\"/><text x=\"" + F(kLeft - 5) + "\" y=\"" + F(py(v) + 4) +
               "\" text-anchor=\"end\">" + Tick(v) + "</text>\n";
      }
    }
  }
  svg += "<text x=\"" + F(kLeft + pw / 2) + "\" y=\"" + F(spec.height_px - 8.0) +
         "\" text-anchor=\"middle\">" + HtmlEscape(spec.x_label) + "</text>\n";
  svg += "<text transform=\"translate(14," + F(kTop + ph / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         HtmlEscape(spec.y_label) + "</text>\n";
  // series, clipped to the plot area
  svg += "<clipPath id=\"" + spec.id + "\"><rect x=\"" + F(kLeft) + "\" y=\"" + F(kTop) + "\" width=\"" + F(pw) +
         "\" height=\"" + F(ph) + "\"/></clipPath>\n<g clip-path=\"url(#" + spec.id + ")\">\n";
  for (const auto& s : series) {
    if (s.dots) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        svg += "<circle cx=\"" + F(px(s.x[i])) + "\" cy=\"" + F(py(s.y[i])) + "\" r=\"1.6\" fill=\"" +
               s.color + "\"/>";
      }
      svg += "\n";
      continue;
    }
    std::string points;
    for (std::size_t i = 0; i < s.x.size(); ++i) points += F(px(s.x[i])) + "," + F(py(s.y[i])) + " ";
    svg += "<polyline fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"1.5\" points=\"" + points + "\"/>\n";
  }
  svg += "</g>\n";
  // legend
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double y = kTop + 10.0 + 16.0 * static_cast<double>(i);
    svg += "<rect x=\"" + F(kLeft + pw + 10) + "\" y=\"" + F(y - 8) + "\" width=\"12\" height=\"4\" fill=\"" +
           series[i].color + "\"/><text x=\"" + F(kLeft + pw + 28) + "\" y=\"" + F(y - 3) + "\">" +
           HtmlEscape(series[i].name) + "</text>\n";
  }
  return svg + "</svg>\n";
}

std::string Base64(const std::vector<unsigned char>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned>(bytes[i]) << 16) |
                       (i + 1 < bytes.size() ? static_cast<unsigned>(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? static_cast<unsigned>(bytes[i + 2]) : 0u);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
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

std::string PaletteColor(std::size_t index) {
  static const char* const kColors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                        "#E69F00", "#56B4E9", "#F0E442", "#999999"};
  return kColors[index % 8];
}

}  // namespace doaslam::eval::detail
