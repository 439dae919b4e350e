// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/orb_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"
#include "support/expect_error.hpp"
#include "doaslam/vo/frame.hpp"
#include "doaslam/vo/orb_matcher.hpp"

namespace doaslam::vo {
namespace {

using doaslam::testing::ExpectErrorContaining;

// deterministic blob texture, 640x480
cv::Mat TestImage(int seed) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(128));
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_int_distribution<int> x(0, 639), y(0, 479), r(2, 14), g(0, 255);
  for (int i = 0; i < 2500; ++i) {
    cv::circle(img, {x(rng), y(rng)}, r(rng), cv::Scalar(g(rng)), cv::FILLED, cv::LINE_AA);
  }
  return img;
}

std::vector<Descriptor> Descriptors(const OrbFeatures& f) {
  std::vector<Descriptor> d(f.keypoints.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::memcpy(d[i].data(), f.descriptors.ptr(static_cast<int>(i)), 32);
  }
  return d;
}

TEST(OrbExtractor, ExtractsTheTargetCountSpreadOverTheImage) {
  OrbExtractor extractor;
  const OrbFeatures f = extractor.Extract(TestImage(1));
  EXPECT_GE(f.keypoints.size(), 950u);
  EXPECT_LE(f.keypoints.size(), 1000u);
  EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.keypoints.size()));
  // at least 80 % of the 40 px cells hold a keypoint (quadtree spreading, ALGORITHMS.md §6.1)
  std::vector<int> cells(16 * 12, 0);
  for (const auto& kp : f.keypoints) {
    cells[static_cast<std::size_t>(static_cast<int>(kp.pt.y / 40) * 16 +
                                   static_cast<int>(kp.pt.x / 40))] = 1;
  }
  int covered = 0;
  for (int c : cells) covered += c;
  EXPECT_GE(covered, static_cast<int>(0.8 * 16 * 12));
  int levels_used = 0;
  std::vector<int> per_level(8, 0);
  for (const auto& kp : f.keypoints) ++per_level[static_cast<std::size_t>(kp.octave)];
  for (int n : per_level) levels_used += n > 0 ? 1 : 0;
  EXPECT_EQ(levels_used, 8);
}

TEST(OrbExtractor, NoKeypointInsideTheExclusionMask) {
  OrbExtractor extractor;
  cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(200, 100, 240, 260), cv::Scalar(255), cv::FILLED);
  cv::circle(mask, {80, 400}, 50, cv::Scalar(1), cv::FILLED);
  const OrbFeatures f = extractor.Extract(TestImage(2), mask);
  EXPECT_GE(f.keypoints.size(), 900u);  // the budget goes to the unmasked area
  for (const auto& kp : f.keypoints) {
    EXPECT_EQ(mask.at<uchar>(cvRound(kp.pt.y), cvRound(kp.pt.x)), 0) << kp.pt;
  }
}

// kFlag keeps the free keypoints of kDrop, in order, and adds ones inside the mask, spread over it
// with their own budget (ALGORITHMS.md §6.1)
TEST(OrbExtractor, FlaggedMaskedKeypointsFollowTheFreeOnes) {
  OrbExtractor extractor;
  cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
  mask.colRange(0, 320).setTo(255);
  const cv::Mat image = TestImage(3);
  const OrbFeatures drop = extractor.Extract(image, mask);
  const OrbFeatures flag = extractor.Extract(image, mask, MaskedKeypoints::kFlag);
  ASSERT_EQ(drop.in_mask.size(), drop.keypoints.size());
  ASSERT_EQ(flag.in_mask.size(), flag.keypoints.size());
  EXPECT_EQ(std::count(drop.in_mask.begin(), drop.in_mask.end(), true), 0);
  ASSERT_GE(flag.keypoints.size(), drop.keypoints.size() + 900u);
  for (std::size_t i = 0; i < flag.keypoints.size(); ++i) {
    const cv::KeyPoint& kp = flag.keypoints[i];
    const bool inside = mask.at<uchar>(cvRound(kp.pt.y), cvRound(kp.pt.x)) != 0;
    EXPECT_EQ(flag.in_mask[i], i >= drop.keypoints.size()) << i;
    EXPECT_EQ(inside, flag.in_mask[i]) << kp.pt;
    if (i < drop.keypoints.size()) {
      EXPECT_EQ(kp.pt, drop.keypoints[i].pt);
      EXPECT_EQ(kp.octave, drop.keypoints[i].octave);
      EXPECT_EQ(cv::norm(flag.descriptors.row(static_cast<int>(i)),
                         drop.descriptors.row(static_cast<int>(i)), cv::NORM_HAMMING),
                0.0);
    }
  }
  // without a mask kFlag changes nothing
  EXPECT_EQ(extractor.Extract(image, cv::Mat(), MaskedKeypoints::kFlag).keypoints.size(),
            extractor.Extract(image).keypoints.size());
}

