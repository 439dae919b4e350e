// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/eval/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "doaslam/error.hpp"
#include "doaslam/eval/error_statistics.hpp"

namespace doaslam::eval {

namespace {

std::vector<double> Stamps(const Trajectory& trajectory, double offset_s) {
  std::vector<double> t;
  t.reserve(trajectory.size());
  for (const auto& pose : trajectory) t.push_back(pose.t_s + offset_s);
  return t;
}

// index of the value in sorted `v` nearest to x (evaluate_rpe.py find_closest_index)
std::size_t Nearest(const std::vector<double>& v, double x) {
  const auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.begin()) return 0;
  if (it == v.end()) return v.size() - 1;
  const auto i = static_cast<std::size_t>(it - v.begin());
  return (x - v[i - 1] <= v[i] - x) ? i - 1 : i;
}

}  // namespace

std::string ToString(Alignment alignment) {
  switch (alignment) {
    case Alignment::kSe3: return "se3";
    case Alignment::kSim3: return "sim3";
    case Alignment::kNone: return "none";
  }
  return "none";
}

Alignment ParseAlignment(const std::string& text) {
  if (text == "se3") return Alignment::kSe3;
  if (text == "sim3") return Alignment::kSim3;
  if (text == "none") return Alignment::kNone;
  throw InputError("alignment '" + text + "': expected se3, sim3 or none");
}

std::string ToString(DeltaUnit unit) { return unit == DeltaUnit::kSeconds ? "s" : "f"; }

DeltaUnit ParseDeltaUnit(const std::string& text) {
  if (text == "s") return DeltaUnit::kSeconds;
  if (text == "f") return DeltaUnit::kFrames;
  throw InputError("delta unit '" + text + "': expected s (seconds) or f (frames)");
}

void AteOptions::Validate() const {
  association.Validate();
  DOASLAM_CHECK_RANGE("AteOptions", scale, kMinScale, kMaxScale);
}

void RpeOptions::Validate() const {
  DOASLAM_CHECK_OPTION("RpeOptions", delta, std::isfinite(delta) && delta > 0);
  // a spacing in frames is a whole number of them
  DOASLAM_CHECK_OPTION("RpeOptions", delta,
                       delta_unit == DeltaUnit::kSeconds ||
                           (delta >= 1 && delta == std::floor(delta)));
  DOASLAM_CHECK_OPTION("RpeOptions", offset_s, std::isfinite(offset_s));
  DOASLAM_CHECK_RANGE("RpeOptions", scale, kMinScale, kMaxScale);
}

AteResult ComputeAte(const Trajectory& groundtruth, const Trajectory& estimate,
                     const AteOptions& options) {
  options.Validate();
  // the association adds the offset to the second list: pass the estimate second
  const auto pairs = dataset::AssociateTimestamps(Stamps(groundtruth, 0.0), Stamps(estimate, 0.0),
                                                  options.association);
  if (pairs.size() < 3) {
    throw InputError("only " + std::to_string(pairs.size()) + " pose pair(s) match within " +
                     ::doaslam::detail::ValueToString(options.association.max_difference_s) +
                     " s; at least 3 are needed (do the clocks differ? try --offset or --max-diff)");
  }
  const auto n = static_cast<Eigen::Index>(pairs.size());
  Eigen::Matrix3Xd gt(3, n), est(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& p = pairs[static_cast<std::size_t>(k)];
    gt.col(k) = groundtruth[p.first].world_from_body.translation();
    est.col(k) = options.scale * estimate[p.second].world_from_body.translation();
  }
  AteResult result;
  if (options.alignment != Alignment::kNone) {
    result.alignment = UmeyamaAlignment(est, gt, options.alignment == Alignment::kSim3);
  }
  const auto& a = result.alignment;
  for (Eigen::Index k = 0; k < n; ++k) {
    result.t_s.push_back(groundtruth[pairs[static_cast<std::size_t>(k)].first].t_s);
    result.error_m.push_back((a.scale * a.R * est.col(k) + a.t - gt.col(k)).norm());
  }
  result.translation_m = ComputeStatistics(result.error_m);
  return result;
}

RpeResult ComputeRpe(const Trajectory& groundtruth, const Trajectory& estimate,
                     const RpeOptions& options) {
  options.Validate();
  if (groundtruth.size() < 2 || estimate.size() < 2) {
    throw InputError("RPE needs at least 2 poses in each trajectory");
  }
  const std::vector<double> t_gt = Stamps(groundtruth, 0.0);
  const std::vector<double> t_est = Stamps(estimate, options.offset_s);
  // evaluate_rpe.py: 2 x numpy's median interval (the mean of the middle two for an even count)
  const double max_gt_gap_s = 2.0 * MedianStep_s(t_gt);

  std::vector<double> frame_index(t_est.size());
  for (std::size_t i = 0; i < frame_index.size(); ++i) frame_index[i] = static_cast<double>(i);
  const auto& index = options.delta_unit == DeltaUnit::kSeconds ? t_est : frame_index;

  std::vector<double> trans, rot;
  for (std::size_t i = 0; i < t_est.size(); ++i) {
    const std::size_t j = Nearest(index, index[i] + options.delta);
    if (j == t_est.size() - 1 || j <= i) continue;
    const std::size_t gi = Nearest(t_gt, t_est[i]);
    const std::size_t gj = Nearest(t_gt, t_est[j]);
    if (std::abs(t_gt[gi] - t_est[i]) > max_gt_gap_s || std::abs(t_gt[gj] - t_est[j]) > max_gt_gap_s) {
      continue;
    }
    Eigen::Isometry3d est_rel = estimate[j].world_from_body.inverse() * estimate[i].world_from_body;
    est_rel.translation() *= options.scale;
    const Eigen::Isometry3d gt_rel =
        groundtruth[gj].world_from_body.inverse() * groundtruth[gi].world_from_body;
    const Eigen::Isometry3d E = est_rel.inverse() * gt_rel;
    trans.push_back(E.translation().norm());
    // angle(E) = arccos((tr R - 1) / 2) as evaluate_rpe.py, computed through the quaternion
    // (2 atan2(|v|, |w|)) so small angles keep their precision
    rot.push_back(Eigen::AngleAxisd(E.linear()).angle() * 180.0 / std::numbers::pi);
  }
  if (trans.empty()) {
    throw InputError("no RPE pair: the trajectories do not overlap in time for a delta of " +
                     ::doaslam::detail::ValueToString(options.delta) + " " +
                     ToString(options.delta_unit));
  }
  return {ComputeStatistics(std::move(trans)), ComputeStatistics(std::move(rot))};
}

}  // namespace doaslam::eval
