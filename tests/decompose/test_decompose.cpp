#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "decompose/decompose_detail.h"
#include "models/fixtures.h"
#include "models/models.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/core/error.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/sweep/mesh_emr.h"

using namespace symhex;

namespace {

// The shared decomposition fixture (tests/support/decompose_run.h), fine intent only.
using Run = test::DecomposeRun;

Run decompose(Assembly a, const DecomposeOptions& o = {}, bool axis_known = true) {
  return test::run_decompose(std::move(a), o, axis_known, /*coarse_too=*/false);
}

Run decompose_file(const std::string& path, const DecomposeOptions& o = {}, bool axis_known = true) {
  return test::run_decompose_file(path, o, axis_known, /*coarse_too=*/false);
}

Assembly single(const TriangleMesh& m, const std::string& name = "part") { return test::make_single_assembly(m, name); }

/// The cell graph's contract: CCW outer loops, CW holes, consecutive uses sharing a vertex,
/// four-sided column segments whose sides concatenate to the region's loop and whose stacked
/// transverse sides coincide; cells add up to each component's volume within 1e-4.
void validate(const Run& r) {
  const CellGraph& g = r.fine.graph;
  REQUIRE(!g.regions.empty());
  for (std::size_t i = 0; i < g.regions.size(); ++i) {
    const auto& R = g.regions[i];
    INFO("region " << i);
    REQUIRE(R.cell >= 0);
    REQUIRE(R.component >= 0);
    for (std::size_t l = 0; l < R.loops.size(); ++l) {
      const auto& L = R.loops[l];
      REQUIRE(!L.empty());
      const double a = detail::loop_area(detail::loop_points(g, L));
      if (l == 0) CHECK(a > 0);
      else CHECK(a < 0);
      for (std::size_t k = 0; k < L.size(); ++k) {
        const auto& u = L[k];
        const auto& v = L[(k + 1) % L.size()];
        const auto end = g.edges[u.edge].vertices[u.reversed ? 0 : 1];
        const auto start = g.edges[v.edge].vertices[v.reversed ? 1 : 0];
        CHECK(end == start);
      }
    }
  }
  for (const auto& col : r.fine.columns) {
    INFO("column " << col.id << ": " << col.note);
    CHECK(col.order >= 1);
    // A residual column is not swept: its segments need not be four-sided (it is warned about).
    bool residual = false;
    for (const auto& seg : col.segments) residual = residual || r.fine.cells[seg.cell].kind == CellKind::kResidual;
    if (residual) {
      CHECK(!r.fine.warnings.empty());
      continue;
    }
    for (std::size_t s = 0; s < col.segments.size(); ++s) {
      const auto& seg = col.segments[s];
      for (const auto& side : seg.sides) CHECK(!side.empty());
      std::vector<EdgeUse> cat;
      for (const auto& side : seg.sides) cat.insert(cat.end(), side.begin(), side.end());
      const auto& loop = g.regions[seg.region].loops[0];
      REQUIRE(cat.size() == loop.size());
      // Same cyclic sequence.
      std::size_t off = 0;
      while (off < loop.size() && !(loop[off].edge == cat[0].edge && loop[off].reversed == cat[0].reversed)) ++off;
      REQUIRE(off < loop.size());
      for (std::size_t k = 0; k < cat.size(); ++k) {
        CHECK(cat[k].edge == loop[(off + k) % loop.size()].edge);
      }
      // The segment above: the next one (stacked), or the next level's in the same sub-strip.
      std::size_t above = s + 1;
      if (!col.substrip_lines.empty()) {
        above = col.segments.size();
        for (std::size_t o = 0; o < col.segments.size(); ++o)
          if (col.segments[o].substrip == seg.substrip && col.segments[o].level == seg.level + 1) above = o;
      }
      if (above < col.segments.size()) {
        const auto& top = seg.sides[2];
        const auto& next = col.segments[above].sides[0];
        REQUIRE(top.size() == next.size());
        for (std::size_t k = 0; k < top.size(); ++k) {
          CHECK(top[k].edge == next[next.size() - 1 - k].edge);
          CHECK(top[k].reversed != next[next.size() - 1 - k].reversed);
        }
      }
    }
  }
  std::vector<double> vol(r.assembly.components.size(), 0);
  for (const auto& c : r.fine.cells) vol[c.component] += c.volume;
  std::vector<double> expected(r.assembly.components.size(), 0);
  for (std::size_t c = 0; c < r.assembly.components.size(); ++c) {
    std::int32_t m = static_cast<std::int32_t>(c);
    for (const auto& cg : r.fine.congruent)
      for (auto mem : cg.members)
        if (mem == static_cast<std::int32_t>(c)) m = cg.master;
    expected[m] += r.assembly.components[c].mesh.volume();
  }
  for (std::size_t c = 0; c < vol.size(); ++c) {
    if (expected[c] == 0) continue;
    INFO("component " << r.assembly.components[c].name);
    CHECK(vol[c] == Approx(expected[c]).epsilon(1e-4));
  }
  const auto& vf = r.fine.volume_fractions;
  CHECK(vf.axisymmetric + vf.cyclic + vf.transition + vf.residual == Approx(1.0).epsilon(1e-9));
}

int count(const Emr& e, CellKind k) {
  int n = 0;
  for (const auto& c : e.cells) n += c.kind == k;
  return n;
}

void print_fractions(const std::string& name, const Emr& e) {
  const auto& vf = e.volume_fractions;
  std::printf("%s: axisymmetric %.1f%%, cyclic %.1f%%, transition %.1f%%, residual %.1f%%\n", name.c_str(),
              100 * vf.axisymmetric, 100 * vf.cyclic, 100 * vf.transition, 100 * vf.residual);
}

}  // namespace

