// Imprints tracked through decomposition (issue 7 item 3): attach_imprints puts each
// interface's boundary curves on the EMR cells of both sides, and emr.json carries them.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/decompose/attach_imprints.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/io/read_assembly.h"
#include "symhex/io/write_emr.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;

namespace {

struct Pipeline {
  Assembly assembly;
  ClassifyResult cls;
  MeridianArrangement arr;
  InterfaceResult interfaces;
  Emr emr;
  std::vector<std::string> names;
  std::vector<std::string> warnings;
};

Pipeline run_pipeline(const std::string& example, InterfaceMethod method) {
  Pipeline p;
  p.assembly = read_assembly({test::bundled_example(example).string()});
  p.cls = classify_assembly(p.assembly, Axis{}, {}, {});
  p.arr = build_meridian_arrangement(p.assembly, p.cls.axis, make_meridian_inputs(p.cls));
  InterfaceOptions io;
  io.method = method;
  p.interfaces = find_interfaces(p.assembly, p.cls, p.arr, io);
  p.emr = decompose_assembly(p.assembly, p.cls, p.arr, {});
  for (const auto& c : p.assembly.components) p.names.push_back(c.name);
  p.warnings = attach_imprints(p.emr, p.interfaces, p.names);
  return p;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + d * t));
}

// Independent of attach_imprints: the distance of p to the nearest edge of the cell's regions.
double distance_to_cell_boundary(const Emr& emr, std::int32_t cell, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::int32_t r : emr.cells[cell].regions)
    for (const auto& loop : emr.graph.regions[r].loops)
      for (const EdgeUse& u : loop) {
        const CellEdge& e = emr.graph.edges[u.edge];
        std::vector<Vec2> run{emr.graph.vertices[e.vertices[0]]};
        run.insert(run.end(), e.shape.begin(), e.shape.end());
        run.push_back(emr.graph.vertices[e.vertices[1]]);
        for (std::size_t k = 0; k + 1 < run.size(); ++k) best = std::min(best, segment_distance(p, run[k], run[k + 1]));
      }
  return best;
}

// θ of p in [theta0, theta0 + 2π).
double theta_from(const CylindricalFrame& f, const Vec3& p, double theta0) {
  double t = std::fmod(f.to_cylindrical(p).theta - theta0, 2 * M_PI);
  if (t < 0) t += 2 * M_PI;
  return t;
}

// Every curve of interface `i` is attached on both sides, on the boundary of the holding cell
// (within the contact tolerance), and a sector cell's copy lies in its column's master sector.
void check_interface_attached(const Pipeline& p, std::size_t i) {
  const Interface3D& in = p.interfaces.interfaces[i];
  const double tol = p.interfaces.contact_tolerance_abs;
  const CylindricalFrame frame(p.emr.axis);
  for (int side = 0; side < 2; ++side) {
    INFO("side " << side << " ('" << p.names[in.components[side]] << "')");
    std::size_t curves = 0;
    for (const CellImprint& ci : p.emr.imprints) {
      if (ci.interface != static_cast<std::int32_t>(i) || ci.component != in.components[side]) continue;
      const EmrCell& cell = p.emr.cells[ci.cell];
      INFO("cell " << ci.cell << " kind " << cell_kind_name(cell.kind));
      CHECK(ci.other_component == in.components[1 - side]);
      CHECK(ci.order == in.order);
      CHECK(ci.max_boundary_distance_abs <= tol);
      curves += ci.points.size();
      for (std::size_t k = 0; k < ci.rz.size(); ++k) {
        REQUIRE(ci.points[k].size() == ci.rz[k].size());
        for (std::size_t q = 0; q < ci.rz[k].size(); ++q) {
          // The 3D point is the (r, z) point at some θ.
          const Cylindrical c = frame.to_cylindrical(ci.points[k][q]);
          CHECK(std::fabs(c.r - ci.rz[k][q].x) <= 1e-9 * (1 + c.r));
          CHECK(std::fabs(c.z - ci.rz[k][q].y) <= 1e-9 * (1 + std::fabs(c.z)));
        }
      }
      if (cell.kind == CellKind::kSector) {
        const Column& col = p.emr.columns[cell.column];
        CHECK(ci.column == col.id);
        CHECK(ci.in_sector);
        const double sector = 2 * M_PI / std::max(col.order, 1);
        for (const auto& curve : ci.points)
          for (const Vec3& v : curve) {
            const double r = frame.to_cylindrical(v).r;
            double t = theta_from(frame, v, col.theta0_rad);
            if (t > 2 * M_PI - tol / r) t -= 2 * M_PI;  // on the θ0 cut from below
            CHECK(t >= -tol / r);
            CHECK(t <= sector + tol / r);
          }
      }
    }
    // Each curve of the interface touches at least one cell of this side.
    CHECK(curves >= in.imprints.size());
  }
}

}  // namespace

