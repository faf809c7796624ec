/// Fuzz target: the Gabor-jet model reader of the recognition module
/// (recognition::JetRecognizer::load: a versioned cv::FileStorage YAML file
/// with the feature layout and an SVM or the nearest-neighbour training
/// views). What it accepts is trained and has at least two classes.

#include <stdexcept>

#include "fuzz_target.hpp"
#include "horopter/recognition/jet_classifier.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  static fuzz::InputFile file("model.yml");
  const auto& path = file.write(data, size);
  fuzz::refuse_only_with_horopter_errors([&] {
    const recognition::JetRecognizer r = recognition::JetRecognizer::load(path);
    if (!r.trained() || r.class_names().size() < 2) throw std::logic_error("jet_model: a model with fewer than two classes was accepted");
  });
  return 0;
}