TEST_CASE("the axisymmetric stack: revolve cells and a core below r_core", "[decompose]") {
  const Run r = decompose_file(test::bundled_example("stack.obj").string());
  validate(r);
  CHECK(r.fine.columns.empty());
  CHECK(count(r.fine, CellKind::kCore) == 1);
  CHECK(count(r.fine, CellKind::kRevolve) == 3);
  CHECK(r.fine.core_radius_abs == Approx(5.0));
  REQUIRE(r.fine.groups.size() == 1);
  CHECK(r.fine.groups[0].divisions % 4 == 0);
  CHECK(r.fine.volume_fractions.axisymmetric == Approx(1.0));
  bool rim = false;
  for (const auto& e : r.fine.graph.edges) rim = rim || e.role == CellEdgeRole::kCoreRim;
  CHECK(rim);
  // The graph's regions cover the meridian's material.
  double a = 0, b = 0;
  for (const auto& R : r.fine.graph.regions) a += R.area;
  for (const auto& R : r.arr.regions) if (R.component >= 0) b += R.area;
  CHECK(a == Approx(b).epsilon(1e-9));
}

// The strip is the holes' extent r 59-71 widened by max(H/2, 10 % of its width) into the plate
// on both sides, so the holes lie strictly inside the column's cross-section.
TEST_CASE("the bundled flange: one axial C8 column r 59-71 widened by H/2, z 0-12, the rest revolve", "[decompose]") {
  const Run r = decompose_file(test::bundled_example("flange.obj").string());
  validate(r);
  REQUIRE(r.fine.columns.size() == 1);
  const Column& c = r.fine.columns[0];
  CHECK(c.order == 8);
  CHECK(c.sweep == SweepKind::kAxial);
  REQUIRE(c.segments.size() == 1);
  double rmin = 1e9, rmax = -1e9, zmin = 1e9, zmax = -1e9;
  for (const Vec2& p : detail::loop_points(r.fine.graph, r.fine.graph.regions[c.segments[0].region].loops[0])) {
    rmin = std::min(rmin, p.x); rmax = std::max(rmax, p.x); zmin = std::min(zmin, p.y); zmax = std::max(zmax, p.y);
  }
  const double H = r.fine.size_abs;
  CHECK(rmin == Approx(59 - 0.5 * H).margin(1e-6));
  CHECK(rmax == Approx(71 + 0.5 * H).margin(1e-6));
  CHECK(zmin == Approx(0).margin(1e-6));
  CHECK(zmax == Approx(12).margin(1e-6));
  // theta0 in the gap between holes (holes at 2πj/8, half-width asin(6/65)).
  const double half = std::asin(6.0 / 65.0);
  const double d = std::fmod(c.theta0_rad + 100 * M_PI / 4, M_PI / 4);
  CHECK(d > half);
  CHECK(d < M_PI / 4 - half);
  CHECK(count(r.fine, CellKind::kSector) == 1);
  CHECK(count(r.fine, CellKind::kRevolve) == 1);
  // Linking sides r = const cut through the plate, caps free.
  for (int s : {1, 3})
    for (const auto& u : c.segments[0].sides[s]) CHECK(r.fine.graph.edges[u.edge].labels.empty());
  for (int s : {0, 2})
    for (const auto& u : c.segments[0].sides[s]) CHECK(r.fine.graph.edges[u.edge].labels.size() == 1);
  CHECK(r.fine.groups[0].divisions % 8 == 0);
  print_fractions("flange", r.fine);
}

