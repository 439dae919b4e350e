// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <string_view>

namespace doaslam::dataset::detail {

/// Writes `content` to "<file>.tmp" and renames it onto `file`, so a reader never sees half a file.
/// Throws IoError naming the path (and whether the parent folder exists) on failure.
void WriteFileAtomic(const std::filesystem::path& file, std::string_view content);

/// Throws IoError unless the parent folder of `file` exists.
void RequireParentDir(const std::filesystem::path& file);

}  // namespace doaslam::dataset::detail
