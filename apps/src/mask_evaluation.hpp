// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// `doaslam eval mask`: a folder of exclusion masks, one PNG per colour image, scored against the
// sequence's instance masks (docs/METRICS.md, "Masks").
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "doaslam/dataset/sequence.hpp"
#include "doaslam/eval/mask_metrics.hpp"

namespace doaslam::apps {

/// The file name of the mask of the image at `t_s`: its timestamp with six decimals, e.g.
/// "1000.033333.png" (what `doaslam run --masks` writes).
std::string MaskFileName(double t_s);

struct MaskEvaluation {
  std::size_t images = 0;   // colour images with a ground-truth mask
  std::size_t missing = 0;  // of those, without a mask file: scored as masking nothing
  std::optional<eval::MaskScores> sounding;  // against the objects heard at each image; nullopt
                                             // when nothing in the sequence sounds
  eval::MaskScores moving;                   // against every object of objects.yaml that moves
};

/// Scores `masks_dir`/MaskFileName(t).png (8-bit, non-zero = masked, the image's size) for every
/// colour image of `seq` with a ground-truth mask. Throws InputError when the sequence has no
/// masks, the folder is not one, a mask has the wrong type or size, or no image has a mask file.
MaskEvaluation EvaluateMaskFolder(const dataset::Sequence& seq, const std::filesystem::path& masks_dir);

}  // namespace doaslam::apps
