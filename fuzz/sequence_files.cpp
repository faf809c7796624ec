/// Fuzz target: the text files of a sequence folder, every reader on the
/// same bytes: the record CSVs of the camera module (objects, lights,
/// commands, events: read_*_csv), the joints CSV (slam::read_joints) and the
/// TUM trajectories (groundtruth.txt, head_T_<camera>.txt: slam::read_tum).
/// The first line of each is a fixed header, so the corpus holds one file
/// of each kind and the fuzzer mixes them.

#include "fuzz_target.hpp"
#include "horopter/camera/sequence_files.hpp"
#include "horopter/slam/io.hpp"
#include "horopter/slam/sequence.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile file("sequence.txt");
  const auto& path = file.write(data, size);
  fuzz::refuse_only_with_horopter_errors([&] { (void)camera::read_objects_csv(path); });
  fuzz::refuse_only_with_horopter_errors([&] { (void)camera::read_lights_csv(path); });
  fuzz::refuse_only_with_horopter_errors([&] { (void)camera::read_commands_csv(path); });
  fuzz::refuse_only_with_horopter_errors([&] { (void)camera::read_events_csv(path); });
  fuzz::refuse_only_with_horopter_errors([&] { (void)slam::read_joints(path); });
  fuzz::refuse_only_with_horopter_errors([&] {
    for (const auto& p : slam::read_tum(path)) {
      bool finite = std::isfinite(p.time);
      for (int i = 0; i < 8; ++i) finite = finite && std::isfinite(p.world_T_head[i]);
      fuzz::require(finite, "read_tum: a non-finite pose accepted");
    }
  });
  return 0;
}
