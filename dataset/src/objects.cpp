// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/dataset/objects.hpp"

#include <set>

#include "atomic_file.hpp"
#include "doaslam/error.hpp"
#include "text_lines.hpp"
#include "yaml_util.hpp"

namespace doaslam::dataset {

std::vector<ObjectInfo> ReadObjects(const std::filesystem::path& file) {
  const auto root = detail::LoadYamlFile(file);
  root.RequireMap({"objects"});
  std::vector<ObjectInfo> objects;
  std::set<long long> ids;
  for (const auto& item : root.Child("objects").Items()) {
    item.RequireMap({"id", "kind", "size_m", "emits_sound"});
    const long long id = item.Integer("id");
    if (id < 1 || id > 65535) {
      throw InputError(item.Child("id").Where() + "expected an id in [1, 65535], got " +
                       std::to_string(id));
    }
    if (!ids.insert(id).second) {
      throw InputError(item.Child("id").Where() + "duplicate object id " + std::to_string(id));
    }
    const auto size = item.Child("size_m").Doubles(3);
    for (double s : size) {
      if (s < 0) throw InputError(item.Child("size_m").Where() + "expected sizes >= 0 m");
    }
    objects.push_back({.id = static_cast<int>(id),
                       .kind = item.String("kind"),
                       .size_m = Eigen::Vector3d(size[0], size[1], size[2]),
                       .emits_sound = item.Child("emits_sound").Bool()});
  }
  return objects;
}

void WriteObjects(const std::filesystem::path& file, const std::vector<ObjectInfo>& objects) {
  std::string text = "objects:\n";
  if (objects.empty()) text = "objects: []\n";
  for (const auto& o : objects) {
    text += "  - id: " + std::to_string(o.id) + "\n    kind: " + detail::YamlQuote(o.kind) +
            "\n    size_m: [" + detail::FormatExact(o.size_m.x()) + ", " +
            detail::FormatExact(o.size_m.y()) + ", " + detail::FormatExact(o.size_m.z()) +
            "]\n    emits_sound: " + (o.emits_sound ? "true" : "false") + "\n";
  }
  detail::WriteFileAtomic(file, text);
}

}  // namespace doaslam::dataset
