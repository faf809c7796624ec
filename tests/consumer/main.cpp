// The consumer project's program: uses the installed algebra core.
#include <cmath>
#include <cstdio>

#include "horopter/cga.hpp"

int main() {
  using namespace horopter::cga;
  const auto z = meet(sphere(Vec3d{0, 0, 0}, 1.0), sphere(Vec3d{1, 0, 0}, 1.0));  // nullopt if concentric
  if (!z) return 1;
  const double r = z->radius();
  std::printf("consumer: circle radius %.12f (expected %.12f)\n", r, std::sqrt(0.75));
  return std::fabs(r - std::sqrt(0.75)) < 1e-12 ? 0 : 1;
}