TEST_CASE("hub_casing: the C10 pads' imprints attach to the C10 column's sector cells of the hub and of the casing",
          "[interfaces][imprints]") {
  const Pipeline p = run_pipeline("hub_casing.obj", InterfaceMethod::kNef);
  for (const auto& w : p.warnings) WARN(w);
  CHECK(p.warnings.empty());
  const double tol = p.interfaces.contact_tolerance_abs;
  int pads = -1;
  for (std::size_t i = 0; i < p.interfaces.interfaces.size(); ++i) {
    const Interface3D& in = p.interfaces.interfaces[i];
    if (in.method != "meridian" && in.order == 10 && in.cls == "axisymmetric-cyclic") pads = static_cast<int>(i);
  }
  REQUIRE(pads >= 0);
  const Interface3D& in = p.interfaces.interfaces[pads];
  REQUIRE(in.imprints.size() == 2);  // pad outline and its pocket, one sector
  check_interface_attached(p, pads);
  // Both sides are sector cells of the one C10 column: the pads' column runs through the hub
  // into the casing (its caps are free surfaces), so the casing bore under the pads is cut
  // into the column's cells too.
  REQUIRE(p.emr.columns.size() == 1);
  const Column& col = p.emr.columns[0];
  for (int side = 0; side < 2; ++side) {
    INFO("side " << side);
    std::set<std::int32_t> cells;
    for (const CellImprint& ci : p.emr.imprints)
      if (ci.interface == pads && ci.component == in.components[side]) {
        cells.insert(ci.cell);
        CHECK(p.emr.cells[ci.cell].kind == CellKind::kSector);
        CHECK(p.emr.cells[ci.cell].column == col.id);
      }
    REQUIRE(!cells.empty());
    // Independent of attach_imprints: every (r, z) point of each imprint curve lies on an edge
    // of one of the cells it was attached to, within the contact tolerance.
    double worst = 0;
    for (const ImprintCurve& curve : in.imprints)
      for (const Vec2& q : curve.rz) {
        double best = std::numeric_limits<double>::infinity();
        for (std::int32_t c : cells) best = std::min(best, distance_to_cell_boundary(p.emr, c, q));
        worst = std::max(worst, best);
      }
    CHECK(worst <= tol);
  }
}

TEST_CASE("discs C10/C4: the cyclic-cyclic imprints attach to the merged C2 column's cells of both discs",
          "[interfaces][imprints]") {
  const Pipeline p = run_pipeline("discs_c10_c4.obj", InterfaceMethod::kPredicates);
  for (const auto& w : p.warnings) WARN(w);
  REQUIRE(p.emr.columns.size() == 1);
  const Column& col = p.emr.columns[0];
  REQUIRE(col.order == 2);
  int found = 0;
  for (std::size_t i = 0; i < p.interfaces.interfaces.size(); ++i) {
    const Interface3D& in = p.interfaces.interfaces[i];
    if (in.method == "meridian") continue;
    INFO("interface " << i << " " << in.cls << " order " << in.order);
    ++found;
    CHECK(in.order == 2);
    check_interface_attached(p, i);
    std::set<std::int32_t> in_column;
    for (const CellImprint& ci : p.emr.imprints)
      if (ci.interface == static_cast<std::int32_t>(i) && p.emr.cells[ci.cell].column == col.id)
        in_column.insert(ci.component);
    CHECK(in_column.size() == 2);  // both discs' cells of the C2 column hold it
  }
  CHECK(found >= 1);
}

