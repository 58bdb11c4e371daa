#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <numeric>

#include "symhex/check/check_hex_mesh.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/error.h"
#include "symhex/sweep/mesh_transition_band.h"
#include "symhex/sweep/revolve_quad_mesh.h"
#include "decompose/plan_transition_bands.h"
#include "sweep/place_band_cap_nodes.h"

using namespace symhex;

namespace {

// Area ratio of the regular M-gon inscribed in a circle: the faceting of a revolve with M divisions.
double polygon_ratio(int m) { return m * std::sin(2 * M_PI / m) / (2 * M_PI); }

// Row heights across a band: fine-side buffer rows one fine edge high, template rows
// `template_factor` fine edges of their own row high, coarse-side buffer rows half a coarse edge,
// measured at the row's starting radius; `outward` when the
// fine side is the inner radius.
std::vector<double> graded_heights(double r_fine, int m_fine, const std::vector<int>& steps, int buffer_rows,
                                   double template_factor, bool outward) {
  std::vector<double> h;
  double r = r_fine;
  int m = m_fine;
  auto push = [&](double dh) {
    h.push_back(dh);
    r += outward ? dh : -dh;
  };
  for (int i = 0; i < buffer_rows; ++i) push(2 * M_PI * r / m);
  for (int s : steps) {
    push(template_factor * 2 * M_PI * r / m);
    m /= s;
  }
  for (int i = 0; i < buffer_rows; ++i) push(0.5 * 2 * M_PI * r / m);
  return h;
}

// Lines of an annulus band: straight radial segments at L heights z0..z1, fine side at r_fine
// (inner when `outward`), row heights `h` in the order fine -> coarse.
std::vector<std::vector<Vec2>> radial_lines(double r_fine, const std::vector<double>& h, bool outward, double z0,
                                            double z1, int lines) {
  std::vector<std::vector<Vec2>> out(lines);
  for (int l = 0; l < lines; ++l) {
    const double z = z0 + (z1 - z0) * l / (lines - 1);
    double r = r_fine;
    out[l].push_back({r, z});
    for (double dh : h) {
      r += outward ? dh : -dh;
      out[l].push_back({r, z});
    }
  }
  return out;
}

struct Band {
  TransitionMeshInput input;
  double r_fine = 0, r_coarse = 0, z0 = 0, z1 = 0;
  int m_coarse = 0;
};

Band annulus_band(int m_fine, int m_coarse, double r_fine, bool outward, int lines = 4, double factor = 1.5,
                  std::vector<std::int32_t> steps = {}) {
  Band b;
  b.input.steps = steps.empty() ? plan_transition_steps(m_fine, m_coarse) : steps;
  b.input.fine_divisions = m_fine;
  b.input.buffer_rows = 1;
  const std::vector<int> st(b.input.steps.begin(), b.input.steps.end());
  const auto h = graded_heights(r_fine, m_fine, st, 1, factor, outward);
  const double width = std::accumulate(h.begin(), h.end(), 0.0);
  b.r_fine = r_fine;
  b.r_coarse = outward ? r_fine + width : r_fine - width;
  b.z0 = 0;
  b.z1 = 2 * M_PI * r_fine / m_fine * (lines - 1);  // sweep intervals about one fine edge long
  b.input.lines = radial_lines(r_fine, h, outward, b.z0, b.z1, lines);
  b.m_coarse = m_coarse;
  b.input.component = 7;
  b.input.cell = 11;
  return b;
}

void require_conformal(const CheckResult& c) {
  CHECK(c.duplicate_nodes == 0);
  CHECK(c.overused_faces == 0);
  CHECK(c.open_boundary_edges == 0);
  CHECK(c.misoriented_faces == 0);
  CHECK(c.degenerate_hexes == 0);
  CHECK(c.unused_nodes == 0);
  CHECK(c.inverted == 0);
  CHECK(c.pieces == 1);
}

// The exact volume of the meshed annulus band: straight-edged quads between the inscribed
// M_coarse-gon and M_fine-gon, swept along z (prisms, so the trilinear volume is exact).
double faceted_volume(const Band& b) {
  const double ro = std::max(b.r_fine, b.r_coarse), ri = std::min(b.r_fine, b.r_coarse);
  const int mo = b.r_coarse > b.r_fine ? b.m_coarse : b.input.fine_divisions;
  const int mi = b.r_coarse > b.r_fine ? b.input.fine_divisions : b.m_coarse;
  return (M_PI * ro * ro * polygon_ratio(mo) - M_PI * ri * ri * polygon_ratio(mi)) * (b.z1 - b.z0);
}

void report(const std::string& name, const TransitionMeshResult& r, const CheckResult& c) {
  std::cout << "transition " << name << ": " << c.hexahedra << " hexes, min SJ " << c.min_scaled_jacobian
            << ", share >= 0.5 " << c.share_scaled_jacobian_ge_0_5 << ", rows:";
  for (const auto& row : r.rows)
    std::cout << " [" << (row.step == 3 ? "3:1" : "4:2") << " M=" << row.fine_divisions << " x_a=" << row.x_a
              << " t_a=" << row.t_a << (row.step == 2 ? " t_c=" + std::to_string(row.t_c) : std::string())
              << " minSJ=" << row.min_scaled_jacobian << "]";
  std::cout << "\n";
}

// Meshes, checks conformity, quality, volume and counts of one annulus band.
TransitionMeshResult check_annulus(const std::string& name, const Band& b, std::size_t hexes_per_interval,
                                   std::size_t nodes_per_line) {
  const TransitionMeshResult r = mesh_transition_band(Axis{}, b.input);
  const CheckResult c = check_hex_mesh(r.mesh);
  report(name, r, c);
  require_conformal(c);
  const std::size_t L = b.input.lines.size();
  CHECK(c.hexahedra == hexes_per_interval * (L - 1));
  CHECK(c.hexahedra == count_transition_hexahedra(b.input));
  CHECK(c.nodes == nodes_per_line * L);
  CHECK(c.interior_faces * 2 + c.boundary_faces == 6 * c.hexahedra);
  CHECK(c.min_scaled_jacobian >= 0.3);
  CHECK(r.min_scaled_jacobian == Approx(c.min_scaled_jacobian).margin(1e-12));
  CHECK(r.share_scaled_jacobian_ge_0_5 == Approx(c.share_scaled_jacobian_ge_0_5).margin(1e-12));
  // Volume: exactly the faceted annulus, and within the faceting deficit of the smooth one.
  const double smooth = M_PI * std::abs(b.r_coarse * b.r_coarse - b.r_fine * b.r_fine) * (b.z1 - b.z0);
  CHECK(c.volume == Approx(faceted_volume(b)).epsilon(1e-9));
  // The outer polygon loses at most π r_o² (1 − f(M_o)) per unit length, the inner one gives
  // back at most π r_i² (1 − f(M_i)).
  const bool outward = b.r_coarse > b.r_fine;
  const double ro = outward ? b.r_coarse : b.r_fine, ri = outward ? b.r_fine : b.r_coarse;
  const int mo = outward ? b.m_coarse : b.input.fine_divisions, mi = outward ? b.input.fine_divisions : b.m_coarse;
  const double dz = b.z1 - b.z0;
  CHECK(c.volume >= smooth - M_PI * ro * ro * (1 - polygon_ratio(mo)) * dz);
  CHECK(c.volume <= smooth + M_PI * ri * ri * (1 - polygon_ratio(mi)) * dz);
  // Ids.
  for (std::size_t h = 0; h < r.mesh.hex_count(); ++h) {
    REQUIRE(r.mesh.kind_ids[h] == static_cast<std::int32_t>(CellKind::kTransition));
    REQUIRE(r.mesh.component_ids[h] == 7);
    REQUIRE(r.mesh.cell_ids[h] == 11);
  }
  std::size_t direct = 0;
  for (auto s : b.input.steps) direct += count_template_quads(s) / 2;
  CHECK(r.direct_hexahedra == direct * (L - 1));
  return r;
}

// The fine-side (level 0) and coarse-side (last level) nodes of line l.
std::vector<Vec3> side_nodes(const TransitionMeshResult& r, const TransitionMeshInput& in, std::size_t l, bool fine) {
  const std::size_t per_line = r.mesh.node_count() / in.lines.size();
  std::size_t off = l * per_line;
  int m = in.fine_divisions;
  std::vector<int> levels{m};
  const std::size_t K = in.lines[0].size() - 1;
  for (std::size_t k = 0; k < K; ++k) {
    const int row = static_cast<int>(k) - in.buffer_rows;
    if (row >= 0 && row < static_cast<int>(in.steps.size())) m /= in.steps[row];
    levels.push_back(m);
  }
  if (!fine)
    for (std::size_t k = 0; k < K; ++k) off += levels[k];
  const int count = fine ? levels.front() : levels.back();
  return {r.mesh.nodes.begin() + off, r.mesh.nodes.begin() + off + count};
}

// An (r, z) grid of quads between r_a and r_b (one interval) at the band's line heights.
QuadMesh side_profile(const TransitionMeshInput& in, bool fine, double thickness) {
  QuadMesh q;
  const std::size_t L = in.lines.size();
  for (std::size_t l = 0; l < L; ++l) {
    const Vec2 p = fine ? in.lines[l].front() : in.lines[l].back();
    const Vec2 q0 = fine ? in.lines[l][1] : in.lines[l][in.lines[l].size() - 2];
    const double dir = p.x > q0.x ? 1 : -1;  // away from the band
    q.nodes.push_back(p);
    q.nodes.push_back({p.x + dir * thickness, p.y});
  }
  for (std::size_t l = 0; l + 1 < L; ++l) {
    const auto a = static_cast<std::uint32_t>(2 * l), c = static_cast<std::uint32_t>(2 * l + 2);
    // Counter-clockwise in (r, z).
    const bool outward = q.nodes[a + 1].x > q.nodes[a].x;
    if (outward) q.quads.push_back({a, a + 1, c + 1, c});
    else q.quads.push_back({a + 1, a, c, c + 1});
  }
  return q;
}

void append(HexMesh& to, const HexMesh& from) {
  const auto off = static_cast<std::uint32_t>(to.nodes.size());
  to.component_ids.resize(to.hexes.size() + from.hexes.size(), 0);
  to.cell_ids.resize(to.hexes.size() + from.hexes.size(), 0);
  to.kind_ids.resize(to.hexes.size() + from.hexes.size(), 0);
  to.nodes.insert(to.nodes.end(), from.nodes.begin(), from.nodes.end());
  for (Hex h : from.hexes) {
    for (auto& v : h) v += off;
    to.hexes.push_back(h);
  }
}

}  // namespace

