#include <catch2/catch.hpp>
#include <cmath>

#include "hex_mesh_builders.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/core/error.h"

using namespace symhex;
using symhex::test::append_mesh;
using symhex::test::make_block_mesh;
using symhex::test::make_ring_mesh;

TEST_CASE("check: structured block is exact and clean", "[check]") {
  const HexMesh m = make_block_mesh(4, 3, 5, {-1, 0, 2}, {3, 1.5, 4.5});
  const CheckResult r = check_hex_mesh(m);
  CHECK(r.hexahedra == 60);
  CHECK(r.nodes == 5 * 4 * 6);
  CHECK(r.volume == Approx(4 * 1.5 * 2.5));
  CHECK(r.boundary_area == Approx(2 * (4 * 1.5 + 4 * 2.5 + 1.5 * 2.5)));
  CHECK(r.boundary_faces == 2 * (4 * 3 + 4 * 5 + 3 * 5));
  CHECK(r.interior_faces == (3 * 3 * 5 + 4 * 2 * 5 + 4 * 3 * 4));
  CHECK(r.min_scaled_jacobian == Approx(1.0));
  CHECK(r.mean_scaled_jacobian == Approx(1.0));
  CHECK(r.share_scaled_jacobian_ge_0_5 == 1.0);
  CHECK(r.pieces == 1);
  CHECK(r.duplicate_nodes == 0);
  CHECK(r.overused_faces == 0);
  CHECK(r.open_boundary_edges == 0);
  CHECK(r.inverted == 0);
  CHECK(r.misoriented_faces == 0);
  CHECK(r.ok());
  CHECK(r.histogram.back() == 60);
}

TEST_CASE("check: revolved ring has the chordal volume and area", "[check]") {
  const double kPi = std::acos(-1.0);
  const int nt = 36;
  const double r0 = 1, r1 = 2, h = 0.5;
  const CheckResult r = check_hex_mesh(make_ring_mesh(3, nt, 2, r0, r1, h));
  const double annulus = nt * 0.5 * std::sin(2 * kPi / nt) * (r1 * r1 - r0 * r0);
  CHECK(r.volume == Approx(annulus * h).epsilon(1e-12));
  const double walls = nt * 2 * std::sin(kPi / nt) * (r0 + r1) * h;
  CHECK(r.boundary_area == Approx(2 * annulus + walls).epsilon(1e-12));
  CHECK(r.pieces == 1);
  CHECK(r.open_boundary_edges == 0);
  CHECK(r.duplicate_nodes == 0);
  CHECK(r.inverted == 0);
  CHECK(r.min_scaled_jacobian > 0.9);
  CHECK(r.ok());
}

TEST_CASE("check: a split node is a duplicate node and opens boundary edges", "[check]") {
  HexMesh m = make_block_mesh(3, 3, 3, {0, 0, 0}, {1, 1, 1});
  // Give hex 0 its own copy of its corner 6 (an interior node shared by 8 hexes).
  const std::uint32_t old = m.hexes[0][6];
  m.nodes.push_back(m.nodes[old]);
  m.hexes[0][6] = static_cast<std::uint32_t>(m.nodes.size() - 1);
  const CheckResult r = check_hex_mesh(m);
  CHECK(r.duplicate_nodes == 1);
  CHECK(r.open_boundary_edges > 0);
  CHECK(r.volume == Approx(1.0));
  CHECK_FALSE(r.ok());
}

TEST_CASE("check: a missing interior hex leaves a closed cavity with more boundary area", "[check]") {
  HexMesh m = make_block_mesh(3, 3, 3, {0, 0, 0}, {3, 3, 3});
  m.hexes.erase(m.hexes.begin() + 13);  // the centre hex
  const CheckResult r = check_hex_mesh(m);
  CHECK(r.open_boundary_edges == 0);
  CHECK(r.boundary_area == Approx(54.0 + 6.0));
  CHECK(r.volume == Approx(26.0));
  CHECK(r.pieces == 1);
  CHECK(r.unused_nodes == 0);
  // A missing corner hex: still closed, the area is unchanged (3 faces out, 3 in).
  HexMesh c = make_block_mesh(3, 3, 3, {0, 0, 0}, {3, 3, 3});
  c.hexes.erase(c.hexes.begin());
  const CheckResult rc = check_hex_mesh(c);
  CHECK(rc.open_boundary_edges == 0);
  CHECK(rc.boundary_area == Approx(54.0));
  CHECK(rc.unused_nodes == 1);
}

