/// Fuzz target: the image-size budget of every image file the project
/// reads (detail::image_header_size and check_image_budget: PNG, JPEG and
/// PNM headers read without decoding, 2^26 pixels at most). When the header
/// states a small image the file is decoded too (detail::read_image_file),
/// and a decoded image must have the size its header states: otherwise the
/// budget check could be passed by a file that decodes larger.

#include "fuzz_target.hpp"
#include "horopter/detail/grey.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile file("image.img");
  const auto& path = file.write(data, size);
  const auto header = detail::image_header_size(path);
  fuzz::refuse_only_with_horopter_errors([&] { detail::check_image_budget(path, "fuzz"); });
  // Decoding is left to Debian's (uninstrumented) decoders and is slow for a
  // large image: only headers of at most 2^16 pixels.
  if (header && (*header)[0] * (*header)[1] <= (std::uint64_t{1} << 16)) {
    fuzz::refuse_only_with_horopter_errors([&] {
      const cv::Mat m = detail::read_image_file(path, cv::IMREAD_UNCHANGED, "fuzz");
      fuzz::require(static_cast<std::uint64_t>(m.cols) == (*header)[0] && static_cast<std::uint64_t>(m.rows) == (*header)[1],
                    "image_header_size: the decoded size differs from the header's");
    });
  }
  return 0;
}
