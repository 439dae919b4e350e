// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Seeded procedural textures, so that ORB features land on walls, floor, clutter and robots.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "doaslam/dataset/scenario.hpp"

namespace doaslam::sim {

/// A width x height CV_8UC3 image in R, G, B channel order around the look's base colour:
/// kPlain uniform; kChecker an 8 x 8 checkerboard with a random mark in every cell; kNoise
/// multi-octave value noise with speckles; kBlocks overlapping rectangles and discs. A PNG file in
/// the look replaces the pattern (resized). Same seed, same image. Throws IoError for an
/// unreadable PNG.
cv::Mat ProceduralTexture(const dataset::SurfaceLook& look, int width, int height,
                          std::uint64_t seed);

}  // namespace doaslam::sim