TEST_CASE("flanges with n bolt holes give one column of order n", "[decompose]") {
  for (int n : {3, 7, 12}) {
    INFO("n = " << n);
    const auto f = models::make_flange(n, 180, 48);
    const Run r = decompose(single(f.mesh));
    validate(r);
    REQUIRE(r.fine.columns.size() == 1);
    CHECK(r.fine.columns[0].order == n);
    CHECK(r.fine.columns[0].sweep == SweepKind::kAxial);
    CHECK(count(r.fine, CellKind::kSector) == 1);
    CHECK(count(r.fine, CellKind::kResidual) == 0);
  }
}

TEST_CASE("a single port gives a 360 degree column of order 1", "[decompose]") {
  const auto f = models::make_single_port_flange(180, 48);
  const Run r = decompose(single(f.mesh));
  validate(r);
  REQUIRE(r.fine.columns.size() == 1);
  CHECK(r.fine.columns[0].order == 1);
}

// The hole bottom / counterbore step lies on the footprint's outline (its (r, z) image is a
// segment), so the footprint does not list it: its cyclic group brings it in as a level.
TEST_CASE("blind and counterbored holes: the column is split at the feature level", "[decompose]") {
  SECTION("blind") {
    const auto f = models::make_blind_holes(6, 180, 48, 6.0);
    const Run r = decompose(single(f.mesh));
    validate(r);
    REQUIRE(r.fine.columns.size() == 1);
    CHECK(r.fine.columns[0].order == 6);
    CHECK(r.fine.columns[0].segments.size() == 2);
  }
  SECTION("counterbored") {
    const auto f = models::make_counterbored_holes(6, 180, 48, 6.0, 4.0);
    const Run r = decompose(single(f.mesh));
    validate(r);
    REQUIRE(r.fine.columns.size() == 1);
    CHECK(r.fine.columns[0].order == 6);
    CHECK(r.fine.columns[0].segments.size() == 2);
  }
}

TEST_CASE("rim slots and hub lugs are axial columns", "[decompose]") {
  SECTION("slots") {
    const auto f = models::make_rim_slots(8, 180, 6.0, 10.0);
    const Run r = decompose(single(f.mesh));
    validate(r);
    REQUIRE(r.fine.columns.size() == 1);
    CHECK(r.fine.columns[0].order == 8);
    CHECK(r.fine.columns[0].sweep == SweepKind::kAxial);
  }
  // The lugs' top and bottom faces are feature levels; beside the lugs the column holds the
  // hub beside void: two sub-strips split at the faceted rim's line r ~ 30. The lug's top
  // corner lies 0.0008 off the line (within the contact tolerance): merged into the line's
  // vertex, so no linking side has a piece across the sweep (it had a 90 degree kink).
  SECTION("lugs") {
    const auto f = models::make_hub_with_lugs(10, 180);
    const Run r = decompose(single(f.mesh));
    validate(r);
    REQUIRE(r.fine.columns.size() == 1);
    const Column& col = r.fine.columns[0];
    CHECK(col.order == 10);
    REQUIRE(col.substrip_lines.size() == 1);
    CHECK(col.segments.size() == 4);
    for (const auto& seg : col.segments)
      for (int k : {1, 3}) {
        INFO("segment of level " << seg.level << ", sub-strip " << seg.substrip << ", side " << k);
        std::vector<Vec2> pts;
        for (const auto& u : seg.sides[k]) {
          const auto p = detail::edge_use_points(r.fine.graph, u);
          pts.insert(pts.end(), pts.empty() ? p.begin() : p.begin() + 1, p.end());
        }
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) CHECK(std::abs(pts[i + 1].y - pts[i].y) > std::abs(pts[i + 1].x - pts[i].x));
      }
  }
}

