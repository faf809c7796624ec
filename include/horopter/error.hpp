#pragma once
/// @file
/// The one exception type of Horopter (DESIGN.md, "Errors").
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
/// what() is a full sentence; file() names the file involved (may be empty);
/// value() is the offending value or key as text (may be empty).
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what, std::string file = {}, std::string value = {})
      : std::runtime_error(compose(what, file, value)), file_(std::move(file)), value_(std::move(value)) {}

  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }

 private:
  static std::string compose(const std::string& what, const std::string& file, const std::string& value) {
    std::string s = what;
    if (!file.empty()) s += " [file: " + file + "]";
    if (!value.empty()) s += " [value: " + value + "]";
    return s;
  }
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
