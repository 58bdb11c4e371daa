// Coarse intent: transition bands meshed with the real meshed columns beside them, in one
// conformal mesh (docs/transitions.md "Bands in the decomposition"): no boundary quad except
// on the input surface, no boundary quad on an interface, every hex of the assembly present.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "decompose/decompose_detail.h"
#include "models/fixtures.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/sweep/mesh_emr.h"

using namespace symhex;

namespace {

std::string warnings_of(const Emr& e, const EmrMeshResult* m = nullptr) {
  std::string s;
  for (const auto& w : e.warnings) s += w + "\n";
  if (m)
    for (const auto& w : m->warnings) s += w + "\n";
  return s;
}

struct Quality {
  std::size_t hexes = 0;
  double min_sj = 1;
  double share_ge_0_5 = 0;
};

// Scaled-Jacobian figures over the hexes of one cell kind (all kinds when kind < 0).
Quality quality_of(const HexMesh& m, int kind) {
  Quality q;
  std::size_t good = 0;
  for (std::size_t h = 0; h < m.hexes.size(); ++h) {
    if (kind >= 0 && m.kind_ids.at(h) != kind) continue;
    std::array<Vec3, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = m.nodes[m.hexes[h][i]];
    const double sj = scaled_jacobian(c);
    q.min_sj = std::min(q.min_sj, sj);
    good += sj >= 0.5;
    ++q.hexes;
  }
  q.share_ge_0_5 = q.hexes ? static_cast<double>(good) / q.hexes : 0;
  return q;
}

// The coarse mesh of an assembly whose columns mesh: complete, conformal (closed, no duplicate
// node, no face in three hexes), every boundary node on the input surface within the fine
// mesh's own chord error (an unmerged face between a band and a column would leave boundary
// quads inside the material), no boundary quad on an interface, volume as the fine mesh's.
struct Meshed {
  EmrMeshResult fine, coarse;
  CheckAgainstResult fine_check, coarse_check;
};

Meshed mesh_both_and_check(const test::DecomposeRun& r) {
  Meshed out;
  out.fine = mesh_emr(r.assembly, r.fine);
  out.coarse = mesh_emr(r.assembly, r.coarse);
  out.fine_check = check_hex_mesh_against(out.fine.mesh, r.assembly);
  out.coarse_check = check_hex_mesh_against(out.coarse.mesh, r.assembly);
  INFO(warnings_of(r.coarse, &out.coarse));
  CHECK(out.fine.unmeshed_cells.empty());
  CHECK(out.coarse.unmeshed_cells.empty());
  const CheckResult& c = out.coarse_check.check;
  CHECK(c.ok());
  CHECK(c.duplicate_nodes == 0);
  CHECK(c.overused_faces == 0);
  CHECK(c.open_boundary_edges == 0);
  CHECK(c.inverted == 0);
  CHECK(out.coarse_check.against.interface_quads == 0);
  // Boundary nodes on the input surface: no worse than the fine mesh's chord error (x 1.5).
  CHECK(out.coarse_check.against.max_boundary_distance <=
        1.5 * out.fine_check.against.max_boundary_distance + 1e-9 * out.coarse_check.against.assembly_diagonal);
  CHECK(std::abs(out.coarse_check.against.volume_deviation_rel) <= 0.01);
  // The bands are checked by the callers; elsewhere the coarse mesh is no worse than the fine
  // one (its columns are the same cells).
  CHECK(c.min_scaled_jacobian >= std::min(0.3, out.fine_check.check.min_scaled_jacobian));
  return out;
}

void print_figures(const std::string& name, const test::DecomposeRun& r, const Meshed& m) {
  const Quality all = quality_of(m.coarse.mesh, -1);
  const Quality band = quality_of(m.coarse.mesh, static_cast<int>(CellKind::kTransition));
  std::cout << name << ": fine " << m.fine.mesh.hexes.size() << " hexes (min SJ " << m.fine_check.check.min_scaled_jacobian
            << "), coarse " << all.hexes << " hexes, " << r.coarse.transitions.size() << " bands, min SJ " << all.min_sj
            << ", >= 0.5 " << all.share_ge_0_5 << "; bands " << band.hexes << " hexes min SJ " << band.min_sj << " >= 0.5 "
            << band.share_ge_0_5 << "; direct " << m.coarse.direct_hexahedra << " ("
            << static_cast<double>(m.coarse.direct_hexahedra) / std::max<std::size_t>(1, all.hexes) << ")\n";
}

}  // namespace

