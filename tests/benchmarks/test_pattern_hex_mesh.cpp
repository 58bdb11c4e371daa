// pattern_hex_mesh with the periodic pairs of an open sector (the benchmark's sector + pattern):
// the same conformal full turn as revolving the whole profile, no duplicate or unused node.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "symhex/core/error.h"
#include "symhex/sweep/revolve_quad_mesh.h"

using namespace symhex;

namespace {

QuadMesh block_profile(int nr, int nz) {
  QuadMesh q;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i <= nr; ++i) q.nodes.push_back({10.0 + 4.0 * i, 10.0 * k});
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nr; ++i) {
      const std::uint32_t a = k * (nr + 1) + i;
      q.quads.push_back({a, a + 1, a + 1 + (nr + 1), a + (nr + 1)});
    }
  return q;
}

std::set<std::vector<long long>> hex_keys(const HexMesh& m) {
  std::set<std::vector<long long>> keys;
  for (const Hex& h : m.hexes) {
    std::vector<long long> k;
    for (auto v : h)
      for (double c : {m.nodes[v].x, m.nodes[v].y, m.nodes[v].z}) k.push_back(std::llround(c * 1e6));
    keys.insert(k);
  }
  return keys;
}

}  // namespace

TEST_CASE("pattern_hex_mesh with sector_periodic_nodes equals the full revolve", "[benchmarks][pattern]") {
  const QuadMesh profile = block_profile(3, 4);
  const int M = 48;
  const Axis axis;
  for (int copies : {2, 3, 4, 6, 24}) {
    INFO("copies " << copies);
    const int per = M / copies;
    HexMesh full, pat;
    revolve_quad_mesh_phase(profile, M, 0.0, 0, M, axis, full);
    revolve_quad_mesh_phase(profile, M, 0.0, 0, per, axis, pat);
    const std::size_t sector_nodes = pat.nodes.size();
    const auto pairs = sector_periodic_nodes(0, sector_nodes, per);
    CHECK(pairs.size() == sector_nodes / (per + 1));
    CHECK(pattern_hex_mesh(pat, copies, axis, pairs) == full.hexes.size() - full.hexes.size() / copies);
    CHECK(pat.nodes.size() == full.nodes.size());
    CHECK(pat.hexes.size() == full.hexes.size());
    CHECK(pat.cell_ids.size() == pat.hexes.size());
    CHECK(pat.kind_ids.size() == pat.hexes.size());
    std::vector<char> used(pat.nodes.size(), 0);
    for (const Hex& h : pat.hexes)
      for (auto v : h) {
        REQUIRE(v < pat.nodes.size());
        used[v] = 1;
      }
    CHECK(std::count(used.begin(), used.end(), 0) == 0);
    HexMesh merged = pat;
    CHECK(merge_coincident_nodes(merged, 1e-6) == 0);
    CHECK(hex_keys(pat) == hex_keys(full));
  }
}

TEST_CASE("pattern_hex_mesh without pairs keeps the copies apart, bad pairs throw", "[benchmarks][pattern]") {
  const QuadMesh profile = block_profile(2, 2);
  const Axis axis;
  HexMesh m;
  revolve_quad_mesh_phase(profile, 24, 0.0, 0, 6, axis, m);
  const std::size_t n = m.nodes.size();
  HexMesh apart = m;
  pattern_hex_mesh(apart, 4, axis);
  CHECK(apart.nodes.size() == 4 * n);
  CHECK_THROWS_AS(pattern_hex_mesh(m, 4, axis, {{0, 0}}), GeometryError);
  CHECK_THROWS_AS(sector_periodic_nodes(0, n + 1, 6), GeometryError);
}
