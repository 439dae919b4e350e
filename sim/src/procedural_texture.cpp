// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/procedural_texture.hpp"

#include <algorithm>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "doaslam/error.hpp"

namespace doaslam::sim {

namespace {

using dataset::TextureKind;

// uniform double in [0, 1) from the raw 64-bit stream (independent of library distributions)
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

cv::Scalar Shade(const Eigen::Vector3d& rgb, double gain, std::mt19937_64& rng, double hue_jitter) {
  cv::Scalar c;
  for (int k = 0; k < 3; ++k) {
    const double jitter = 1.0 + hue_jitter * (2.0 * Uniform(rng) - 1.0);
    c[k] = std::clamp(255.0 * rgb[k] * gain * jitter + 40.0 * (gain - 1.0), 0.0, 255.0);
  }
  return c;
}

void Speckles(cv::Mat& img, const Eigen::Vector3d& rgb, int count, std::mt19937_64& rng) {
  for (int i = 0; i < count; ++i) {
    const cv::Point p(static_cast<int>(Uniform(rng) * img.cols),
                      static_cast<int>(Uniform(rng) * img.rows));
    const int r = 1 + static_cast<int>(Uniform(rng) * std::max(2, img.cols / 64));
    cv::circle(img, p, r, Shade(rgb, 0.2 + 1.6 * Uniform(rng), rng, 0.3), cv::FILLED, cv::LINE_8);
  }
}

void Blocks(cv::Mat& img, const Eigen::Vector3d& rgb, std::mt19937_64& rng) {
  const int n = 60;
  for (int i = 0; i < n; ++i) {
    const int w = 4 + static_cast<int>(Uniform(rng) * img.cols / 5);
    const int h = 4 + static_cast<int>(Uniform(rng) * img.rows / 5);
    const cv::Point a(static_cast<int>(Uniform(rng) * img.cols),
                      static_cast<int>(Uniform(rng) * img.rows));
    const cv::Scalar c = Shade(rgb, 0.3 + 1.3 * Uniform(rng), rng, 0.4);
    if (Uniform(rng) < 0.6) {
      cv::rectangle(img, a, a + cv::Point(w, h), c, cv::FILLED, cv::LINE_8);
    } else {
      cv::circle(img, a, std::max(2, w / 2), c, cv::FILLED, cv::LINE_8);
    }
  }
}

void Noise(cv::Mat& img, const Eigen::Vector3d& rgb, std::mt19937_64& rng) {
  cv::Mat gain(img.rows, img.cols, CV_32F, cv::Scalar(0.0f));
  float weight = 0.5f;
  for (int cells = 4; cells <= img.cols / 2; cells *= 2, weight *= 0.6f) {
    cv::Mat grid(cells, cells, CV_32F);
    for (int r = 0; r < cells; ++r) {
      for (int c = 0; c < cells; ++c) grid.at<float>(r, c) = static_cast<float>(Uniform(rng));
    }
    cv::Mat up;
    cv::resize(grid, up, img.size(), 0, 0, cv::INTER_LINEAR);
    gain += weight * up;
  }
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const double g = 0.35 + 1.1 * gain.at<float>(r, c);
      auto& px = img.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<uchar>(255.0 * rgb[k] * g);
    }
  }
  Speckles(img, rgb, img.cols * img.rows / 400, rng);
}

void Checker(cv::Mat& img, const Eigen::Vector3d& rgb, std::mt19937_64& rng) {
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const cv::Rect cell(j * img.cols / n, i * img.rows / n, img.cols / n, img.rows / n);
      const double gain = (i + j) % 2 == 0 ? 1.2 : 0.45;
      cv::rectangle(img, cell, Shade(rgb, gain, rng, 0.0), cv::FILLED);
      const cv::Point centre(cell.x + static_cast<int>(Uniform(rng) * cell.width),
                             cell.y + static_cast<int>(Uniform(rng) * cell.height));
      cv::circle(img, centre, std::max(2, cell.width / 6), Shade(rgb, 1.7 - gain, rng, 0.5),
                 cv::FILLED);
    }
  }
}

}  // namespace

cv::Mat ProceduralTexture(const dataset::SurfaceLook& look, int width, int height,
                          std::uint64_t seed) {
  if (!look.png.empty()) {
    cv::Mat bgr = cv::imread(look.png.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw IoError("cannot read texture image '" + look.png.string() + "'");
    cv::Mat rgb, sized;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    cv::resize(rgb, sized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    return sized;
  }
  std::mt19937_64 rng(seed);
  cv::Mat img(height, width, CV_8UC3,
              cv::Scalar(255 * look.rgb[0], 255 * look.rgb[1], 255 * look.rgb[2]));
  switch (look.texture) {
    case TextureKind::kPlain: break;
    case TextureKind::kChecker: Checker(img, look.rgb, rng); break;
    case TextureKind::kNoise: Noise(img, look.rgb, rng); break;
    case TextureKind::kBlocks:
      Noise(img, look.rgb, rng);
      Blocks(img, look.rgb, rng);
      break;
  }
  return img;
}

}  // namespace doaslam::sim
