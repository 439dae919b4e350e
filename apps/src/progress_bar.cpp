// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace doaslam::apps {

ProgressBar::ProgressBar(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  if (enabled_) std::fprintf(stderr, "\n");
}

void ProgressBar::Update(std::size_t done) {
  if (!enabled_ || total_ == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  const double eta_s = done > 0 ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%-28s [%s] %3d%%  %zu/%zu  elapsed %4.0fs  eta %4.0fs", label_.c_str(), bar.c_str(),
               static_cast<int>(100.0 * fraction), done, total_, elapsed_s, eta_s);
  std::fflush(stderr);
}

}  // namespace doaslam::apps
