// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace doaslam::dataset::detail {

/// Calls `write` on "<file>.tmp" and renames that onto `file`, so a reader never sees half a file.
/// The temporary file is removed when `write` throws or the rename fails. Throws IoError naming
/// the path on failure: its parent folder does not exist, it is a folder, or writing failed.
void WriteAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& tmp)>& write);

/// WriteAtomically with `content` as the file's bytes.
void WriteFileAtomic(const std::filesystem::path& file, std::string_view content);

/// Throws IoError "cannot write '<file>': <UnwritableFileReason>" when there is one.
void RequireWritableFile(const std::filesystem::path& file);

}  // namespace doaslam::dataset::detail
