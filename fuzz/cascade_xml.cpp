/// Fuzz target: the cascade reader of the recognition module
/// (recognition::read_cascade_xml: OpenCV traincascade XML/YAML through
/// cv::FileStorage). What it accepts passes CascadeModel::validate().

#include "fuzz_target.hpp"
#include "horopter/recognition/cascade_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile file("cascade.xml");
  const auto& path = file.write(data, size);
  fuzz::refuse_only_with_horopter_errors([&] { recognition::read_cascade_xml(path).validate(); });
  return 0;
}
