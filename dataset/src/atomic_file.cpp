// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "atomic_file.hpp"

#include <fstream>

#include "doaslam/error.hpp"

namespace doaslam::dataset::detail {

void RequireParentDir(const std::filesystem::path& file) {
  const auto parent = std::filesystem::absolute(file).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec)) {
    throw IoError("cannot write '" + file.string() + "': the folder '" + parent.string() +
                  "' does not exist");
  }
}

void WriteAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& tmp)>& write) {
  RequireParentDir(file);
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw IoError("cannot write '" + file.string() + "': it is a folder; expected a file path");
  }
  auto tmp = file;
  tmp += ".tmp";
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

}  // namespace doaslam::dataset::detail
