// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "doaslam/geometry/pinhole_camera.hpp"
#include "doaslam/vo/frame.hpp"
#include "doaslam/vo/local_ba.hpp"
#include "doaslam/vo/local_map.hpp"
#include "doaslam/vo/orb_extractor.hpp"
#include "doaslam/vo/pose_optimizer.hpp"
#include "doaslam/vo/virtual_stereo.hpp"

namespace doaslam::vo {

// kNotInitialised: no world frame yet (too few features with depth, or the caller has not
// started the odometry), so no pose
enum class TrackingState { kTracked, kLost, kRelocalised, kNotInitialised };
std::string ToString(TrackingState state);  // "tracked" | "lost" | "relocalised" | "not-initialised"

/// RGB-D odometry settings; defaults follow ORB-SLAM2's TUM configuration (ALGORITHMS.md §6).
struct RgbdOdometryOptions {
  OrbOptions orb;                         // feature extraction
  PoseOptimizerOptions pose;              // pose-only optimisation
  LocalBaOptions ba;                      // windowed bundle adjustment
  bool local_ba = false;                  // windowed BA at every new keyframe (ALGORITHMS.md §6.6)
  double virtual_baseline_m = 0.0773;     // bf / fx (ORB-SLAM2 TUM bf = 40 px m at fx 517)
  double disparity_sigma_px = 1.0;        // sigma of a depth's disparity bf/depth (§6.4)
  double close_depth_m = 3.09;            // ThDepth: close/far split (40 baselines)
  int min_init_features = 500;            // keypoints with depth needed to initialise, times the
                                          // share of the image outside the exclusion mask (>= 0.2)
  double motion_radius_px = 15.0;         // motion-model search radius at level 0 (RGB-D th)
  int min_motion_matches = 20;            // below this the motion search retries at 2x radius
  double local_radius_factor = 3.0;       // local-map search radius, x 2.5 or 4 px (RGB-D th)
  int min_pose_inliers = 10;              // after motion-model or keyframe tracking
  int min_local_inliers = 30;             // after local-map tracking
  int keyframe_window = 10;               // keyframes whose points form the local map
  int max_frames_between_keyframes = 30;  // c1a: force a keyframe after this many frames
  int min_frames_between_keyframes = 3;   // c1b: no keyframe sooner than this
  double keyframe_inlier_ratio = 0.75;    // c2: inliers below this share of reference points
  int min_new_points = 100;               // points created per keyframe when few are close
  double min_found_ratio = 0.25;          // points matched less often than this are culled
  double pnp_reprojection_px = 3.0;       // PnP RANSAC inlier threshold (motion model, fallback)
  int pnp_iterations = 200;               // PnP RANSAC iterations (motion model, fallback)
  int min_fallback_matches = 15;          // matches needed before a PnP RANSAC is tried
  // kFlag: keypoints inside the exclusion mask are kept to match map points that at least
  // confirmed_observations keyframes observed; they make no points (ALGORITHMS.md §6.7)
  MaskedKeypoints masked_keypoints = MaskedKeypoints::kDrop;
  int confirmed_observations = 2;
  // an image whose free pixels receive fewer local-map points than this at the predicted pose
  // keeps its masked keypoints and lets them match any point (0: never; ALGORITHMS.md §6.3)
  int min_free_map_points = 30;
  // a pose farther from the last tracked one than max_speed_mps x the time between them plus
  // speed_margin_m is refused and the frame is lost (0: no bound; ALGORITHMS.md §6.3)
  double max_speed_mps = 3.0;
  double speed_margin_m = 0.05;
  void Validate() const;
};

/// Per-frame counts and stage times.
struct FrameStats {
  int features = 0;           // keypoints extracted outside the exclusion mask
  int matched = 0;            // keypoints matched to map points before the last optimisation
  int inliers = 0;            // matches kept by the last pose optimisation
  int local_points = 0;       // map points of the local map
  bool keyframe = false;      // a keyframe was inserted
  bool mask_lifted = false;   // the mask hid the map, so its keypoints matched too (§6.3)
  bool too_fast = false;      // the pose found was refused by the speed bound, so lost (§6.3)
  double extract_ms = 0.0;    // ORB extraction and frame construction
  double track_ms = 0.0;      // motion model or keyframe fallback with pose optimisation
  double local_map_ms = 0.0;  // local-map projection matching and pose optimisation
  double mapping_ms = 0.0;    // keyframe decision, insertion, point culling and local BA
  double local_ba_ms = 0.0;   // the local BA alone (0 without a new keyframe)
  double total_ms = 0.0;      // whole Track() call
};

struct FrameResult {
  double t_s = 0.0;
  Eigen::Isometry3d world_from_cam = Eigen::Isometry3d::Identity();  // camera-to-world
  TrackingState state = TrackingState::kLost;
  FrameStats stats;
  std::vector<cv::Point2f> inlier_px;  // image positions (as detected) of the inlier keypoints
};

/// Causal RGB-D visual odometry on ORB features (ORB-SLAM2 tracking without loop closing,
/// ALGORITHMS.md §6). Per frame: constant-velocity prediction, projection matching of the last
/// frame's points, a PnP RANSAC consensus on those matches, pose-only optimisation, then the same
/// against the local map of the last keyframes; the last keyframe by descriptors when the motion
/// model fails. The first frame with enough features defines the world frame; frames before it are
/// kNotInitialised (identity, not a pose). Afterwards every call returns a pose; when tracking
/// fails the pose is the constant-velocity prediction and state is kLost.
class RgbdOdometry {
 public:
  /// Throws ConfigError for invalid options or camera.
  RgbdOdometry(const PinholeCamera& camera, const RgbdOdometryOptions& options = {});

