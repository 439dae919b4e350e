// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace doaslam::dataset {

/// Writes `content` to "<file>.tmp" and renames it onto `file`, so no reader ever sees a partial
/// file. Throws IoError naming the path (and a missing parent folder) on failure.
void WriteTextFile(const std::filesystem::path& file, std::string_view content);

/// Why `file` cannot be written, known before anything is tried: "the folder '<parent>' does not
/// exist" or "it is a folder, not a file"; nothing when writing may be tried.
std::optional<std::string> UnwritableFileReason(const std::filesystem::path& file);

/// The whole file; throws IoError naming the path when it cannot be read.
std::string ReadTextFile(const std::filesystem::path& file);

}  // namespace doaslam::dataset
