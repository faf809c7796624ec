#pragma once
/// @file
/// The one exception type of Horopter (docs/architecture.md, "Errors").
///
/// Public functions that read files, parse calibrations, take images or user
/// parameters throw an exception derived from horopter::Error when their input
/// is bad, and change nothing. Results that may legitimately be absent come
/// back as std::optional instead. The hot algebra does not check (assert only).

#include <stdexcept>
#include <string>
#include <utility>

namespace horopter {

/// Base of every exception Horopter throws.
/// message() says what is wrong, prefixed by the function or Class::method
/// that found it ("ZnccMatcher: half_window must be in [1, 32]"); file()
/// names the file involved (may be empty); value() is the offending value
/// or key as text (may be empty). what() is
/// "<message> (<value>) [file: <file>]", the parts that are empty left out.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, std::string file = {}, std::string value = {})
      : std::runtime_error(compose(message, file, value)),
        message_(message),
        file_(std::move(file)),
        value_(std::move(value)) {}

  [[nodiscard]] const std::string& message() const noexcept { return message_; }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }

 private:
  static std::string compose(const std::string& message, const std::string& file, const std::string& value) {
    std::string s = message;
    if (!value.empty()) s += " (" + value + ")";
    if (!file.empty()) s += " [file: " + file + "]";
    return s;
  }
  std::string message_;
  std::string file_;
  std::string value_;
};

/// Input that does not satisfy a documented precondition (NaN, wrong size, degenerate geometry).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// A file that is missing, unreadable or malformed.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace horopter
