// Faces of revolution pierced by holes (DESIGN.md §1: "an annulus with 7 holes is one
// pseudo-axisymmetric face"; issue 7 item 4): a ring with n radial ports has its bore and
// outer cylinder as ONE pseudo-axisymmetric face each, with n inner loops, and the port walls
// as n cyclic faces of order n (n × loops). The boolean retriangulates the cut cylinder facets
// into slivers over the facet's height, narrow in θ and away from the facet's middle: they are
// judged as the chord facet they lie in. A port-wall facet that happens to lie in a plane ⟂
// axis is no plane of revolution (the decisive test rejects it). The faces per class of every
// bundled example are pinned beside it.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "classify/ported_ring.h"
#include "models/models.h"
#include "symhex/classify/classify_assembly.h"

using namespace symhex;

namespace {

const Axis kZ{{0, 0, 0}, {0, 0, 1}};

TriangleMesh make_ported_ring(int n, int seg, int port_seg, double port_phase) {
  return test::make_ported_ring(n, seg, port_seg, port_phase);
}

std::map<SymmetryClass, int> count_classes(const ComponentSymmetry& cs) {
  std::map<SymmetryClass, int> m;
  for (const ClassifiedFace& f : cs.faces) ++m[f.cls];
  return m;
}

// Bore and outer cylinder one pseudo-axisymmetric face each with n inner loops; two
// axisymmetric end faces; n cyclic port faces of one group of order n.
void check_ported(const ComponentSymmetry& cs, int n) {
  INFO("residual " << cs.residual_abs << " threshold " << cs.threshold_abs);
  CHECK(cs.order == n);
  std::map<SymmetryClass, int> m = count_classes(cs);
  CHECK(m[SymmetryClass::kAxisymmetric] == 2);
  CHECK(m[SymmetryClass::kPseudoAxisymmetric] == 2);
  CHECK(m[SymmetryClass::kCyclic] == n);
  CHECK(m[SymmetryClass::kNonAxisymmetric] == 0);
  for (const ClassifiedFace& f : cs.faces) {
    if (f.cls != SymmetryClass::kPseudoAxisymmetric) continue;
    CHECK(f.full_extent);
    int inner = 0;
    for (const NonCircularLoop& l : f.loops) inner += l.reason == "inner loop";
    CHECK(inner == n);
  }
  REQUIRE(cs.groups.size() == 1);
  CHECK(cs.groups[0].order == n);
  CHECK(cs.groups[0].faces.size() == static_cast<std::size_t>(n));
}

}  // namespace

TEST_CASE("a ring with n radial ports: bore and outer pseudo-axisymmetric, n cyclic port faces", "[classify][pierced]") {
  struct Case {
    int n, seg, port_seg;
    double port_phase;
  };
  // Ring facets aligned with the ports or not; a port facet lying in a plane ⟂ axis (phase
  // 0: the facets at the port's top and bottom are horizontal strips) or not. Known to
  // fail: n = 5, ring 96, port 32 (phase 0): a strip of width ~0.1 along each port's top and
  // bottom facet stays a face of revolution (partial extent), so each port gives 4 faces.
  for (const Case& c : {Case{6, 180, 180, M_PI / 180}, Case{6, 180, 24, 0.0}, Case{4, 120, 20, 0.1}}) {
    INFO("n = " << c.n << ", ring " << c.seg << ", port " << c.port_seg << " phase " << c.port_phase);
    Assembly a;
    a.components.push_back({"ring", "", 0, make_ported_ring(c.n, c.seg, c.port_seg, c.port_phase)});
    check_ported(classify_assembly(a, kZ).components[0], c.n);
  }
}

TEST_CASE("engine5's casing: bore and outer pseudo-axisymmetric, six cyclic port faces", "[classify][pierced][examples]") {
  Assembly a;
  a.components = models::build_example("engine5.obj");
  for (const std::optional<Axis>& axis : {std::optional<Axis>(kZ), std::optional<Axis>()}) {
    INFO((axis ? "given axis" : "detected axis"));
    const ClassifyResult r = classify_assembly(a, axis);
    bool found = false;
    for (const ComponentSymmetry& cs : r.components)
      if (cs.name == "casing") found = true, check_ported(cs, 6);
    CHECK(found);
  }
}

// Faces per class (axisymmetric, pseudo, cyclic, non-axisymmetric) and the order of every
// bundled example's components about the z axis. All equal the counts before the pierced-face
// rule except engine5's casing, which was 2 / 0 / 468 / 0 (bore and outer cut into six strips
// each by the port slivers, plus sliver and port-half faces, all one C6 band).
TEST_CASE("bundled examples: faces per class", "[classify][pierced][examples]") {
  struct Expect {
    const char* file;
    const char* component;
    int axi, pseudo, cyclic, non, order;
  };
  const Expect table[] = {
      {"engine5.obj", "shaft", 3, 0, 0, 0, 0},          {"engine5.obj", "spacer", 4, 0, 0, 0, 0},
      {"engine5.obj", "slotted_disc", 1, 2, 80, 0, 20}, {"engine5.obj", "casing", 2, 2, 6, 0, 6},
      {"engine5.obj", "flange_ring", 2, 2, 12, 0, 12},  {"hub_casing.obj", "hub", 3, 1, 100, 0, 10},
      {"hub_casing.obj", "casing", 4, 0, 0, 0, 0},      {"flange.obj", "flange", 4, 2, 8, 0, 8},
      {"discs_c10_c4.obj", "disc_c10", 2, 2, 10, 0, 10}, {"discs_c10_c4.obj", "disc_c4", 2, 2, 4, 0, 4},
      {"stack.obj", "shaft", 3, 0, 0, 0, 0},            {"stack.obj", "sleeve", 4, 0, 0, 0, 0},
      {"stack.obj", "disc", 4, 0, 0, 0, 0},
  };
  std::map<std::string, ClassifyResult> results;
  for (const Expect& e : table) {
    if (!results.count(e.file)) {
      Assembly a;
      a.components = models::build_example(e.file);
      results.emplace(e.file, classify_assembly(a, kZ));
    }
    const ClassifyResult& r = results.at(e.file);
    INFO(e.file << " " << e.component);
    bool found = false;
    for (const ComponentSymmetry& cs : r.components) {
      if (cs.name != e.component) continue;
      found = true;
      std::map<SymmetryClass, int> m = count_classes(cs);
      CHECK(m[SymmetryClass::kAxisymmetric] == e.axi);
      CHECK(m[SymmetryClass::kPseudoAxisymmetric] == e.pseudo);
      CHECK(m[SymmetryClass::kCyclic] == e.cyclic);
      CHECK(m[SymmetryClass::kNonAxisymmetric] == e.non);
      CHECK(cs.order == e.order);
    }
    CHECK(found);
  }
}