TEST_CASE("plan_transition_steps: rows of 4:2 first, then 3:1", "[sweep]") {
  using V = std::vector<std::int32_t>;
  CHECK(plan_transition_steps(40, 10) == V{2, 2});
  CHECK(plan_transition_steps(30, 10) == V{3});
  CHECK(plan_transition_steps(60, 10) == V{2, 3});
  CHECK(plan_transition_steps(72, 8) == V{3, 3});
  CHECK(plan_transition_steps(72, 6) == V{2, 2, 3});
  CHECK(plan_transition_steps(10, 10) == V{});
  CHECK(plan_transition_steps(9, 3) == V{3});
  CHECK(plan_transition_steps(48, 4) == V{2, 2, 3});
  CHECK_THROWS_AS(plan_transition_steps(50, 10), GeometryError);
  CHECK_THROWS_WITH(plan_transition_steps(50, 10), Catch::Contains("2^b 3^a") && Catch::Contains("factor 5"));
  CHECK_THROWS_WITH(plan_transition_steps(8, 2), Catch::Contains("at least 3 divisions"));
  CHECK_THROWS_WITH(plan_transition_steps(25, 10), Catch::Contains("multiple of the coarse count"));
  CHECK_THROWS_WITH(plan_transition_steps(5, 10), Catch::Contains("multiple of the coarse count"));
  CHECK_THROWS_WITH(plan_transition_steps(30, 15), Catch::Contains("coarse count must be even"));
  CHECK_THROWS_WITH(plan_transition_steps(70, 10), Catch::Contains("factor 7"));
  CHECK(count_template_quads(3) == 4);
  CHECK(count_template_quads(2) == 6);
  CHECK_THROWS_AS(count_template_quads(5), GeometryError);
}