namespace {

// The column of a one-part fixture meshes complete and within the quality bounds.
void check_column_meshes_clean(const models::Fixture& f) {
  const Run r = decompose(single(f.mesh));
  for (const auto& c : r.fine.cells) CHECK(c.kind != CellKind::kResidual);
  const EmrMeshResult m = mesh_emr(r.assembly, r.fine, {});
  std::string warnings;
  for (const auto& w : m.warnings) warnings += w + "\n";
  INFO(warnings);
  CHECK(m.unmeshed_cells.empty());
  const CheckAgainstResult c = check_hex_mesh_against(m.mesh, r.assembly, {});
  CHECK(c.check.inverted == 0);
  CHECK(c.check.duplicate_nodes == 0);
  CHECK(c.check.overused_faces == 0);
  CHECK(c.check.open_boundary_edges == 0);
  CHECK(c.check.min_scaled_jacobian >= 0.3);
  CHECK(c.check.share_scaled_jacobian_ge_0_5 >= 0.95);
  CHECK(std::abs(c.against.volume_deviation_rel) <= 0.01);
}

}  // namespace

// The slots' walls end on the free rim (s = 1, a footprint end with no cell across it): the
// column mesher takes them as walls on that side and splits its arc at their ends. Other
// tessellations and slot counts too (12 slots on a 96-facet rim; 6 wide slots on 120 below).
TEST_CASE("rim slots: the column meshes complete and clean", "[decompose][mesh]") {
  SECTION("8 slots, 180 rim facets") { check_column_meshes_clean(models::make_rim_slots(8, 180, 6.0, 10.0)); }
  SECTION("12 slots, 96 rim facets") { check_column_meshes_clean(models::make_rim_slots(12, 96, 4.0, 14.0)); }
}

// 6 wide slots on a 120-facet rim: the regression of 2b6092c (18 duplicate nodes, 94.9 % of hexes
// >= 0.5). The duplicates were two interior nodes of the section's free face 2.6e-4 apart: the
// quad smoother, scored by the scaled Jacobian (blind to edge length), had pulled a node onto its
// neighbour; the smoother now refuses moves that leave an edge shorter than 1/10 of the node's
// mean edge. Session 8 (default H = L / 40 = 4.25 with L from the axis frame): 94.9 % again,
// and a size scan was fragile (H 4.5 94.3 %, 4.6 min SJ 0.294). The bad hexes were the column's
// section quads in the ligament of thickness ~0.55 H between the slots' bottom and the s = 0 arc
// (r 46-48, next to the bottom corners, every layer): the U-shaped face around the slot
// classifies as submappable, but interval assignment gave each slot wall as many intervals as the
// periodic sides (the loop equations balance either way), so the slot's bottom lay on the arc's
// row in the integer plane, the submap degenerated and the face fell back to a free mesh of split
// triangles there. The quad mesher now asks facing sides of a submap to stay one interval apart.
TEST_CASE("rim slots: 6 wide slots on a 120-facet rim mesh complete and clean", "[decompose][mesh]") {
  check_column_meshes_clean(models::make_rim_slots(6, 120, 8.0, 12.0));
}

