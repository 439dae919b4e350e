// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/text_file.hpp"

#include "atomic_file.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset {

void WriteTextFile(const std::filesystem::path& file, std::string_view content) {
  detail::WriteFileAtomic(file, content);
}

std::string ReadTextFile(const std::filesystem::path& file) { return detail::ReadFile(file); }

}  // namespace doaslam::dataset
