/// Fuzz target: the PFM reader of the sim (sim::read_pfm, the float depth
/// maps the sequence writer stores with --depth pfm).

#include "fuzz_target.hpp"
#include "horopter/sim/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile file("depth.pfm");
  const auto& path = file.write(data, size);
  fuzz::refuse_only_with_horopter_errors([&] {
    const cv::Mat m = sim::read_pfm(path.string());
    fuzz::require(!m.empty() && m.type() == CV_32F, "read_pfm: an empty or non-float image accepted");
  });
  return 0;
}
