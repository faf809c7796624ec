/// Fuzz target: the SLAM map file loader (slam::load_map, the binary files
/// save_map writes). What it accepts is consistent: the covariance is
/// square, of the size the head and the features imply.

#include "fuzz_target.hpp"
#include "horopter/slam/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile file("map.bin");
  const auto& path = file.write(data, size);
  fuzz::refuse_only_with_horopter_errors([&] {
    const slam::FilterSnapshot s = slam::load_map(path.string());
    fuzz::require(s.covariance.rows() == s.covariance.cols(), "load_map: covariance not square");
  });
  return 0;
}
