// check_hex_mesh_against on curved interfaces: two concentric rings meshed with matching or
// mismatched circumferential divisions, against input annuli tessellated more finely.
#include <catch2/catch.hpp>
#include <cmath>

#include "hex_mesh_builders.h"
#include "models/models.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/core/error.h"

using namespace symhex;

namespace {
const double kPi = std::acos(-1.0);

Assembly two_annuli(int segments) {
  Assembly a;
  a.components.push_back({"inner", "", 0, models::make_annulus(1.0, 1.5, 0.0, 0.6, segments)});
  a.components.push_back({"outer", "", 0, models::make_annulus(1.5, 2.0, 0.0, 0.6, segments)});
  return a;
}

HexMesh two_rings(int nt_inner, int nt_outer) {
  HexMesh m = symhex::test::make_ring_mesh(2, nt_inner, 3, 1.0, 1.5, 0.6);
  m.component_ids.assign(m.hexes.size(), 0);
  HexMesh o = symhex::test::make_ring_mesh(2, nt_outer, 3, 1.5, 2.0, 0.6);
  o.component_ids.assign(o.hexes.size(), 1);
  symhex::test::append_mesh(m, o);
  merge_coincident_nodes(m, 1e-9);
  m.component_names = {"inner", "outer"};
  return m;
}
}  // namespace

TEST_CASE("against: mismatched divisions on a curved interface are caught", "[check]") {
  const Assembly input = two_annuli(96);
  const CheckAgainstResult r = check_hex_mesh_against(two_rings(24, 36), input);
  CHECK(r.check.pieces == 2);
  // Nodes merge where the divisions meet (every 30°): the two shells share those 12 × 3 vertical
  // edges, each in four boundary faces.
  CHECK(r.check.open_boundary_edges == 12 * 3);
  CHECK(r.against.component_mapping == "name");
  CHECK(r.against.interface_quads == 24 * 3 + 36 * 3);
  // Boundary nodes lie on the true circles; the 96-gon is inside them by up to R(1 − cos(π/96)).
  CHECK(r.against.max_boundary_distance <= 2.0 * (1 - std::cos(kPi / 96)) + 1e-12);
  CHECK(r.against.max_boundary_distance > 0);
  CHECK(r.against.max_boundary_distance_rel == Approx(r.against.max_boundary_distance / input.bbox().diagonal()));
  REQUIRE(r.against.components.size() == 2);
  CHECK(r.against.components[0].mapped);
  CHECK(r.against.components[0].mesh_volume == Approx(12 * std::sin(2 * kPi / 24) * (1.5 * 1.5 - 1.0) * 0.6));
}

TEST_CASE("against: matching divisions give no interface quad, also without component ids", "[check]") {
  const Assembly input = two_annuli(96);
  HexMesh m = two_rings(24, 24);
  CheckAgainstResult r = check_hex_mesh_against(m, input);
  CHECK(r.check.pieces == 1);
  CHECK(r.check.ok());
  CHECK(r.against.interface_quads == 0);
  // The faceted mesh loses volume against the finer input: chord deficit (2π/M)²/6 at M = 24.
  CHECK(r.against.volume_deviation_rel < 0);
  CHECK(-r.against.volume_deviation_rel < std::pow(2 * kPi / 24, 2) / 6);
  m.component_ids.clear();
  m.component_names.clear();
  r = check_hex_mesh_against(m, input);
  CHECK(r.against.component_mapping == "none");
  CHECK(r.against.interface_quads == 0);
  // And the mismatched one without ids: still caught (on the surfaces of two components).
  HexMesh nc = two_rings(24, 36);
  nc.component_ids.clear();
  nc.component_names.clear();
  CHECK(check_hex_mesh_against(nc, input).against.interface_quads == 24 * 3 + 36 * 3);
}

TEST_CASE("against: components mapped by index when names differ, error on an empty assembly", "[check]") {
  HexMesh m = two_rings(24, 24);
  m.component_names = {"a", "b"};
  const CheckAgainstResult r = check_hex_mesh_against(m, two_annuli(96));
  CHECK(r.against.component_mapping == "index");
  CHECK(r.against.interface_quads == 0);
  CHECK_THROWS_AS(check_hex_mesh_against(m, Assembly{}), InputError);
}

TEST_CASE("against: a thin conformal layer beside a flush contact is not an interface", "[check]") {
  // Two boxes stacked; the hex layers next to the shared face are 5e-4 thick, so the side-wall
  // quads there have centres 2.5e-4 from the other box (below 1e-3 of the diagonal).
  HexMesh m = symhex::test::make_block_mesh(2, 2, 3, {0, 0, 0}, {1, 1, 1});
  for (auto& p : m.nodes)
    if (std::abs(p.z - 2.0 / 3) < 1e-12) p.z = 1 - 5e-4;
  m.component_ids.assign(m.hexes.size(), 0);
  HexMesh u = symhex::test::make_block_mesh(2, 2, 3, {0, 0, 1}, {1, 1, 2});
  for (auto& p : u.nodes)
    if (std::abs(p.z - 4.0 / 3) < 1e-12) p.z = 1 + 5e-4;
  u.component_ids.assign(u.hexes.size(), 1);
  symhex::test::append_mesh(m, u);
  merge_coincident_nodes(m, 1e-9);
  m.component_names = {"lower", "upper"};
  Assembly input;
  input.components.push_back({"lower", "", 0, models::make_box({0, 0, 0}, {1, 1, 1})});
  input.components.push_back({"upper", "", 0, models::make_box({0, 0, 1}, {1, 1, 2})});
  const CheckAgainstResult r = check_hex_mesh_against(m, input);
  CHECK(r.check.ok());
  CHECK(r.check.pieces == 1);
  CHECK(r.against.interface_quads == 0);
  // The same mesh cut apart at the shared face (nodes duplicated, no merge): caught.
  HexMesh cut = symhex::test::make_block_mesh(2, 2, 3, {0, 0, 0}, {1, 1, 1});
  for (auto& p : cut.nodes)
    if (std::abs(p.z - 2.0 / 3) < 1e-12) p.z = 1 - 5e-4;
  cut.component_ids.assign(cut.hexes.size(), 0);
  HexMesh cu = symhex::test::make_block_mesh(3, 3, 3, {0, 0, 1}, {1, 1, 2});
  cu.component_ids.assign(cu.hexes.size(), 1);
  symhex::test::append_mesh(cut, cu);
  merge_coincident_nodes(cut, 1e-9);
  cut.component_names = {"lower", "upper"};
  CHECK(check_hex_mesh_against(cut, input).against.interface_quads == 4 + 9);
}
