// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace doaslam::dataset {

enum class Origin { kSimulated, kRecorded };
std::string ToString(Origin origin);
Origin ParseOrigin(const std::string& text);  // throws InputError for anything else

/// How a simulated sequence was made.
struct Generator {
  std::string scenario;         // built-in name or scenario file
  std::uint64_t seed = 0;       // random seed
  std::string doaslam_version;  // version of the generating program
  bool operator==(const Generator&) const = default;
};

/// Contents of sequence.yaml.
struct SequenceInfo {
  static constexpr int kFormatVersion = 1;
  std::string name;
  double duration_s = 0.0;
  Origin origin = Origin::kRecorded;
  std::optional<Generator> generator;  // required for simulated sequences
  bool operator==(const SequenceInfo&) const = default;
};

/// Reads sequence.yaml strictly (format must be "doaslam-sequence", version 1).
SequenceInfo ReadSequenceInfo(const std::filesystem::path& file);
void WriteSequenceInfo(const std::filesystem::path& file, const SequenceInfo& info);

}  // namespace doaslam::dataset