// A flange whose C24 bolt circle sits at a third of a wide outer rim: the column's group takes
// M = 24 k from the rim's size-based count, far above what the material between the bore and
// the bolt circle needs, so a band steps down towards the bore, beside the real meshed
// bolt-hole column, while the rim (same component, beside the column's other side) stays fine:
// the component's revolve material is then two cells (one per piece). (Smaller holes against H
// leave the column's cross-section unmeshable: a column-stage limit, not the band's.) The band
// here costs more hexes than it saves (its rows are thinner than the fine profile's rows and
// the coarse material beyond is only two rows deep): printed, not asserted.
TEST_CASE("coarse flange C24 at a third of the rim: a band beside the meshed bolt-hole column, conformal and complete",
          "[sweep][coarse]") {
  models::PlateParams p;
  p.bore_radius = 10;
  p.pitch_radius = 40;
  p.outer_radius = 120;
  p.thickness = 10;
  p.hole_radius = 3;
  const auto f = models::make_flange(24, 192, 16, p);
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "flange24"));
  INFO(warnings_of(r.coarse));
  REQUIRE(r.coarse.columns.size() == 1);
  REQUIRE(r.coarse.transitions.size() == 1);
  const TransitionBand& band = r.coarse.transitions[0];
  CHECK(band.coarse_divisions < band.fine_divisions);
  CHECK(band.fine_divisions == r.fine.groups.at(0).divisions);
  // The band lies between the bore and the bolt circle.
  for (const EdgeUse& u : band.sides[2])
    for (const Vec2& q : detail::edge_use_points(r.coarse.graph, u)) {
      CHECK(q.x > p.bore_radius);
      CHECK(q.x < p.pitch_radius);
    }
  const Meshed m = mesh_both_and_check(r);
  print_figures("flange C24", r, m);
  const Quality band_q = quality_of(m.coarse.mesh, static_cast<int>(CellKind::kTransition));
  CHECK(band_q.hexes > 0);
  CHECK(band_q.min_sj >= 0.3);
  CHECK(band_q.share_ge_0_5 >= 0.95);
  // Determinism: the same input gives the same mesh.
  const EmrMeshResult again = mesh_emr(r.assembly, r.coarse);
  CHECK(again.mesh.nodes == m.coarse.mesh.nodes);
  CHECK(again.mesh.hexes == m.coarse.mesh.hexes);
}

// hub_casing: the pad column meshes (side-by-side segments), and the coarse mesh is complete
// and conformal across the C10 interface; the hub's band beside the column meets >= 95 % >= 0.5.
TEST_CASE("coarse hub_casing: bands and the meshed pad column in one conformal mesh", "[sweep][coarse]") {
  const test::DecomposeRun r = test::run_decompose_file(test::bundled_example("hub_casing.obj").string());
  INFO(warnings_of(r.coarse));
  REQUIRE(!r.coarse.transitions.empty());
  const Meshed m = mesh_both_and_check(r);
  print_figures("hub_casing", r, m);
  CHECK(m.coarse.mesh.hexes.size() < m.fine.mesh.hexes.size());
  const Quality band_q = quality_of(m.coarse.mesh, static_cast<int>(CellKind::kTransition));
  CHECK(band_q.min_sj >= 0.3);
  CHECK(band_q.share_ge_0_5 >= 0.95);
}

// engine5: the slotted disc's band beside the rim-slot column (its walls end on the free rim
// side: split arc, session 5).
TEST_CASE("coarse engine5: the slotted disc's band with its meshed column", "[sweep][coarse][slow]") {
  const test::DecomposeRun r = test::run_decompose_file(test::bundled_example("engine5.obj").string());
  INFO(warnings_of(r.coarse));
  REQUIRE(!r.coarse.transitions.empty());
  const Meshed m = mesh_both_and_check(r);
  print_figures("engine5", r, m);
  const Quality band_q = quality_of(m.coarse.mesh, static_cast<int>(CellKind::kTransition));
  CHECK(band_q.min_sj >= 0.3);
  CHECK(band_q.share_ge_0_5 >= 0.95);
}

// Scan of plate parameters (hidden): which C24 flanges get a band and mesh whole.
TEST_CASE("coarse flange scan (report)", "[.][report]") {
  struct P { double bore, pitch, outer, thick, hole; int holes; };
  for (const P& q : {P{5, 30, 90, 10, 2.5, 24}, P{5, 25, 80, 10, 2.0, 24}, P{8, 30, 100, 12, 3.0, 24}, P{5, 20, 60, 10, 1.6, 24},
                     P{5, 16, 60, 10, 1.26, 24}, P{10, 40, 120, 10, 3, 24}, P{5, 30, 90, 10, 2.5, 12}}) {
    models::PlateParams p;
    p.bore_radius = q.bore;
    p.pitch_radius = q.pitch;
    p.outer_radius = q.outer;
    p.thickness = q.thick;
    p.hole_radius = q.hole;
    const auto f = models::make_flange(q.holes, 192, 16, p);
    const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "flange"));
    const EmrMeshResult fm = mesh_emr(r.assembly, r.fine);
    const EmrMeshResult cm = mesh_emr(r.assembly, r.coarse);
    std::cout << "bore " << q.bore << " pitch " << q.pitch << " outer " << q.outer << " hole " << q.hole << " C" << q.holes
              << ": H " << r.fine.size_abs << " fine M " << r.fine.groups.at(0).divisions << " unmeshed "
              << fm.unmeshed_cells.size() << "; coarse bands " << r.coarse.transitions.size() << " unmeshed "
              << cm.unmeshed_cells.size() << " hexes " << fm.mesh.hexes.size() << " -> " << cm.mesh.hexes.size() << "\n"
              << warnings_of(r.coarse, &cm);
  }
}
