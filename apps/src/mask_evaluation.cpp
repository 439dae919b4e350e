// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "mask_evaluation.hpp"

#include <cstdio>
#include <set>
#include <vector>

#include "cli_util.hpp"
#include "doaslam/dataset/image_io.hpp"
#include "doaslam/error.hpp"
#include "progress_bar.hpp"
#include "sounding_objects.hpp"

namespace doaslam::apps {

namespace fs = std::filesystem;

std::string MaskFileName(double t_s) {
  char name[64];
  std::snprintf(name, sizeof(name), "%.6f.png", t_s);
  return name;
}

MaskEvaluation EvaluateMaskFolder(const dataset::Sequence& seq, const fs::path& masks_dir) {
  if (seq.MaskList().empty()) {
    throw InputError("'" + seq.Dir().string() + "' has no ground-truth masks (mask.txt): nothing to score against");
  }
  if (!fs::is_directory(masks_dir)) throw InputError("'" + masks_dir.string() + "' is not a folder");

  std::vector<double> rgb_t_s;
  for (const auto& entry : seq.RgbList()) rgb_t_s.push_back(entry.t_s);
  const SoundingObjects sounding(seq, ImageInterval_s(rgb_t_s));
  // a parked object is static scene (as for vo+oracle and the inlier share)
  const std::set<int> static_ids = eval::StaticObjectIds(seq.ObjectTrajectories());
  std::set<int> moving_ids;
  for (const auto& o : seq.Objects()) {
    if (!static_ids.contains(o.id)) moving_ids.insert(o.id);
  }

  MaskEvaluation result;
  if (sounding.Any()) result.sounding.emplace();
  ProgressBar progress("masks", rgb_t_s.size());
  for (std::size_t k = 0; k < rgb_t_s.size(); ++k) {
    progress.Update(k);
    const cv::Mat ids = seq.LoadMaskNear(rgb_t_s[k]);
    if (ids.empty()) continue;
    ++result.images;
    const fs::path file = masks_dir / MaskFileName(rgb_t_s[k]);
    cv::Mat predicted;
    if (fs::exists(file)) {
      predicted = dataset::ReadUint8(file);
      if (predicted.size() != ids.size()) {
        throw InputError("'" + file.string() + "': " + std::to_string(predicted.cols) + "x" +
                         std::to_string(predicted.rows) + " pixels, the sequence's images are " +
                         std::to_string(ids.cols) + "x" + std::to_string(ids.rows));
      }
    } else {
      ++result.missing;
      predicted = cv::Mat::zeros(ids.size(), CV_8UC1);
    }
    if (result.sounding) result.sounding->Add(predicted, ids, sounding.At(rgb_t_s[k]));
    result.moving.Add(predicted, ids, moving_ids);
  }
  progress.Update(rgb_t_s.size());
  if (result.images == 0) {
    throw InputError("no colour image of '" + seq.Dir().string() +
                     "' has a ground-truth mask within 1 ms of it (rgb.txt against mask.txt)");
  }
  if (result.missing == result.images) {
    throw InputError("'" + masks_dir.string() + "' has no mask for any image of '" + seq.Dir().string() +
                     "' (expected files named by the image's timestamp, e.g. " + MaskFileName(rgb_t_s.front()) +
                     ", as doaslam run --masks writes)");
  }
  return result;
}

}  // namespace doaslam::apps
