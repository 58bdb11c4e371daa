// Helical and straight teeth (issue 8's "helical teeth (residual, with its fraction)"): a toothed
// solid built in C++, its teeth twisted about the axis along z or straight.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "models/fixtures.h"
#include "support/decompose_run.h"

using namespace symhex;

namespace {

/// A solid gear about the z axis, z in [0, h]: `teeth` teeth (root radius r_root, tip radius
/// r_tip, flanks straight in the section), each layer of the wall rotated by
/// twist · z / h (radians), caps fanned from the axis. `layers` layers along z.
TriangleMesh make_toothed_solid(int teeth, double r_root, double r_tip, double h, double twist, int layers) {
  // One tooth period: 8 root points over 60 % of the period, then 4 on the flanks and tip.
  std::vector<Vec2> section;  // (r, phi)
  const double period = 2 * M_PI / teeth;
  for (int k = 0; k < teeth; ++k) {
    const double p0 = k * period;
    for (int i = 0; i < 8; ++i) section.push_back({r_root, p0 + 0.6 * period * i / 8.0});
    section.push_back({r_root, p0 + 0.6 * period});
    section.push_back({r_tip, p0 + 0.7 * period});
    section.push_back({r_tip, p0 + 0.9 * period});
    section.push_back({r_root, p0 + 1.0 * period - 1e-9 * period});
  }
  // Drop the duplicate root point at each period's end (the next period starts there).
  std::vector<Vec2> ring;
  for (std::size_t i = 0; i < section.size(); ++i)
    if (i % 12 != 11) ring.push_back(section[i]);
  const std::size_t m = ring.size();
  TriangleMesh mesh;
  for (int l = 0; l <= layers; ++l) {
    const double z = h * l / layers, rot = twist * l / layers;
    for (const Vec2& p : ring) mesh.vertices.push_back({p.x * std::cos(p.y + rot), p.x * std::sin(p.y + rot), z});
  }
  auto id = [&](int l, std::size_t i) { return static_cast<std::uint32_t>(l * m + i % m); };
  for (int l = 0; l < layers; ++l)
    for (std::size_t i = 0; i < m; ++i) {  // the ring runs counter-clockwise: outward normals
      mesh.triangles.push_back({id(l, i), id(l, i + 1), id(l + 1, i + 1)});
      mesh.triangles.push_back({id(l, i), id(l + 1, i + 1), id(l + 1, i)});
    }
  const auto bottom = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back({0, 0, 0});
  const auto top = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back({0, 0, h});
  for (std::size_t i = 0; i < m; ++i) {
    mesh.triangles.push_back({bottom, id(0, i + 1), id(0, i)});
    mesh.triangles.push_back({top, id(layers, i), id(layers, i + 1)});
  }
  return mesh;
}

double residual_volume(const Emr& e) {
  double v = 0;
  for (const auto& c : e.cells)
    if (c.kind == CellKind::kResidual) v += c.volume;
  return v;
}

}  // namespace

TEST_CASE("helical teeth are a residual cell with its fraction, straight teeth a sector column of the teeth's order", "[decompose][teeth]") {
  const int teeth = 12;
  for (double twist : {0.0, 10 * M_PI / 180}) {  // helical: 10° over the height (a tooth spans 12° of its 30° period)
    INFO("twist " << twist);
    const TriangleMesh gear = make_toothed_solid(teeth, 20, 24, 20, twist, 20);
    REQUIRE(gear.volume() > 0);
    const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(gear, "gear"), {}, true, false);
    const Emr& e = r.fine;
    const auto& vf = e.volume_fractions;
    std::printf("teeth, twist %.3f: %zu cells, %zu columns; axisymmetric %.1f%%, cyclic %.1f%%, residual %.1f%%\n", twist,
                e.cells.size(), e.columns.size(), 100 * vf.axisymmetric, 100 * vf.cyclic, 100 * vf.residual);
    for (const auto& w : e.warnings) std::printf("  warning: %s\n", w.c_str());
    // Volume accounting: the cells add up to the solid.
    double sum = 0;
    for (const auto& c : e.cells) sum += c.volume;
    CHECK(sum == Approx(gear.volume()).epsilon(1e-4));
    // Teeth between r 20 and 24 of a solid of radius 24: their share of the volume is about
    // 1 - (area below the root) / (section area).
    const double section = gear.volume() / 20, teeth_share = 1 - M_PI * 20 * 20 / section;
    bool twisted_warning = false;
    for (const auto& w : e.warnings) twisted_warning = twisted_warning || (w.find("twisted") != std::string::npos && w.find("'gear'") != std::string::npos);
    if (twist == 0) {
      bool found = false;
      for (const auto& c : e.columns) found = found || (c.order == teeth && c.sweep == SweepKind::kAxial);
      CHECK(found);
      CHECK(vf.residual == 0);
      CHECK(vf.cyclic > 0.99);  // the same whole-solid column, a C12 sector
      CHECK_FALSE(twisted_warning);
    } else {
      CHECK(twisted_warning);
      CHECK(residual_volume(e) > 0);
      // The teeth column is residual; its cells hold at least the teeth's share of the volume.
      // Measured: the star-shaped end caps are faces of the teeth's C12 group, so the column
      // spans the whole solid (r 0-24) and the residual cell is the whole gear (100 %): the
      // twisted teeth drift by 5° between the halves of the height (10° over all of it).
      CHECK(vf.residual >= 0.9 * teeth_share);
      CHECK(vf.residual > 0.99);
      CHECK(vf.cyclic == 0);
    }
  }
}

// A straight pattern on a coarse tessellation: 12 slots cut into a 97-facet rim (not C12 itself).
// The angle of the upper half of the master instance against the lower half's drifted by 9.3 deg
// (the slot walls' few large triangles weigh the two walls differently in each half) and the
// column was called twisted; the walls' own twist rate dθ/dz is 0 on every facet of a wall
// parallel to the axis. The helical teeth above stay twisted.
TEST_CASE("a straight 12-slot rim on 97 facets is not twisted", "[decompose][teeth]") {
  const auto f = models::make_rim_slots(12, 97, 4.0, 14.0);
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "rim"), {}, true, false);
  const Emr& e = r.fine;
  for (const auto& w : e.warnings) std::printf("  warning: %s\n", w.c_str());
  bool twisted_warning = false;
  for (const auto& w : e.warnings) twisted_warning = twisted_warning || w.find("twisted") != std::string::npos;
  CHECK_FALSE(twisted_warning);
  bool slots = false;
  for (const auto& c : e.columns) slots = slots || (c.order == 12 && c.sweep == SweepKind::kAxial);
  CHECK(slots);
  CHECK(e.volume_fractions.residual == 0);
}
