// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// Bad-input checks: the error type alone does not show that the right rule fired, so every such
// test also asserts the message.
#pragma once

#include <initializer_list>
#include <source_location>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "doaslam/error.hpp"

namespace doaslam::testing {

/// Runs `fn`, expects an exception of type E whose message contains every one of `parts`.
/// Failures are traced to the calling line, since one test often makes several such calls.
template <typename E, typename Fn>
void ExpectErrorContaining(Fn&& fn, const std::vector<std::string>& parts,
                           const std::source_location& where = std::source_location::current()) {
  const ::testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()),
                                     "ExpectErrorContaining called here");
  try {
    std::forward<Fn>(fn)();
    ADD_FAILURE() << "no exception; expected one mentioning '"
                  << (parts.empty() ? std::string() : parts.front()) << "'";
  } catch (const E& e) {
    const std::string what = e.what();
    for (const auto& part : parts) {
      EXPECT_NE(what.find(part), std::string::npos) << "message: " << what << "\nmissing: " << part;
    }
  }
}

/// As above, for the usual inline list of parts.
template <typename E, typename Fn>
void ExpectErrorContaining(Fn&& fn, std::initializer_list<std::string> parts,
                           const std::source_location& where = std::source_location::current()) {
  ExpectErrorContaining<E>(std::forward<Fn>(fn), std::vector<std::string>(parts), where);
}

/// An options struct's Validate() (or its consumer) refusing a value: a ConfigError whose message
/// names it, e.g. "StftOptions::frame_samples = 1073741824".
template <typename Fn>
void ExpectRefused(Fn&& validate, const std::string& what,
                   const std::source_location& where = std::source_location::current()) {
  ExpectErrorContaining<ConfigError>(std::forward<Fn>(validate), {what}, where);
}

}  // namespace doaslam::testing
