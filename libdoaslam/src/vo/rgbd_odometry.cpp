// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Per-frame tracking loop and keyframe policy after ORB-SLAM2 Tracking::Track (ALGORITHMS.md §6.3,
// §6.5).
#include "doaslam/vo/rgbd_odometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "../geometry/depth_check.hpp"
#include "doaslam/error.hpp"
#include "vo/mask_check.hpp"

namespace doaslam::vo {

namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

std::string ToString(TrackingState state) {
  switch (state) {
    case TrackingState::kTracked: return "tracked";
    case TrackingState::kLost: return "lost";
    case TrackingState::kRelocalised: return "relocalised";
    case TrackingState::kNotInitialised: return "not-initialised";
  }
  return "lost";
}

void RgbdOdometryOptions::Validate() const {
  constexpr const char* kOwner = "RgbdOdometryOptions";
  orb.Validate();
  pose.Validate();
  ba.Validate();
  DOASLAM_CHECK_OPTION(kOwner, virtual_baseline_m, virtual_baseline_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, disparity_sigma_px, disparity_sigma_px > 0);
  DOASLAM_CHECK_OPTION(kOwner, close_depth_m, close_depth_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, min_init_features, min_init_features >= 10);
  DOASLAM_CHECK_OPTION(kOwner, motion_radius_px, motion_radius_px > 0);
  DOASLAM_CHECK_OPTION(kOwner, min_motion_matches, min_motion_matches >= 3);
  DOASLAM_CHECK_OPTION(kOwner, local_radius_factor, local_radius_factor > 0);
  DOASLAM_CHECK_OPTION(kOwner, min_pose_inliers, min_pose_inliers >= 3);
  DOASLAM_CHECK_OPTION(kOwner, min_local_inliers, min_local_inliers >= 3);
  DOASLAM_CHECK_OPTION(kOwner, keyframe_window, keyframe_window >= 1);
  // a window no larger than the fixed keyframes would leave local BA nothing to refine
  DOASLAM_CHECK_OPTION(kOwner, ba.fixed_keyframes,
                       !local_ba || ba.fixed_keyframes < keyframe_window);
  DOASLAM_CHECK_OPTION(kOwner, max_frames_between_keyframes, max_frames_between_keyframes >= 1);
  DOASLAM_CHECK_RANGE(kOwner, min_frames_between_keyframes, 0, max_frames_between_keyframes);
  DOASLAM_CHECK_OPTION(kOwner, keyframe_inlier_ratio,
                       keyframe_inlier_ratio > 0 && keyframe_inlier_ratio <= 1);
  DOASLAM_CHECK_OPTION(kOwner, min_new_points, min_new_points >= 0);
  DOASLAM_CHECK_OPTION(kOwner, min_found_ratio, min_found_ratio >= 0 && min_found_ratio < 1);
  DOASLAM_CHECK_OPTION(kOwner, pnp_reprojection_px, pnp_reprojection_px > 0);
  DOASLAM_CHECK_OPTION(kOwner, pnp_iterations, pnp_iterations >= 1);
  DOASLAM_CHECK_OPTION(kOwner, min_fallback_matches, min_fallback_matches >= 6);
  DOASLAM_CHECK_OPTION(kOwner, confirmed_observations, confirmed_observations >= 1);
  DOASLAM_CHECK_OPTION(kOwner, min_free_map_points, min_free_map_points >= 0);
  DOASLAM_CHECK_OPTION(kOwner, max_speed_mps, max_speed_mps >= 0);
  DOASLAM_CHECK_OPTION(kOwner, speed_margin_m, speed_margin_m >= 0);
}

RgbdOdometry::RgbdOdometry(const PinholeCamera& camera, const RgbdOdometryOptions& options)
    : camera_(camera),
      options_(options),
      extractor_((options.Validate(), camera.Validate(), options.orb)),
      map_(static_cast<std::size_t>(options.keyframe_window)) {
  stereo_ = {.bf_px_m = options_.virtual_baseline_m * camera_.fx,
             .disparity_sigma_px = options_.disparity_sigma_px};
}

FrameResult RgbdOdometry::Track(const cv::Mat& image, const cv::Mat& depth_m, double t_s,
                                const cv::Mat& exclusion_mask) {
  const auto t0 = Clock::now();
  const cv::Size size(camera_.width, camera_.height);
  if (image.size() != size || (image.type() != CV_8UC1 && image.type() != CV_8UC3)) {
    throw InputError("RgbdOdometry::Track: image must be CV_8UC1 or CV_8UC3 of the camera size " +
                     std::to_string(size.width) + "x" + std::to_string(size.height) + ", got " +
                     std::to_string(image.cols) + "x" + std::to_string(image.rows));
  }
  detail::RequireDepthOfCamera(depth_m, camera_, "RgbdOdometry::Track");
  detail::RequireExclusionMask(exclusion_mask, size, "RgbdOdometry::Track");
  cv::Mat gray = image;
  if (image.type() == CV_8UC3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);

  FrameResult result;
  result.t_s = t_s;
  // a mask that hides the whole map leaves nothing true to match, and descriptor matching may
  // then pair the free pixels with copies of a repeating texture elsewhere (ALGORITHMS.md §6.3):
  // such a frame keeps its masked keypoints, and they match like free ones but make no points
  const Eigen::Isometry3d predicted_cam_from_world =
      last_ok_ && has_velocity_ ? velocity_ * last_cam_from_world_ : last_cam_from_world_;
  mask_lifted_ = initialised_ && !exclusion_mask.empty() && options_.min_free_map_points > 0 &&
                 FreeMapPoints(exclusion_mask, predicted_cam_from_world,
                               options_.min_free_map_points) < options_.min_free_map_points;
  result.stats.mask_lifted = mask_lifted_;
  const MaskedKeypoints masked = mask_lifted_ ? MaskedKeypoints::kFlag : options_.masked_keypoints;
  Frame frame = MakeFrame(extractor_.Extract(gray, exclusion_mask, masked), depth_m, camera_,
                          stereo_.bf_px_m, t_s);
  const auto t1 = Clock::now();
  result.stats.features =
      static_cast<int>(std::count(frame.in_mask.begin(), frame.in_mask.end(), false));
  result.stats.extract_ms = Ms(t0, t1);

  // initialisation: the first frame with enough features with depth is the world frame
  // (ALGORITHMS.md §6.3); an exclusion mask leaves only part of the image, and the count needed
  // shrinks with it
  if (!initialised_) {
    result.state = TrackingState::kNotInitialised;
    int with_depth = 0;
    for (std::size_t i = 0; i < frame.Size(); ++i) {
      with_depth += frame.depth_m[i] > 0.0 && !frame.in_mask[i] ? 1 : 0;
    }
    const double free_share =
        exclusion_mask.empty() ? 1.0 : 1.0 - cv::countNonZero(exclusion_mask) / static_cast<double>(size.area());
    const int needed = static_cast<int>(std::ceil(std::max(free_share, 0.2) * options_.min_init_features));
    if (with_depth >= needed) {
      Tracked tracked;
      tracked.point_of_kp.assign(frame.Size(), -1);
      InsertKeyframe(frame, tracked);
      last_frame_ = std::move(frame);
      last_point_of_kp_ = map_.Keyframes().back().point_of_kp;
      initialised_ = true;
      last_ok_ = true;
      last_tracked_center_ = Eigen::Vector3d::Zero();  // keyframe 0 is the world frame
      last_tracked_t_s_ = t_s;
      result.state = TrackingState::kTracked;
      result.stats.keyframe = true;
    }
    result.stats.total_ms = Ms(t0, Clock::now());
    ++frame_index_;
    return result;
  }

  // motion model first, the last keyframe by descriptors when that fails; when lost, the whole
  // local map (ALGORITHMS.md §6.3)
  Tracked tracked;
  bool ok = false;
  if (last_ok_ && has_velocity_) ok = TrackMotionModel(frame, tracked);
  if (!ok) ok = last_ok_ ? TrackKeyframeFallback(frame, tracked) : Relocalise(frame, tracked);
  const auto t2 = Clock::now();
  result.stats.track_ms = Ms(t1, t2);
  if (ok) ok = TrackLocalMap(frame, tracked);
  // no camera jumps metres between two images: such a pose is a copy of a repeating texture
  // (ALGORITHMS.md §6.3)
  if (ok && TooFast(tracked.cam_from_world, t_s)) {
    ok = false;
    result.stats.too_fast = true;
  }
  const auto t3 = Clock::now();
  result.stats.local_map_ms = Ms(t2, t3);
  result.stats.matched = tracked.matched;
  result.stats.inliers = tracked.inliers;
  if (ok) {
    for (std::size_t i = 0; i < tracked.point_of_kp.size(); ++i) {
      if (tracked.point_of_kp[i] >= 0) result.inlier_px.push_back(frame.keypoints[i].pt);
    }
  }

  if (ok) {
    // after a lost frame the previous pose is only a prediction: restart from standing still
    const Eigen::Isometry3d previous_world_from_cam =
        last_ok_ ? last_cam_from_world_.inverse() : tracked.cam_from_world.inverse();
    velocity_ = tracked.cam_from_world * previous_world_from_cam;
    has_velocity_ = true;
    result.state = last_ok_ ? TrackingState::kTracked : TrackingState::kRelocalised;
    last_cam_from_world_ = tracked.cam_from_world;
    const bool keyframe = NeedKeyframe(frame, tracked);
    if (keyframe) {
      result.stats.local_ba_ms = InsertKeyframe(frame, tracked);
      // the new keyframe is this frame: report its pose after the window refinement
      last_cam_from_world_ = map_.Keyframes().back().cam_from_world;
      velocity_ = last_cam_from_world_ * previous_world_from_cam;
    }
    result.stats.keyframe = keyframe;
    last_tracked_center_ = last_cam_from_world_.inverse().translation();
    last_tracked_t_s_ = t_s;
    last_frame_ = std::move(frame);
    // a new keyframe's points are matchable from the next frame on
    last_point_of_kp_ = keyframe ? map_.Keyframes().back().point_of_kp : tracked.point_of_kp;
  } else {
    // lost: report the constant-velocity prediction and stop trusting the velocity
    if (has_velocity_) last_cam_from_world_ = velocity_ * last_cam_from_world_;
    has_velocity_ = false;
    result.state = TrackingState::kLost;
  }
  last_ok_ = ok;
  result.stats.mapping_ms = Ms(t3, Clock::now());
  result.stats.local_points = static_cast<int>(map_.LocalPointIds().size());
  result.world_from_cam = last_cam_from_world_.inverse();
  result.stats.total_ms = Ms(t0, Clock::now());
  ++frame_index_;
  return result;
}

bool RgbdOdometry::TooFast(const Eigen::Isometry3d& cam_from_world, double t_s) const {
  if (options_.max_speed_mps == 0.0) return false;
  const double dt_s = std::max(t_s - last_tracked_t_s_, 0.0);
  const double moved_m = (cam_from_world.inverse().translation() - last_tracked_center_).norm();
  return moved_m > options_.max_speed_mps * dt_s + options_.speed_margin_m;
}

bool RgbdOdometry::NeedKeyframe(const Frame& frame, const Tracked& tracked) const {
  // ORB-SLAM2 NeedNewKeyFrame with a synchronous mapper (ALGORITHMS.md §6.5); ORB-SLAM2 counts an
  // observation with depth twice, so its thresholds 2 / 3 become 1 / 2 keyframes here
  const Keyframe& ref = map_.Keyframes().back();
  const std::size_t min_obs = map_.Keyframes().size() <= 2 ? 1 : 2;
  int ref_matches = 0;
  for (int id : ref.point_of_kp) {
    if (id < 0) continue;
    const MapPoint& p = map_.Points()[static_cast<std::size_t>(id)];
    if (!p.bad && p.observations.size() >= min_obs) ++ref_matches;
  }
  int tracked_close = 0;
  int untracked_close = 0;
  for (std::size_t i = 0; i < frame.Size(); ++i) {
    if (frame.depth_m[i] <= 0.0 || frame.depth_m[i] >= options_.close_depth_m) continue;
    if (frame.in_mask[i] && tracked.point_of_kp[i] < 0) continue;  // could make no point
    if (tracked.point_of_kp[i] >= 0) {
      ++tracked_close;
    } else {
      ++untracked_close;
    }
  }
  const bool need_close = tracked_close < 100 && untracked_close > 70;
  const int since = frame_index_ - last_keyframe_frame_;
  const double ratio = map_.Keyframes().size() < 2 ? 0.4 : options_.keyframe_inlier_ratio;
  const bool c1a = since >= options_.max_frames_between_keyframes;
  const bool c1b = since >= options_.min_frames_between_keyframes;
  const bool c1c = tracked.inliers < 0.25 * ref_matches || need_close;
  const bool c2 = (tracked.inliers < ratio * ref_matches || need_close) && tracked.inliers > 15;
  return (c1a || c1b || c1c) && c2;
}

double RgbdOdometry::InsertKeyframe(Frame frame, const Tracked& tracked) {
  Keyframe kf;
  kf.id = next_keyframe_id_++;
  kf.cam_from_world = tracked.cam_from_world;
  kf.point_of_kp = tracked.point_of_kp;
  kf.frame = std::move(frame);
  map_.AddKeyframe(std::move(kf), camera_, extractor_.Scales(), options_.close_depth_m,
                   options_.min_new_points);
  map_.CullPoints(options_.min_found_ratio);
  last_keyframe_frame_ = frame_index_;
  if (!options_.local_ba) return 0.0;
  const auto t0 = Clock::now();
  RunLocalBa(map_, camera_, stereo_, extractor_.Scales(), options_.ba);
  return Ms(t0, Clock::now());
}

}  // namespace doaslam::vo