TEST_CASE("transition band 40 -> 10 (two 4:2 rows) in an annulus", "[sweep]") {
  const Band b = annulus_band(40, 10, 10.0, true, 4);
  // Per line interval: buffer 40 + 10 x 6 + 5 x 6 + buffer 10; per line: levels 40+40+20+10+10,
  // interior 10 x 3 + 5 x 3.
  check_annulus("40->10", b, 40 + 60 + 30 + 10, 120 + 45);
}

TEST_CASE("transition band 30 -> 10 (one 3:1 row) in an annulus", "[sweep]") {
  const Band b = annulus_band(30, 10, 10.0, true, 3);
  // buffer 30 + 10 x 4 + buffer 10; levels 30+30+10+10, interior 10 x 2.
  check_annulus("30->10", b, 30 + 40 + 10, 80 + 20);
}

TEST_CASE("transition band 72 -> 8 (two 3:1 rows) in an annulus", "[sweep]") {
  const Band b = annulus_band(72, 8, 20.0, true, 3);
  // buffer 72 + 24 x 4 + 8 x 4 + buffer 8; levels 72+72+24+8+8, interior 24 x 2 + 8 x 2.
  check_annulus("72->8", b, 72 + 96 + 32 + 8, 184 + 64);
}

TEST_CASE("transition band 72 -> 6 (4:2, 4:2, 3:1) with the fine side outside", "[sweep]") {
  const Band b = annulus_band(72, 6, 60.0, false, 3);
  // buffer 72 + 18 x 6 + 9 x 6 + 6 x 4 + buffer 6; levels 72+72+36+18+6+6, interior 18x3 + 9x3 + 6x2.
  check_annulus("72->6 inward", b, 72 + 108 + 54 + 24 + 6, 210 + 93);
}

