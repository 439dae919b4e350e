// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Complex Gaussian mixture over candidate azimuths with fixed components, weights updated online
// (X. Li et al., IEEE JSTSP 2019; multiple-speaker CGMM with sparsity, TASLP 2017).
#pragma once

#include <string>

#include <Eigen/Core>

#include "doaslam/doa/dprtf_estimator.hpp"

namespace doaslam {

/// Online weight update rule (ALGORITHMS.md §3.3–3.4). kBinRecursiveEm is recursive EM with one
/// source per frequency bin: a bin's features (one per microphone pair) are assigned together.
enum class CgmmUpdate { kExponentiatedGradient, kRecursiveEm, kBinRecursiveEm };
std::string ToString(CgmmUpdate update);              // "eg", "recursive-em", "bin-em"
CgmmUpdate ParseCgmmUpdate(const std::string& name);  // throws InputError for an unknown name

/// Constants of ALGORITHMS.md §3.2–3.5 (the authors' reference code).
struct CgmmOptions {
  double variance = 0.1;  // sigma^2 of every complex Gaussian component
  CgmmUpdate update = CgmmUpdate::kExponentiatedGradient;  // weight update rule
  double step_size = 0.15;  // eta of the EG update (reference code 0.07; see docs/ALGORITHMS.md)
  double entropy_weight = 0.1;  // gamma, weight of the entropy (sparsity) term
  double max_gain = 100.0;      // cap of the EG multiplicative factor
  double smoothing = 0.02;      // s, circular neighbour smoothing after each EG update
  double em_step = 0.1;         // rho of the recursive-EM updates
  double decay = 0.935;         // w <- decay w + (1 - decay) / I in frames without data
  // alpha of the fixed-share mixing w <- (1 - alpha) w + alpha / I after every update (Herbster &
  // Warmuth, Machine Learning 32(2), 1998): keeps every weight >= alpha / I so that a source that
  // starts after another can take the weight within a few frames; 0 = the reference update
  double share = 0.01;

  /// Throws ConfigError naming the field that breaks a constraint.
  void Validate() const;
};

/// Mixture weights over I candidates. Component means are the templates mu_{slot,i}
/// (slot = bin * K + pair), given as real and imaginary parts, I x (F*K); K = slots_per_bin
/// groups the slots into bins for kBinRecursiveEm.
class Cgmm {
 public:
  Cgmm(Eigen::MatrixXf template_re, Eigen::MatrixXf template_im, const CgmmOptions& options,
       int slots_per_bin = 1);

  /// One online update with the frame's valid features (N >= 1), ALGORITHMS.md §3.3–3.4.
  void Update(const DprtfFeatures& features);
  /// A frame without usable data: w <- decay w + (1 - decay) / I.
  void Decay();

  const Eigen::VectorXd& Weights() const { return weights_; }

 private:
  // the EG or recursive-EM step over independent features, before the fixed share
  void UpdateFromFeatures(const DprtfFeatures& features);
  // accumulates sum_n p(c_n|i) / sum_j w_j p(c_n|j) (EG) or sum_n post_{n,i} (EM) into acc_
  void AccumulateResponsibilities(const DprtfFeatures& features);
  // accumulates the posteriors of whole bins into acc_ (kBinRecursiveEm); returns the bin count
  int AccumulateBinPosteriors(const DprtfFeatures& features);

  CgmmOptions options_;
  int slots_per_bin_;
  Eigen::MatrixXf template_re_, template_im_;
  Eigen::VectorXd weights_;
  static constexpr int kChunk = 64;
  Eigen::ArrayXXf lik_;         // I x kChunk, p(c_n|i) up to the common factor 1/(pi sigma^2)
  Eigen::ArrayXf inv_mixture_;  // kChunk, 1 / sum_i w_i p(c_n|i)
  Eigen::ArrayXf w_f_;          // I, weights in float for the inner loop
  Eigen::ArrayXf acc_f_;        // I, per-frame sum in float
  Eigen::ArrayXd acc_;          // I
  Eigen::ArrayXd work_;         // I
  Eigen::ArrayXf bin_loglik_;   // I, log w_i + sum of one bin's log p(c|i) (kBinRecursiveEm)
};

}  // namespace doaslam
