/// Fuzz target: the stereo calibration file reader
/// (camera::read_stereo_calibration; OpenCV FileStorage YAML, XML or JSON,
/// by content), once with nothing required and once with what
/// stereo::read_calibration requires. What it accepts passes validate().

#include "fuzz_target.hpp"
#include "horopter/camera/stereo_calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile file("calibration.yml");
  const auto& path = file.write(data, size);
  fuzz::refuse_only_with_horopter_errors([&] {
    std::vector<std::string> notes;
    const camera::StereoCalibration c = camera::read_stereo_calibration(path, {}, &notes);
    camera::validate(c);
  });
  fuzz::refuse_only_with_horopter_errors([&] {
    const camera::StereoCalibration c =
        camera::read_stereo_calibration(path, {"M1", "D1", "M2", "D2", "R", "T", "E", "F"});
    camera::validate(c);
  });
  return 0;
}
