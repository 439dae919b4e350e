// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The 120-frame slice of TUM RGB-D fr1/xyz shared by the dataset, VO and CLI tests.
#pragma once

#include <filesystem>

namespace doaslam::testing {

/// The slice's folder, relative to the repository root (ctest's working directory).
inline const std::filesystem::path kTumSlice = "../shared/data/tum_fr1_xyz_120";

}  // namespace doaslam::testing
