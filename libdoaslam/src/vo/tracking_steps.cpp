// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Tracking steps of RgbdOdometry: motion model, keyframe fallback and relocalisation with PnP
// RANSAC, local map (ORB-SLAM2 TrackWithMotionModel, TrackReferenceKeyFrame, Relocalization,
// TrackLocalMap; ALGORITHMS.md §6.3).
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "doaslam/vo/orb_matcher.hpp"
#include "doaslam/vo/pnp_ransac.hpp"
#include "doaslam/vo/rgbd_odometry.hpp"

namespace doaslam::vo {

namespace {

// pixel and virtual right coordinate u - bf/z (ALGORITHMS.md §6.2) of a map point seen from
// cam_from_world; false when it is behind the camera or outside the frame's undistorted bounds
bool ProjectToFrame(const PinholeCamera& camera, double bf, const Frame& frame,
                    const Eigen::Isometry3d& cam_from_world, const Eigen::Vector3d& p_in_world,
                    Eigen::Vector2d* uv, double* u_right) {
  const Eigen::Vector3d p_in_cam = cam_from_world * p_in_world;
  if (p_in_cam.z() <= 0.0) return false;
  *uv = camera.Project(p_in_cam);
  if (uv->x() < frame.min_u || uv->x() >= frame.max_u || uv->y() < frame.min_v ||
      uv->y() >= frame.max_v) {
    return false;
  }
  *u_right = uv->x() - bf / p_in_cam.z();
  return true;
}

}  // namespace

int RgbdOdometry::FreeMapPoints(const cv::Mat& exclusion_mask,
                                const Eigen::Isometry3d& cam_from_world, int enough) const {
  int n = 0;
  for (int id : map_.LocalPointIds()) {
    const MapPoint& p = map_.Points()[static_cast<std::size_t>(id)];
    if (p.bad) continue;
    const Eigen::Vector3d p_in_cam = cam_from_world * p.p_in_world;
    if (p_in_cam.z() <= 0.0) continue;
    const Eigen::Vector2d uv = camera_.Project(p_in_cam);
    const int u = cvRound(uv.x());  // as the extractor tests a keypoint against the mask
    const int v = cvRound(uv.y());
    if (u < 0 || v < 0 || u >= exclusion_mask.cols || v >= exclusion_mask.rows) continue;
    if (exclusion_mask.at<uchar>(v, u) == 0 && ++n >= enough) break;
  }
  return n;
}

int RgbdOdometry::Optimize(const Frame& frame, Tracked& tracked) const {
  std::vector<PoseObservation> obs;
  std::vector<std::size_t> kp_of_obs;
  const auto& scales = extractor_.Scales();
  for (std::size_t k = 0; k < frame.Size(); ++k) {
    const int id = tracked.point_of_kp[k];
    if (id < 0) continue;
    const double s = scales[static_cast<std::size_t>(frame.octave[k])];
    obs.push_back({map_.Points()[static_cast<std::size_t>(id)].p_in_world, frame.uv[k],
                   frame.u_right[k], 1.0 / (s * s)});
    kp_of_obs.push_back(k);
  }
  tracked.matched = static_cast<int>(obs.size());
  if (static_cast<int>(obs.size()) < options_.min_pose_inliers) {
    tracked.inliers = 0;
    return 0;
  }
  const PoseOptimizationResult r =
      OptimizePose(obs, tracked.cam_from_world, camera_, stereo_, options_.pose);
  tracked.cam_from_world = r.cam_from_world;
  // outliers lose their match
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (!r.inlier[i]) tracked.point_of_kp[kp_of_obs[i]] = -1;
  }
  tracked.inliers = r.num_inliers;
  return r.num_inliers;
}

