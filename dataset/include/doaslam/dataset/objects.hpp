// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace doaslam::dataset {

/// One moving object of objects.yaml. Its id is the instance id in mask/*.png and the source_id in
/// doa_groundtruth.txt; its trajectory is objects/<id>.txt.
struct ObjectInfo {
  int id = 1;                                      // >= 1 (0 is the static scene in masks)
  std::string kind;                                // e.g. "spark-t", "agv", "box"
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // bounding box extent x, y, z
  bool emits_sound = false;
  bool operator==(const ObjectInfo&) const = default;
};

/// Reads objects.yaml ("objects: [ {id, kind, size_m, emits_sound}, ... ]"); ids must be unique
/// and in [1, 65535].
std::vector<ObjectInfo> ReadObjects(const std::filesystem::path& file);
void WriteObjects(const std::filesystem::path& file, const std::vector<ObjectInfo>& objects);

}  // namespace doaslam::dataset
