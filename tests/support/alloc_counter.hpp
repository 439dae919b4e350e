// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Counts heap allocations so tests can assert that a hot path does not allocate: malloc, calloc,
// realloc and the aligned allocators are wrapped in alloc_counter.cpp, linked once into the test
// binary (under AddressSanitizer, which owns malloc, only operator new is counted).
#pragma once

#include <cstddef>

namespace doaslam::test {

/// Number of heap allocations since the program started.
std::size_t AllocationCount();

}  // namespace doaslam::test
