// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "yaml_util.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "doaslam/error.hpp"
#include "text_lines.hpp"

namespace doaslam::dataset::detail {

namespace {

std::string Scalar(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : "<non-scalar>"; }

}  // namespace

int YamlNode::Line() const { return node.Mark().line + 1; }

std::string YamlNode::Where() const {
  return detail::Where(file, Line()) + (context.empty() ? std::string() : context + ": ");
}

void YamlNode::RequireMap(std::initializer_list<std::string_view> allowed) const {
  if (context.empty() && (!node.IsDefined() || node.IsNull())) {
    throw InputError(file.string() + ": the file is empty; expected a mapping of keys to values");
  }
  if (!node.IsMap()) {
    throw InputError(Where() + "expected a mapping of keys to values");
  }
  // yaml-cpp keeps the first of two equal keys without a word
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string where = detail::Where(file, kv.first.Mark().line + 1);
    if (!kv.first.IsScalar()) {
      throw InputError(where + "a key" + (context.empty() ? "" : " in " + context) +
                       " must be a plain name, not a list or mapping");
    }
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) {
      throw InputError(where + "key '" + key + "'" + (context.empty() ? "" : " in " + context) +
                       " is given twice");
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string known;
      for (auto k : allowed) known += (known.empty() ? "" : ", ") + std::string(k);
      throw InputError(where + "unknown key '" + key +
                       "'" + (context.empty() ? "" : " in " + context) + " (known: " + known + ")");
    }
  }
}

bool YamlNode::Has(std::string_view key) const {
  return node.IsMap() && node[std::string(key)].IsDefined();
}

YamlNode YamlNode::Child(std::string_view key) const {
  const std::string k(key);
  const std::string child_context = context.empty() ? k : context + "." + k;
  if (!Has(key)) throw InputError(Where() + "missing key '" + k + "'");
  return {node[k], file, child_context};
}

double YamlNode::Double() const {
  if (!node.IsScalar()) throw InputError(Where() + "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(Where() + "expected a number, got '" + Scalar(node) + "'");
  }
  if (!std::isfinite(value)) {
    throw InputError(Where() + "expected a finite number, got '" + Scalar(node) + "'");
  }
  return value;
}

long long YamlNode::Integer() const {
  if (!node.IsScalar()) throw InputError(Where() + "expected an integer");
  try {
    return node.as<long long>();
  } catch (const YAML::Exception&) {
    throw InputError(Where() + "expected an integer, got '" + Scalar(node) + "'");
  }
}

int YamlNode::Int() const {
  const long long v = Integer();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw InputError(Where() + "integer " + std::to_string(v) + " is out of range");
  }
  return static_cast<int>(v);
}

bool YamlNode::Bool() const {
  if (!node.IsScalar()) throw InputError(Where() + "expected true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    throw InputError(Where() + "expected true or false, got '" + Scalar(node) + "'");
  }
}

std::string YamlNode::String() const {
  if (!node.IsScalar()) throw InputError(Where() + "expected a text value");
  return node.Scalar();
}

std::vector<double> YamlNode::Doubles(std::size_t expected_size) const {
  if (!node.IsSequence()) throw InputError(Where() + "expected a list of numbers");
  if (expected_size != 0 && node.size() != expected_size) {
    throw InputError(Where() + "expected " + std::to_string(expected_size) + " numbers, got " +
                     std::to_string(node.size()));
  }
  std::vector<double> values;
  for (const auto& item : Items()) values.push_back(item.Double());
  return values;
}

std::vector<YamlNode> YamlNode::Items() const {
  if (!node.IsSequence()) throw InputError(Where() + "expected a list");
  std::vector<YamlNode> items;
  for (std::size_t i = 0; i < node.size(); ++i) {
    items.push_back({node[i], file, context + "[" + std::to_string(i) + "]"});
  }
  return items;
}

YamlNode LoadYamlFile(const std::filesystem::path& file) {
  const std::string content = ReadFile(file);
  try {
    return {YAML::Load(content), file, ""};
  } catch (const YAML::Exception& e) {
    throw InputError(detail::Where(file, e.mark.line + 1) + "YAML syntax error: " + e.msg);
  }
}

std::string YamlQuote(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

}  // namespace doaslam::dataset::detail
