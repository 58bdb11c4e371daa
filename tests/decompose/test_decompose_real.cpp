// Decomposition of real models from ../shared/data (see /work/shared/data/README.md).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "decompose/decompose_detail.h"
#include "support/test_support.h"
#include "symhex/core/tolerance.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;

namespace {

struct Run {
  Assembly assembly;
  ClassifyResult cls;
  MeridianArrangement arr;
  Emr emr;
};

Run decompose_files(const std::vector<std::string>& files) {
  Run r;
  std::vector<std::string> paths;
  for (const auto& f : files) paths.push_back(test::shared_data(f).string());
  r.assembly = read_assembly(paths);
  r.cls = classify_assembly(r.assembly, std::nullopt, {}, {});
  r.arr = build_meridian_arrangement(r.assembly, r.cls.axis, make_meridian_inputs(r.cls));
  r.emr = decompose_assembly(r.assembly, r.cls, r.arr, {});
  return r;
}

/// Each master component's cells add up to its volume plus its congruent members' within 1e-4.
void check_volume_accounting(const Run& r) {
  const std::size_t n = r.assembly.components.size();
  std::vector<double> vol(n, 0), expected(n, 0);
  for (const auto& c : r.emr.cells) vol[c.component] += c.volume;
  for (std::size_t c = 0; c < n; ++c) {
    std::int32_t m = static_cast<std::int32_t>(c);
    for (const auto& cg : r.emr.congruent)
      for (auto mem : cg.members)
        if (mem == static_cast<std::int32_t>(c)) m = cg.master;
    expected[m] += r.assembly.components[c].mesh.volume();
  }
  // 1e-4 relative, with a margin of 1e-7 of the whole assembly's volume: turbo3d's
  // t3d_impeller_03 is a 0.13 x 0.07 x 0.12 box artefact (12 triangles, volume 1.7e-4),
  // smaller than the contact tolerance, whose footprint the cell graph drops as a sliver (with a
  // warning, checked in the test).
  double total = 0;
  for (double e : expected) total += e;
  for (std::size_t c = 0; c < n; ++c) {
    if (expected[c] == 0) continue;
    INFO("component " << r.assembly.components[c].name);
    CHECK(vol[c] == Approx(expected[c]).epsilon(1e-4).margin(1e-7 * total));
  }
  const auto& vf = r.emr.volume_fractions;
  CHECK(vf.axisymmetric + vf.cyclic + vf.transition + vf.residual == Approx(1.0).epsilon(1e-9));
}

void print_fractions(const std::string& name, const Emr& e) {
  const auto& vf = e.volume_fractions;
  std::printf("%s: %zu cells; axisymmetric %.1f%%, cyclic %.1f%%, transition %.1f%%, residual %.1f%%\n", name.c_str(),
              e.cells.size(), 100 * vf.axisymmetric, 100 * vf.cyclic, 100 * vf.transition, 100 * vf.residual);
}

}  // namespace

// The 9 blades are separate solids (t3d_impeller_01, 02, 04..10; 03 is a 0.00017 mm³ sliver
// box, 11 the hub), tessellated separately (1552..1634 triangles each).
TEST_CASE("turbo3d impeller: the blades are one master plus 8 rotations, the twisted blade is residual", "[decompose][real]") {
  const Run r = decompose_files({"turbo3d_impeller/t3d_impeller_assembly.obj"});
  print_fractions("turbo3d_impeller", r.emr);
  REQUIRE(r.assembly.components.size() == 11);
  REQUIRE(r.emr.congruent.size() == 1);
  const auto& cg = r.emr.congruent[0];
  CHECK(cg.members.size() == 9);
  // Members list the master (rotation 0) and eight others, rotated by distinct multiples of about 2π/9.
  std::vector<double> steps;
  for (double a : cg.rotations_rad) {
    const double k = a / (2 * M_PI / 9);
    CHECK(std::abs(k - std::round(k)) < 0.05);
    steps.push_back(std::round(k));
  }
  std::sort(steps.begin(), steps.end());
  CHECK(std::unique(steps.begin(), steps.end()) == steps.end());
  // Members other than the master get no cells.
  for (const auto& c : r.emr.cells) {
    bool member = false;
    for (auto m : cg.members) member = member || (m == c.component && m != cg.master);
    CHECK_FALSE(member);
  }
  // The blade twists about the axis along its sweep: residual, with a warning naming it.
  bool twisted = false;
  for (const auto& w : r.emr.warnings) twisted = twisted || (w.find("twisted") != std::string::npos && w.find("t3d_impeller") != std::string::npos);
  CHECK(twisted);
  int residual = 0;
  for (const auto& c : r.emr.cells) residual += c.kind == CellKind::kResidual;
  CHECK(residual > 0);
  // The blade column extends through the hub (interfaces do not stop it), so both are residual.
  CHECK(r.emr.volume_fractions.residual > 0.99);
  // t3d_impeller_03, the box artefact about the size of the contact tolerance, is never left out
  // silently: it gets a cell or is the one component named in a "has no cell" warning (with the
  // monotone profile chains of the hub, 1,010 -> 115 points, its footprint is no longer dropped
  // as a sliver and it gets a cell).
  std::size_t no_cell = 0;
  bool named = false, box_has_cell = false;
  for (const auto& w : r.emr.warnings)
    if (w.find("has no cell") != std::string::npos) {
      ++no_cell;
      named = named || w.find("'t3d_impeller_03'") != std::string::npos;
    }
  for (const auto& c : r.emr.cells) box_has_cell = box_has_cell || r.assembly.components[c.component].name == "t3d_impeller_03";
  CHECK(no_cell <= 1);
  CHECK(named != box_has_cell);
  check_volume_accounting(r);
}

