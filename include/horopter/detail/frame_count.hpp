#pragma once
/// @file
/// The programs' frame-count option: a count of frames to process is >= 1,
/// or -1 for all of them (0 used to run no frame and write empty outputs).
///
/// Internal: included by the programs, not installed.

#include <string>

#include "horopter/error.hpp"

namespace horopter::detail {

/// Throws InvalidArgument("<what> must be >= 1 (or -1: <all>)", {}, frames)
/// unless frames >= 1 or frames == -1. `what` names the program and the
/// option ("horopter sim: frames"), `all` what -1 means ("all", "the scene's").
inline void check_frame_count(long frames, const std::string& what, const std::string& all = "all") {
  if (frames == 0 || frames < -1)
    throw InvalidArgument(what + " must be >= 1 (or -1: " + all + ")", {}, std::to_string(frames));
}

}  // namespace horopter::detail
