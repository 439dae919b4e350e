// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Absolute and relative trajectory error with the TUM RGB-D benchmark's definitions
// (Sturm et al., IROS 2012; evaluate_ate.py and evaluate_rpe.py --fixed_delta).
#pragma once

#include <string>
#include <vector>

#include "doaslam/dataset/association.hpp"
#include "doaslam/eval/error_statistics.hpp"
#include "doaslam/eval/umeyama.hpp"
#include "doaslam/geometry/stamped_pose.hpp"

namespace doaslam::eval {

enum class Alignment { kSe3, kSim3, kNone };
std::string ToString(Alignment alignment);
Alignment ParseAlignment(const std::string& text);  // "se3" | "sim3" | "none"

/// The estimate's scale factors accepted (a monocular estimate's unknown scale lies far inside):
/// beyond them the squares of the alignment and of the errors leave the range of a double.
inline constexpr double kMinScale = 1e-6, kMaxScale = 1e6;

struct AteOptions {
  dataset::AssociationOptions association;  // TUM greedy rule; offset added to estimate stamps
  Alignment alignment = Alignment::kSe3;     // evaluate_ate aligns rigidly
  double scale = 1.0;                        // estimate positions are multiplied by this first
  void Validate() const;
};

struct AteResult {
  ErrorStatistics translation_m;  // ‖s R p_est + t − p_gt‖ over the matched pairs
  Similarity alignment;           // estimate -> ground truth
  std::vector<double> t_s;        // ground-truth stamp of each matched pair
  std::vector<double> error_m;    // its error, in the same order
};

/// Throws InputError when fewer than 3 pairs match (names the window and offset to try).
AteResult ComputeAte(const Trajectory& groundtruth, const Trajectory& estimate,
                     const AteOptions& options = {});

enum class DeltaUnit { kSeconds, kFrames };
std::string ToString(DeltaUnit unit);
DeltaUnit ParseDeltaUnit(const std::string& text);  // "s" | "f"

struct RpeOptions {
  double delta = 1.0;                   // pair spacing, in delta_unit (whole frames)
  DeltaUnit delta_unit = DeltaUnit::kSeconds;
  double offset_s = 0.0;                // added to estimate stamps
  double scale = 1.0;                   // applied to estimate relative translations
  void Validate() const;
};

struct RpeResult {
  ErrorStatistics translation_m;  // ‖trans(E)‖, E = inv(inv(P_j) P_i) inv(Q_j) Q_i
  ErrorStatistics rotation_deg;   // angle(E)
};

/// Fixed-delta RPE of evaluate_rpe.py: for each estimate i, j is the estimate nearest to i + delta
/// (pairs ending on the last estimate are skipped); each estimate stamp takes the nearest ground-
/// truth pose, and pairs whose ground truth is more than twice the median ground-truth interval
/// away are dropped. Throws InputError when no pair remains.
RpeResult ComputeRpe(const Trajectory& groundtruth, const Trajectory& estimate,
                     const RpeOptions& options = {});

}  // namespace doaslam::eval