TEST_CASE("transition band: mirror-symmetric about theta = 0", "[sweep]") {
  for (auto mc : {10, 8}) {
    const Band b = annulus_band(mc == 10 ? 60 : 72, mc, 15.0, true, 3);
    const TransitionMeshResult r = mesh_transition_band(Axis{}, b.input);
    const CylindricalFrame f{Axis{}};
    HexMesh both = r.mesh;
    for (const Vec3& p : r.mesh.nodes) {
      Cylindrical c = f.to_cylindrical(p);
      c.theta = -c.theta;
      both.nodes.push_back(f.to_cartesian(c));
    }
    // Every reflected node lands on an original one.
    CHECK(merge_coincident_nodes(both, 1e-9 * b.r_coarse) == r.mesh.node_count());
  }
}

TEST_CASE("transition band: faces on the fine and coarse sides merge conformally with revolve cells", "[sweep]") {
  for (bool outward : {true, false}) {
    const Band b = annulus_band(40, 10, outward ? 10.0 : 40.0, outward, 4);
    const TransitionMeshResult r = mesh_transition_band(Axis{}, b.input);
    HexMesh fine_cell, coarse_cell;
    const QuadMesh pf = side_profile(b.input, true, 1.5), pc = side_profile(b.input, false, 4.0);
    const std::uint32_t f0 = revolve_quad_mesh(pf, 40, Axis{}, fine_cell);
    const std::uint32_t c0 = revolve_quad_mesh(pc, 10, Axis{}, coarse_cell);
    // The fine-side nodes are the revolve formula's nodes at M_fine, bit for bit; the coarse
    // side's those at M_coarse.
    for (std::size_t l = 0; l < b.input.lines.size(); ++l) {
      const auto fine = side_nodes(r, b.input, l, true), coarse = side_nodes(r, b.input, l, false);
      REQUIRE(fine.size() == 40);
      REQUIRE(coarse.size() == 10);
      for (int j = 0; j < 40; ++j) REQUIRE(fine[j] == fine_cell.nodes[f0 + 2 * l * 40 + j]);
      for (int j = 0; j < 10; ++j) REQUIRE(coarse[j] == coarse_cell.nodes[c0 + 2 * l * 10 + j]);
    }
    HexMesh all = r.mesh;
    append(all, fine_cell);
    append(all, coarse_cell);
    const std::size_t L = b.input.lines.size();
    CHECK(merge_coincident_nodes(all, 1e-9 * 40) == L * (40 + 10));
    const CheckResult c = check_hex_mesh(all);
    require_conformal(c);
    CHECK(c.hexahedra == r.mesh.hex_count() + (L - 1) * (40 + 10));
    CHECK(c.min_scaled_jacobian >= 0.3);
  }
}