TEST_CASE("emr.json carries the attached imprints", "[interfaces][imprints]") {
  const Pipeline p = run_pipeline("hub_casing.obj", InterfaceMethod::kPredicates);
  REQUIRE(!p.emr.imprints.empty());
  const auto j = nlohmann::json::parse(emr_json(p.emr, p.names));
  REQUIRE(j.contains("imprints"));
  REQUIRE(j["imprints"].size() == p.emr.imprints.size());
  for (std::size_t k = 0; k < p.emr.imprints.size(); ++k) {
    const auto& ji = j["imprints"][k];
    const CellImprint& ci = p.emr.imprints[k];
    CHECK(ji["interface"].get<int>() == ci.interface);
    CHECK(ji["cell"].get<int>() == ci.cell);
    CHECK(ji["component"].get<int>() == ci.component);
    CHECK(ji["in_sector"].get<bool>() == ci.in_sector);
    REQUIRE(ji["curves"].size() == ci.points.size());
    for (std::size_t c = 0; c < ci.points.size(); ++c) {
      CHECK(ji["curves"][c]["points"].size() == ci.points[c].size());
      CHECK(ji["curves"][c]["rz"].size() == ci.rz[c].size());
    }
  }
}

TEST_CASE("symhex decompose attaches the imprints in emr.json", "[interfaces][imprints][cli]") {
  const auto dir = test::fresh_dir("decompose_imprints");
  const auto res = test::run_symhex(
      {"decompose", test::bundled_example("hub_casing.obj").string(), "--out", dir.string(), "--quiet"});
  INFO(res.err);
  REQUIRE(res.exit_code == 0);
  const auto emr = nlohmann::json::parse(test::read_text(dir / "emr.json"));
  REQUIRE(emr.contains("imprints"));
  REQUIRE(!emr["imprints"].empty());
  std::set<int> components;
  for (const auto& i : emr["imprints"]) {
    CHECK(i["in_sector"].get<bool>());
    CHECK(i["order"].get<int>() == 10);
    CHECK(!i["curves"].empty());
    components.insert(i["component"].get<int>());
  }
  CHECK(components.size() == 2);  // hub and casing
  const auto report = nlohmann::json::parse(test::read_text(dir / "report.json"));
  CHECK(report["timings"].contains("imprints"));
}

// "Tracked through decomposition" for the mesher: the hex mesh's quads shared by hub and casing
// hexes cover the pads' contact (its area is already the whole turn: area × order).
TEST_CASE("hub_casing mesh: the interface quads between hub and casing cover the imprinted area", "[interfaces][imprints][cli]") {
  const auto dir = test::fresh_dir("mesh_imprints");
  const auto ires = test::run_symhex(
      {"interfaces", test::bundled_example("hub_casing.obj").string(), "--out", (dir / "i").string(), "--quiet"});
  REQUIRE(ires.exit_code == 0);
  const auto report = nlohmann::json::parse(test::read_text(dir / "i" / "report.json"));
  double area = 0;
  for (const auto& i : report["interfaces"])
    if (i["order"].get<int>() == 10) area += i["area"].get<double>();
  REQUIRE(area > 0);
  const auto mres = test::run_symhex({"mesh", test::bundled_example("hub_casing.obj").string(), "--out",
                                      (dir / "m").string(), "--quiet", "--no-check"});
  INFO(mres.err);
  REQUIRE(mres.exit_code == 0);
  const auto py = test::run_python((test::source_dir() / "tests/interfaces/interface_quads.py").string(),
                                   {(dir / "m" / "mesh.vtu").string()});
  INFO(py.err);
  REQUIRE(py.exit_code == 0);
  int quads = 0;
  double quad_area = 0;
  REQUIRE(std::sscanf(py.out.c_str(), "%d %lf", &quads, &quad_area) == 2);
  CHECK(quads > 0);
  CHECK(std::fabs(quad_area - area) <= 0.02 * area);
}
