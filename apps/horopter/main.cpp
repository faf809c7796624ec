// horopter: one program, one subcommand per perception module (README, "The
// horopter program"). `horopter --help` lists the subcommands that were
// built; `horopter <subcommand> --help` gives a subcommand's options.
#include <iostream>

#include "dispatch.hpp"
#include "programs.hpp"
#ifdef HOROPTER_HAVE_DEMO
#include "demo.hpp"
#endif

namespace {

using Run = int (*)(int, char**);
namespace p = horopter::programs;

// The functions of the modules that were built (CMakeLists.txt defines
// HOROPTER_HAVE_<MODULE> for each one and compiles its subcommands).
#ifdef HOROPTER_HAVE_SIM
constexpr Run kSim = &p::sim;
#else
constexpr Run kSim = nullptr;
#endif
#ifdef HOROPTER_HAVE_STEREO
constexpr Run kStereo = &p::stereo;
#else
constexpr Run kStereo = nullptr;
#endif
#ifdef HOROPTER_HAVE_SLAM
constexpr Run kSlam = &p::slam;
#else
constexpr Run kSlam = nullptr;
#endif
#ifdef HOROPTER_HAVE_RECOGNITION
constexpr Run kLandmarks = &p::landmarks, kRecognize = &p::recognize;
#else
constexpr Run kLandmarks = nullptr, kRecognize = nullptr;
#endif
#ifdef HOROPTER_HAVE_DEMO
constexpr Run kDemo = &p::demo;
#else
constexpr Run kDemo = nullptr;
#endif
#ifdef HOROPTER_HAVE_REALTIME
constexpr Run kRealtime = &p::realtime;
#else
constexpr Run kRealtime = nullptr;
#endif
#ifdef HOROPTER_HAVE_BINOCULAR
constexpr Run kVisualSpace = &p::visual_space, kRetina = &p::retina;
#else
constexpr Run kVisualSpace = nullptr, kRetina = nullptr;
#endif

constexpr horopter::cli::Subcommand kSubcommands[] = {
    {"demo", "sim, slam, recognition, foveation and binocular",
     "The whole system on the embedded scene: SLAM with landmarks, gaze, recognition; a report folder", kDemo},
    {"realtime", "sim, slam, recognition, foveation and binocular",
     "The whole system per frame over a sequence rendered into memory: per-stage timings and frames/s", kRealtime},
    {"sim", "sim", "Render a scene file into a stereo sequence folder with ground truth", kSim},
    {"stereo", "stereo", "Stereo calibration from chessboard pairs; match a pair: matches CSV, PLY cloud, disparity PNG",
     kStereo},
    {"slam", "slam", "Stereo EKF SLAM on a sequence folder: trajectory, map, plots, ATE/RPE with ground truth", kSlam},
    {"landmarks", "recognition",
     "Viola-Jones landmarks: create-samples, train, evaluate, detect; locate: 3D landmarks of stereo pairs", kLandmarks},
    {"recognize", "recognition", "Object recognition by Gabor jets: train, test on class folders", kRecognize},
    {"visual-space", "binocular", "Cyclopean view and 3D log-polar voxel grid of a stereo pair or disparity map",
     kVisualSpace},
    {"retina", "binocular", "2D retinotopic (cortical) maps of an image or of every image of a folder", kRetina},
};

}  // namespace

int main(int argc, char** argv) {
  return horopter::cli::dispatch(kSubcommands, HOROPTER_VERSION, argc, argv, std::cout, std::cerr);
}
