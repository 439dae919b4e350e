// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/vo/virtual_stereo.hpp"

#include "doaslam/error.hpp"

namespace doaslam::vo {

void VirtualStereo::Validate() const {
  constexpr const char* kOwner = "VirtualStereo";
  DOASLAM_CHECK_OPTION(kOwner, bf_px_m, bf_px_m > 0);
  DOASLAM_CHECK_OPTION(kOwner, disparity_sigma_px, disparity_sigma_px > 0);
}

}  // namespace doaslam::vo
