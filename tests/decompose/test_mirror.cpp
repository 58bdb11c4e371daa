// The mirror test and reflected columns (issue 8 items 2, 3, 5; docs/emr.md "Reflection"):
// a sector column is reflected only when its geometry is symmetric under reflection in the
// sector's mid-plane (and its cut), checked on the input triangles, never assumed from the order.
#include <catch2/catch.hpp>

#include <cmath>
#include <nlohmann/json.hpp>

#include "decompose/test_mirror_symmetry.h"
#include "models/models.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/io/write_emr.h"

using namespace symhex;

namespace {

constexpr double kTwoPi = 2 * M_PI;

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

// Plate r 15-90 (z 0-12) with a hub r 15-35 up to z 40 and `n` bolt holes r 6 on the 65
// circle (the bundled flange's shape); `extra` > 0 adds a second hole of that radius 15°
// after each bolt hole (a pattern without mirror symmetry).
TriangleMesh make_flange(int n, double extra = 0) {
  using namespace models;
  Polygon2 plate, hub;
  plate.outer = make_regular_polygon({0, 0}, 90, 180);
  plate.holes.push_back(make_regular_polygon({0, 0}, 15, 180));
  for (int j = 0; j < n; ++j) {
    const double t = division_angle(j, n);
    plate.holes.push_back(make_regular_polygon({65 * std::cos(t), 65 * std::sin(t)}, 6, 72));
    if (extra > 0) {
      const double u = t + 15 * M_PI / 180;
      plate.holes.push_back(make_regular_polygon({65 * std::cos(u), 65 * std::sin(u)}, extra, 72));
    }
  }
  hub.outer = make_regular_polygon({0, 0}, 35, 180);
  hub.holes.push_back(make_regular_polygon({0, 0}, 15, 180));
  return extrude_layers({{plate, 0, 12}, {hub, 12, 40}});
}

const Column* only_sector_column(const Emr& e) {
  const Column* found = nullptr;
  int count = 0;
  for (const Column& c : e.columns) {
    bool sector = !c.segments.empty();
    for (const ColumnSegment& s : c.segments) sector = sector && e.cells[s.cell].kind == CellKind::kSector;
    if (sector) {
      found = &c;
      ++count;
    }
  }
  return count == 1 ? found : nullptr;
}

}  // namespace

TEST_CASE("mirror test: a flange with n bolt holes is reflected (half-sector master, multiplier 2)", "[decompose][mirror]") {
  for (int n : {6, 8}) {
    INFO("n = " << n);
    DecomposeOptions o;
    o.reflection_may_raise_divisions = true;
    const auto run = test::run_decompose(test::make_single_assembly(make_flange(n), "flange"), o, true, true);
    for (const Emr* e : {&run.fine, &run.coarse}) {
      INFO(to_string(e->intent));
      const Column* col = only_sector_column(*e);
      REQUIRE(col != nullptr);
      CHECK(col->order == n);
      CHECK(col->reflected);
      CHECK(std::abs(wrap(col->mirror_theta_rad - col->theta0_rad) - M_PI / n) < 1e-12);
      const AngularGroup& g = e->groups.at(col->angular_group);
      CHECK(g.multiplier == 2);
      CHECK(g.divisions % (2 * n) == 0);
      // The mirror plane is a node of the group's list (the half sector holds M / 2n intervals).
      const double j = (col->mirror_theta_rad - g.phase_rad) / (kTwoPi / g.divisions);
      CHECK(std::abs(j - std::round(j)) < 1e-9);
      CHECK(col->note.find(": symmetric") != std::string::npos);
      // emr.json: reflected with the mirror plane, the half-sector master, the transform.
      const auto j_emr = nlohmann::json::parse(emr_json(*e, {"flange"}));
      const auto& cj = j_emr["columns"][col->id];
      CHECK(cj["reflected"] == true);
      CHECK(cj["mirror_theta"].get<double>() == Approx(col->mirror_theta_rad));
      CHECK(cj["master_theta"][1].get<double>() - cj["master_theta"][0].get<double>() == Approx(M_PI / n));
      bool listed = false;
      for (const auto& t : j_emr["transforms"])
        if (t.contains("column") && t["column"] == col->id) {
          listed = t.contains("reflection") && t["reflection"]["theta"].get<double>() == Approx(col->mirror_theta_rad);
          CHECK(t["rotations"].size() == static_cast<std::size_t>(n - 1));
        }
      CHECK(listed);
    }
  }
}

