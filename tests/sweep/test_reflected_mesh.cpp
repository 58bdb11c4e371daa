// Reflection in the mesher's pattern step (issue 9 item 1 "patterns by rotation and
// reflection"): reflect_hex_mesh completes a half sector by index arithmetic (mirror-plane
// nodes shared), pattern_hex_mesh then rotates it; and the EMRs with and without reflected
// columns both mesh conformally.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <vector>

#include "models/models.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/error.h"
#include "symhex/sweep/mesh_emr.h"
#include "symhex/sweep/revolve_quad_mesh.h"

using namespace symhex;

namespace {

QuadMesh block_profile(int nr, int nz) {
  QuadMesh q;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i <= nr; ++i) q.nodes.push_back({10.0 + 4.0 * i + 0.5 * k, 10.0 * k});
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nr; ++i) {
      const std::uint32_t a = k * (nr + 1) + i;
      q.quads.push_back({a, a + 1, a + 1 + (nr + 1), a + (nr + 1)});
    }
  return q;
}

// Each hex as the sorted set of its corners' rounded coordinates (a mirrored hex lists its
// corners in another, equally positive, order).
std::set<std::vector<std::array<long long, 3>>> hex_keys(const HexMesh& m) {
  std::set<std::vector<std::array<long long, 3>>> keys;
  for (const Hex& h : m.hexes) {
    std::vector<std::array<long long, 3>> k;
    for (auto v : h) k.push_back({std::llround(m.nodes[v].x * 1e6), std::llround(m.nodes[v].y * 1e6), std::llround(m.nodes[v].z * 1e6)});
    std::sort(k.begin(), k.end());
    keys.insert(k);
  }
  return keys;
}

std::array<Vec3, 8> corners(const HexMesh& m, const Hex& h) {
  std::array<Vec3, 8> p;
  for (int i = 0; i < 8; ++i) p[i] = m.nodes[h[i]];
  return p;
}

// A plate r 15-90 (z 0-12), hub r 15-35 to z 40, 8 bolt holes r 6 on the 65 circle.
TriangleMesh make_flange() {
  using namespace models;
  Polygon2 plate, hub;
  plate.outer = make_regular_polygon({0, 0}, 90, 180);
  plate.holes.push_back(make_regular_polygon({0, 0}, 15, 180));
  for (int j = 0; j < 8; ++j) {
    const double t = division_angle(j, 8);
    plate.holes.push_back(make_regular_polygon({65 * std::cos(t), 65 * std::sin(t)}, 6, 72));
  }
  hub.outer = make_regular_polygon({0, 0}, 35, 180);
  hub.holes.push_back(make_regular_polygon({0, 0}, 15, 180));
  return extrude_layers({{plate, 0, 12}, {hub, 12, 40}});
}

}  // namespace

