/// Fuzz target: the mesh readers of the sim (sim::load_off and
/// sim::load_ply on the same bytes). What they accept has every face's
/// indices within the vertex list.

#include "fuzz_target.hpp"
#include "horopter/sim/mesh_io.hpp"

namespace {
void check(const horopter::sim::TriangleMesh& m) {
  const auto n = static_cast<long>(m.vertices.size());
  for (const auto& f : m.faces)
    for (int i : f) horopter::fuzz::require(i >= 0 && i < n, "mesh: a face index out of range accepted");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile off("mesh.off"), ply("mesh.ply");
  const auto& off_path = off.write(data, size);
  const auto& ply_path = ply.write(data, size);
  fuzz::refuse_only_with_horopter_errors([&] { check(sim::load_off(off_path.string())); });
  fuzz::refuse_only_with_horopter_errors([&] { check(sim::load_ply(ply_path.string())); });
  return 0;
}
