// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/sim/trajectory_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "doaslam/error.hpp"

namespace doaslam::sim {

void ValidateTrajectory(const Trajectory& trajectory, const std::string& what) {
  if (trajectory.empty()) throw InputError(what + " is empty; at least one pose is needed");
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const StampedPose& p = trajectory[i];
    if (!std::isfinite(p.t_s) || !p.world_from_body.matrix().allFinite()) {
      throw InputError(what + ": pose " + std::to_string(i) +
                       " at t_s = " + ::doaslam::detail::ValueToString(p.t_s) + " is not finite");
    }
    if (i > 0 && !(p.t_s > trajectory[i - 1].t_s)) {
      throw InputError(what + ": t_s = " + ::doaslam::detail::ValueToString(p.t_s) + " at pose " +
                       std::to_string(i) + " does not exceed the previous " +
                       ::doaslam::detail::ValueToString(trajectory[i - 1].t_s) +
                       "; timestamps must strictly increase");
    }
  }
}

Eigen::Isometry3d PoseAt(const Trajectory& trajectory, double t_s) {
  DOASLAM_ASSERT(!trajectory.empty(), "PoseAt on an empty trajectory");
  if (t_s <= trajectory.front().t_s) return trajectory.front().world_from_body;
  if (t_s >= trajectory.back().t_s) return trajectory.back().world_from_body;
  const auto after = std::upper_bound(trajectory.begin(), trajectory.end(), t_s,
                                      [](double t, const StampedPose& p) { return t < p.t_s; });
  const StampedPose& a = *(after - 1);
  const StampedPose& b = *after;
  const double u = (t_s - a.t_s) / (b.t_s - a.t_s);
  const Eigen::Quaterniond qa(a.world_from_body.linear()), qb(b.world_from_body.linear());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = qa.slerp(u, qb).toRotationMatrix();
  pose.translation() =
      (1.0 - u) * a.world_from_body.translation() + u * b.world_from_body.translation();
  return pose;
}

}  // namespace doaslam::sim