  /// `image` CV_8UC1 or CV_8UC3 (BGR) of the camera size; `depth_m` CV_32F metres (0 = none),
  /// registered to the raw colour image; `exclusion_mask` empty or CV_8UC1, non-zero pixels
  /// give no features. Throws InputError for wrong types or sizes.
  FrameResult Track(const cv::Mat& image, const cv::Mat& depth_m, double t_s,
                    const cv::Mat& exclusion_mask = cv::Mat());

  const LocalMap& Map() const { return map_; }

 private:
  struct Tracked {
    Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
    std::vector<int> point_of_kp;
    int matched = 0;
    int inliers = 0;
  };

  bool TrackMotionModel(const Frame& frame, Tracked& tracked) const;
  bool TrackKeyframeFallback(const Frame& frame, Tracked& tracked) const;
  bool Relocalise(const Frame& frame, Tracked& tracked) const;
  bool TrackByDescriptors(const Frame& frame, const std::vector<Descriptor>& descriptors,
                          const std::vector<int>& point_ids, Tracked& tracked) const;
  bool TrackLocalMap(const Frame& frame, Tracked& tracked);
  bool SolvePnp(const Frame& frame, const std::vector<std::pair<int, int>>& kp_point,
                Tracked& tracked) const;
  int Optimize(const Frame& frame, Tracked& tracked) const;
  bool NeedKeyframe(const Frame& frame, const Tracked& tracked) const;
  /// True when `cam_from_world` at `t_s` lies beyond the speed bound from the last tracked pose.
  bool TooFast(const Eigen::Isometry3d& cam_from_world, double t_s) const;
  /// Keyframes that must observe a map point before a keypoint in the mask may match it: none
  /// while the mask is lifted.
  std::size_t ConfirmedObservations() const {
    return mask_lifted_ ? 0 : static_cast<std::size_t>(options_.confirmed_observations);
  }
  /// Local-map points that project onto pixels the exclusion mask leaves free, counted up to
  /// `enough`.
  int FreeMapPoints(const cv::Mat& exclusion_mask, const Eigen::Isometry3d& cam_from_world,
                    int enough) const;
  /// Adds a keyframe and, when enabled, refines the window; returns the local BA time in ms.
  double InsertKeyframe(Frame frame, const Tracked& tracked);

  PinholeCamera camera_;
  RgbdOdometryOptions options_;
  VirtualStereo stereo_;  // bf = virtual_baseline_m x fx
  OrbExtractor extractor_;
  LocalMap map_;

  bool initialised_ = false;
  bool last_ok_ = false;
  bool has_velocity_ = false;
  bool mask_lifted_ = false;  // this frame's mask hides the map (FrameStats::mask_lifted)
  int frame_index_ = 0;
  int last_keyframe_frame_ = 0;
  int next_keyframe_id_ = 0;
  Eigen::Isometry3d velocity_ =
      Eigen::Isometry3d::Identity();  // cam_from_world_k * world_from_cam_k-1
  Eigen::Isometry3d last_cam_from_world_ = Eigen::Isometry3d::Identity();
  // the last pose that was tracked rather than predicted, and its time (the speed bound's origin)
  Eigen::Vector3d last_tracked_center_ = Eigen::Vector3d::Zero();
  double last_tracked_t_s_ = 0.0;
  Frame last_frame_;
  std::vector<int> last_point_of_kp_;
};

}  // namespace doaslam::vo