TEST_CASE("transition band: the planned order (2s first) is at least as good as the reverse", "[sweep]") {
  // Uniform row heights (one fine edge): the row after a 4:2 is flatter than after a 3:1.
  for (double factor : {1.0, 1.5}) {
    TransitionMeshInput in;
    in.fine_divisions = 60;
    in.buffer_rows = 1;
    const double w = 2 * M_PI * 20 / 60;
    in.lines = radial_lines(20, {w, factor * w, factor * w, factor * w}, true, 0, 3 * w, 4);
    in.steps = plan_transition_steps(60, 10);
    const auto planned = mesh_transition_band(Axis{}, in);
    in.steps = {3, 2};
    const auto reverse = mesh_transition_band(Axis{}, in);
    std::cout << "transition 60->10 rows of " << factor << " fine edges: {2,3} min SJ " << planned.min_scaled_jacobian
              << ", {3,2} min SJ " << reverse.min_scaled_jacobian << "\n";
    report("60->10 {2,3}", planned, check_hex_mesh(planned.mesh));
    report("60->10 {3,2}", reverse, check_hex_mesh(reverse.mesh));
    CHECK(planned.min_scaled_jacobian >= reverse.min_scaled_jacobian - 1e-9);
    CHECK(check_hex_mesh(planned.mesh).ok());
    CHECK(check_hex_mesh(reverse.mesh).ok());
  }
}

TEST_CASE("transition band across z (axial lines), fine side at the bottom, oblique top", "[sweep]") {
  // Lines run along z at radii 20..26 (the sweep is radial); the coarse side is a slope.
  TransitionMeshInput in;
  in.fine_divisions = 48;
  in.steps = plan_transition_steps(48, 12);
  in.buffer_rows = 1;
  const double w = 2 * M_PI * 20 / 48;
  const std::vector<double> h{w, 1.5 * w, 3 * w, 2 * w};
  for (int l = 0; l < 5; ++l) {
    const double r = 20 + 1.5 * l;
    std::vector<Vec2> line{{r, 0}};
    const double stretch = 1 + 0.05 * l;
    double z = 0;
    for (double dh : h) line.push_back({r, z += dh * stretch});
    in.lines.push_back(line);
  }
  in.fine_phase_rad = M_PI / 48;  // a phase shifts every level alike
  const auto r = mesh_transition_band(make_axis({1, 2, 3}, {0, 1, 1}), in);
  const CheckResult c = check_hex_mesh(r.mesh);
  report("48->12 axial", r, c);
  require_conformal(c);
  CHECK(c.min_scaled_jacobian >= 0.3);
  CHECK(c.hexahedra == 4 * (48 + 12 * 6 + 6 * 6 + 12));
}

