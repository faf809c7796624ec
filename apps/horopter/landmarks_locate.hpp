#pragma once
/// @file
/// `horopter landmarks locate`: Viola–Jones landmarks in 3D on a folder of
/// stereo pairs (landmarks_locate.cpp), a subcommand of `horopter landmarks`.

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "horopter/recognition/detector.hpp"
#include "horopter/recognition/landmark3d.hpp"

namespace horopter::cli {

/// The files and options of one run.
struct LocateCommand {
  std::filesystem::path calib_file, left_dir, right_dir, out, head_left, head_right;
  std::string cascade = "haarcascade_frontalface_default", label = "face";
  recognition::DetectorOptions dopt;
  recognition::LandmarkOptions lopt;
};

/// Adds the subcommand "locate" with its options (bound to `c`) to `parent`.
CLI::App* add_locate_subcommand(CLI::App& parent, LocateCommand& c);
/// Runs it: writes c.out (throws horopter errors for bad input, nothing written).
int run_locate(const LocateCommand& c);

}  // namespace horopter::cli
