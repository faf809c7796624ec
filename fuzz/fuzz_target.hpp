#pragma once
/// @file
/// What every fuzz target of fuzz/ shares (docs/fuzzing.md): the input as a
/// file for the parsers that take a path, and the error policy. A parser may
/// refuse its input only with horopter::Error (or a subclass); any other
/// exception leaves LLVMFuzzerTestOneInput, which libFuzzer and the replay
/// program (replay_main.cpp) report as a finding, as they do a crash, a leak
/// or a sanitizer report.

#include "horopter/error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unistd.h>

namespace horopter::fuzz {

/// The bytes as text.
inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A file in the temporary folder, named per process and `name` (whose
/// extension the parser may look at), rewritten for every input and removed
/// when the program ends.
class InputFile {
 public:
  explicit InputFile(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("horopter-fuzz-" + std::to_string(static_cast<long>(::getpid())) + "-" + name)) {}
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  /// Writes the bytes (replacing the previous input); returns the path.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) throw std::runtime_error("fuzz: cannot write the input file " + path_.string());  // not a finding
    return path_;
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Runs the parser call `f`; horopter::Error is a refusal of bad input and
/// fine; everything else propagates (a finding).
template <class F>
void refuse_only_with_horopter_errors(F&& f) {
  try {
    f();
  } catch (const horopter::Error&) {
  }
}

/// A property of an accepted input that must hold; aborts (a finding) if not.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: invariant violated: %s\n", what);
    std::abort();
  }
}

}  // namespace horopter::fuzz
