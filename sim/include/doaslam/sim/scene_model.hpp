// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// A renderable MuJoCo 2.2.2 scene (MJCF text plus texture images) and its generation from a
// scenario (ALGORITHMS.md §7.8).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "doaslam/dataset/scenario.hpp"

namespace doaslam::sim {

/// Image that replaces the pixels of the model's texture `name` before upload (R, G, B order).
struct SceneTexture {
  std::string name;
  cv::Mat rgb;  // CV_8UC3, resized to the texture's size
};

/// A mocap body moved by the caller; its geoms carry `instance_id` in the mask (0 = static).
struct SceneBody {
  std::string name;
  int instance_id = 0;
};

struct SceneModel {
  std::string mjcf;                    // MuJoCo 2.2.2 XML
  std::vector<SceneTexture> textures;  // procedural images for the model's textures
  std::vector<SceneBody> bodies;       // mocap bodies, in the order the caller poses them
  std::string camera = "eye";          // camera at the origin of a mocap body, identity rotation
};

/// The most textures a scene may have: MuJoCo 2.2.2's rendering context keeps 100 (mjrContext's
/// `texture[100]` and `textureType[100]` in mjrender.h, although mjMAXTEXTURE says 1000), and
/// mjr_makeContext writes the names of further ones over the fields after them, so those
/// textures are drawn wrong and, past about 390, memory beyond the context is overwritten.
inline constexpr std::size_t kMaxSceneTextures = 100;

/// Room planes, clutter and robot bodies (robot i is body i, instance id i + 1) with seeded
/// textures; the camera rides a mocap body of its own. Clip planes and extent are fixed
/// (ALGORITHMS.md §7.8): znear 0.05 m, zfar 50 m, extent 1. CheckSceneTextures tells whether the
/// Renderer can take it.
SceneModel BuildSceneModel(const dataset::Scenario& scenario);

/// Throws InputError when the scenario's scene would need more than kMaxSceneTextures textures:
/// 3 for the room, 1 for each clutter item and box or cylinder robot, 2 for each spark-t or agv.
void CheckSceneTextures(const dataset::Scenario& scenario);

}  // namespace doaslam::sim
