// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Which DOA frames (125 Hz) belong to a camera image (~30 Hz).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace doaslam {

enum class DoaAssociation {
  kNearest,  // the DOA frame nearest to the image timestamp
  kUnion,    // every DOA frame within the image's interval (its zones are united)
};
std::string ToString(DoaAssociation mode);
DoaAssociation ParseDoaAssociation(const std::string& text);  // "nearest" | "union"

/// Indices into `doa_t_s` (sorted, on the image clock: audio start + frame centre) for an image
/// taken at `image_t_s` whose frame interval is `image_interval_s`. kUnion takes the frames in
/// [t - interval/2, t + interval/2) and falls back to the nearest frame when none is inside; both
/// modes return nothing when the nearest frame is farther than one interval (no audio then).
std::vector<std::size_t> SelectDoaFrames(const std::vector<double>& doa_t_s, double image_t_s,
                                         double image_interval_s, DoaAssociation mode);

}  // namespace doaslam