namespace {
std::size_t count_kind(const Emr& e, CellKind k) {
  std::size_t n = 0;
  for (const auto& c : e.cells) n += c.kind == k;
  return n;
}
bool has_warning(const Emr& e, const std::string& a, const std::string& b) {
  for (const auto& w : e.warnings)
    if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
  return false;
}
}  // namespace

// laufrad (C14 fan wheel): the blades' walls are parallel to the axis (deviation from e_z
// 0.0006), so their footprint is an axial C14 column r 480-655, z -3..397, from the back disc to
// the curved shroud. The column is an (r, z) box; the shroud's curved profile runs through it
// (the strip cannot be widened: a free surface would pass through the column) and cuts the box's
// material into pieces that do not reach both linking sides r = const: not four-sided, so the
// whole blade column is residual, with a warning. An oblique one-to-one sweep between the disc
// and the shroud (caps on both, linking sides on the passage's inlet and outlet) would mesh it;
// the decomposition builds columns as (r, z) boxes only. Before the monotone profile chains the
// meridian stage did not finish within minutes (a 4,203-point chain with 3,043 reversals).
TEST_CASE("laufrad impeller: the blades are an axial C14 column between disc and curved shroud, left residual", "[decompose][real][slow]") {
  const Run r = decompose_files({"laufrad_impeller/laufrad.stl"});
  print_fractions("laufrad_impeller", r.emr);
  REQUIRE(r.emr.columns.size() == 1);
  const auto& col = r.emr.columns[0];
  CHECK(col.order == 14);
  CHECK(col.sweep == SweepKind::kAxial);
  CHECK(col.strip_lo == Approx(480).margin(5));
  CHECK(col.strip_hi == Approx(655).margin(5));
  CHECK(count_kind(r.emr, CellKind::kRevolve) == 1);
  CHECK(count_kind(r.emr, CellKind::kSector) == 0);
  CHECK(count_kind(r.emr, CellKind::kResidual) == col.segments.size());
  CHECK(col.segments.size() <= 40);
  CHECK(has_warning(r.emr, "column 0 left as residual", "does not reach both linking sides"));
  CHECK(has_warning(r.emr, "residual cell", "'laufrad'"));
  // The hub inside r 480 is revolved (3 %), the blade passage with disc and shroud residual.
  CHECK(r.emr.volume_fractions.residual > 0.9);
  CHECK(r.emr.volume_fractions.residual < 0.99);
  CHECK(r.emr.graph.regions.size() <= 100);
  check_volume_accounting(r);
}

// kurbelwelle (crankshaft, no symmetry about the journals' axis): its webs and pins are order-1
// footprints, twisted or not four-sided, so every column is residual and covers the journals too.
// Before the monotone profile chains the webs' zigzagging chains (1,221 points, 646 reversals)
// diced the footprints into 3,584 regions (3,155 residual cells, 15.3 M facet pieces in the
// volume accounting, 77 s CPU); now 22 regions.
TEST_CASE("kurbelwelle crankshaft: residual, with its fraction, in a bounded number of cells", "[decompose][real]") {
  const Run r = decompose_files({"kurbelwelle_crankshaft/Kurbelwelle.stl"});
  print_fractions("kurbelwelle_crankshaft", r.emr);
  CHECK(r.emr.graph.regions.size() <= 60);
  CHECK(r.emr.cells.size() <= 40);
  CHECK(count_kind(r.emr, CellKind::kResidual) >= 1);
  CHECK(count_kind(r.emr, CellKind::kSector) == 0);
  CHECK(r.emr.volume_fractions.residual > 0.99);
  CHECK(has_warning(r.emr, "residual cell", "'Kurbelwelle'"));
  CHECK(has_warning(r.emr, "is twisted", "'Kurbelwelle'"));
  check_volume_accounting(r);
}