// A keypoint in the mask matches a map point only when enough keyframes observed the point
TEST(MatchByProjection, MaskedKeypointsMatchOnlyConfirmedPoints) {
  const PinholeCamera cam;
  OrbFeatures features;
  features.keypoints = {cv::KeyPoint(100.f, 100.f, 31.f), cv::KeyPoint(300.f, 100.f, 31.f)};
  features.descriptors = cv::Mat::zeros(2, 32, CV_8U);
  features.in_mask = {true, false};
  const Frame frame = MakeFrame(features, cv::Mat::zeros(480, 640, CV_32F), cam, 40.0, 0.0);
  const Descriptor zero{};
  for (std::size_t observations : {1u, 2u}) {
    const std::vector<ProjectedPoint> points = {
        {.point_id = 7, .uv = {100.0, 100.0}, .descriptor = &zero, .observations = observations},
        {.point_id = 8, .uv = {300.0, 100.0}, .descriptor = &zero, .observations = observations}};
    std::vector<int> point_of_kp(2, -1);
    const int matched =
        MatchByProjection(frame, points, {.min_observations_in_mask = 2}, point_of_kp);
    EXPECT_EQ(matched, observations == 2 ? 2 : 1);
    EXPECT_EQ(point_of_kp[0], observations == 2 ? 7 : -1);
    EXPECT_EQ(point_of_kp[1], 8);
  }
}

TEST(MakeFrame, DepthOfAnotherSizeAndMissingFlagsAreErrors) {
  const PinholeCamera cam;  // 640 x 480
  OrbFeatures features;
  features.keypoints = {cv::KeyPoint(100.f, 100.f, 31.f)};
  features.descriptors = cv::Mat::zeros(1, 32, CV_8U);
  features.in_mask = {false};
  ExpectErrorContaining<InputError>(
      [&] { MakeFrame(features, cv::Mat::zeros(240, 320, CV_32F), cam, 40.0, 0.0); },
      {"MakeFrame: depth must be CV_32F metres of 640x480, got 320x240"});
  ExpectErrorContaining<InputError>(
      [&] { MakeFrame(features, cv::Mat::zeros(480, 640, CV_16U), cam, 40.0, 0.0); },
      {"MakeFrame: depth must be CV_32F metres of 640x480, got 640x480 of another type"});
  features.in_mask.clear();
  ExpectErrorContaining<InputError>(
      [&] { MakeFrame(features, cv::Mat::zeros(480, 640, CV_32F), cam, 40.0, 0.0); },
      {"MakeFrame: 1 keypoints need as many mask flags (0 given) and 32-byte descriptor rows (1 "
       "given)"});
}

TEST(MatchByProjection, BadOptionsAreConfigErrors) {
  const PinholeCamera cam;
  OrbFeatures features;
  features.descriptors = cv::Mat::zeros(0, 32, CV_8U);
  const Frame frame = MakeFrame(features, cv::Mat::zeros(480, 640, CV_32F), cam, 40.0, 0.0);
  std::vector<int> point_of_kp;
  ExpectErrorContaining<ConfigError>(
      [&] { MatchByProjection(frame, {}, {.ratio = 0.0}, point_of_kp); },
      {"ProjectionMatchOptions::ratio = 0", "violated: ratio > 0.0 && ratio <= 1.0"});
  ExpectErrorContaining<ConfigError>(
      [&] { MatchByProjection(frame, {}, {.max_distance = 300}, point_of_kp); },
      {"ProjectionMatchOptions::max_distance = 300"});
  ExpectErrorContaining<ConfigError>(
      [&] { MatchByProjection(frame, {}, {.levels_below = -1}, point_of_kp); },
      {"ProjectionMatchOptions::levels_below = -1"});
}

