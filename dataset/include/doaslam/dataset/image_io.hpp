// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace doaslam::dataset {

/// 8-bit colour image as OpenCV stores it (CV_8UC3, BGR). Throws IoError if unreadable.
cv::Mat ReadRgb(const std::filesystem::path& file);

/// 16-bit single-channel PNG as stored (depth units or instance ids). Throws InputError for any
/// other pixel type.
cv::Mat ReadUint16(const std::filesystem::path& file);

/// 8-bit single-channel PNG (an exclusion mask: non-zero = masked). Throws InputError for any
/// other pixel type.
cv::Mat ReadUint8(const std::filesystem::path& file);

/// Depth units to metres (CV_32F): value / depth_scale, 0 stays 0 (no data).
cv::Mat DepthToMetres(const cv::Mat& depth_units, double depth_scale);

/// Metres (CV_32F) to depth units (CV_16U), rounded; non-finite, <= 0 or out-of-range become 0.
cv::Mat MetresToDepth(const cv::Mat& depth_m, double depth_scale);

/// PNG bytes of an image (for embedding in reports). Throws IoError if encoding fails.
std::vector<unsigned char> EncodePng(const cv::Mat& image);

/// Writes a PNG atomically (lossless).
void WritePng(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace doaslam::dataset
