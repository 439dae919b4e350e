// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doaslam/audio/array_geometry.hpp"
#include "doaslam/audio/stft.hpp"
#include "doaslam/doa/candidate_grid.hpp"
#include "doaslam/doa/peak_picker.hpp"

namespace doaslam {

/// Localisation methods behind the DoaLocalizer interface (ALGORITHMS.md §2–4).
enum class DoaMethod { kDprtf, kSrpPhat, kGccPhat, kMusic, kNormMusic };
std::string ToString(DoaMethod method);  // "dprtf", "srp-phat", "gcc-phat", "music", "normmusic"
DoaMethod ParseDoaMethod(const std::string& name);  // throws InputError for an unknown name

/// One output frame of a localiser.
struct DoaFrame {
  double t_s = 0.0;            // frame centre, seconds after the first pushed sample
  Eigen::VectorXf weights;     // I, one per candidate azimuth (a distribution, sums to 1)
  std::vector<DoaPeak> peaks;  // detected sources, strongest first
};

/// Streaming multi-source DOA: push M x n samples at the STFT rate, receive one DoaFrame per hop.
/// After construction the hot path (Push) does not allocate; usable from a real-time thread.
/// Not thread-safe: one instance per stream.
class DoaLocalizer {
 public:
  /// Throws ConfigError for invalid options or geometry (e.g. fewer than 2 microphones).
  DoaLocalizer(const ArrayGeometry& array, const StftOptions& stft,
               const CandidateGridOptions& grid, const PeakOptions& peaks);
  virtual ~DoaLocalizer() = default;
  DoaLocalizer(const DoaLocalizer&) = delete;
  DoaLocalizer& operator=(const DoaLocalizer&) = delete;

  virtual DoaMethod Method() const = 0;
  const CandidateGrid& Grid() const { return grid_; }
  const StftOptions& Stft() const { return stft_.Options(); }
  int NumMics() const { return stft_.NumChannels(); }

  /// samples: NumMics() x n at Stft().sample_rate_hz. Calls on_frame(const DoaFrame&) for every
  /// completed frame; the reference is valid only during the call. Throws InputError for a wrong
  /// channel count or non-finite samples.
  template <typename OnFrame>
  void Push(const Eigen::Ref<const Eigen::MatrixXf>& samples, OnFrame&& on_frame) {
    CheckInput(samples);
    stft_.Push(samples, [&](const Eigen::MatrixXcf& spectrum, double t_s) {
      frame_.t_s = t_s;
      Update(spectrum, frame_.weights);
      PickPeaks(frame_.weights, grid_, peak_options_, frame_.peaks);
      on_frame(static_cast<const DoaFrame&>(frame_));
    });
  }

  /// Offline convenience: pushes `samples` and returns copies of all frames (allocates).
  std::vector<DoaFrame> Process(const Eigen::Ref<const Eigen::MatrixXf>& samples);

 protected:
  /// Consumes one STFT frame (M x F, bins Stft().first_bin..last_bin) and writes the weight map.
  virtual void Update(const Eigen::MatrixXcf& spectrum, Eigen::VectorXf& weights) = 0;

  /// Normalises a non-negative score map to weights: (P - min P) / sum, uniform when flat.
  static void ScoresToWeights(const Eigen::VectorXf& scores, Eigen::VectorXf& weights);

  /// Bin angular frequency 2 pi f_k of 0-based band index b.
  double Omega_radps(int band_index) const;

  /// Free-field phase difference w_b (t_i(a) - t_j(a)) of every microphone pair i < j at every
  /// band bin for every candidate a: I x (F*K), column b*K + pair (ALGORITHMS.md §3.1).
  Eigen::MatrixXd PairPhases_rad() const;

 private:
  void CheckInput(const Eigen::Ref<const Eigen::MatrixXf>& samples) const;

  CandidateGrid grid_;
  PeakOptions peak_options_;
  doaslam::Stft stft_;
  DoaFrame frame_;
};

}  // namespace doaslam
