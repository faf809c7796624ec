/// Fuzz target: the options files (JSON through detail::options_from_text):
/// the SLAM options (slam::slam_options_from_json, which also validates
/// them), the stereo matcher's ZnccParams, and a struct with one field of
/// every kind options_from_text supports (bool, the integer widths the
/// programs' configs use, double with "inf", string, enum, nested struct),
/// as the programs' --config files are read.

#include "fuzz_target.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/slam/options.hpp"
#include "horopter/stereo/zncc.hpp"

#include <array>
#include <type_traits>
#include <utility>

namespace {

enum class Kind { A, B };
constexpr std::array<std::pair<Kind, const char*>, 2> enum_names(Kind) { return {{{Kind::A, "a"}, {Kind::B, "b"}}}; }

struct Inner {
  unsigned u = 1;
  float f = 0.5F;
};
struct Every {
  bool b = false;
  int i = 0;
  long l = 0;
  long long ll = -1;
  std::size_t z = 0;
  double d = 1.0;
  std::string s;
  Kind k = Kind::A;
  Inner inner;
};

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, Inner>
void visit_fields(P& p, V&& v) {
  v("u", p.u);
  v("f", p.f);
}
template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, Every>
void visit_fields(P& p, V&& v) {
  v("b", p.b);
  v("i", p.i);
  v("l", p.l);
  v("ll", p.ll);
  v("z", p.z);
  v("d", p.d);
  v("s", p.s);
  v("k", p.k);
  v("inner", p.inner);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace horopter;
  const std::string text = fuzz::text_of(data, size);
  fuzz::refuse_only_with_horopter_errors([&] {
    const slam::SlamOptions o = slam::slam_options_from_json(text, "fuzz.json");
    // What is accepted writes back and reads back to the same text.
    const std::string again = slam::to_json(o);
    fuzz::require(slam::to_json(slam::slam_options_from_json(again)) == again,
                  "slam options: write(read(write(o))) != write(o)");
  });
  fuzz::refuse_only_with_horopter_errors([&] {
    const auto p = detail::options_from_text<stereo::ZnccParams>(text, "fuzz zncc", "fuzz.json");
    (void)p;
  });
  fuzz::refuse_only_with_horopter_errors([&] {
    const Every e = detail::options_from_text<Every>(text, "fuzz options", "fuzz.json");
    const std::string again = detail::options_to_text(e);
    fuzz::require(detail::options_to_text(detail::options_from_text<Every>(again, "fuzz options", "again")) == again,
                  "options: write(read(write(o))) != write(o)");
  });
  return 0;
}
