// Radial columns (issue 8 "radial holes through a casing wall (radial sweep)", "one single
// port (n = 1)"; issue 9 "flanges with ... radial holes"): a ring with n radial ports, whose
// bore and outer face are pseudo-axisymmetric faces pierced by the ports, is one radial column
// of order n from the bore to the outer face (its caps on those faces' lines, the chord-sag
// band of their (r, z) images taken as the line), its sector cut in an angular gap between
// ports, the rest of the ring revolve; it meshes complete, conformal and within the quality
// bounds.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "classify/ported_ring.h"
#include "models/models.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/sweep/mesh_emr.h"

using namespace symhex;

namespace {

struct PortedRing {
  int n, seg, port_seg;
  double port_phase, rotation;
};

std::string describe(const PortedRing& p) {
  return "n = " + std::to_string(p.n) + ", ring " + std::to_string(p.seg) + ", port " + std::to_string(p.port_seg) +
         ", phase " + std::to_string(p.port_phase) + ", rotated " + std::to_string(p.rotation);
}

test::DecomposeRun decompose_ring(const PortedRing& p) {
  const TriangleMesh ring = test::make_ported_ring(p.n, p.seg, p.port_seg, p.port_phase, 50, 60, 60, 5, p.rotation);
  return test::run_decompose(test::make_single_assembly(ring, "ring"), {}, true, false);
}

// Port centres θ = π/n + 2πj/n + rotation, port half-angle asin(rp / r_in) at the bore.
double gap_clearance(const PortedRing& p, double theta0) {
  const double half = std::asin(5.0 / 50.0);
  double worst = 1e300;
  for (int j = 0; j < p.n; ++j) {
    double d = std::remainder(theta0 - (M_PI / p.n + 2 * M_PI * j / p.n + p.rotation), 2 * M_PI);
    worst = std::min(worst, std::abs(d) - half);
  }
  return worst;
}

void check_radial_column(const test::DecomposeRun& r, const PortedRing& p) {
  const Emr& e = r.fine;
  std::string warnings;
  for (const auto& w : e.warnings) warnings += w + "\n";
  INFO(warnings);
  REQUIRE(e.columns.size() == 1);
  const Column& col = e.columns[0];
  INFO(col.note);
  CHECK(col.order == p.n);
  CHECK(col.sweep == SweepKind::kRadial);
  CHECK(col.radial_strip);
  REQUIRE(col.segments.size() == 1);
  // Caps on the bore and the outer face, not on the chord-sag band of their images.
  REQUIRE(col.level_lines.size() == 2);
  const double sag = 60 * (1 - std::cos(M_PI / p.seg)) + 1e-9;
  CHECK(col.level_lines.front() == Approx(50).margin(sag));
  CHECK(col.level_lines.back() == Approx(60).margin(sag));
  // The strip holds the port (z 25-35) with room on both sides.
  CHECK(col.strip_lo < 25);
  CHECK(col.strip_hi > 35);
  // The sector cut in an angular gap between ports.
  CHECK(gap_clearance(p, col.theta0_rad) > 0.05);
  int sectors = 0, residual = 0, revolve = 0;
  for (const auto& c : e.cells) {
    sectors += c.kind == CellKind::kSector;
    residual += c.kind == CellKind::kResidual;
    revolve += c.kind == CellKind::kRevolve;
  }
  CHECK(sectors == 1);
  CHECK(residual == 0);
  CHECK(revolve == 1);
  // Volumes accounted: the cells add up to the ring's volume, each positive.
  double sum = 0;
  for (const auto& c : e.cells) {
    CHECK(c.volume > 0);
    sum += c.volume;
  }
  CHECK(sum == Approx(r.assembly.components[0].mesh.volume()).epsilon(1e-4));
  CHECK(e.volume_fractions.residual == 0);
}

}  // namespace

TEST_CASE("ported rings: one radial column of order n from the bore to the outer face", "[decompose][radial]") {
  // The ported-ring fixtures of the classify tests (ring facets aligned with the ports or not,
  // a port facet in a plane perpendicular to the axis or not), a rotated copy, and n = 5.
  for (const PortedRing& p : {PortedRing{6, 180, 180, M_PI / 180, 0.0}, PortedRing{6, 180, 24, 0.0, 0.0},
                              PortedRing{4, 120, 20, 0.1, 0.0}, PortedRing{6, 96, 32, M_PI / 32, 0.3},
                              PortedRing{5, 96, 32, 0.0, 0.0}}) {
    INFO(describe(p));
    check_radial_column(decompose_ring(p), p);
  }
}