bool RgbdOdometry::SolvePnp(const Frame& frame, const std::vector<std::pair<int, int>>& kp_point,
                            Tracked& tracked) const {
  // RANSAC consensus over (keypoint, map point) pairs, independent of any pose prediction
  if (static_cast<int>(kp_point.size()) < options_.min_fallback_matches) return false;
  std::vector<Eigen::Vector3d> p_in_world;
  std::vector<Eigen::Vector2d> uv;
  for (const auto& [k, id] : kp_point) {
    p_in_world.push_back(map_.Points()[static_cast<std::size_t>(id)].p_in_world);
    uv.push_back(frame.uv[static_cast<std::size_t>(k)]);
  }
  const auto pnp = SolvePnpRansac(p_in_world, uv, camera_, options_.pnp_reprojection_px,
                                  options_.pnp_iterations, options_.min_pose_inliers);
  if (!pnp) return false;
  tracked.cam_from_world = pnp->cam_from_world;
  tracked.point_of_kp.assign(frame.Size(), -1);
  for (int i : pnp->inliers) {
    const auto& [k, id] = kp_point[static_cast<std::size_t>(i)];
    tracked.point_of_kp[static_cast<std::size_t>(k)] = id;
  }
  return true;
}

bool RgbdOdometry::TrackMotionModel(const Frame& frame, Tracked& tracked) const {
  tracked.cam_from_world = velocity_ * last_cam_from_world_;
  const auto& scales = extractor_.Scales();
  std::vector<ProjectedPoint> projected;
  for (std::size_t k = 0; k < last_frame_.Size(); ++k) {
    const int id = last_point_of_kp_[k];
    if (id < 0) continue;
    const MapPoint& p = map_.Points()[static_cast<std::size_t>(id)];
    if (p.bad) continue;
    Eigen::Vector2d uv;
    double u_right = 0.0;
    if (!ProjectToFrame(camera_, stereo_.bf_px_m, frame, tracked.cam_from_world, p.p_in_world,
                        &uv, &u_right)) {
      continue;
    }
    const int level = last_frame_.octave[k];
    projected.push_back({id, uv, u_right, level,
                         options_.motion_radius_px * scales[static_cast<std::size_t>(level)],
                         &p.descriptor, p.observations.size()});
  }
  // no ratio test for the motion model (ratio 1 never rejects), ALGORITHMS.md §6.3
  const ProjectionMatchOptions match{.max_distance = 100,
                                     .ratio = 1.0,
                                     .levels_below = 1,
                                     .levels_above = 1,
                                     .min_observations_in_mask = ConfirmedObservations()};
  tracked.point_of_kp.assign(frame.Size(), -1);
  int n = MatchByProjection(frame, projected, match, tracked.point_of_kp);
  if (n < options_.min_motion_matches) {
    for (auto& p : projected) p.radius_px *= 2.0;
    tracked.point_of_kp.assign(frame.Size(), -1);
    n = MatchByProjection(frame, projected, match, tracked.point_of_kp);
  }
  if (n < options_.min_motion_matches) return false;
  // consensus before refinement: wrong matches cluster around the predicted positions and would
  // otherwise pull the optimisation towards the prediction, which feeds back through the velocity
  std::vector<std::pair<int, int>> kp_point;
  for (std::size_t k = 0; k < frame.Size(); ++k) {
    const int id = tracked.point_of_kp[k];
    if (id >= 0) kp_point.emplace_back(static_cast<int>(k), id);
  }
  if (!SolvePnp(frame, kp_point, tracked)) return false;
  return Optimize(frame, tracked) >= options_.min_pose_inliers;
}

bool RgbdOdometry::TrackKeyframeFallback(const Frame& frame, Tracked& tracked) const {
  // the last keyframe's points with the descriptors it observed them by (ORB-SLAM2's reference
  // keyframe, ALGORITHMS.md §6.3)
  const Keyframe& kf = map_.Keyframes().back();
  std::vector<Descriptor> descriptors;
  std::vector<int> point_ids;
  for (std::size_t k = 0; k < kf.frame.Size(); ++k) {
    const int id = kf.point_of_kp[k];
    if (id < 0 || map_.Points()[static_cast<std::size_t>(id)].bad) continue;
    descriptors.push_back(kf.frame.descriptors[k]);
    point_ids.push_back(id);
  }
  return TrackByDescriptors(frame, descriptors, point_ids, tracked);
}