TEST_CASE("mirror test: the internal switch keeps every column unreflected and the multiplier 1", "[decompose][mirror]") {
  DecomposeOptions o;
  o.allow_reflection = false;
  const auto run = test::run_decompose(test::make_single_assembly(make_flange(8), "flange"), o, true, false);
  const Column* col = only_sector_column(run.fine);
  REQUIRE(col != nullptr);
  CHECK_FALSE(col->reflected);
  CHECK(run.fine.groups.at(col->angular_group).multiplier == 1);
  // Reflection only raises M_g to a multiple of 2n: the same size otherwise.
  DecomposeOptions raise;
  raise.reflection_may_raise_divisions = true;
  const auto on = test::run_decompose(test::make_single_assembly(make_flange(8), "flange"), raise, true, false);
  const Column* c2 = only_sector_column(on.fine);
  REQUIRE(c2 != nullptr);
  const int m_off = run.fine.groups.at(col->angular_group).divisions, m_on = on.fine.groups.at(c2->angular_group).divisions;
  CHECK(m_on >= m_off);
  CHECK(m_on - m_off < 16);
  CHECK(std::abs(c2->theta0_rad - col->theta0_rad) < 1e-12);
}

TEST_CASE("mirror test: by default a group is reflected only when its M_g already holds the mirror planes", "[decompose][mirror]") {
  // H = 6: M_g = 96 = 12 x 8 (even per sector): reflected, the same 96 divisions as unreflected.
  // H = 8: M_g = 72 = 9 x 8: symmetric but not reflected (raising M_g would change the mesh).
  const Assembly a = test::make_single_assembly(make_flange(8), "flange");
  for (double h : {6.0, 8.0}) {
    INFO("H = " << h);
    DecomposeOptions o, off;
    o.size_abs = off.size_abs = h;
    off.allow_reflection = false;
    const auto on = test::run_decompose(a, o, true, true), un = test::run_decompose(a, off, true, true);
    for (int intent = 0; intent < 2; ++intent) {
      const Emr& e = intent == 0 ? on.fine : on.coarse;
      const Emr& f = intent == 0 ? un.fine : un.coarse;
      INFO(to_string(e.intent));
      const Column* col = only_sector_column(e);
      REQUIRE(col != nullptr);
      const AngularGroup& g = e.groups.at(col->angular_group);
      CHECK(col->reflected == (h == 6.0));
      CHECK(g.multiplier == (h == 6.0 ? 2 : 1));
      CHECK(g.divisions == f.groups.at(only_sector_column(f)->angular_group).divisions);
      CHECK(e.transitions.size() == f.transitions.size());
      CHECK(col->note.find(": symmetric") != std::string::npos);
      if (h == 8.0) CHECK(col->note.find("symmetric but not reflected") != std::string::npos);
    }
  }
}

TEST_CASE("mirror test: a cyclic pattern without mirror symmetry is not reflected", "[decompose][mirror]") {
  // Each bolt hole has a smaller hole 15° after it: C8, axial, sweepable, but chiral.
  DecomposeOptions o;
  o.reflection_may_raise_divisions = true;
  const auto run = test::run_decompose(test::make_single_assembly(make_flange(8, 3.0), "flange"), o, true, false);
  const Column* col = only_sector_column(run.fine);
  REQUIRE(col != nullptr);
  CHECK(col->order == 8);
  CHECK_FALSE(col->reflected);
  CHECK(run.fine.groups.at(col->angular_group).multiplier == 1);
  CHECK(col->note.find("not symmetric") != std::string::npos);
}