TEST_CASE("check: a face in three hexes is overused", "[check]") {
  HexMesh m = make_block_mesh(1, 1, 2, {0, 0, 0}, {1, 1, 2});
  // A third hex on the shared face z = 1, pointing down into the lower one (overlapping).
  Hex top = m.hexes[1];
  Hex extra = {top[0], top[1], top[2], top[3], 0, 0, 0, 0};
  m.nodes.push_back({0.2, 0.2, 0.5});
  m.nodes.push_back({0.8, 0.2, 0.5});
  m.nodes.push_back({0.8, 0.8, 0.5});
  m.nodes.push_back({0.2, 0.8, 0.5});
  const auto n = static_cast<std::uint32_t>(m.nodes.size());
  // Face 0-1-2-3 shared, other face at z = 0.5: listed so the hex is positive.
  extra = {n - 4, n - 3, n - 2, n - 1, top[0], top[1], top[2], top[3]};
  m.hexes.push_back(extra);
  const CheckResult r = check_hex_mesh(m);
  CHECK(r.overused_faces == 1);
  CHECK(r.overused_examples.size() == 1);
  CHECK(r.inverted == 0);
  CHECK_FALSE(r.ok());
}

TEST_CASE("check: an inverted hex is counted and flips its shared faces", "[check]") {
  HexMesh m = make_block_mesh(2, 2, 2, {0, 0, 0}, {1, 1, 1});
  Hex& h = m.hexes[3];
  h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};  // mirrored numbering
  const CheckResult r = check_hex_mesh(m);
  CHECK(r.inverted == 1);
  REQUIRE(r.inverted_examples.size() == 1);
  CHECK(r.inverted_examples[0] == 3);
  CHECK(r.min_scaled_jacobian == Approx(-1.0));
  CHECK(r.misoriented_faces == 3);
  CHECK(r.volume == Approx(1.0 - 2 * 0.125));
  CHECK_FALSE(r.ok());
}

TEST_CASE("check: two blocks touching non-conformally are two closed pieces", "[check]") {
  HexMesh a = make_block_mesh(2, 2, 2, {0, 0, 0}, {1, 1, 1});
  HexMesh b = make_block_mesh(3, 3, 3, {0, 0, 1}, {1, 1, 2});
  append_mesh(a, b);
  const CheckResult r = check_hex_mesh(a);
  CHECK(r.pieces == 2);
  CHECK(r.open_boundary_edges == 0);
  CHECK(r.overused_faces == 0);
  CHECK(r.duplicate_nodes == 4);  // the four corners of the shared face; the rest do not match
  CHECK(r.volume == Approx(2.0));
}

TEST_CASE("check: bad node indices are an InternalError", "[check]") {
  HexMesh m = make_block_mesh(1, 1, 1, {0, 0, 0}, {1, 1, 1});
  m.hexes[0][3] = 99;
  CHECK_THROWS_AS(check_hex_mesh(m), InternalError);
  CHECK_THROWS_WITH(check_hex_mesh(m), Catch::Contains("hexahedron 0 references node 99"));
}

TEST_CASE("check: empty mesh", "[check]") {
  const CheckResult r = check_hex_mesh(HexMesh{});
  CHECK(r.hexahedra == 0);
  CHECK(r.pieces == 0);
  CHECK(r.volume == 0);
  CHECK(r.ok());
}

TEST_CASE("check: near-coincident nodes within the tolerance are duplicates, beyond it not", "[check]") {
  HexMesh m = make_block_mesh(4, 4, 4, {0, 0, 0}, {1, 1, 1});
  const double tol = CheckOptions{}.duplicate_rel * std::sqrt(3.0);
  for (std::size_t v : {std::size_t(7), std::size_t(31), std::size_t(62)}) {
    m.nodes.push_back(m.nodes[v] + Vec3{0.4, -0.3, 0.2} * tol);  // within
    m.nodes.push_back(m.nodes[v] + Vec3{1.5, 0, 0} * tol);       // beyond
  }
  const CheckResult r = check_hex_mesh(m);
  CHECK(r.duplicate_nodes == 3);
  CHECK(r.unused_nodes == 6);
  CHECK(r.duplicate_tolerance_abs == Approx(tol));
}