TEST_CASE("reflect_hex_mesh + pattern_hex_mesh on a half sector equals the full revolve", "[sweep][reflect]") {
  const QuadMesh profile = block_profile(3, 4);
  const int M = 48;
  const Axis axis{{1, -2, 3}, {0, 0, 1}};
  const double phase = 0.3;
  for (int n : {1, 2, 3, 4, 6, 8, 12}) {
    INFO("n = " << n);
    const int half = M / (2 * n);
    HexMesh full, m;
    revolve_quad_mesh_phase(profile, M, phase, 0, M, axis, full);
    revolve_quad_mesh_phase(profile, M, phase, 0, half, axis, m);
    const std::size_t half_nodes = m.nodes.size(), half_hexes = m.hexes.size();
    const auto plane = sector_end_nodes(0, half_nodes, half);
    const auto image = reflect_hex_mesh(m, axis, phase + M_PI / n, plane);
    CHECK(m.nodes.size() == 2 * half_nodes - plane.size());
    CHECK(m.hexes.size() == 2 * half_hexes);
    CHECK(m.cell_ids.size() == m.hexes.size());
    // Every hex stays positive (the mirrored corner order).
    for (const Hex& h : m.hexes) REQUIRE(scaled_jacobian(corners(m, h)) > 0.5);
    // Periodic pairs of the completed sector: θ0 side node -> its mirror image on θ0 + 2π/n.
    std::vector<std::array<std::uint32_t, 2>> pairs;
    for (const auto& p : sector_periodic_nodes(0, half_nodes, half)) pairs.push_back({p[0], image[p[0]]});
    if (n == 1) {
      // The whole turn closes on itself: the image of the θ0 side is θ0 + 2π, the θ0 side.
      for (const auto& p : pairs) CHECK(distance(m.nodes[p[0]], m.nodes[p[1]]) < 1e-9);
      continue;
    }
    pattern_hex_mesh(m, n, axis, pairs);
    CHECK(m.nodes.size() == full.nodes.size());
    CHECK(m.hexes.size() == full.hexes.size());
    HexMesh merged = m;
    CHECK(merge_coincident_nodes(merged, 1e-6) == 0);
    CHECK(hex_keys(m) == hex_keys(full));
    const CheckResult c = check_hex_mesh(m);
    CHECK(c.duplicate_nodes == 0);
    CHECK(c.overused_faces == 0);
    CHECK(c.open_boundary_edges == 0);
    CHECK(c.misoriented_faces == 0);
    CHECK(c.inverted == 0);
    CHECK(c.pieces == 1);
    CHECK(c.volume == Approx(check_hex_mesh(full).volume).epsilon(1e-12));
  }
}

TEST_CASE("reflect_hex_mesh refuses bad mirror-plane nodes", "[sweep][reflect]") {
  HexMesh m;
  revolve_quad_mesh_phase(block_profile(2, 2), 24, 0.0, 0, 3, Axis{}, m);
  const std::uint32_t n = static_cast<std::uint32_t>(m.nodes.size());
  HexMesh a = m, b = m;
  CHECK_THROWS_AS(reflect_hex_mesh(a, Axis{}, 0.5, {n}), GeometryError);
  CHECK_THROWS_AS(reflect_hex_mesh(b, Axis{}, 0.5, {0, 0}), GeometryError);
  CHECK_THROWS_AS(sector_end_nodes(0, n + 1, 3), GeometryError);
}

TEST_CASE("reflected and unreflected EMRs of a bolted flange mesh conformally, deterministically", "[sweep][reflect]") {
  DecomposeOptions off;
  off.allow_reflection = false;
  DecomposeOptions size;
  size.size_abs = 8;
  size.reflection_may_raise_divisions = true;  // M_g 72 -> 80
  off.size_abs = 8;
  const Assembly a = test::make_single_assembly(make_flange(), "flange");
  const auto on = test::run_decompose(a, size, true, false);
  const auto un = test::run_decompose(a, off, true, false);
  REQUIRE(on.fine.columns.size() == 1);
  REQUIRE(on.fine.columns[0].reflected);
  REQUIRE_FALSE(un.fine.columns[0].reflected);
  EmrMeshOptions mo;
  const EmrMeshResult r_on = mesh_emr(a, on.fine, mo), r_un = mesh_emr(a, un.fine, mo);
  const double input = a.components[0].mesh.volume();
  for (const EmrMeshResult* r : {&r_on, &r_un}) {
    for (const auto& w : r->warnings) UNSCOPED_INFO(w);
    CHECK(r->unmeshed_cells.empty());
    const CheckResult c = check_hex_mesh(r->mesh);
    CHECK(c.duplicate_nodes == 0);
    CHECK(c.overused_faces == 0);
    CHECK(c.open_boundary_edges == 0);
    CHECK(c.inverted == 0);
    CHECK(c.pieces == 1);
    CHECK(c.min_scaled_jacobian >= 0.3);
    CHECK(std::abs(c.volume - input) / input < 0.01);
  }
  // The reflected column's group as meshed: a multiple of 2n (the mirror plane is a list node).
  const Column& col = on.fine.columns[0];
  CHECK(r_on.group_divisions.at(col.angular_group) % 16 == 0);
  // Deterministic, and the same for 1 and 2 threads.
  EmrMeshOptions two = mo;
  two.threads = 2;
  const EmrMeshResult again = mesh_emr(a, on.fine, mo), threaded = mesh_emr(a, on.fine, two);
  for (const EmrMeshResult* r : {&again, &threaded}) {
    CHECK(r->mesh.hexes == r_on.mesh.hexes);
    CHECK(r->mesh.nodes.size() == r_on.mesh.nodes.size());
    bool same = r->mesh.nodes.size() == r_on.mesh.nodes.size();
    for (std::size_t i = 0; same && i < r->mesh.nodes.size(); ++i) same = r->mesh.nodes[i] == r_on.mesh.nodes[i];
    CHECK(same);
  }
}

