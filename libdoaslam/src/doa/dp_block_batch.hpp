// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The DP-RTF information-form solve of ALGORITHMS.md §2.4 for a group of kLanes frequency bins:
// R <- lambda R + Sigma(phi), R + loading = L L^H with the direct-path unknowns last, and the DP
// block D = (L22 L22^H)^{-1} of R^{-1} (Eq. 3). Each bin is one SIMD lane of a lane-interleaved
// (structure-of-arrays) layout that also holds the bins' information matrices between frames, so
// the complex Cholesky runs at full vector width without shuffles or transposes.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace doaslam {

class DpBlockBatch {
 public:
  // One native vector register per Lanes value: wider groups spill to the stack (16 lanes on AVX2
  // took 2.5 times as long as 8, docs/PERFORMANCE.md). A lane's arithmetic does not depend on the
  // width, so every width gives the same DP blocks.
#if defined(__AVX512F__)
  static constexpr int kLanes = 16;
#elif defined(__AVX__)
  static constexpr int kLanes = 8;
#else
  static constexpr int kLanes = 4;
#endif
  /// One value per lane (GCC/Clang vector extension).
  using Lanes = float __attribute__((vector_size(kLanes * sizeof(float))));
  using LaneMask = int __attribute__((vector_size(kLanes * sizeof(int))));

  /// Unknowns are ordered lag-major with lag 0 last: index (Q - 1 - q) * M + m is a_m(q). Every
  /// lane starts from R = initial_r * I.
  DpBlockBatch(int num_mics, int ctf_length, float initial_r);

  /// Restarts a lane from R = initial_r * I.
  void ResetLane(int lane);
  /// Sets the lane's noise-subtracted lagged cross-PSDs phi - noise (M x Q; Eq. 1, ALGORITHMS.md
  /// §2.2).
  void SetPhi(int lane, const Eigen::MatrixXcf& phi, const Eigen::MatrixXcf& noise);

  /// Updates R of the lanes whose bit is set in active_lanes (the others keep theirs) and factors
  /// every lane with diagonal loading loading_factor * tr(R) / n.
  void Solve(unsigned active_lanes, float lambda, float loading_factor);

  /// False if the lane's R was not numerically positive definite at the last Solve().
  bool Ok(int lane) const { return ok_[static_cast<std::size_t>(lane)] != 0; }
  /// The lane's M x M DP block of the last Solve().
  void DpBlock(int lane, Eigen::MatrixXcf& dp_block) const;
  /// The lane's information matrix R (n x n Hermitian).
  Eigen::MatrixXcf InformationMatrix(int lane) const;

 private:
  int PackedSize() const { return col_start_.back(); }
  // position of entry (row, col), row >= col, in a packed lower triangle (column-major)
  std::size_t PackedIndex(int row, int col) const {
    return static_cast<std::size_t>(col_start_[static_cast<std::size_t>(col)] + row - col);
  }
  void UpdateInformation(unsigned active_lanes, float lambda);
  void Factorize(float loading_factor);
  void InvertTrailingBlock();

  int num_mics_;
  int ctf_length_;
  int n_;
  float initial_r_;
  std::vector<int> col_start_;  // n + 1 column offsets into a packed lower triangle
  // lane-interleaved arrays: element e of lane l at [e][l]
  std::vector<Lanes> r_re_, r_im_;      // packed R
  std::vector<Lanes> a_re_, a_im_;      // packed R + loading, factored in place
  std::vector<Lanes> phi_re_, phi_im_;  // phi(m, q) at m * Q + q
  std::vector<Lanes> s_re_, s_im_;      // S(i, j) = sum_c conj(phi_c(i)) phi_c(j) at i * Q + j
  std::vector<Lanes> d_re_, d_im_;      // M x M DP block at r * M + c
  std::vector<Lanes> x_re_, x_im_;      // M x M inverse of the trailing factor
  std::vector<char> ok_;
};

}  // namespace doaslam
