// Writes the bundled examples into the folder given as the only argument.
#include <cstdio>
#include <filesystem>

#include "models/models.h"

using namespace symhex;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: symhex-make-examples OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  // (d) the fully axisymmetric stack: solid shaft touching the axis, sleeve, disc.
  const int seg = 180;  // 2 degrees per facet
  Component shaft{"shaft", "", 0, models::revolve_profile({{0, 0}, {10, 0}, {10, 100}, {0, 100}}, seg)};
  Component sleeve{"sleeve", "", 0, models::revolve_profile({{10, 20}, {16, 20}, {16, 80}, {10, 80}}, seg)};
  Component disc{"disc", "", 0, models::revolve_profile({{16, 40}, {60, 40}, {60, 60}, {16, 60}}, seg)};
  models::write_obj((dir / "stack.obj").string(), {shaft, sleeve, disc});
  return 0;
}