// The same fixture over target sizes H 3.6 - 5.0 (step 0.1): every mesh complete and within the
// bounds (min SJ 0.3, 95 % >= 0.5, volume within 1 %).
TEST_CASE("rim slots: 6 wide slots mesh clean at every size from 3.6 to 5.0", "[decompose][mesh]") {
  const auto f = models::make_rim_slots(6, 120, 8.0, 12.0);
  for (int k = 36; k <= 50; ++k) {
    DecomposeOptions o;
    o.size_abs = k / 10.0;
    INFO("H = " << o.size_abs);
    const Run r = decompose(single(f.mesh), o);
    const EmrMeshResult m = mesh_emr(r.assembly, r.fine, {});
    CHECK(m.unmeshed_cells.empty());
    const CheckAgainstResult c = check_hex_mesh_against(m.mesh, r.assembly, {});
    std::printf("rim slots 6 wide, H %.1f: %zu hexes, min SJ %.3f, %.1f %% >= 0.5\n", o.size_abs, m.mesh.hexes.size(),
                c.check.min_scaled_jacobian, 100 * c.check.share_scaled_jacobian_ge_0_5);
    CHECK(c.check.inverted == 0);
    CHECK(c.check.duplicate_nodes == 0);
    CHECK(c.check.open_boundary_edges == 0);
    CHECK(c.check.min_scaled_jacobian >= 0.3);
    CHECK(c.check.share_scaled_jacobian_ge_0_5 >= 0.95);
    CHECK(std::abs(c.against.volume_deviation_rel) <= 0.01);
  }
  // Deterministic: the same mesh node for node when run again (H 4.5, a submapped face).
  DecomposeOptions o;
  o.size_abs = 4.5;
  const Run r1 = decompose(single(f.mesh), o), r2 = decompose(single(f.mesh), o);
  const EmrMeshResult m1 = mesh_emr(r1.assembly, r1.fine, {}), m2 = mesh_emr(r2.assembly, r2.fine, {});
  REQUIRE(m1.mesh.nodes.size() == m2.mesh.nodes.size());
  REQUIRE(m1.mesh.hexes.size() == m2.mesh.hexes.size());
  bool same = m1.mesh.hexes == m2.mesh.hexes;
  for (std::size_t i = 0; same && i < m1.mesh.nodes.size(); ++i)
    same = m1.mesh.nodes[i].x == m2.mesh.nodes[i].x && m1.mesh.nodes[i].y == m2.mesh.nodes[i].y && m1.mesh.nodes[i].z == m2.mesh.nodes[i].z;
  CHECK(same);
}

// The lugs' column is split into sub-strips; the box lugs united with the faceted hub leave
// the lug's top corner at r 29.9971 beside the line r = 29.9979: merged (decompose), so every
// segment is four-sided with straight linking sides and the column meshes.
TEST_CASE("hub lugs: the column meshes complete and clean", "[decompose][mesh]") {
  check_column_meshes_clean(models::make_hub_with_lugs(10, 180));
}

// Without the merge, the hub segment beside the lug (cell 2) has a 0.0008 piece across the
// sweep in its linking side and its forced mapping degenerates in the one quad mesh of the
// cell graph: that cell's column is left out and named, the rest is meshed (it used to throw
// for the whole assembly); with require_complete it throws.
TEST_CASE("a cell whose profile mesh fails is left out and named, the rest meshed", "[decompose][mesh]") {
  DecomposeOptions o;
  o.merge_substrip_vertices = false;
  const Run r = decompose(single(models::make_hub_with_lugs(10, 180).mesh), o);
  REQUIRE(r.fine.columns.size() == 1);
  std::set<std::int32_t> column_cells;
  for (const auto& s : r.fine.columns[0].segments) column_cells.insert(s.cell);
  EmrMeshResult m;
  REQUIRE_NOTHROW(m = mesh_emr(r.assembly, r.fine, {}));
  std::string warnings;
  for (const auto& w : m.warnings) warnings += w + "\n";
  INFO(warnings);
  CHECK(std::set<std::int32_t>(m.unmeshed_cells.begin(), m.unmeshed_cells.end()) == column_cells);
  CHECK_THAT(warnings, Catch::Contains("could not be meshed") && Catch::Contains("left out") &&
                           Catch::Contains("forced mapping"));
  bool names_a_column_cell = false;
  for (auto c : column_cells) names_a_column_cell = names_a_column_cell || warnings.find("cell " + std::to_string(c) + " (sector") != std::string::npos;
  CHECK(names_a_column_cell);
  // The revolve cell (the hub outside the column) is meshed, and only it.
  CHECK(m.mesh.hexes.size() > 0);
  double revolve_volume = 0;
  for (const auto& c : r.fine.cells)
    if (c.kind == CellKind::kRevolve) revolve_volume += c.volume;
  const CheckAgainstResult c = check_hex_mesh_against(m.mesh, r.assembly, {});
  CHECK(c.check.inverted == 0);
  CHECK(std::abs(c.check.volume - revolve_volume) <= 0.01 * revolve_volume);
  EmrMeshOptions strict;
  strict.require_complete = true;
  CHECK_THROWS_AS(mesh_emr(r.assembly, r.fine, strict), GeometryError);
}

