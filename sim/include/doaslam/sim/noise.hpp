// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <cstdint>
#include <filesystem>

#include <Eigen/Core>

namespace doaslam::sim {

/// Gaussian white noise with standard deviation `rms`, from std::mt19937_64 seeded with `seed`.
Eigen::VectorXf WhiteNoise(Eigen::Index num_samples, std::uint64_t seed, double rms = 1.0);

/// Pink (1/f power) Gaussian noise of RMS `rms`: white noise shaped by 1/√f in one FFT over the
/// signal (DC removed). Same seed, same output.
Eigen::VectorXf PinkNoise(Eigen::Index num_samples, std::uint64_t seed, double rms = 1.0);

/// A sound file at any rate as a source signal at fs_hz (libsamplerate), mixed to mono by averaging
/// the channels. Throws IoError / InputError from the reader, InputError for a bad fs_hz.
Eigen::VectorXf SourceSignalFromWav(const std::filesystem::path& file, double fs_hz);

}  // namespace doaslam::sim