TEST_CASE("transition band: bad input is rejected with the reason", "[sweep]") {
  Band b = annulus_band(40, 10, 10.0, true, 3);
  auto bad = b.input;
  bad.lines.resize(1);
  CHECK_THROWS_WITH(mesh_transition_band(Axis{}, bad), Catch::Contains("at least 2 lines"));
  bad = b.input;
  bad.lines[1].pop_back();
  CHECK_THROWS_WITH(mesh_transition_band(Axis{}, bad), Catch::Contains("line 1 has 4 nodes") && Catch::Contains("need 5"));
  bad = b.input;
  bad.lines[2][0].x = 0;
  CHECK_THROWS_WITH(mesh_transition_band(Axis{}, bad), Catch::Contains("on or across the axis"));
  bad = b.input;
  bad.fine_divisions = 30;  // 30 is not a multiple of 4
  CHECK_THROWS_WITH(mesh_transition_band(Axis{}, bad), Catch::Contains("multiple of 4"));
  bad = b.input;
  bad.steps = {3, 3};
  bad.fine_divisions = 18;  // 18 -> 6 -> 2
  CHECK_THROWS_WITH(mesh_transition_band(Axis{}, bad), Catch::Contains("at least 3 divisions"));
  bad = b.input;
  bad.steps = {2, 5};
  CHECK_THROWS_WITH(mesh_transition_band(Axis{}, bad), Catch::Contains("steps by 3 (3:1) or 2 (4:2), got 5"));
  CHECK_THROWS_AS(count_transition_hexahedra(bad), GeometryError);
}

TEST_CASE("transition templates: quality against the row aspect ratio (report)", "[.][report]") {
  // One template row between two buffer rows, nearly flat (r = 1000, M = 3000: fine edge
  // 2.09), row height rho fine edges; three lines one fine edge apart.
  for (int step : {3, 2}) {
    for (double rho : {0.35, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0}) {
      TransitionMeshInput in;
      in.fine_divisions = 3000;
      in.steps = {step};
      const double w = 2 * M_PI * 1000 / 3000;
      in.lines = radial_lines(1000, {w, rho * w, w * step}, true, 0, 2 * w, 3);
      const auto r = mesh_transition_band(Axis{}, in);
      std::cout << (step == 3 ? "3:1" : "4:2") << " rho " << rho << ": min SJ " << r.rows[0].min_scaled_jacobian
                << " x_a " << r.rows[0].x_a << " t_a " << r.rows[0].t_a << " t_c " << r.rows[0].t_c << "\n";
    }
  }
}

TEST_CASE("transition band: 0 or 2 buffer rows, and a band without templates", "[sweep]") {
  for (int buffers : {0, 2}) {
    TransitionMeshInput in;
    in.fine_divisions = 36;
    in.steps = plan_transition_steps(36, 12);
    in.buffer_rows = buffers;
    const double w = 2 * M_PI * 15 / 36;
    std::vector<double> h(buffers, w);
    h.push_back(1.5 * w);
    for (int i = 0; i < buffers; ++i) h.push_back(2 * w);
    in.lines = radial_lines(15, h, true, 0, 2 * w, 3);
    const auto r = mesh_transition_band(Axis{}, in);
    const CheckResult c = check_hex_mesh(r.mesh);
    require_conformal(c);
    CHECK(c.min_scaled_jacobian >= 0.3);
    // 12 templates of 4 quads, buffers of 36 and 12.
    CHECK(c.hexahedra == 2 * (static_cast<std::size_t>(buffers) * (36 + 12) + 12 * 4));
    CHECK(c.nodes == 3 * (static_cast<std::size_t>(buffers + 1) * 36 + (buffers + 1) * 12 + 12 * 2));
  }
  TransitionMeshInput plain;
  plain.fine_divisions = 12;
  plain.lines = radial_lines(5, {1, 1}, true, 0, 1, 2);
  const auto r = mesh_transition_band(Axis{}, plain);
  CHECK(r.mesh.hex_count() == 24);
  CHECK(r.direct_hexahedra == 0);
  CHECK(check_hex_mesh(r.mesh).ok());
}

