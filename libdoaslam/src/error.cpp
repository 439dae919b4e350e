// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/error.hpp"

#include <cstdio>
#include <cstdlib>

namespace doaslam::detail {

void AssertFail(const char* expr, const char* msg, const char* func, const char* file, int line) {
  std::fprintf(stderr, "doaslam internal error: %s (assertion '%s' failed in %s at %s:%d)\n", msg,
               expr, func, file, line);
  std::abort();
}

}  // namespace doaslam::detail
