// The bundled examples: casing axisymmetric, the hub's features a G10, the discs 10 and 4,
// the stack all axisymmetric — about the given axis and the detected one.
#include <catch2/catch.hpp>

#include "models/models.h"
#include "symhex/classify/classify_assembly.h"

using namespace symhex;

TEST_CASE("bundled examples: expected orders", "[classify][examples]") {
  struct Case {
    const char* file;
    std::vector<int> orders;
  };
  for (const Case& c : {Case{"hub_casing.obj", {10, 0}}, Case{"discs_c10_c4.obj", {10, 4}}, Case{"stack.obj", {0, 0, 0}}}) {
    INFO(c.file);
    Assembly a;
    a.components = models::build_example(c.file);  // what the build writes to <build>/examples
    REQUIRE(a.components.size() == c.orders.size());
    for (const std::optional<Axis>& axis : {std::optional<Axis>(Axis{{0, 0, 0}, {0, 0, 1}}), std::optional<Axis>()}) {
      const ClassifyResult r = classify_assembly(a, axis);
      CHECK(std::abs(r.axis.direction.z) == Approx(1.0).margin(1e-9));
      for (std::size_t i = 0; i < c.orders.size(); ++i) {
        INFO("component " << r.components[i].name << (axis ? " (given axis)" : " (detected axis)"));
        CHECK(r.components[i].order == c.orders[i]);
      }
    }
  }
}
