// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/cgmm.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <utility>

#include "doaslam/error.hpp"

namespace doaslam {

namespace {

// folds |c| > 0.5 to modulus 1 - |c| so that the louder channel is the reference (ALGORITHMS.md
// §3.2); the free-field templates have modulus 0.5 and are unchanged by the fold
std::complex<float> Folded(std::complex<float> c) {
  const float mag = std::sqrt(std::norm(c));
  return mag > 0.5f ? c * ((1.0f - mag) / mag) : c;
}

}  // namespace

std::string ToString(CgmmUpdate update) {
  switch (update) {
    case CgmmUpdate::kExponentiatedGradient:
      return "eg";
    case CgmmUpdate::kRecursiveEm:
      return "recursive-em";
    case CgmmUpdate::kBinRecursiveEm:
      return "bin-em";
  }
  return "?";
}

CgmmUpdate ParseCgmmUpdate(const std::string& name) {
  for (const auto u : {CgmmUpdate::kExponentiatedGradient, CgmmUpdate::kRecursiveEm,
                       CgmmUpdate::kBinRecursiveEm}) {
    if (name == ToString(u)) return u;
  }
  throw InputError("unknown CGMM update '" + name + "' (known: eg, recursive-em, bin-em)");
}

void CgmmOptions::Validate() const {
  const char* owner = "CgmmOptions";
  // the likelihoods are floats: below 1e-6 exp(-d^2 / sigma^2) vanishes for every feature
  DOASLAM_CHECK_RANGE(owner, variance, 1e-6, 1e6);
  DOASLAM_CHECK_OPTION(owner, step_size, std::isfinite(step_size) && step_size > 0);
  DOASLAM_CHECK_OPTION(owner, entropy_weight, std::isfinite(entropy_weight) && entropy_weight >= 0);
  DOASLAM_CHECK_OPTION(owner, max_gain, max_gain > 1 && max_gain <= 1e6);
  DOASLAM_CHECK_OPTION(owner, smoothing, smoothing >= 0 && smoothing < 0.5);
  DOASLAM_CHECK_OPTION(owner, em_step, em_step > 0 && em_step <= 1);
  DOASLAM_CHECK_RANGE(owner, decay, 0, 1);
  DOASLAM_CHECK_OPTION(owner, share, share >= 0 && share < 1);
}

Cgmm::Cgmm(Eigen::MatrixXf template_re, Eigen::MatrixXf template_im, const CgmmOptions& options,
           int slots_per_bin)
    : options_((options.Validate(), options)),
      slots_per_bin_(slots_per_bin),
      template_re_(std::move(template_re)),
      template_im_(std::move(template_im)) {
  DOASLAM_ASSERT(template_re_.rows() == template_im_.rows() &&
                     template_re_.cols() == template_im_.cols() && template_re_.rows() >= 1,
                 "templates are I x slots");
  DOASLAM_ASSERT(slots_per_bin_ >= 1 && template_re_.cols() % slots_per_bin_ == 0,
                 "the slots form whole bins");
  const auto num = template_re_.rows();
  weights_ = Eigen::VectorXd::Constant(num, 1.0 / static_cast<double>(num));
  lik_.resize(num, kChunk);
  inv_mixture_.resize(kChunk);
  w_f_.resize(num);
  acc_.resize(num);
  acc_f_.resize(num);
  work_.resize(num);
  bin_loglik_.resize(num);
}

void Cgmm::AccumulateResponsibilities(const DprtfFeatures& features) {
  const float inv_var = static_cast<float>(1.0 / options_.variance);
  w_f_ = weights_.array().cast<float>();
  acc_f_.setZero();
  // features in chunks of kChunk, so that exp() runs over one contiguous I x chunk block
  for (int first = 0; first < features.Size(); first += kChunk) {
    const int count = std::min(kChunk, features.Size() - first);
    for (int k = 0; k < count; ++k) {
      const std::complex<float> c = Folded(features.value[static_cast<std::size_t>(first + k)]);
      const int slot = features.slot[static_cast<std::size_t>(first + k)];
      // log p(c|i) = -log(pi sigma^2) - |c - mu_i|^2 / sigma^2 (§3.2); the constant cancels
      lik_.col(k) = -inv_var * ((template_re_.col(slot).array() - c.real()).square() +
                                (template_im_.col(slot).array() - c.imag()).square());
    }
    auto lik = lik_.leftCols(count);
    lik = lik.exp();
    // 1 / mixture_n = 1 / sum_i w_i p(c_n|i); a vanished mixture (below the smallest normal
    // float, whose inverse would overflow) contributes nothing
    auto inv_mixture = inv_mixture_.head(count);
    inv_mixture.matrix().noalias() = lik.matrix().transpose() * w_f_.matrix();
    inv_mixture = (inv_mixture >= std::numeric_limits<float>::min())
                      .select(inv_mixture.inverse(), 0.0f);
    acc_f_.matrix().noalias() += lik.matrix() * inv_mixture.matrix();
  }
  // EG needs sum_n p(c_n|i) / mixture_n, EM the posteriors w_i p(c_n|i) / mixture_n
  acc_ = acc_f_.cast<double>();
  if (options_.update == CgmmUpdate::kRecursiveEm) acc_ *= weights_.array();
}

int Cgmm::AccumulateBinPosteriors(const DprtfFeatures& features) {
  // A time-frequency bin is taken to hold one source (W-disjoint orthogonality: Yilmaz & Rickard,
  // IEEE TSP 52(7), 2004), so the features of its microphone pairs are assigned together and their
  // log-likelihoods add: post_{b,i} = w_i prod_{k in b} p(c_k|i) / sum_j w_j prod_{k in b}
  // p(c_k|j). Features come grouped by bin (DprtfEstimator writes them bin by bin).
  const float inv_var = static_cast<float>(1.0 / options_.variance);
  const Eigen::ArrayXf log_w = weights_.array().max(1e-30).log().cast<float>();
  auto& loglik = bin_loglik_;
  acc_.setZero();
  int bins = 0;
  for (int n = 0; n < features.Size(); ++bins) {
    const int bin = features.slot[static_cast<std::size_t>(n)] / slots_per_bin_;
    loglik = log_w;
    for (; n < features.Size() && features.slot[static_cast<std::size_t>(n)] / slots_per_bin_ == bin; ++n) {
      const std::complex<float> c = Folded(features.value[static_cast<std::size_t>(n)]);
      const int slot = features.slot[static_cast<std::size_t>(n)];
      loglik -= inv_var * ((template_re_.col(slot).array() - c.real()).square() +
                           (template_im_.col(slot).array() - c.imag()).square());
    }
    loglik = (loglik - loglik.maxCoeff()).exp();
    acc_ += (loglik / loglik.sum()).cast<double>();
  }
  return bins;
}

void Cgmm::Update(const DprtfFeatures& features) {
  DOASLAM_ASSERT(features.Size() >= 1, "an update needs at least one feature");
  if (options_.update == CgmmUpdate::kBinRecursiveEm) {
    // recursive EM over bins: w <- (1 - rho) w + rho mean_b post_b
    const int bins = AccumulateBinPosteriors(features);
    weights_ = (1.0 - options_.em_step) * weights_.array() + (options_.em_step / bins) * acc_;
  } else {
    UpdateFromFeatures(features);
  }
  weights_ /= weights_.sum();
  if (options_.share > 0) {
    // fixed share (Herbster & Warmuth 1998): mix a fraction alpha of the uniform distribution in
    const double floor = options_.share / static_cast<double>(weights_.size());
    weights_ = (1.0 - options_.share) * weights_.array() + floor;
  }
}

void Cgmm::UpdateFromFeatures(const DprtfFeatures& features) {
  AccumulateResponsibilities(features);
  const double inv_n = 1.0 / features.Size();
  if (options_.update == CgmmUpdate::kRecursiveEm) {
    // Cappe-Moulines recursive EM on the weights: w <- (1 - rho) w + rho mean posterior
    weights_ = (1.0 - options_.em_step) * weights_.array() + options_.em_step * inv_n * acc_;
  } else {
    // exponentiated gradient on -loglik + gamma H(w) (ALGORITHMS.md §3.3)
    work_ = -inv_n * acc_ - options_.entropy_weight * (1.0 + weights_.array().max(1e-300).log());
    weights_.array() *= (-options_.step_size * work_).exp().min(options_.max_gain);
  }
  weights_ /= weights_.sum();
  if (options_.update == CgmmUpdate::kExponentiatedGradient && options_.smoothing > 0) {
    // circular neighbour smoothing, s = 0.02
    const auto num = weights_.size();
    const double s = options_.smoothing;
    for (Eigen::Index i = 0; i < num; ++i) {
      work_[i] = (weights_[i] + s * (weights_[(i + num - 1) % num] + weights_[(i + 1) % num])) /
                 (1.0 + 2.0 * s);
    }
    weights_ = work_.matrix();
  }
}

void Cgmm::Decay() {
  const double uniform = 1.0 / static_cast<double>(weights_.size());
  weights_ = options_.decay * weights_.array() + (1.0 - options_.decay) * uniform;
}

}  // namespace doaslam
