#pragma once
/// @file
/// `horopter realtime`: the whole perception system per frame over a
/// sequence rendered into memory first (pipeline.hpp), with per-stage
/// timings and the frame rate (docs/benchmarks.md, "Real time").

namespace horopter::programs {

/// argv[0] names the program in messages. Exit status 0; 1 for bad input or a
/// failure (one line on stderr, nothing written for bad input).
int realtime(int argc, char** argv);

}  // namespace horopter::programs
