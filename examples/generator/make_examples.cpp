// Writes the bundled examples (models::bundled_examples()) into the folder given as the only
// argument. Deterministic: the same build writes byte-identical files.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "models/models.h"

using namespace symhex;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: symhex-make-examples OUT_DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    for (const models::ExampleInfo& e : models::bundled_examples()) {
      const std::vector<Component> parts = models::build_example(e.file);
      for (const Component& c : parts) models::verify_solid(c.mesh, e.file + ": component '" + c.name + "'");
      models::write_obj((dir / e.file).string(), parts);
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "symhex-make-examples: %s\n", ex.what());
    return 1;
  }
  return 0;
}
