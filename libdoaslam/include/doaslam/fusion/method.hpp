// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The method family compared on the leaderboards: odometry with no mask, with DOA sound zones of
// several kinds, or with the ground-truth masks of moving objects.
#pragma once

#include <string>
#include <vector>

#include "doaslam/doa/doa_localizer.hpp"

namespace doaslam {

enum class MaskSource {
  kNone,         // "vo": no mask
  kFixedZones,   // "vo+doa": a fixed-width zone around each DOA peak
  kAdaptiveZones,// "doaslam": zones grown along the weight map (the paper's method)
  kDepthZones,   // "doaslam+depth": adaptive zones cut to the depth segment of the source
  kOracle,       // "vo+oracle": the sequence's instance masks of moving objects
};

struct MethodSpec {
  MaskSource mask = MaskSource::kNone;
  DoaMethod doa = DoaMethod::kDprtf;  // localiser feeding the zones (ignored without zones)
  // "+confirmed": keypoints in the mask still match map points that two keyframes observed
  // (vo::MaskedKeypoints::kFlag, ALGORITHMS.md §6.7); without it the mask drops them
  bool confirmed = false;

  bool UsesDoa() const;
  /// "vo", "vo+doa", "doaslam", "doaslam+depth", "vo+oracle"; a masked method with `confirmed`
  /// gains "+confirmed", one with a non-default localiser ":<localiser>", e.g.
  /// "vo+doa+confirmed:srp-phat".
  std::string Name() const;
  bool operator==(const MethodSpec&) const = default;
};

/// Parses a method name as Name() writes it; throws InputError listing the known names.
MethodSpec ParseMethod(const std::string& name);

/// The leaderboard's default methods, in table order.
std::vector<MethodSpec> DefaultMethods();

}  // namespace doaslam
