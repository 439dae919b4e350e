// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "atomic_file.hpp"

#include <fstream>

#include "doaslam/dataset/text_file.hpp"
#include "doaslam/error.hpp"

namespace doaslam::dataset {

std::optional<std::string> UnwritableFileReason(const std::filesystem::path& file) {
  std::error_code ec;
  const auto parent = std::filesystem::absolute(file).parent_path();
  if (!std::filesystem::is_directory(parent, ec)) {
    return "the folder '" + parent.string() + "' does not exist";
  }
  if (std::filesystem::is_directory(file, ec)) return "it is a folder, not a file";
  return std::nullopt;
}

namespace detail {

void RequireWritableFile(const std::filesystem::path& file) {
  if (const auto why = UnwritableFileReason(file)) {
    throw IoError("cannot write '" + file.string() + "': " + *why);
  }
}

void WriteAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& tmp)>& write) {
  RequireWritableFile(file);
  auto tmp = file;
  tmp += ".tmp";
  std::error_code ec;
  try {
    write(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw IoError("cannot rename '" + tmp.string() + "' to '" + file.string() + "'");
  }
}

void WriteFileAtomic(const std::filesystem::path& file, std::string_view content) {
  WriteAtomically(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot open '" + tmp.string() + "' for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw IoError("cannot write '" + tmp.string() + "' (disk full?)");
  });
}

}  // namespace detail
}  // namespace doaslam::dataset
