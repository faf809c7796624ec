/// Fuzz target: the sim's scene file reader (sim::parse_scene, what
/// load_scene_file calls on the file's text). Relative paths resolve in a
/// folder that does not exist, so meshes and textures named by the input
/// are not found (a horopter error), and the data cache is one too.

#include "fuzz_target.hpp"
#include "horopter/sim/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  horopter::sim::SceneFileOptions o;
  o.data_cache = "/nonexistent/horopter-fuzz-cache";
  horopter::fuzz::refuse_only_with_horopter_errors([&] {
    const auto spec = horopter::sim::parse_scene(horopter::fuzz::text_of(data, size), "fuzz scene",
                                                 "/nonexistent/horopter-fuzz-scene", o);
    (void)spec;
  });
  return 0;
}