TEST_CASE("bundled hub and casing: the casing shares the C10 group", "[decompose]") {
  const Run r = decompose_file(test::bundled_example("hub_casing.obj").string());
  validate(r);
  REQUIRE(r.fine.columns.size() == 1);
  CHECK(r.fine.columns[0].order == 10);
  REQUIRE(r.fine.groups.size() == 1);
  CHECK(r.fine.groups[0].lcm == 10);
  CHECK(r.fine.groups[0].divisions % 10 == 0);
  std::set<std::int32_t> comps;
  for (auto c : r.fine.groups[0].cells) comps.insert(r.fine.cells[c].component);
  CHECK(comps.size() == 2);
  print_fractions("hub_casing", r.fine);
}

// The holes' strips (r 39-51 and 55-65) are 4 apart, less than H (5.7): widened by the margin
// they overlap, so the two columns merge into one of order gcd(10, 4) = 2 through both discs
// (a strip stopped halfway would leave 2 of clearance and squeeze the cross-section's quads).
TEST_CASE("bundled C10/C4 discs: the holes' columns merge into one C2 column through both discs", "[decompose]") {
  const Run r = decompose_file(test::bundled_example("discs_c10_c4.obj").string());
  validate(r);
  REQUIRE(r.fine.columns.size() == 1);
  const Column& c = r.fine.columns[0];
  INFO(c.note);
  CHECK(c.order == 2);
  CHECK(c.footprints.size() == 2);
  CHECK(c.segments.size() == 2);
  CHECK(c.components.size() == 2);
  REQUIRE(r.fine.groups.size() == 1);
  CHECK(r.fine.groups[0].lcm == 2);
  print_fractions("discs_c10_c4", r.fine);
}


TEST_CASE("engine5: radial ports, slotted disc, flange ring, the volume fractions", "[decompose]") {
  const Run r = decompose_file(test::bundled_example("engine5.obj").string());
  validate(r);
  int radial = 0, axial = 0;
  for (const auto& c : r.fine.columns) {
    radial += c.sweep == SweepKind::kRadial;
    axial += c.sweep == SweepKind::kAxial;
  }
  CHECK(radial == 1);
  CHECK(axial >= 2);
  CHECK(count(r.fine, CellKind::kCore) == 1);
  print_fractions("engine5 (paper: 60 / 28 / 5 / 4+3)", r.fine);
}

TEST_CASE("an lcm blow-up in the fine intent names the orders", "[decompose]") {
  // Two touching rings with 37 and 24 holes: lcm 888.
  models::PlateParams p;
  p.pitch_radius = 30;
  const auto a = models::make_flange(37, 180, 24, p);
  models::PlateParams q = p;
  q.pitch_radius = 48;
  auto b = models::make_flange(24, 180, 24, q);
  for (auto& v : b.mesh.vertices) v.z += p.thickness;
  Assembly as;
  as.components.push_back(Component{"a", "", 0, a.mesh});
  as.components.push_back(Component{"b", "", 0, b.mesh});
  try {
    decompose(as);
    FAIL("no error");
  } catch (const GeometryError& e) {
    const std::string m = e.what();
    CHECK(m.find("37") != std::string::npos);
    CHECK(m.find("24") != std::string::npos);
  }
}

