// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <deque>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "doaslam/vo/frame.hpp"

namespace doaslam::vo {

/// A 3-D point with the descriptor and viewing range used for projection matching
/// (ORB-SLAM2 MapPoint, ALGORITHMS.md §6.5).
struct MapPoint {
  Eigen::Vector3d p_in_world = Eigen::Vector3d::Zero();
  Descriptor descriptor{};                            // most distinctive over observations
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // mean viewing direction, unit
  double min_distance_m = 0.0;                        // scale-invariance range
  double max_distance_m = 0.0;
  std::vector<std::pair<int, int>> observations;  // (keyframe id, keypoint index)
  int visible = 1;                                // frames it was predicted visible in
  int found = 1;                                  // frames it was matched in
  bool bad = false;
};

/// A keyframe: its features, pose and the map point of each keypoint (-1 = none).
struct Keyframe {
  int id = 0;
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  Frame frame;
  std::vector<int> point_of_kp;
};

/// Keyframes of a sliding window and the points they observe. Point ids index Points() and stay
/// valid; points leave the local map when no window keyframe observes them any more.
class LocalMap {
 public:
  explicit LocalMap(std::size_t window_size) : window_size_(window_size) {}

  std::deque<Keyframe>& Keyframes() { return keyframes_; }
  const std::deque<Keyframe>& Keyframes() const { return keyframes_; }
  std::vector<MapPoint>& Points() { return points_; }
  const std::vector<MapPoint>& Points() const { return points_; }
  const Keyframe* Find(int keyframe_id) const;

  /// Adds `kf` (its point_of_kp holds the tracked matches), creates points for the unmatched
  /// keypoints with depth outside the exclusion mask: all closer than `close_depth_m`, or the
  /// closest `min_new_points` when fewer (ORB-SLAM2 keyframe points, ALGORITHMS.md §6.5); the
  /// map's first keyframe makes a point of every such keypoint (§6.3). Drops the oldest keyframe
  /// beyond the window.
  void AddKeyframe(Keyframe kf, const PinholeCamera& camera, const std::vector<double>& scales,
                   double close_depth_m, int min_new_points);

  /// Ids of the good points observed by the window's keyframes, ascending.
  std::vector<int> LocalPointIds() const;

  /// Recomputes descriptor, normal and distance range of a point from its observations.
  void UpdatePointStats(int point_id, const std::vector<double>& scales);

  /// Marks points with found/visible < `min_found_ratio` bad once they were visible long enough.
  void CullPoints(double min_found_ratio);

 private:
  std::size_t window_size_;
  std::deque<Keyframe> keyframes_;
  std::vector<MapPoint> points_;
};

}  // namespace doaslam::vo
