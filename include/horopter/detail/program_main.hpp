#pragma once
/// @file
/// The guarded main of the example programs: every exception ends the
/// program with one line on stderr and exit status 1 (docs/inputs.md).
///
/// A horopter::Error prints "<program>: error: <what>" (a leading
/// "<program>: " of <what> dropped); any other
/// std::exception (cv::Exception, std::filesystem::filesystem_error,
/// std::bad_alloc, nlohmann::json's errors) prints
/// "<program>: error: <kind>: <what>"; anything else "<program>: error:
/// unknown exception". Line breaks inside a message (cv::Exception ends in
/// one) are folded to spaces so that the message is one line. The command
/// line's own parse errors (help, version, a bad flag) go to the App's
/// exit(), which the caller names as the ParseError type so that this
/// header does not need CLI11.

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <typeinfo>
#include <utility>

#include "horopter/error.hpp"

namespace horopter::detail {

/// `text` on one line: every CR/LF run becomes one space, trailing space dropped.
inline std::string one_line(const std::string& text) {
  std::string s;
  s.reserve(text.size());
  bool gap = false;
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      gap = true;
      continue;
    }
    if (gap && !s.empty()) s += ' ';
    gap = false;
    s += c;
  }
  return s;
}

/// `text` without a leading "<program>: " (a message that names the program
/// itself would otherwise print it twice: "horopter sim: error: horopter sim: ...").
inline std::string without_prefix(const std::string& text, const char* program) {
  const std::string prefix = std::string(program) + ": ";
  return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
}

/// Runs `body()` (returns the exit status) and turns every exception into
/// one line on stderr and status 1; `ParseError` exceptions go to `app.exit(e)`.
template <class ParseError, class App, class Body>
int guarded_main(const char* program, App& app, Body&& body) noexcept {
  try {
    try {
      return body();
    } catch (const ParseError& e) {
      return app.exit(e);
    } catch (const horopter::Error& e) {
      std::cerr << program << ": error: " << without_prefix(one_line(e.what()), program) << '\n';
    } catch (const std::bad_alloc&) {
      std::cerr << program << ": error: out of memory (std::bad_alloc): an input asks for more than this machine has\n";
    } catch (const std::exception& e) {
      const std::string what = one_line(e.what());
      const std::string kind = what.rfind("OpenCV", 0) == 0 ? "OpenCV" : "exception";
      std::cerr << program << ": error: " << kind << ": " << what << '\n';
    } catch (...) {
      std::cerr << program << ": error: unknown exception\n";
    }
  } catch (...) {  // writing the message failed: still a non-zero exit
  }
  return 1;
}

/// The same for a program without a CLI11 command line (it parses its own
/// arguments and returns the exit status of a bad one itself).
template <class Body>
int guarded_main(const char* program, Body&& body) noexcept {
  struct NoParseError {};
  struct NoApp {
    int exit(const NoParseError&) const { return 2; }
  } app;
  return guarded_main<NoParseError>(program, app, std::forward<Body>(body));
}

}  // namespace horopter::detail
