// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Counts global operator new calls so tests can assert that a hot path does not allocate. The
// replacement operators are defined in alloc_counter.cpp, linked once into the test binary.
#pragma once

#include <cstddef>

namespace doaslam::test {

/// Number of global operator new calls since the program started.
std::size_t AllocationCount();

}  // namespace doaslam::test
