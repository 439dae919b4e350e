// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace doaslam {

/// Base of every error doaslam throws at a boundary (file, argument, public API input).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Caller data that breaks a rule: a sample rate, a channel count, a malformed file line.
class InputError : public Error {
 public:
  using Error::Error;
};

/// An options struct or configuration file whose values violate a constraint. `Field()` names the
/// member at fault when one does (DOASLAM_CHECK_OPTION sets it), so that a reader of a file can
/// point at that key's line.
class ConfigError : public Error {
 public:
  explicit ConfigError(const std::string& message, std::string field = {})
      : Error(message), field_(std::move(field)) {}
  const std::string& Field() const { return field_; }

 private:
  std::string field_;
};

/// A file that cannot be opened, read, written or renamed.
class IoError : public Error {
 public:
  using Error::Error;
};

namespace detail {
[[noreturn]] void AssertFail(const char* expr, const char* msg, const char* func, const char* file,
                             int line);

template <typename T>
std::string ValueToString(const T& value) {
  std::ostringstream os;
  os << value;
  return os.str();
}
}  // namespace detail

}  // namespace doaslam

/// Internal invariant: prints expression, function and file:line, then aborts. Never compiled out.
#define DOASLAM_ASSERT(expr, msg)                                                   \
  do {                                                                              \
    if (!(expr)) {                                                                  \
      ::doaslam::detail::AssertFail(#expr, msg, __func__, __FILE__, __LINE__);      \
    }                                                                               \
  } while (false)

/// Range check for Validate(): throws ConfigError("<Struct>::<field> = <value>; violated: <lo> <=
/// <field> <= <hi>") with the bounds' values (NaN is outside every range).
#define DOASLAM_CHECK_RANGE(owner, field, lo, hi)                                   \
  do {                                                                              \
    if (!((field) >= (lo) && (field) <= (hi))) {                                    \
      throw ::doaslam::ConfigError(std::string(owner) + "::" #field " = " +         \
                                       ::doaslam::detail::ValueToString(field) +    \
                                       "; violated: " +                             \
                                       ::doaslam::detail::ValueToString(lo) +       \
                                       " <= " #field " <= " +                       \
                                       ::doaslam::detail::ValueToString(hi),        \
                                   #field);                                         \
    }                                                                               \
  } while (false)

/// Option check for Validate(): throws ConfigError("<Struct>::<field> = <value>; violated: <expr>").
#define DOASLAM_CHECK_OPTION(owner, field, expr)                                    \
  do {                                                                              \
    if (!(expr)) {                                                                  \
      throw ::doaslam::ConfigError(std::string(owner) + "::" #field " = " +         \
                                       ::doaslam::detail::ValueToString(field) +    \
                                       "; violated: " #expr,                        \
                                   #field);                                         \
    }                                                                               \
  } while (false)