TEST_CASE("mirror test: holes with their axes tilted tangentially fail on the geometry", "[decompose][mirror]") {
  // 8 holes r 5 on the 65 circle through a plate z 0-12, each axis tilted by 20° towards +θ:
  // C8 under rotation, not under any reflection. The column is given by hand (decomposition
  // would call the drifting holes twisted and leave them residual before any mirror test).
  using namespace models;
  TriangleMesh plate = make_annulus(40, 90, 0, 12, 180);
  std::vector<TriangleMesh> holes;
  for (int j = 0; j < 8; ++j) {
    TriangleMesh h = rotate(make_cylinder(5, -8, 20, 48), Axis{{0, 0, 6}, {1, 0, 0}}, 20 * M_PI / 180);
    holes.push_back(rotate(translate(h, {65, 0, 0}), Axis{}, division_angle(j, 8)));
  }
  Assembly a = test::make_single_assembly(subtract(plate, merge_meshes(holes)), "tilted");
  const Tolerance tol(a.bbox());
  const CylindricalFrame frame{Axis{}};
  Column col;
  col.order = 8;
  col.theta0_rad = M_PI / 8;
  col.strip_lo = 50;
  col.strip_hi = 80;
  col.level_lines = {0, 12};
  col.components = {0};
  detail::SurfaceDistanceCache surfaces(a);
  const auto mid = detail::test_mirror_symmetry(a, frame, col, col.theta0_rad + M_PI / 8, tol.contact_abs(), surfaces);
  CHECK_FALSE(mid.passed);
  CHECK(mid.samples > 100);
  CHECK(mid.worst_abs > 10 * tol.contact_abs());  // the tilt moves the walls by ~2 mm
  // The same plate with straight holes passes at the same planes.
  std::vector<TriangleMesh> straight;
  for (int j = 0; j < 8; ++j) straight.push_back(rotate(translate(make_cylinder(5, -8, 20, 48), {65, 0, 0}), Axis{}, division_angle(j, 8)));
  Assembly b = test::make_single_assembly(subtract(plate, merge_meshes(straight)), "straight");
  detail::SurfaceDistanceCache sb(b);
  const auto ok = detail::test_mirror_symmetry(b, frame, col, col.theta0_rad + M_PI / 8, tol.contact_abs(), sb);
  CHECK(ok.passed);
  CHECK(ok.worst_abs < 0.1 * tol.contact_abs());
}

TEST_CASE("mirror test: reflected columns of the bundled flange, hub_casing and discs", "[decompose][mirror]") {
  // flange: the C8 bolt-hole column; hub_casing: the C10 pad column (pads and pockets are
  // symmetric about their mid-planes); discs: the merged C2 column is not (the C10 and C4
  // holes' mirror planes do not coincide). With M_g raised where needed (flange 88 -> 96,
  // hub_casing 90 -> 100); by default (M_g 88 = 11 x 8, 90 = 9 x 10) none is reflected.
  DecomposeOptions o;
  o.reflection_may_raise_divisions = true;
  struct Case {
    const char* file;
    int order;
    bool reflected;
  };
  for (const Case& k : {Case{"flange.obj", 8, true}, Case{"hub_casing.obj", 10, true}, Case{"discs_c10_c4.obj", 2, false}}) {
    INFO(k.file);
    const auto run = test::run_decompose_file(test::bundled_example(k.file).string(), o, true, true);
    const auto dflt = test::run_decompose(run.assembly, {}, true, false);
    const Column* dc = only_sector_column(dflt.fine);
    REQUIRE(dc != nullptr);
    CHECK_FALSE(dc->reflected);
    CHECK((dc->note.find("symmetric but not reflected") != std::string::npos) == k.reflected);
    for (const Emr* e : {&run.fine, &run.coarse}) {
      INFO(to_string(e->intent));
      const Column* col = only_sector_column(*e);
      REQUIRE(col != nullptr);
      CHECK(col->order == k.order);
      CHECK(col->reflected == k.reflected);
      CHECK(e->groups.at(col->angular_group).multiplier % 2 == (k.reflected ? 0 : 1));
      if (k.reflected) CHECK(e->groups.at(col->angular_group).divisions % (2 * k.order) == 0);
    }
  }
}

TEST_CASE("mirror test: engine5's rim slots, flange-ring bolts and (when sweepable) ports are reflected", "[decompose][mirror][slow]") {
  // The C20 rim slots, the C12 bolt holes and the C6 radial ports are all symmetric about their
  // mid-planes; a residual column (the ports while their column is not sweepable) is not tested.
  DecomposeOptions o;
  o.reflection_may_raise_divisions = true;
  const auto run = test::run_decompose_file(test::bundled_example("engine5.obj").string(), o, true, false);
  int sectors = 0;
  for (const Column& c : run.fine.columns) {
    INFO("column " << c.id << " C" << c.order << ": " << c.note);
    bool sector = !c.segments.empty();
    for (const ColumnSegment& s : c.segments) sector = sector && run.fine.cells[s.cell].kind == CellKind::kSector;
    CHECK(c.reflected == sector);
    if (c.order == 20 || c.order == 12) CHECK(sector);
    if (c.reflected) CHECK(run.fine.groups.at(c.angular_group).divisions % (2 * c.order) == 0);
    sectors += sector ? 1 : 0;
  }
  CHECK(sectors >= 2);
}
