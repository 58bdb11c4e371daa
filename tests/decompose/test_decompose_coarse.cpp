// Coarse intent: transition bands placed by the decomposition beside columns (DESIGN.md §2
// Transitions, docs/transitions.md "Bands in the decomposition").
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "decompose/decompose_detail.h"
#include "decompose/plan_transition_bands.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"
#include "symhex/sweep/mesh_transition_band.h"

using namespace symhex;

namespace {

using Run = test::DecomposeRun;

Run decompose_both(const std::string& path, double size = 0) {
  DecomposeOptions o;
  o.size_abs = size;
  return test::run_decompose_file(path, o);
}

int size_count(double r_max, double H) { return std::max(8, 4 * static_cast<int>(std::ceil(2 * M_PI * r_max / H / 4.0))); }

double group_r_max(const Emr& e, std::int32_t group) {
  double m = 0;
  for (auto c : e.groups[group].cells)
    for (auto r : e.cells[c].regions)
      for (const auto& loop : e.graph.regions[r].loops)
        for (const Vec2& p : detail::loop_points(e.graph, loop)) m = std::max(m, p.x);
  return m;
}

bool has_warning(const Emr& e, const std::string& text) {
  for (const auto& w : e.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

/// What every band of a coarse EMR must satisfy.
void check_bands(const Emr& e) {
  const CellGraph& g = e.graph;
  for (std::size_t b = 0; b < e.transitions.size(); ++b) {
    const TransitionBand& t = e.transitions[b];
    INFO("band " << b);
    REQUIRE(t.cell >= 0);
    const EmrCell& cell = e.cells[t.cell];
    CHECK(cell.kind == CellKind::kTransition);
    CHECK(cell.transition == static_cast<std::int32_t>(b));
    CHECK(cell.volume > 0);
    REQUIRE(cell.regions.size() == 1);
    CHECK(cell.regions.front() == t.region);
    // Four sides, concatenating to the region's loop (up to rotation).
    std::vector<EdgeUse> walk;
    for (const auto& s : t.sides) {
      REQUIRE(!s.empty());
      walk.insert(walk.end(), s.begin(), s.end());
    }
    const auto& loop = g.regions[t.region].loops.at(0);
    REQUIRE(walk.size() == loop.size());
    std::size_t shift = 0;
    while (shift < loop.size() && loop[shift].edge != walk[0].edge) ++shift;
    REQUIRE(shift < loop.size());
    for (std::size_t i = 0; i < walk.size(); ++i) CHECK(loop[(shift + i) % loop.size()].edge == walk[i].edge);
    // Caps are free surface, or (stacked components) an interface with the next band of its stack.
    for (int k : {1, 3})
      for (const EdgeUse& u : t.sides[k]) {
        bool shared = false;
        for (auto o : t.stack)
          if (o != static_cast<std::int32_t>(b))
            for (int j : {1, 3})
              for (const EdgeUse& v : e.transitions[o].sides[j]) shared = shared || v.edge == u.edge;
        CHECK((g.edges[u.edge].role == CellEdgeRole::kBoundary || shared));
      }
    if (!t.stack.empty()) CHECK(std::find(t.stack.begin(), t.stack.end(), static_cast<std::int32_t>(b)) != t.stack.end());
    // Groups and counts: M_fine = 2^b 3^a M_coarse, the coarse side never finer than the size asks.
    REQUIRE(t.fine_group >= 0);
    REQUIRE(t.coarse_group >= 0);
    CHECK(t.fine_group != t.coarse_group);
    CHECK(cell.angular_group == t.fine_group);
    CHECK(e.groups[t.fine_group].divisions == t.fine_divisions);
    CHECK(e.groups[t.coarse_group].divisions == t.coarse_divisions);
    CHECK(e.groups[t.coarse_group].lcm == 1);
    CHECK(e.groups[t.coarse_group].phase_rad == e.groups[t.fine_group].phase_rad);
    REQUIRE(t.coarse_divisions > 0);
    CHECK(t.fine_divisions % t.coarse_divisions == 0);
    const int ratio = std::accumulate(t.steps.begin(), t.steps.end(), 1, std::multiplies<int>());
    CHECK(ratio == t.fine_divisions / t.coarse_divisions);
    CHECK(t.steps == plan_transition_steps(t.fine_divisions, t.coarse_divisions));
    CHECK(t.coarse_divisions <= size_count(group_r_max(e, t.coarse_group), e.size_abs));
    CHECK(t.fine_divisions > size_count(group_r_max(e, t.coarse_group), e.size_abs));
    // Graded rows: steps + 2 rows, increasing.
    REQUIRE(t.row_fractions.size() == t.steps.size() + 3);
    CHECK(t.row_fractions.front() == 0.0);
    CHECK(t.row_fractions.back() == 1.0);
    for (std::size_t i = 1; i < t.row_fractions.size(); ++i) CHECK(t.row_fractions[i] > t.row_fractions[i - 1]);
    // No cell of the coarse group shares an edge with a cell of the fine group other than
    // across this kind of band's coarse side.
  }
  const VolumeFractions& vf = e.volume_fractions;
  CHECK(vf.axisymmetric + vf.cyclic + vf.transition + vf.residual == Approx(1.0).epsilon(1e-9));
  if (!e.transitions.empty()) CHECK(vf.transition > 0);
  // Groups are closed: a region's neighbours across any edge are in its group, except across
  // the coarse sides of bands.
  std::set<std::int32_t> coarse_edges;
  for (const auto& t : e.transitions)
    for (const EdgeUse& u : t.sides[2]) coarse_edges.insert(u.edge);
  std::vector<std::vector<std::int32_t>> edge_regions(g.edges.size());
  for (std::size_t r = 0; r < g.regions.size(); ++r)
    for (const auto& loop : g.regions[r].loops)
      for (const EdgeUse& u : loop) edge_regions[u.edge].push_back(static_cast<std::int32_t>(r));
  for (std::size_t ed = 0; ed < g.edges.size(); ++ed) {
    if (edge_regions[ed].size() != 2 || coarse_edges.count(static_cast<std::int32_t>(ed))) continue;
    const auto a = e.cells[g.regions[edge_regions[ed][0]].cell].angular_group;
    const auto b = e.cells[g.regions[edge_regions[ed][1]].cell].angular_group;
    CHECK(a == b);
  }
}

double total_volume(const Emr& e) {
  double v = 0;
  for (const auto& c : e.cells) v += c.volume;
  return v;
}

}  // namespace

TEST_CASE("grade_band_rows: fine buffer, template rows 1.5 of their fine edge, half a coarse edge", "[decompose]") {
  const auto f = detail::grade_band_rows({2, 3}, 1.0);
  // rows 1, 1.5, 3, 0.5 * 6 = 3: total 8.5
  REQUIRE(f.size() == 5);
  CHECK(f[1] == Approx(1 / 8.5));
  CHECK(f[2] == Approx(2.5 / 8.5));
  CHECK(f[3] == Approx(5.5 / 8.5));
  CHECK(f[4] == 1.0);
  CHECK(detail::measure_band_thickness({2, 3}, 1.0) == Approx(8.5));
  CHECK(detail::measure_band_thickness({}, 2.0) == Approx(3.0));
  // Thinner than graded: the buffer rows give way first (down to 0.35), the templates keep 1.5.
  // Buffers 1 + 3 = 4, templates 4.5: at 4.5 + 0.35 * 4 = 5.9 the templates are whole.
  const auto g = detail::grade_band_rows({2, 3}, 1.0, 5.9);
  REQUIRE(g.size() == 5);
  CHECK(g[1] * 5.9 == Approx(0.35));
  CHECK((g[2] - g[1]) * 5.9 == Approx(1.5));
  CHECK((g[3] - g[2]) * 5.9 == Approx(3.0));
  CHECK((1 - g[3]) * 5.9 == Approx(1.05));
  // Then the templates, to one fine edge: 3 + 1.4 = 4.4 is the least thickness.
  CHECK(detail::measure_min_band_thickness({2, 3}, 1.0) == Approx(4.4));
  const auto m = detail::grade_band_rows({2, 3}, 1.0, 4.4);
  CHECK((m[2] - m[1]) * 4.4 == Approx(1.0));
  CHECK((m[3] - m[2]) * 4.4 == Approx(2.0));
  // Growth: across r outward the fine edge grows with the radius, so rows are taller.
  const double r0 = 10;
  const auto o = detail::grade_band_rows({3}, 1.0, 0, 1 / r0);
  const double T = detail::measure_band_thickness({3}, 1.0, 1 / r0);
  CHECK(o[1] * T == Approx(1.0));
  CHECK((o[2] - o[1]) * T == Approx(1.5 * 1.1));
}

TEST_CASE("fine intent never makes a transition band", "[decompose]") {
  for (const char* m : {"hub_casing.obj", "engine5.obj"}) {
    const Run r = decompose_both(test::bundled_example(m).string());
    CHECK(r.fine.transitions.empty());
    CHECK(r.fine.volume_fractions.transition == 0);
    check_bands(r.coarse);
  }
}

TEST_CASE("coarse intent, hub_casing: bands beside the C10 pads in the hub and the casing", "[decompose][coarse]") {
  const Run r = decompose_both(test::bundled_example("hub_casing.obj").string());
  const Emr& e = r.coarse;
  INFO([&] { std::string s; for (const auto& w : e.warnings) s += w + "\n"; return s; }());
  check_bands(e);
  REQUIRE(!e.transitions.empty());
  REQUIRE(e.transitions.size() <= 2);
  std::set<std::int32_t> comps;
  for (const auto& t : e.transitions) {
    comps.insert(e.cells[t.cell].component);
    CHECK(t.fine_divisions == r.fine.groups.at(0).divisions);
    CHECK(t.coarse_divisions < t.fine_divisions);
  }
  // One band in the hub; one in the casing when the column leaves room for it there (with the
  // pad column of side-by-side segments reaching r 52.15 it does not: said in a warning).
  CHECK(comps.count(0) == 1);
  if (comps.count(1) == 0) CHECK(has_warning(e, "no room"));
  // Same material, same cells' total; the fine intent's single group is split, one coarse
  // group per band.
  CHECK(total_volume(e) == Approx(total_volume(r.fine)).epsilon(1e-9));
  CHECK(r.fine.groups.size() == 1);
  CHECK(e.groups.size() == 1 + e.transitions.size());
  CHECK(e.volume_fractions.transition > 0.05);
  CHECK(e.volume_fractions.cyclic == Approx(r.fine.volume_fractions.cyclic).epsilon(1e-6));
}

TEST_CASE("coarse intent, engine5: a band in the slotted disc, the casing group stays fine, saying why", "[decompose][coarse]") {
  const Run r = decompose_both(test::bundled_example("engine5.obj").string());
  const Emr& e = r.coarse;
  INFO([&] { std::string s; for (const auto& w : e.warnings) s += w + "\n"; return s; }());
  check_bands(e);
  REQUIRE(e.transitions.size() >= 1);
  bool disc = false;
  for (const auto& t : e.transitions) disc = disc || r.assembly.components[e.cells[t.cell].component].name == "slotted_disc";
  CHECK(disc);
  // The coarse group holds the shaft's core: M_coarse a multiple of 4.
  for (const auto& t : e.transitions) {
    bool core = false;
    for (auto c : e.groups[t.coarse_group].cells) core = core || e.cells[c].kind == CellKind::kCore;
    if (core) CHECK(t.coarse_divisions % 4 == 0);
  }
  // The casing's C6 port column: no band fits (no room), or a planned band is dropped (the
  // radial column since the pierced-face classification: the material beyond holds columns).
  CHECK((has_warning(e, "coarse intent: no transition band beside column") || has_warning(e, "coarse intent: band beside column")));
  CHECK(total_volume(e) == Approx(total_volume(r.fine)).epsilon(1e-9));
}

// The C10 and C4 columns of the discs overlap once widened and merge into one C2 column
// (gcd): M_fine is then the size-based count and no band is needed, as for the flange.
TEST_CASE("coarse intent, C10/C4 discs: the merged C2 column needs no band", "[decompose][coarse]") {
  const Run r = decompose_both(test::bundled_example("discs_c10_c4.obj").string());
  const Emr& e = r.coarse;
  check_bands(e);
  REQUIRE(e.columns.size() == 1);
  CHECK(e.columns[0].order == 2);
  CHECK(e.transitions.empty());
  CHECK(e.groups.size() == r.fine.groups.size());
  CHECK(e.groups.at(0).divisions == r.fine.groups.at(0).divisions);
  CHECK(total_volume(e) == Approx(total_volume(r.fine)).epsilon(1e-9));
}

// The bolt-hole column's outer side needs no band (M_fine = 88 is the rim's size-based count);
// the hub inside the bolt circle needs fewer, and with one revolve cell per connected piece it
// gets a band (88 -> 44) while the rim, a piece of the same component, stays fine.
TEST_CASE("coarse intent, flange: a band inside the bolt circle, the rim stays fine", "[decompose][coarse]") {
  const Run r = decompose_both(test::bundled_example("flange.obj").string());
  INFO([&] { std::string t; for (const auto& w : r.coarse.warnings) t += w + "\n"; return t; }());
  check_bands(r.coarse);
  REQUIRE(r.coarse.transitions.size() == 1);
  const TransitionBand& t = r.coarse.transitions[0];
  CHECK(t.fine_divisions == r.fine.groups.at(0).divisions);
  CHECK(r.coarse.groups.at(t.fine_group).divisions == r.fine.groups.at(0).divisions);
  CHECK(t.coarse_divisions < t.fine_divisions);
  // The component's revolve material is two cells: the hub piece (coarse) and the rim (fine).
  int revolve = 0;
  for (const auto& c : r.coarse.cells) revolve += c.kind == CellKind::kRevolve;
  CHECK(revolve == 2);
  CHECK(total_volume(r.coarse) == Approx(total_volume(r.fine)).epsilon(1e-9));
  // A size at which lcm(8) rounds the count up: bands beside the bolt-hole column.
  const Run s = decompose_both(test::bundled_example("flange.obj").string(), 10.0);
  INFO([&] { std::string t; for (const auto& w : s.coarse.warnings) t += w + "\n"; return t; }());
  check_bands(s.coarse);
}

TEST_CASE("coarse intent: the same input gives the same bands", "[decompose][coarse]") {
  const Run a = decompose_both(test::bundled_example("hub_casing.obj").string());
  const Run b = decompose_both(test::bundled_example("hub_casing.obj").string());
  REQUIRE(a.coarse.transitions.size() == b.coarse.transitions.size());
  for (std::size_t i = 0; i < a.coarse.transitions.size(); ++i) {
    const auto &x = a.coarse.transitions[i], &y = b.coarse.transitions[i];
    CHECK(x.region == y.region);
    CHECK(x.cell == y.cell);
    CHECK(x.row_fractions == y.row_fractions);
    for (int k = 0; k < 4; ++k) {
      REQUIRE(x.sides[k].size() == y.sides[k].size());
      for (std::size_t j = 0; j < x.sides[k].size(); ++j) CHECK(x.sides[k][j].edge == y.sides[k][j].edge);
    }
  }
  CHECK(a.coarse.graph.vertices.size() == b.coarse.graph.vertices.size());
  CHECK(a.coarse.volume_fractions.transition == b.coarse.volume_fractions.transition);
}
