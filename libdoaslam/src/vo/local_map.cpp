// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/local_map.hpp"

#include <algorithm>
#include <limits>

namespace doaslam::vo {

const Keyframe* LocalMap::Find(int keyframe_id) const {
  for (const Keyframe& kf : keyframes_) {
    if (kf.id == keyframe_id) return &kf;
  }
  return nullptr;
}

void LocalMap::AddKeyframe(Keyframe kf, const PinholeCamera& camera,
                           const std::vector<double>& scales, double close_depth_m,
                           int min_new_points) {
  const Eigen::Isometry3d world_from_cam = kf.cam_from_world.inverse();
  // the map's first keyframe makes a point of every keypoint with depth (ORB-SLAM2
  // Tracking::StereoInitialization); later ones stop as below (ORB-SLAM2 CreateNewKeyFrame)
  const bool initial = keyframes_.empty();
  keyframes_.push_back(std::move(kf));
  Keyframe& k = keyframes_.back();
  const std::size_t n = k.frame.Size();
  k.point_of_kp.resize(n, -1);

  // tracked points gain an observation
  for (std::size_t i = 0; i < n; ++i) {
    const int id = k.point_of_kp[i];
    if (id < 0) continue;
    points_[static_cast<std::size_t>(id)].observations.emplace_back(k.id, static_cast<int>(i));
    UpdatePointStats(id, scales);
  }

  // new points from depth, nearest first: all close ones, at least min_new_points (§6.3, §6.5 of
  // ALGORITHMS.md); none from keypoints in the exclusion mask
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i) {
    if (k.frame.depth_m[i] > 0.0 && !k.frame.in_mask[i]) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return k.frame.depth_m[a] < k.frame.depth_m[b];
  });
  int n_points = 0;
  for (std::size_t i : order) {
    const double z = k.frame.depth_m[i];
    if (k.point_of_kp[i] < 0) {
      MapPoint p;
      p.p_in_world = world_from_cam * camera.Unproject(k.frame.uv[i], z);
      p.observations.emplace_back(k.id, static_cast<int>(i));
      k.point_of_kp[i] = static_cast<int>(points_.size());
      points_.push_back(p);
      UpdatePointStats(k.point_of_kp[i], scales);
    }
    ++n_points;
    if (!initial && z > close_depth_m && n_points > min_new_points) break;
  }

  if (keyframes_.size() > window_size_) keyframes_.pop_front();
}

std::vector<int> LocalMap::LocalPointIds() const {
  std::vector<int> ids;
  for (const Keyframe& kf : keyframes_) {
    for (int id : kf.point_of_kp) {
      if (id >= 0 && !points_[static_cast<std::size_t>(id)].bad) ids.push_back(id);
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

void LocalMap::UpdatePointStats(int point_id, const std::vector<double>& scales) {
  MapPoint& p = points_[static_cast<std::size_t>(point_id)];
  std::vector<const Descriptor*> descs;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  const Keyframe* ref = nullptr;
  int ref_kp = -1;
  for (const auto& [kf_id, kp] : p.observations) {
    const Keyframe* kf = Find(kf_id);
    if (kf == nullptr) continue;
    descs.push_back(&kf->frame.descriptors[static_cast<std::size_t>(kp)]);
    const Eigen::Vector3d center = kf->cam_from_world.inverse().translation();
    normal += (p.p_in_world - center).normalized();
    if (ref == nullptr) {
      ref = kf;
      ref_kp = kp;
    }
  }
  if (ref == nullptr) return;
  p.normal = normal.normalized();

  // distance range from the first observation still in the window (ORB-SLAM2 UpdateNormalAndDepth)
  const double dist = (p.p_in_world - ref->cam_from_world.inverse().translation()).norm();
  const int level = ref->frame.octave[static_cast<std::size_t>(ref_kp)];
  p.max_distance_m = dist * scales[static_cast<std::size_t>(level)];
  p.min_distance_m = p.max_distance_m / scales.back();

  // most distinctive descriptor: least median distance to the others
  int best_median = std::numeric_limits<int>::max();
  for (std::size_t a = 0; a < descs.size(); ++a) {
    std::vector<int> d;
    for (std::size_t b = 0; b < descs.size(); ++b) {
      if (a != b) d.push_back(HammingDistance(*descs[a], *descs[b]));
    }
    int median = 0;
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + static_cast<long>((d.size() - 1) / 2), d.end());
      median = d[(d.size() - 1) / 2];
    }
    if (median < best_median) {
      best_median = median;
      p.descriptor = *descs[a];
    }
  }
}

void LocalMap::CullPoints(double min_found_ratio) {
  for (int id : LocalPointIds()) {
    MapPoint& p = points_[static_cast<std::size_t>(id)];
    if (p.visible >= 5 && p.found < min_found_ratio * p.visible) p.bad = true;
  }
}

}  // namespace doaslam::vo
