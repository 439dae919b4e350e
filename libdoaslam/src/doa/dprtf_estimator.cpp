// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/dprtf_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "doaslam/error.hpp"
#include "dp_block_batch.hpp"

namespace doaslam {

namespace {

// a / b without the slow path of std::complex division (__divsc3); a zero b gives a non-finite
// value, which fails the consistency test
std::complex<float> Divide(std::complex<float> a, std::complex<float> b) {
  return a * std::conj(b) / std::norm(b);
}

}  // namespace

void DprtfOptions::Validate() const {
  const char* owner = "DprtfOptions";
  DOASLAM_CHECK_RANGE(owner, ctf_length, 1, 256);
  DOASLAM_CHECK_OPTION(owner, beta, beta >= 0 && beta < 1);
  DOASLAM_CHECK_OPTION(owner, warmup_frames, warmup_frames >= 1);
  DOASLAM_CHECK_OPTION(owner, lambda, lambda > 0 && lambda <= 1);
  DOASLAM_CHECK_RANGE(owner, min_window_frames, 1, 100000);
  DOASLAM_CHECK_OPTION(owner, speech_threshold, speech_threshold >= noise_threshold);
  DOASLAM_CHECK_OPTION(owner, noise_threshold, noise_threshold >= 1);
  DOASLAM_CHECK_RANGE(owner, min_speech_fraction, 0, 1);
  DOASLAM_CHECK_OPTION(owner, diagonal_loading, diagonal_loading > 0 && diagonal_loading < 1);
  DOASLAM_CHECK_OPTION(owner, initial_r, initial_r > 0 && std::isfinite(initial_r));
  DOASLAM_CHECK_OPTION(owner, consistency_threshold,
                       consistency_threshold >= 0 && consistency_threshold < 1);
}

DprtfEstimator::DprtfEstimator(int num_mics, int num_bins, const DprtfOptions& options)
    : options_((options.Validate(), options)), num_mics_(num_mics), num_bins_(num_bins) {
  if (num_mics < 2) {
    throw InputError("DprtfEstimator: " + std::to_string(num_mics) +
                     " microphone(s); at least 2 are needed");
  }
  if (num_bins < 1) throw InputError("DprtfEstimator: no frequency bins");
  const int q = options_.ctf_length;
  constexpr int kLanes = DpBlockBatch::kLanes;
  for (int g = 0; g < (num_bins + kLanes - 1) / kLanes; ++g) {
    groups_.emplace_back(num_mics, q, static_cast<float>(options_.initial_r));
  }
  bins_.resize(static_cast<std::size_t>(num_bins));
  for (auto& bin : bins_) {
    bin.his = Eigen::MatrixXcf::Zero(num_mics, q);
    bin.phi = Eigen::MatrixXcf::Zero(num_mics, q);
    bin.noise = Eigen::MatrixXcf::Zero(num_mics, q);
    bin.D = Eigen::MatrixXcf::Zero(num_mics, num_mics);
    bin.min_ring = Eigen::VectorXf::Zero(options_.min_window_frames);
  }
  speech_.assign(static_cast<std::size_t>(num_bins), 0);
}

DprtfEstimator::~DprtfEstimator() = default;
DprtfEstimator::DprtfEstimator(DprtfEstimator&&) noexcept = default;
DprtfEstimator& DprtfEstimator::operator=(DprtfEstimator&&) noexcept = default;

Eigen::MatrixXcf DprtfEstimator::InformationMatrix(int b) const {
  return groups_[static_cast<std::size_t>(b / DpBlockBatch::kLanes)].InformationMatrix(
      b % DpBlockBatch::kLanes);
}

int DprtfEstimator::UnknownIndex(int m, int q) const {
  return (options_.ctf_length - 1 - q) * num_mics_ + m;
}

void DprtfEstimator::UpdateStatistics(const Eigen::MatrixXcf& spectrum) {
  const int q_len = options_.ctf_length;
  const auto beta = static_cast<float>(options_.beta);
  for (int b = 0; b < num_bins_; ++b) {
    BinState& bin = bins_[static_cast<std::size_t>(b)];
    // shift the STFT history and smooth the lagged cross-PSDs against channel 0, Eq. (1)
    for (int q = q_len - 1; q > 0; --q) bin.his.col(q) = bin.his.col(q - 1);
    bin.his.col(0) = spectrum.col(b);
    const std::complex<float> ref = std::conj(spectrum(0, b));
    bin.phi = beta * bin.phi + ((1.0f - beta) * ref) * bin.his;
    // smoothed power over all channels (ALGORITHMS.md §2.2, step 1)
    bin.pow = beta * bin.pow + (1.0f - beta) * spectrum.col(b).squaredNorm();
  }
}

void DprtfEstimator::ClassifyBins() {
  const auto warmup = static_cast<long long>(options_.warmup_frames);
  num_speech_ = 0;
  for (int b = 0; b < num_bins_; ++b) {
    BinState& bin = bins_[static_cast<std::size_t>(b)];
    // the minimum buffer starts full of the first usable power (§2.2, step 2)
    if (frame_ == warmup) bin.min_ring.setConstant(bin.pow);
    bin.min_ring[ring_pos_] = bin.pow;
    const float mn = bin.min_ring.minCoeff();
    if (bin.pow <= static_cast<float>(options_.noise_threshold) * mn) bin.noise = bin.phi;
    const bool speech = bin.pow > static_cast<float>(options_.speech_threshold) * mn;
    speech_[static_cast<std::size_t>(b)] = speech ? 1 : 0;
    num_speech_ += speech ? 1 : 0;
  }
  ring_pos_ = (ring_pos_ + 1) % options_.min_window_frames;
}

// Solves the speech bins of group g together (one SIMD lane each) and extracts their features
// (ALGORITHMS.md §2.4–2.5); a failed factorisation restarts its bin from the prior.
void DprtfEstimator::SolveGroup(int g, DprtfFeatures& features) {
  constexpr int kLanes = DpBlockBatch::kLanes;
  DpBlockBatch& group = groups_[static_cast<std::size_t>(g)];
  const int first = g * kLanes;
  const int last = std::min(first + kLanes, num_bins_);
  unsigned active = 0;
  for (int b = first; b < last; ++b) {
    if (!speech_[static_cast<std::size_t>(b)]) continue;
    const BinState& bin = bins_[static_cast<std::size_t>(b)];
    group.SetPhi(b - first, bin.phi, bin.noise);
    active |= 1u << (b - first);
  }
  if (active == 0) return;
  group.Solve(active, static_cast<float>(options_.lambda),
              static_cast<float>(options_.diagonal_loading));
  for (int b = first; b < last; ++b) {
    if (!((active >> (b - first)) & 1u)) continue;
    BinState& bin = bins_[static_cast<std::size_t>(b)];
    group.DpBlock(b - first, bin.D);
    if (!group.Ok(b - first) || !bin.D.allFinite()) {
      group.ResetLane(b - first);
      continue;
    }
    ExtractFeatures(b, bin.D, features);
  }
}

void DprtfEstimator::ExtractFeatures(int b, const Eigen::MatrixXcf& D,
                                     DprtfFeatures& features) const {
  const auto threshold = static_cast<float>(options_.consistency_threshold);
  int pair = 0;
  for (int i = 0; i < num_mics_; ++i) {
    for (int j = i + 1; j < num_mics_; ++j, ++pair) {
      // two estimates of the DP-RTF of j w.r.t. i and their cosine similarity (§2.5)
      const std::complex<float> A = Divide(D(j, i), D(i, i));
      const std::complex<float> B = Divide(D(j, j), D(i, j));
      // moduli via sqrt(norm): std::abs (hypotf) is far slower and overflow is impossible here
      const float sim = std::sqrt(std::norm(1.0f + A * std::conj(B)) /
                                  ((1.0f + std::norm(A)) * (1.0f + std::norm(B))));
      if (!(sim > threshold)) continue;
      const std::complex<float> d = 0.5f * (A + B);
      features.value.push_back(d / (1.0f + std::sqrt(std::norm(d))));
      features.slot.push_back(b * NumPairs() + pair);
    }
  }
}

int DprtfEstimator::Update(const Eigen::MatrixXcf& spectrum, DprtfFeatures& features) {
  DOASLAM_ASSERT(spectrum.rows() == num_mics_ && spectrum.cols() == num_bins_, "spectrum is M x F");
  features.Clear();
  UpdateStatistics(spectrum);
  // warm-up: no classification before L_s frames of smoothing (§2.2, step 6)
  if (frame_ < options_.warmup_frames) {
    ++frame_;
    num_speech_ = 0;
    return 0;
  }
  ClassifyBins();
  ++frame_;
  if (num_speech_ < options_.min_speech_fraction * num_bins_ || num_speech_ == 0) return 0;
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g) SolveGroup(g, features);
  return features.Size();
}

}  // namespace doaslam