bool RgbdOdometry::Relocalise(const Frame& frame, Tracked& tracked) const {
  // every point of the window's keyframes, as ORB-SLAM2 relocalises against all its keyframes
  // (ALGORITHMS.md §6.3): a frame that sees only part of the last keyframe's view finds the map
  std::vector<Descriptor> descriptors;
  const std::vector<int> point_ids = map_.LocalPointIds();
  descriptors.reserve(point_ids.size());
  for (int id : point_ids) {
    descriptors.push_back(map_.Points()[static_cast<std::size_t>(id)].descriptor);
  }
  return TrackByDescriptors(frame, descriptors, point_ids, tracked);
}

bool RgbdOdometry::TrackByDescriptors(const Frame& frame,
                                      const std::vector<Descriptor>& descriptors,
                                      const std::vector<int>& point_ids, Tracked& tracked) const {
  // brute-force descriptor matching with a ratio test, then PnP RANSAC (ALGORITHMS.md §6.3);
  // keypoints in the mask compete only for confirmed points (§6.7)
  std::vector<bool> confirmed(point_ids.size());
  for (std::size_t t = 0; t < point_ids.size(); ++t) {
    confirmed[t] = map_.Points()[static_cast<std::size_t>(point_ids[t])].observations.size() >=
                   ConfirmedObservations();
  }
  const auto pairs =
      MatchByDescriptor(frame.descriptors, descriptors, 0.8, 100, frame.in_mask, confirmed);
  if (static_cast<int>(pairs.size()) < options_.min_fallback_matches) return false;
  std::vector<std::pair<int, int>> kp_point;
  for (const auto& [q, t] : pairs) kp_point.emplace_back(q, point_ids[static_cast<std::size_t>(t)]);
  if (!SolvePnp(frame, kp_point, tracked)) return false;
  return Optimize(frame, tracked) >= options_.min_pose_inliers;
}

bool RgbdOdometry::TrackLocalMap(const Frame& frame, Tracked& tracked) {
  const auto& scales = extractor_.Scales();
  const double log_scale = std::log(options_.orb.scale_factor);
  const int n_levels = options_.orb.num_levels;
  const Eigen::Vector3d center = tracked.cam_from_world.inverse().translation();
  std::vector<bool> already(map_.Points().size(), false);
  for (int id : tracked.point_of_kp) {
    if (id >= 0) already[static_cast<std::size_t>(id)] = true;
  }

  // frustum test of every local point (ORB-SLAM2 isInFrustum)
  std::vector<ProjectedPoint> projected;
  for (int id : map_.LocalPointIds()) {
    MapPoint& p = map_.Points()[static_cast<std::size_t>(id)];
    if (already[static_cast<std::size_t>(id)]) {
      ++p.visible;
      continue;
    }
    Eigen::Vector2d uv;
    double u_right = 0.0;
    if (!ProjectToFrame(camera_, stereo_.bf_px_m, frame, tracked.cam_from_world, p.p_in_world,
                        &uv, &u_right)) {
      continue;
    }
    const Eigen::Vector3d ray = p.p_in_world - center;
    const double dist = ray.norm();
    if (dist < 0.8 * p.min_distance_m || dist > 1.2 * p.max_distance_m) continue;
    const double view_cos = ray.dot(p.normal) / dist;
    if (view_cos < 0.5) continue;
    const int level =
        std::clamp(static_cast<int>(std::ceil(std::log(p.max_distance_m / dist) / log_scale)), 0,
                   n_levels - 1);
    ++p.visible;
    const double r = (view_cos > 0.998 ? 2.5 : 4.0) * options_.local_radius_factor;
    projected.push_back({id, uv, u_right, level, r * scales[static_cast<std::size_t>(level)],
                         &p.descriptor, p.observations.size()});
  }
  const ProjectionMatchOptions match{.max_distance = 100,
                                     .ratio = 0.8,
                                     .levels_below = 1,
                                     .levels_above = 0,
                                     .min_observations_in_mask = ConfirmedObservations()};
  MatchByProjection(frame, projected, match, tracked.point_of_kp);
  const int inliers = Optimize(frame, tracked);
  for (int id : tracked.point_of_kp) {
    if (id >= 0) ++map_.Points()[static_cast<std::size_t>(id)].found;
  }
  return inliers >= options_.min_local_inliers;
}

}  // namespace doaslam::vo
