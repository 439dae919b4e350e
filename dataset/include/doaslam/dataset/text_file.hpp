// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace doaslam::dataset {

/// Writes `content` to "<file>.tmp" and renames it onto `file`, so no reader ever sees a partial
/// file. Throws IoError naming the path (and a missing parent folder) on failure.
void WriteTextFile(const std::filesystem::path& file, std::string_view content);

/// The whole file; throws IoError naming the path when it cannot be read.
std::string ReadTextFile(const std::filesystem::path& file);

}  // namespace doaslam::dataset
