// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The objects heard at an image's time: what sound zones are scored against (`doaslam run`,
// `doaslam eval mask`; docs/METRICS.md).
#pragma once

#include <set>
#include <vector>

#include "doaslam/dataset/doa_groundtruth.hpp"
#include "doaslam/dataset/sequence.hpp"

namespace doaslam::apps {

/// The sources that doa_groundtruth.txt lists at its frame nearest to the image, within half an
/// image interval (a robot standing still makes no motor noise), or, without DOA ground truth,
/// every object objects.yaml marks emits_sound.
class SoundingObjects {
 public:
  SoundingObjects(const dataset::Sequence& seq, double image_interval_s) : max_gap_s_(0.5 * image_interval_s) {
    if (seq.DoaGroundTruth()) {
      labels_ = &*seq.DoaGroundTruth();
      return;
    }
    for (const auto& o : seq.Objects()) {
      if (o.emits_sound) always_.insert(o.id);
    }
  }

  bool Any() const { return labels_ ? !labels_->empty() : !always_.empty(); }

  std::set<int> At(double t_s) const {
    return labels_ ? dataset::ActiveSourcesAt(*labels_, t_s, max_gap_s_) : always_;
  }

 private:
  double max_gap_s_;
  const std::vector<dataset::DoaLabel>* labels_ = nullptr;  // owned by the sequence
  std::set<int> always_;
};

}  // namespace doaslam::apps
