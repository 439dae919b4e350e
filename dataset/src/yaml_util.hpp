// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Strict YAML reading: unknown keys, wrong types and missing keys are errors naming file:line:key.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace doaslam::dataset::detail {

/// A YAML node with the file it came from, for messages "<file>:<line>: ...".
struct YamlNode {
  YAML::Node node;
  std::filesystem::path file;
  std::string context;  // dotted path of the node, e.g. "camera" or "objects[2]"

  int Line() const;
  std::string Where() const;

  /// Throws InputError unless the node is a map whose keys are all in `allowed`.
  void RequireMap(std::initializer_list<std::string_view> allowed) const;
  bool Has(std::string_view key) const;
  YamlNode Child(std::string_view key) const;  // throws "missing key" when absent

  double Double() const;      // finite number
  long long Integer() const;  // integer
  int Int() const;            // integer within the range of int
  bool Bool() const;
  std::string String() const;
  std::vector<double> Doubles(std::size_t expected_size) const;  // 0 = any size
  std::vector<YamlNode> Items() const;                           // sequence elements

  double Double(std::string_view key) const { return Child(key).Double(); }
  long long Integer(std::string_view key) const { return Child(key).Integer(); }
  int Int(std::string_view key) const { return Child(key).Int(); }
  std::string String(std::string_view key) const { return Child(key).String(); }
};

/// Loads a YAML file; throws IoError if it cannot be read, InputError "<file>:<line>: ..." on a
/// syntax error.
YamlNode LoadYamlFile(const std::filesystem::path& file);

/// Double-quoted YAML scalar with escapes, for writers.
std::string YamlQuote(std::string_view text);

}  // namespace doaslam::dataset::detail