// kurbelwelle's one revolve cell is made of regions ~1e-4 thick (areas 1.4e-5 / 8.4e-6; it was
// meshed into 216 degenerate hexes, min SJ 4e-19): a cell whose regions are all thinner than
// the contact tolerance is no cell to mesh. It is residual, warned about as a sliver, and its
// volume stays accounted (no meshable cell of the EMR is thinner than the tolerance).
TEST_CASE("kurbelwelle crankshaft: the sliver revolve cell is residual, warned about and accounted", "[decompose][real]") {
  const Run r = decompose_files({"kurbelwelle_crankshaft/Kurbelwelle.stl"});
  const double tol = make_tolerance(r.assembly.bbox()).contact_abs();
  CHECK(has_warning(r.emr, "a sliver", "'Kurbelwelle'"));
  std::size_t slivers = 0;
  for (const auto& c : r.emr.cells) {
    double thickest = 0;
    for (auto reg : c.regions) {
      double a = 0, perimeter = 0;
      for (const auto& L : r.emr.graph.regions[reg].loops) {
        const auto pts = detail::loop_points(r.emr.graph, L);
        a += detail::loop_area(pts);
        for (std::size_t i = 0; i < pts.size(); ++i) perimeter += norm(pts[(i + 1) % pts.size()] - pts[i]);
      }
      if (perimeter > 0) thickest = std::max(thickest, 2 * std::abs(a) / perimeter);
    }
    INFO("cell " << c.id << " " << cell_kind_name(c.kind) << ": thickest region " << thickest << ", tolerance " << tol);
    if (c.kind == CellKind::kRevolve || c.kind == CellKind::kCore) CHECK(thickest >= tol);
    if (c.kind == CellKind::kResidual && c.note.find("a sliver") != std::string::npos) {
      ++slivers;
      CHECK(thickest < tol);
    }
  }
  CHECK(slivers >= 1);
  CHECK(count_kind(r.emr, CellKind::kRevolve) == 0);
  check_volume_accounting(r);
}

// mcad_spur_gear (30 straight teeth, 6 lightening holes): two axial sector columns, the holes'
// C6 (r 9-19.1, z 0-6, the web with its holes) and the teeth's C30 (r 22.1-26.7, z 0-10), nothing residual.
// (symhex mesh meshes both since session 8: test_decompose_gear.cpp.)
TEST_CASE("mcad spur gear: a C6 column for the holes and a C30 column for the straight teeth", "[decompose][real]") {
  const Run r = decompose_files({"mcad_spur_gear/spur_gear.stl"});
  print_fractions("mcad_spur_gear", r.emr);
  REQUIRE(r.emr.columns.size() == 2);
  std::vector<int> orders;
  for (const auto& c : r.emr.columns) {
    orders.push_back(c.order);
    CHECK(c.sweep == SweepKind::kAxial);
  }
  std::sort(orders.begin(), orders.end());
  CHECK(orders == std::vector<int>{6, 30});
  for (const auto& c : r.emr.columns)
    if (c.order == 30) {
      // From the teeth's root (r 23.1) down into the rim's revolve region (22.15 since the rim is
      // a region of the meridian arrangement, session 7; 23.1 before, when it was none; 21.18
      // since session 8: H below the root circle, a sub-strip line, docs/emr.md "Free tip circles").
      CHECK(c.strip_lo >= 21.0);
      CHECK(c.strip_lo <= 23.2);
      CHECK(c.strip_hi == Approx(26.67).margin(0.1));
    }
  // 3: the C6 cell and the C30 column's two sub-strips (the root circle r 23.1 is a sub-strip
  // line since its cut runs through a gap between teeth: docs/emr.md "Free tip circles").
  CHECK(count_kind(r.emr, CellKind::kSector) == 3);
  CHECK(count_kind(r.emr, CellKind::kResidual) == 0);
  CHECK(r.emr.volume_fractions.residual == 0);
  check_volume_accounting(r);
}