// The decomposition grades a band by detail::grade_band_rows (rows against the fine edge where
// each row starts) and may shrink it (down to measure_min_band_thickness; buffer rows give way
// first) when room is short: the band meshes above 0.3 with >= 95 % of hexes >= 0.5 for the cases
// the bundled models make (hub_casing 90 -> 30 beside the C10 pads at r = 40 inward and r = 50
// outward, engine5 60 -> 20 at r = 80 inward), at full, 0.55 (hub_casing's casing) and least
// thickness.
TEST_CASE("transition band graded as the decomposition grades it, full and least thickness", "[sweep]") {
  struct Case { int m_fine, m_coarse; double r_fine; bool outward; };
  for (const Case& k : {Case{90, 30, 40, false}, Case{90, 30, 50, true}, Case{60, 20, 80, false}, Case{84, 42, 110, false},
                        Case{60, 10, 30, true}, Case{72, 8, 20, true}, Case{96, 12, 25, true}})
    for (int which = 0; which < 3; ++which) {
      TransitionMeshInput in;
      in.steps = plan_transition_steps(k.m_fine, k.m_coarse);
      in.fine_divisions = k.m_fine;
      in.buffer_rows = 1;
      const double w0 = 2 * M_PI * k.r_fine / k.m_fine;
      const double growth = (k.outward ? 1.0 : -1.0) / k.r_fine;
      const double full = detail::measure_band_thickness(in.steps, w0, growth);
      const double least = detail::measure_min_band_thickness(in.steps, w0, growth);
      CHECK(least < full);
      const double T = which == 0 ? full : which == 1 ? std::max(least, 0.55 * full) : least;
      INFO(k.m_fine << " -> " << k.m_coarse << " at r " << k.r_fine << (k.outward ? " outward" : " inward") << ", thickness "
                    << T << " of " << full);
      const auto f = detail::grade_band_rows(in.steps, w0, T, growth);
      REQUIRE(f.size() == in.steps.size() + 3);
      const int lines = 4;
      for (int l = 0; l < lines; ++l) {
        std::vector<Vec2> line;
        for (double fr : f) line.push_back({k.r_fine + (k.outward ? 1 : -1) * T * fr, w0 * l});
        in.lines.push_back(line);
      }
      const TransitionMeshResult r = mesh_transition_band(Axis{}, in);
      const CheckResult c = check_hex_mesh(r.mesh);
      report("graded " + std::to_string(k.m_fine) + "->" + std::to_string(k.m_coarse) + " thickness " + std::to_string(T / full),
             r, c);
      require_conformal(c);
      CHECK(c.min_scaled_jacobian >= 0.3);
      // Template rows at least one fine edge high: their hexes >= 0.5, except against the
      // curvature limit (docs/transitions.md): few coarse divisions outside want taller rows
      // than the least thickness gives (60 -> 10 outward at r 30: 0.85 >= 0.5 at the least).
      if (k.m_coarse >= (which == 2 ? 20 : 10)) CHECK(r.share_scaled_jacobian_ge_0_5 >= 0.95);
    }
}

TEST_CASE("place_band_cap_nodes: graded nodes along a polyline, from either end", "[sweep]") {
  const std::vector<Vec2> line{{0, 0}, {1, 0}, {1, 3}};  // length 4
  const std::vector<double> f{0, 0.25, 0.5, 1};
  const auto a = detail::place_band_cap_nodes(line, true, f);
  REQUIRE(a.size() == 2);
  CHECK(a[0].x == Approx(1));
  CHECK(a[0].y == Approx(0).margin(1e-12));
  CHECK(a[1].x == Approx(1));
  CHECK(a[1].y == Approx(1));
  // Fine side at the far end: distances 1 and 2 from (1, 3), listed in the polyline's order.
  const auto b = detail::place_band_cap_nodes(line, false, f);
  REQUIRE(b.size() == 2);
  CHECK(b[0].y == Approx(1));
  CHECK(b[1].y == Approx(2));
}
