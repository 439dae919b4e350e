// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/sequence_info.hpp"

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"
#include "yaml_util.hpp"

namespace doaslam::dataset {

std::string ToString(Origin origin) {
  return origin == Origin::kSimulated ? "simulated" : "recorded";
}

Origin ParseOrigin(const std::string& text) {
  if (text == "simulated") return Origin::kSimulated;
  if (text == "recorded") return Origin::kRecorded;
  throw InputError("origin '" + text + "': expected simulated or recorded");
}

SequenceInfo ReadSequenceInfo(const std::filesystem::path& file) {
  const auto root = detail::LoadYamlFile(file);
  root.RequireMap({"format", "version", "name", "duration_s", "origin", "generator"});
  if (root.String("format") != "doaslam-sequence") {
    throw InputError(root.Child("format").Where() + "expected 'doaslam-sequence', got '" +
                     root.String("format") + "'");
  }
  if (root.Integer("version") != SequenceInfo::kFormatVersion) {
    throw InputError(root.Child("version").Where() + "this program reads format version " +
                     std::to_string(SequenceInfo::kFormatVersion) + ", the file has version " +
                     std::to_string(root.Integer("version")));
  }
  SequenceInfo info;
  if (root.Has("name")) info.name = root.String("name");
  if (root.Has("duration_s")) {
    info.duration_s = root.Double("duration_s");
    if (info.duration_s < 0) {
      throw InputError(root.Child("duration_s").Where() + "expected a duration >= 0 s");
    }
  }
  if (root.Has("origin")) {
    try {
      info.origin = ParseOrigin(root.String("origin"));
    } catch (const InputError& e) {
      throw InputError(root.Child("origin").Where() + e.what());
    }
  }
  if (root.Has("generator")) {
    const auto gen = root.Child("generator");
    gen.RequireMap({"scenario", "seed", "doaslam_version"});
    const long long seed = gen.Integer("seed");
    if (seed < 0) throw InputError(gen.Child("seed").Where() + "expected a seed >= 0");
    info.generator = Generator{.scenario = gen.String("scenario"),
                               .seed = static_cast<std::uint64_t>(seed),
                               .doaslam_version = gen.String("doaslam_version")};
  } else if (info.origin == Origin::kSimulated) {
    throw InputError(root.Where() + "a simulated sequence needs a 'generator' block");
  }
  return info;
}

void WriteSequenceInfo(const std::filesystem::path& file, const SequenceInfo& info) {
  std::string text = "format: doaslam-sequence\nversion: " +
                     std::to_string(SequenceInfo::kFormatVersion) + "\n";
  text += "name: " + detail::YamlQuote(info.name) + "\n";
  text += "duration_s: " + detail::FormatExact(info.duration_s) + "\n";
  text += "origin: " + ToString(info.origin) + "\n";
  if (info.generator) {
    text += "generator:\n  scenario: " + detail::YamlQuote(info.generator->scenario) +
            "\n  seed: " + std::to_string(info.generator->seed) +
            "\n  doaslam_version: " + detail::YamlQuote(info.generator->doaslam_version) + "\n";
  }
  detail::WriteFileAtomic(file, text);
}

}  // namespace doaslam::dataset