TEST_CASE("bundled examples: meshes of the reflected and the unreflected EMRs", "[sweep][reflect][slow]") {
  // With reflection_may_raise_divisions, M_g is raised to a multiple of 2n and the reflected
  // columns are meshed as half sectors and their mirror images (or whole, with a warning saying
  // why): both meshes are conformal, leave the same cells out and have volumes within 1 %. The
  // figures (with the wall time of mesh_emr) are printed for the report (docs/emr.md "Reflection").
  for (const char* file : {"flange.obj", "hub_casing.obj", "discs_c10_c4.obj", "engine5.obj"}) {
    for (const bool coarse : {false, true}) {
      if (coarse && std::string(file) == "engine5.obj") continue;  // minutes of decomposition: fine only
      INFO(file << (coarse ? " coarse" : " fine"));
      DecomposeOptions on, off;
      on.reflection_may_raise_divisions = true;
      off.allow_reflection = false;
      on.intent = off.intent = coarse ? SimulationIntent::kCoarse : SimulationIntent::kFine;
      const Assembly a = read_assembly({test::bundled_example(file).string()});
      const auto ron = test::run_decompose(a, on, true, false), roff = test::run_decompose(a, off, true, false);
      // run_decompose forces the fine intent into .fine; decompose the coarse one directly.
      const Emr e_on = coarse ? decompose_assembly(a, ron.cls, ron.arr, on) : ron.fine;
      const Emr e_off = coarse ? decompose_assembly(a, roff.cls, roff.arr, off) : roff.fine;
      std::vector<std::int32_t> left[2];
      double vol[2] = {0, 0};
      int k = 0;
      for (const Emr* e : {&e_on, &e_off}) {
        const auto t0 = std::chrono::steady_clock::now();
        const EmrMeshResult r = mesh_emr(a, *e, {});
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const CheckResult c = check_hex_mesh(r.mesh);
        std::string refl;
        for (const Column& col : e->columns)
          refl += " C" + std::to_string(col.order) + (col.reflected ? "(reflected)" : "");
        std::string divs;
        for (auto m : r.group_divisions) divs += " " + std::to_string(m);
        std::size_t whole = 0;
        for (const auto& w : r.warnings)
          if (w.find("meshed as a whole sector") != std::string::npos) {
            ++whole;
            WARN(w);
          }
        WARN(file << (coarse ? " coarse" : " fine") << (k == 0 ? " reflection on:" : " reflection off:") << " columns" << refl
                  << ", M_g" << divs << ", " << r.mesh.hex_count() << " hexes (direct " << r.direct_hexahedra << "), "
                  << r.mesh.node_count() << " nodes, volume " << c.volume << ", min SJ " << c.min_scaled_jacobian << ", "
                  << c.share_scaled_jacobian_ge_0_5 * 100 << " % >= 0.5, " << whole
                  << " reflected columns meshed whole, " << r.unmeshed_cells.size()
                  << " cells left out, mesh_emr " << secs << " s");
        CHECK(c.duplicate_nodes == 0);
        CHECK(c.overused_faces == 0);
        CHECK(c.open_boundary_edges == 0);
        CHECK(c.inverted == 0);
        left[k] = r.unmeshed_cells;
        vol[k] = c.volume;
        ++k;
      }
      CHECK(left[0].size() == left[1].size());
      if (left[0].empty() && left[1].empty()) CHECK(std::abs(vol[0] - vol[1]) / vol[1] < 0.01);
    }
  }
}