TEST_CASE("emr.json carries side-by-side segments: hub_casing's pad column grid and its constraints", "[decompose][cli]") {
  const auto dir = test::fresh_dir("decompose_side_by_side");
  const auto res = test::run_symhex({"decompose", test::bundled_example("hub_casing.obj").string(), "--out", dir.string(), "--quiet"});
  INFO(res.err);
  REQUIRE(res.exit_code == 0);
  const auto emr = nlohmann::json::parse(test::read_text(dir / "emr.json"));
  REQUIRE(emr["columns"].size() == 1);
  const auto& col = emr["columns"][0];
  CHECK(col["order"].get<int>() == 10);
  // The pads meet the hub ring (r = 40) and touch the casing bore (r = 50) inside the widened strip.
  const auto lines = col["substrip_lines"].get<std::vector<double>>();
  REQUIRE(lines.size() >= 2);
  const auto strip = col["strip"].get<std::vector<double>>();
  REQUIRE(strip.size() == 2);
  CHECK(strip[0] < 40.0 - 1e-6);
  CHECK(strip[1] > 50.0 + 1e-6);
  const auto near = [&](double r) {
    for (double l : lines)
      if (std::abs(l - r) < 1e-3 * (strip[1] - strip[0])) return true;
    return false;
  };
  CHECK(near(40.0));
  CHECK(near(50.0));
  for (std::size_t i = 1; i < lines.size(); ++i) CHECK(lines[i] > lines[i - 1]);
  CHECK(col["level_lines"].size() >= 2);
  // Segments: distinct (level, sub-strip) pieces of that grid, in (level, sub-strip) order.
  std::vector<std::pair<int, int>> keys;
  for (const auto& s : col["segments"]) {
    const int level = s["level"].get<int>(), sub = s["substrip"].get<int>();
    CHECK(level >= 0);
    CHECK(level + 1 < static_cast<int>(col["level_lines"].size()));
    CHECK(sub >= 0);
    CHECK(sub <= static_cast<int>(lines.size()));
    keys.emplace_back(level, sub);
  }
  REQUIRE(keys.size() >= 2);
  for (std::size_t i = 1; i < keys.size(); ++i) CHECK(keys[i - 1] < keys[i]);
  // The profile mesh's ties are in the constraint graph: one per pair of segments of one level
  // (linking sides) and one per pair of one sub-strip (transverse sides).
  std::size_t want_level = 0, want_sub = 0, got_level = 0, got_sub = 0;
  for (std::size_t a = 0; a < keys.size(); ++a)
    for (std::size_t b = a + 1; b < keys.size(); ++b) {
      want_level += keys[a].first == keys[b].first;
      want_sub += keys[a].second == keys[b].second;
    }
  for (const auto& c : emr["constraints"]) {
    const auto what = c["what"].get<std::string>();
    got_level += what == "linking sides of side-by-side segments of one level";
    got_sub += what == "transverse sides of side-by-side segments of one sub-strip";
  }
  CHECK(got_level == want_level);
  CHECK(got_sub == want_sub);
  CHECK(want_level + want_sub > 0);
}

TEST_CASE("symhex decompose writes report.json, emr.json, cells.vtp and profiles.svg", "[decompose][cli]") {
  const auto dir = test::fresh_dir("decompose_cli");
  const auto res = test::run_symhex({"decompose", test::bundled_example("flange.obj").string(), "--axis", "0,0,0,0,0,1",
                                     "--out", dir.string(), "--quiet"});
  INFO(res.err);
  REQUIRE(res.exit_code == 0);
  const auto report = nlohmann::json::parse(test::read_text(dir / "report.json"));
  for (const char* k : {"axis", "components", "interfaces", "cells", "volume_fractions", "timings"}) CHECK(report.contains(k));
  REQUIRE(report["cells"].size() >= 2);
  for (const auto& c : report["cells"]) {
    CHECK(c.contains("component"));
    CHECK(c.contains("kind"));
    CHECK(c.contains("order"));
    CHECK(c.contains("volume"));
  }
  for (const char* k : {"axisymmetric", "cyclic", "transition", "residual"}) CHECK(report["volume_fractions"].contains(k));
  const auto emr = nlohmann::json::parse(test::read_text(dir / "emr.json"));
  CHECK(emr["columns"].size() == 1);
  CHECK(emr.contains("constraints"));
  CHECK(emr.contains("transforms"));
  CHECK(emr["fine_variants"].size() == 2);
  CHECK(test::read_text(dir / "profiles.svg").find("<svg") != std::string::npos);
  CHECK(test::read_text(dir / "cells.vtp").find("PolyData") != std::string::npos);
  const auto bad = test::run_symhex({"decompose", test::bundled_example("flange.obj").string(), "--intent", "medium",
                                     "--out", test::fresh_dir("decompose_bad").string()});
  CHECK(bad.exit_code == 2);
}

