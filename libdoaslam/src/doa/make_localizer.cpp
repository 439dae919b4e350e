// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/doa/make_localizer.hpp"

#include "doaslam/doa/dprtf_localizer.hpp"
#include "doaslam/error.hpp"

namespace doaslam {

void DoaOptions::Validate() const {
  stft.Validate();
  grid.Validate();
  peaks.Validate();
  baseline_peaks.Validate();
  dprtf.Validate();
  cgmm.Validate();
  srp_phat.Validate();
  music.Validate();
  gcc_phat.Validate();
}

std::unique_ptr<DoaLocalizer> MakeDoaLocalizer(const ArrayGeometry& array,
                                               const DoaOptions& options) {
  options.Validate();
  switch (options.method) {
    case DoaMethod::kDprtf:
      return std::make_unique<DprtfLocalizer>(array, options.stft, options.grid, options.peaks,
                                              options.dprtf, options.cgmm);
    case DoaMethod::kSrpPhat:
      return std::make_unique<SrpPhatLocalizer>(array, options.stft, options.grid,
                                                options.baseline_peaks, options.srp_phat);
    case DoaMethod::kGccPhat:
      return std::make_unique<GccPhatLocalizer>(array, options.stft, options.grid,
                                                options.baseline_peaks, options.gcc_phat);
    case DoaMethod::kMusic:
    case DoaMethod::kNormMusic: {
      MusicOptions music = options.music;
      music.normalize = options.method == DoaMethod::kNormMusic;
      return std::make_unique<MusicLocalizer>(array, options.stft, options.grid,
                                              options.baseline_peaks, music);
    }
  }
  throw ConfigError("DoaOptions::method has an unknown value");
}

}  // namespace doaslam
