// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// ORB extraction after ORB-SLAM2's ORBextractor (ALGORITHMS.md §6.1); descriptors from
// cv::ORB::compute.
#include "doaslam/vo/orb_extractor.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "doaslam/error.hpp"
#include "vo/mask_check.hpp"
#include "vo/quadtree_spread.hpp"

namespace doaslam::vo {

namespace {

constexpr int kPatchSize = 31;
constexpr int kHalfPatch = 15;
constexpr int kMinBorder = 16;  // keypoints stay this far inside each level (patch radius + 1)
constexpr int kFastRadius = 3;

// level pixel to level-0 pixel: cv::resize maps pixel centres as (x + 0.5) s - 0.5
cv::Point2f ToLevel0(cv::Point2f pt, double scale) {
  const auto s = static_cast<float>(scale);
  return {(pt.x + 0.5f) * s - 0.5f, (pt.y + 0.5f) * s - 0.5f};
}

// Harris corner response over a 7x7 block (as cv::ORB's HARRIS_SCORE), k = 0.04
float HarrisResponse(const cv::Mat& image, cv::Point2f pt) {
  constexpr int kBlock = 7;
  constexpr int kHalf = kBlock / 2;
  const int x0 = cvRound(pt.x) - kHalf;
  const int y0 = cvRound(pt.y) - kHalf;
  const int step = static_cast<int>(image.step1());
  double a = 0, b = 0, c = 0;
  for (int y = 0; y < kBlock; ++y) {
    const uchar* p = image.ptr<uchar>(y0 + y) + x0;
    for (int x = 0; x < kBlock; ++x, ++p) {
      const int ix =
          (p[1] - p[-1]) * 2 + (p[-step + 1] - p[-step - 1]) + (p[step + 1] - p[step - 1]);
      const int iy =
          (p[step] - p[-step]) * 2 + (p[step - 1] - p[-step - 1]) + (p[step + 1] - p[-step + 1]);
      a += ix * ix;
      b += iy * iy;
      c += ix * iy;
    }
  }
  return static_cast<float>(a * b - c * c - 0.04 * (a + b) * (a + b));
}

}  // namespace

void OrbOptions::Validate() const {
  constexpr const char* kOwner = "OrbOptions";
  DOASLAM_CHECK_OPTION(kOwner, num_features, num_features > 0 && num_features <= 100000);
  DOASLAM_CHECK_OPTION(kOwner, scale_factor, scale_factor > 1.0 && scale_factor <= 4.0);
  DOASLAM_CHECK_RANGE(kOwner, num_levels, 1, 16);
  DOASLAM_CHECK_OPTION(kOwner, initial_fast_threshold,
                       initial_fast_threshold > 0 && initial_fast_threshold < 255);
  DOASLAM_CHECK_OPTION(kOwner, min_fast_threshold,
                       min_fast_threshold > 0 && min_fast_threshold <= initial_fast_threshold);
  DOASLAM_CHECK_RANGE(kOwner, cell_size_px, 8, 512);
}

OrbExtractor::OrbExtractor(const OrbOptions& options) : options_(options) {
  options_.Validate();
  const int levels = options_.num_levels;
  scales_.resize(static_cast<std::size_t>(levels));
  for (int l = 0; l < levels; ++l)
    scales_[static_cast<std::size_t>(l)] = std::pow(options_.scale_factor, l);

  // per-level counts: geometric series n0 (1 + 1/s + ...), remainder to the last level
  const double inv = 1.0 / options_.scale_factor;
  double per_level = options_.num_features * (1.0 - inv) / (1.0 - std::pow(inv, levels));
  int sum = 0;
  features_per_level_.resize(static_cast<std::size_t>(levels));
  for (int l = 0; l < levels - 1; ++l) {
    features_per_level_[static_cast<std::size_t>(l)] = static_cast<int>(std::lround(per_level));
    sum += features_per_level_[static_cast<std::size_t>(l)];
    per_level *= inv;
  }
  features_per_level_.back() = std::max(options_.num_features - sum, 0);

  // circular patch half-widths for the intensity centroid (as in ORB)
  umax_.resize(kHalfPatch + 1);
  const int vmax = static_cast<int>(std::floor(kHalfPatch * std::sqrt(2.0) / 2 + 1));
  const int vmin = static_cast<int>(std::ceil(kHalfPatch * std::sqrt(2.0) / 2));
  for (int v = 0; v <= vmax; ++v) {
    umax_[static_cast<std::size_t>(v)] =
        static_cast<int>(std::lround(std::sqrt(double(kHalfPatch * kHalfPatch - v * v))));
  }
  for (int v = kHalfPatch, v0 = 0; v >= vmin; --v) {
    while (umax_[static_cast<std::size_t>(v0)] == umax_[static_cast<std::size_t>(v0 + 1)]) ++v0;
    umax_[static_cast<std::size_t>(v)] = v0;
    ++v0;
  }

  orb_ = cv::ORB::create(options_.num_features, static_cast<float>(options_.scale_factor), levels,
                         kMinBorder, 0, 2, cv::ORB::FAST_SCORE, kPatchSize,
                         options_.initial_fast_threshold);
}

float OrbExtractor::Orientation(const cv::Mat& image, cv::Point2f pt) const {
  // intensity centroid over the radius-15 disc (Rublee et al. 2011)
  const int cx = cvRound(pt.x);
  const int cy = cvRound(pt.y);
  const int step = static_cast<int>(image.step1());
  const uchar* center = image.ptr<uchar>(cy) + cx;
  int m01 = 0;
  int m10 = 0;
  for (int u = -kHalfPatch; u <= kHalfPatch; ++u) m10 += u * center[u];
  for (int v = 1; v <= kHalfPatch; ++v) {
    int v_sum = 0;
    const int d = umax_[static_cast<std::size_t>(v)];
    for (int u = -d; u <= d; ++u) {
      const int val_plus = center[u + v * step];
      const int val_minus = center[u - v * step];
      v_sum += val_plus - val_minus;
      m10 += u * (val_plus + val_minus);
    }
    m01 += v * v_sum;
  }
  float angle = cv::fastAtan2(static_cast<float>(m01), static_cast<float>(m10));
  return angle >= 360.f ? angle - 360.f : angle;
}

std::vector<cv::KeyPoint> OrbExtractor::DetectLevel(int level, const cv::Mat& exclusion_mask,
                                                    std::vector<cv::KeyPoint>* masked) const {
  const cv::Mat& image = pyramid_[static_cast<std::size_t>(level)];
  const double scale = scales_[static_cast<std::size_t>(level)];
  const int x_min = kMinBorder - kFastRadius;
  const int y_min = kMinBorder - kFastRadius;
  const int x_max = image.cols - kMinBorder + kFastRadius;
  const int y_max = image.rows - kMinBorder + kFastRadius;
  const int width = x_max - x_min;
  const int height = y_max - y_min;
  if (width <= 2 * kFastRadius || height <= 2 * kFastRadius) return {};

  // FAST per cell (cells overlap by the FAST radius), threshold fallback in empty cells
  const int cols = std::max(1, width / options_.cell_size_px);
  const int rows = std::max(1, height / options_.cell_size_px);
  const int cell_w = (width + cols - 1) / cols;
  const int cell_h = (height + rows - 1) / rows;
  std::vector<cv::KeyPoint> candidates;
  std::vector<cv::KeyPoint> masked_candidates;
  std::vector<cv::KeyPoint> cell_kps;
  for (int r = 0; r < rows; ++r) {
    const int y0 = y_min + r * cell_h;
    if (y0 >= y_max - 2 * kFastRadius) break;
    const int y1 = std::min(y0 + cell_h + 2 * kFastRadius, y_max);
    for (int c = 0; c < cols; ++c) {
      const int x0 = x_min + c * cell_w;
      if (x0 >= x_max - 2 * kFastRadius) break;
      const int x1 = std::min(x0 + cell_w + 2 * kFastRadius, x_max);
      const cv::Mat cell = image(cv::Range(y0, y1), cv::Range(x0, x1));
      cell_kps.clear();
      cv::FAST(cell, cell_kps, options_.initial_fast_threshold, true);
      if (cell_kps.empty()) cv::FAST(cell, cell_kps, options_.min_fast_threshold, true);
      for (auto& kp : cell_kps) {
        kp.pt.x += static_cast<float>(x0);
        kp.pt.y += static_cast<float>(y0);
        // the exclusion mask applies before spreading, so masked areas do not use up the budget
        bool inside = false;
        if (!exclusion_mask.empty()) {
          const cv::Point2f p0 = ToLevel0(kp.pt, scale);
          const int u = std::clamp(cvRound(p0.x), 0, exclusion_mask.cols - 1);
          const int v = std::clamp(cvRound(p0.y), 0, exclusion_mask.rows - 1);
          inside = exclusion_mask.at<uchar>(v, u) != 0;
          if (inside && masked == nullptr) continue;
        }
        // rank by cornerness: FAST also fires along curved edges, which match imprecisely
        kp.response = HarrisResponse(image, kp.pt);
        (inside ? masked_candidates : candidates).push_back(kp);
      }
    }
  }

  const cv::Rect2f area(static_cast<float>(kMinBorder), static_cast<float>(kMinBorder),
                        static_cast<float>(image.cols - 2 * kMinBorder),
                        static_cast<float>(image.rows - 2 * kMinBorder));
  const int budget = features_per_level_[static_cast<std::size_t>(level)];
  const auto finish = [&](std::vector<cv::KeyPoint>& kps) {
    for (auto& kp : kps) {
      kp.angle = Orientation(image, kp.pt);
      kp.octave = level;
      kp.size = static_cast<float>(kPatchSize * scale);
    }
  };
  if (masked != nullptr) {
    *masked = detail::QuadtreeSpread(masked_candidates, area, budget);
    finish(*masked);
  }
  std::vector<cv::KeyPoint> kept = detail::QuadtreeSpread(candidates, area, budget);
  finish(kept);
  return kept;
}

OrbFeatures OrbExtractor::Extract(const cv::Mat& gray, const cv::Mat& exclusion_mask,
                                  MaskedKeypoints masked) {
  if (gray.empty() || gray.type() != CV_8UC1) {
    throw InputError("OrbExtractor::Extract: the image must be a non-empty CV_8UC1 image");
  }
  doaslam::detail::RequireExclusionMask(exclusion_mask, gray.size(), "OrbExtractor::Extract");

  // pyramid: each level resized from the previous one (INTER_LINEAR)
  pyramid_.resize(static_cast<std::size_t>(options_.num_levels));
  pyramid_[0] = gray;
  for (std::size_t l = 1; l < pyramid_.size(); ++l) {
    const cv::Size size(cvRound(gray.cols / scales_[l]), cvRound(gray.rows / scales_[l]));
    cv::resize(pyramid_[l - 1], pyramid_[l], size, 0, 0, cv::INTER_LINEAR);
  }

  // keypoints per level in level-0 coordinates; class_id tracks them through cv::ORB::compute
  // (the masked ones, with kFlag, after all free ones)
  OrbFeatures out;
  std::vector<cv::KeyPoint> all;
  std::vector<cv::KeyPoint> computed;
  const auto levels = static_cast<std::size_t>(options_.num_levels);
  std::vector<std::vector<cv::KeyPoint>> masked_levels(levels);
  const auto add = [&](std::vector<cv::KeyPoint>& kps, int level) {
    const auto scale = static_cast<float>(scales_[static_cast<std::size_t>(level)]);
    for (auto& kp : kps) {
      // cv::ORB::compute expects level coordinates times the scale
      kp.class_id = static_cast<int>(all.size());
      cv::KeyPoint for_orb = kp;
      for_orb.pt *= scale;
      computed.push_back(for_orb);
      kp.pt = ToLevel0(kp.pt, scale);
      all.push_back(kp);
    }
  };
  const bool flag = masked == MaskedKeypoints::kFlag && !exclusion_mask.empty();
  for (int l = 0; l < options_.num_levels; ++l) {
    auto* masked_out = flag ? &masked_levels[static_cast<std::size_t>(l)] : nullptr;
    std::vector<cv::KeyPoint> kps = DetectLevel(l, exclusion_mask, masked_out);
    add(kps, l);
  }
  const std::size_t num_free = all.size();
  for (int l = 0; l < options_.num_levels; ++l) add(masked_levels[static_cast<std::size_t>(l)], l);
  if (all.empty()) {
    out.descriptors = cv::Mat(0, 32, CV_8U);
    return out;
  }
  cv::Mat descriptors;
  orb_->compute(gray, computed, descriptors);

  // keep input order; points the descriptor stage dropped at the border are left out
  out.keypoints.reserve(computed.size());
  out.descriptors.create(static_cast<int>(computed.size()), 32, CV_8U);
  std::vector<int> row_of(all.size(), -1);
  for (int i = 0; i < static_cast<int>(computed.size()); ++i) {
    row_of[static_cast<std::size_t>(computed[static_cast<std::size_t>(i)].class_id)] = i;
  }
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (row_of[k] < 0) continue;
    const int dst = static_cast<int>(out.keypoints.size());
    descriptors.row(row_of[k]).copyTo(out.descriptors.row(dst));
    out.keypoints.push_back(all[k]);
    out.keypoints.back().class_id = -1;
    out.in_mask.push_back(k >= num_free);
  }
  return out;
}

}  // namespace doaslam::vo
