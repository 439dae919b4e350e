// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/trajectory_io.hpp"

#include <cmath>
#include <limits>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

namespace {
constexpr double kQuaternionNormTolerance = 1e-3;
}  // namespace

Trajectory ReadTumTrajectory(const std::filesystem::path& file) {
  const std::string content = detail::ReadFile(file);
  Trajectory trajectory;
  double previous_t_s = -std::numeric_limits<double>::infinity();
  for (const auto& line : detail::DataLines(content)) {
    const auto v = detail::ParseNumbers(line, file, 8);
    detail::CheckIncreasing(v[0], previous_t_s, false, file, line.number);
    previous_t_s = v[0];
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // TUM order qx qy qz qw
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      throw InputError(detail::Where(file, line.number) + "quaternion norm is " +
                       std::to_string(norm) + "; expected 1 within 1e-3");
    }
    q.normalize();
    StampedPose pose{.t_s = v[0]};
    pose.world_from_body.linear() = q.toRotationMatrix();
    pose.world_from_body.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    trajectory.push_back(pose);
  }
  return trajectory;
}

void WriteTumTrajectory(const std::filesystem::path& file, const Trajectory& trajectory) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  for (const auto& pose : trajectory) {
    const Eigen::Quaterniond q(pose.world_from_body.rotation());
    const Eigen::Vector3d t = pose.world_from_body.translation();
    for (double x : {pose.t_s, t.x(), t.y(), t.z(), q.x(), q.y(), q.z()}) {
      text += detail::FormatExact(x) + " ";
    }
    text += detail::FormatExact(q.w()) + "\n";
  }
  detail::WriteFileAtomic(file, text);
}

}  // namespace doaslam::dataset