// Descriptor matching restricts a keypoint in the mask to confirmed points before the ratio test and
// the assignment: it takes no unconfirmed point from a free keypoint and finds its confirmed one
TEST(MatchByDescriptor, MaskedQueriesCompeteOnlyForConfirmedPoints) {
  const auto with_bits = [](int n) {
    Descriptor d{};
    for (int b = 0; b < n; ++b) d[static_cast<std::size_t>(b / 8)] |= std::uint8_t(1u << (b % 8));
    return d;
  };
  // query 0 is free, 10 bits from train 0 (unconfirmed); query 1 is in the mask, 0 bits from
  // train 0 and 40 from train 1 (confirmed)
  const std::vector<Descriptor> query = {with_bits(10), with_bits(0)};
  std::vector<Descriptor> train = {with_bits(0), with_bits(0)};
  for (std::size_t byte = 10; byte < 15; ++byte) train[1][byte] = 0xff;
  const std::vector<bool> in_mask = {false, true};
  const std::vector<bool> confirmed = {false, true};

  const auto unrestricted = MatchByDescriptor(query, train, 0.8, 100);
  ASSERT_EQ(unrestricted.size(), 1u);
  EXPECT_EQ(unrestricted[0], std::make_pair(1, 0));  // the masked query wins the unconfirmed point

  const auto restricted = MatchByDescriptor(query, train, 0.8, 100, in_mask, confirmed);
  ASSERT_EQ(restricted.size(), 2u);
  EXPECT_EQ(restricted[0], std::make_pair(0, 0));  // the free query keeps it
  EXPECT_EQ(restricted[1], std::make_pair(1, 1));  // the masked one takes the confirmed point

  ExpectErrorContaining<InputError>(
      [&] { MatchByDescriptor(query, train, 0.8, 100, in_mask, {true}); },
      {"MatchByDescriptor: 2 mask flags for 2 queries, 1 confirmed flags for 2 train entries"});
}

TEST(OrbExtractor, DescriptorsMatchAShiftedImageAtTheShift) {
  OrbExtractor extractor;
  const cv::Mat a = TestImage(3);
  cv::Mat b;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 7, 0, 1, -4);
  cv::warpAffine(a, b, shift, a.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT_101);
  const OrbFeatures fa = extractor.Extract(a);
  const OrbFeatures fb = extractor.Extract(b);
  const auto pairs = MatchByDescriptor(Descriptors(fa), Descriptors(fb), 0.8, 64);
  ASSERT_GE(pairs.size(), 300u);
  // blobs repeat, so a few nearest descriptors belong to a look-alike elsewhere
  int correct = 0;
  for (const auto& [i, j] : pairs) {
    const cv::Point2f d =
        fb.keypoints[static_cast<std::size_t>(j)].pt - fa.keypoints[static_cast<std::size_t>(i)].pt;
    correct += std::hypot(d.x - 7.f, d.y + 4.f) < 1.5f ? 1 : 0;
  }
  EXPECT_GE(correct, static_cast<int>(0.75 * static_cast<double>(pairs.size())));
}

TEST(OrbExtractor, DeterministicAndValidated) {
  OrbExtractor extractor;
  const OrbFeatures f1 = extractor.Extract(TestImage(4));
  const OrbFeatures f2 = extractor.Extract(TestImage(4));
  ASSERT_EQ(f1.keypoints.size(), f2.keypoints.size());
  EXPECT_EQ(cv::norm(f1.descriptors, f2.descriptors, cv::NORM_HAMMING), 0.0);
  ExpectErrorContaining<ConfigError>(
      [] { OrbExtractor(OrbOptions{.num_levels = 0}); },
      {"OrbOptions::num_levels = 0", "violated: 1 <= num_levels <= 16"});
  ExpectErrorContaining<InputError>(
      [&] { extractor.Extract(cv::Mat(480, 640, CV_8UC3)); },
      {"OrbExtractor::Extract: the image must be a non-empty CV_8UC1 image"});
  ExpectErrorContaining<InputError>(
      [&] { extractor.Extract(cv::Mat(480, 640, CV_8UC1), cv::Mat(480, 320, CV_8UC1)); },
      {"OrbExtractor::Extract: exclusion mask must be CV_8UC1 of 640x480, got 320x480 of OpenCV "
       "type 0"});
}

}  // namespace
}  // namespace doaslam::vo