TEST_CASE("a single radial port (n = 1) is one 360 degree radial column", "[decompose][radial]") {
  const PortedRing p{1, 180, 48, M_PI / 48, 0.0};
  INFO(describe(p));
  check_radial_column(decompose_ring(p), p);
}

namespace {

// Complete and conformal always; the quality bounds (min scaled Jacobian >= 0.3, >= 95 % at
// least 0.5) only when `quality`.
void check_ring_mesh(const PortedRing& p, bool quality) {
  INFO(describe(p));
  const test::DecomposeRun r = decompose_ring(p);
  const EmrMeshResult m = mesh_emr(r.assembly, r.fine, {});
  std::string warnings;
  for (const auto& w : m.warnings) warnings += w + "\n";
  INFO(warnings);
  CHECK(m.unmeshed_cells.empty());
  const CheckAgainstResult c = check_hex_mesh_against(m.mesh, r.assembly, {});
  INFO("hexes " << c.check.hexahedra << " min SJ " << c.check.min_scaled_jacobian << " >= 0.5 "
                << c.check.share_scaled_jacobian_ge_0_5 << " volume " << c.against.volume_deviation_rel);
  CHECK(c.check.inverted == 0);
  CHECK(c.check.duplicate_nodes == 0);
  CHECK(c.check.overused_faces == 0);
  CHECK(c.check.open_boundary_edges == 0);
  CHECK(c.check.pieces == 1);
  CHECK(c.against.interface_quads == 0);
  int M = 0;
  for (auto d : m.group_divisions) M = std::max(M, static_cast<int>(d));
  const double deficit = std::max(std::pow(2 * M_PI / std::max(M, 1), 2) / 6, std::pow(2 * M_PI / p.seg, 2) / 6);
  CHECK(std::abs(c.against.volume_deviation_rel) <= std::max(0.01, deficit));
  if (quality) {
    CHECK(c.check.min_scaled_jacobian >= 0.3);
    CHECK(c.check.share_scaled_jacobian_ge_0_5 >= 0.95);
  }
}

const PortedRing kMeshedRings[] = {{4, 120, 20, 0.1, 0.0}, {5, 96, 32, 0.0, 0.0}, {6, 180, 180, M_PI / 180, 0.0}};

}  // namespace

TEST_CASE("ported rings (C4, C5, C6) mesh complete and conformal, volume within the chord deficit", "[decompose][radial][mesh]") {
  for (const PortedRing& p : kMeshedRings) check_ring_mesh(p, false);
}

// Measured (session 6, default size), min scaled Jacobian before / after the column mesher
// maps the cross-section onto each layer by conformal arc length (the outer cap row is pieced
// at the port's footprint vertices, so by node index the section was squeezed there) and
// blends loops by similarity + improvement: C4 0.238 (94.99 % >= 0.5) / 0.500 (99.9 %),
// C5 0.412 / 0.505, C6 0.272 / 0.414 (99.2 %), the single port (n = 1) 0.457 / 0.502.
TEST_CASE("ported rings mesh within the quality bounds, and a single port meshes", "[decompose][radial][mesh]") {
  for (const PortedRing& p : kMeshedRings) check_ring_mesh(p, true);
  check_ring_mesh({1, 180, 48, M_PI / 48, 0.0}, true);
}

TEST_CASE("engine5: the casing's radial port column is one C6 column and is meshed", "[decompose][radial][mesh][slow]") {
  const test::DecomposeRun r = test::run_decompose_file(test::bundled_example("engine5.obj").string(), {}, true, false);
  const Column* port = nullptr;
  for (const Column& c : r.fine.columns)
    if (c.sweep == SweepKind::kRadial) port = &c;
  REQUIRE(port != nullptr);
  INFO(port->note);
  CHECK(port->order == 6);
  CHECK(port->segments.size() == 1);
  REQUIRE(port->level_lines.size() == 2);
  CHECK(port->level_lines.front() == Approx(100).margin(1e-9));
  CHECK(port->level_lines.back() == Approx(110).margin(1e-9));
  for (const auto& c : r.fine.cells) CHECK(c.kind != CellKind::kResidual);
  const EmrMeshResult m = mesh_emr(r.assembly, r.fine, {});
  std::string warnings;
  for (const auto& w : m.warnings) warnings += w + "\n";
  INFO(warnings);
  for (auto cell : m.unmeshed_cells) CHECK(r.fine.cells[cell].column != port->id);
  const CheckAgainstResult c = check_hex_mesh_against(m.mesh, r.assembly, {});
  CHECK(c.check.inverted == 0);
  CHECK(c.check.overused_faces == 0);
  CHECK(c.check.min_scaled_jacobian >= 0.3);
}
