// horopter-demo: `horopter demo` as its own executable (docs/demo.md).
#include "demo.hpp"

#include <string>

int main(int argc, char** argv) {
  std::string name = "horopter demo";
  argv[0] = name.data();
  return horopter::programs::demo(argc, argv);
}
