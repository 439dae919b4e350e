// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/image_io.hpp"

#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"

namespace doaslam::dataset {

namespace {

cv::Mat Read(const std::filesystem::path& file, int flags) {
  cv::Mat image = cv::imread(file.string(), flags);
  if (image.empty()) {
    std::error_code ec;
    throw IoError("cannot read image '" + file.string() + "'" +
                  (std::filesystem::exists(file, ec) ? " (not a readable image)" : " (missing)"));
  }
  return image;
}

}  // namespace

cv::Mat ReadRgb(const std::filesystem::path& file) {
  cv::Mat image = Read(file, cv::IMREAD_COLOR);
  if (image.depth() != CV_8U) {
    throw InputError("'" + file.string() + "': expected an 8-bit colour image");
  }
  return image;
}

namespace {

// a single-channel image of `type` (CV_8UC1 or CV_16UC1), as stored
cv::Mat ReadSingleChannel(const std::filesystem::path& file, int type) {
  cv::Mat image = Read(file, cv::IMREAD_UNCHANGED);
  if (image.type() != type) {
    throw InputError("'" + file.string() + "': expected " + (type == CV_8UC1 ? "an 8" : "a 16") +
                     "-bit single-channel PNG, got " + std::to_string(image.channels()) +
                     " channel(s) of " + std::to_string(8 * static_cast<int>(image.elemSize1())) + " bit");
  }
  return image;
}

}  // namespace

cv::Mat ReadUint16(const std::filesystem::path& file) { return ReadSingleChannel(file, CV_16UC1); }

cv::Mat ReadUint8(const std::filesystem::path& file) { return ReadSingleChannel(file, CV_8UC1); }

cv::Mat DepthToMetres(const cv::Mat& depth_units, double depth_scale) {
  DOASLAM_ASSERT(depth_units.type() == CV_16UC1, "depth must be CV_16UC1");
  cv::Mat depth_m;
  depth_units.convertTo(depth_m, CV_32F, 1.0 / depth_scale);
  return depth_m;
}

cv::Mat MetresToDepth(const cv::Mat& depth_m, double depth_scale) {
  DOASLAM_ASSERT(depth_m.type() == CV_32FC1, "depth must be CV_32FC1");
  cv::Mat units(depth_m.size(), CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* in = depth_m.ptr<float>(r);
    auto* out = units.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double v = std::round(static_cast<double>(in[c]) * depth_scale);
      out[c] = (std::isfinite(v) && v > 0 && v <= 65535) ? static_cast<std::uint16_t>(v) : 0;
    }
  }
  return units;
}

std::vector<unsigned char> EncodePng(const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (image.empty() || !cv::imencode(".png", image, bytes)) {
    throw IoError("cannot encode a " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                  " image as PNG");
  }
  return bytes;
}

void WritePng(const std::filesystem::path& file, const cv::Mat& image) {
  detail::RequireWritableFile(file);
  const std::vector<unsigned char> bytes = EncodePng(image);
  detail::WriteFileAtomic(file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace doaslam::dataset
