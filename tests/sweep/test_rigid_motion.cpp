// The same part placed elsewhere gives the same mesh: an assembly turned about its axis, or
// turned onto a tilted axis and moved, must give the same cells and the same hex mesh (counts,
// quality, volume) as the original, with the axis given or detected. Tilting puts rounding noise
// of ~1e-14 L into every r, z and θ; what must not move with it: L (the tolerances and the
// default size are scaled by the axis frame's box, not the world bounding box), the inside test
// of a projected wall (a meridional wall projects to a sliver through the axis), the order of
// the meridian arrangement (CGAL's sweep orders vertices by exact coordinates).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "detail/distance_to_origin.h"
#include "support/test_support.h"

using namespace symhex::test;
using Json = nlohmann::json;

namespace {

struct Motion {
  double R[3][3];
  double t[3];
};

// Rotation by `deg` about the unit vector k, then a translation.
Motion make_motion(const double k_in[3], double deg, const double t[3]) {
  const double n = std::sqrt(k_in[0] * k_in[0] + k_in[1] * k_in[1] + k_in[2] * k_in[2]);
  const double k[3] = {k_in[0] / n, k_in[1] / n, k_in[2] / n};
  const double a = deg * M_PI / 180, c = std::cos(a), s = std::sin(a);
  Motion m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.R[i][j] = (i == j ? c : 0) + (1 - c) * k[i] * k[j];
  m.R[0][1] -= s * k[2], m.R[0][2] += s * k[1];
  m.R[1][0] += s * k[2], m.R[1][2] -= s * k[0];
  m.R[2][0] -= s * k[1], m.R[2][1] += s * k[0];
  for (int i = 0; i < 3; ++i) m.t[i] = t[i];
  return m;
}

// Writes the OBJ `in` moved by `m` to `out` (vertex lines only; groups and faces kept).
void move_obj(const std::filesystem::path& in, const std::filesystem::path& out, const Motion& m) {
  std::istringstream src(read_text(in));
  std::ofstream dst(out);
  dst << std::setprecision(17);
  std::string line;
  while (std::getline(src, line)) {
    if (line.rfind("v ", 0) == 0) {
      std::istringstream ls(line.substr(2));
      double p[3];
      ls >> p[0] >> p[1] >> p[2];
      double q[3];
      for (int i = 0; i < 3; ++i) q[i] = m.R[i][0] * p[0] + m.R[i][1] * p[1] + m.R[i][2] * p[2] + m.t[i];
      dst << "v " << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
    } else {
      dst << line << '\n';
    }
  }
}

// `symhex COMMAND input --quiet --out fresh_dir(tag) extra...`: its report.json, and for
// decompose its emr.json as "_emr".
Json run_command(const std::string& command, const std::filesystem::path& input, const std::string& tag,
                 const std::vector<std::string>& extra = {}) {
  const auto out = fresh_dir(tag);
  std::vector<std::string> args{command, input.string(), "--quiet", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_symhex(args);
  INFO(input << ": " << r.err);
  REQUIRE(r.exit_code == 0);
  Json rep = Json::parse(read_text(out / "report.json"));
  if (command == "decompose") rep["_emr"] = Json::parse(read_text(out / "emr.json"));
  return rep;
}

Json run_mesh(const std::filesystem::path& input, const std::string& tag, const std::vector<std::string>& extra = {}) {
  return run_command("mesh", input, tag, extra);
}

Json run_decompose(const std::filesystem::path& input, const std::string& tag, const std::vector<std::string>& extra = {}) {
  return run_command("decompose", input, tag, extra);
}

// The report's cells (kind, order, component, volume) are the same.
void check_same_cell_list(const Json& a, const Json& b) {
  REQUIRE(b["cells"].size() == a["cells"].size());
  for (std::size_t i = 0; i < a["cells"].size(); ++i) {
    INFO("cell " << i);
    CHECK(b["cells"][i]["kind"] == a["cells"][i]["kind"]);
    CHECK(b["cells"][i]["order"] == a["cells"][i]["order"]);
    CHECK(b["cells"][i]["component"] == a["cells"][i]["component"]);
    CHECK(b["cells"][i]["volume"].get<double>() == Approx(a["cells"][i]["volume"].get<double>()).epsilon(1e-6));
  }
}

void check_same_mesh(const Json& a, const Json& b) {
  INFO(b["warnings"].dump());
  CHECK(b["mesh"]["unmeshed_cells"].size() == a["mesh"]["unmeshed_cells"].size());
  CHECK(b["mesh"]["hexahedra"].get<long>() == a["mesh"]["hexahedra"].get<long>());
  CHECK(b["mesh"]["nodes"].get<long>() == a["mesh"]["nodes"].get<long>());
  CHECK(b["mesh"]["group_divisions"] == a["mesh"]["group_divisions"]);
  CHECK(b["mesh"]["size"].get<double>() == Approx(a["mesh"]["size"].get<double>()).epsilon(1e-9));
  CHECK(b["check"]["min_scaled_jacobian"].get<double>() ==
        Approx(a["check"]["min_scaled_jacobian"].get<double>()).margin(1e-6));
  CHECK(b["mesh"]["volume"].get<double>() == Approx(a["mesh"]["volume"].get<double>()).epsilon(1e-8));
  check_same_cell_list(a, b);
}

std::string axis_arg(const Motion& m) {
  std::ostringstream s;
  s << std::setprecision(17) << m.t[0] << ',' << m.t[1] << ',' << m.t[2] << ',' << m.R[0][2] << ',' << m.R[1][2] << ','
    << m.R[2][2];
  return s.str();
}

}  // namespace

TEST_CASE("distance_to_origin: a projected wall through the axis's line is a sliver, not a triangle around the axis",
          "[sweep][core]") {
  using symhex::Vec2;
  // A fan triangle of an end disc: the axis is inside.
  const Vec2 fan[3] = {{-1, -1}, {2, 0}, {0, 2}};
  CHECK(symhex::detail::distance_to_origin(fan) == 0.0);
  // Outside: the nearest point of an edge.
  const Vec2 off[3] = {{3, 0}, {5, 0}, {4, 1}};
  CHECK(symhex::detail::distance_to_origin(off) == Approx(3.0));
  // A wall in a meridional plane (r 40-50 at θ = 0.3) projects to a segment along a ray from the
  // origin; rounding leaves an area of ~1e-14 whose three orientation signs are noise. Every
  // perturbation of the third vertex across the ray gives 40, never 0.
  const double th = 0.3, c = std::cos(th), s = std::sin(th);
  for (double e : {-3e-14, -1e-15, 0.0, 1e-15, 3e-14}) {
    const Vec2 wall[3] = {{40 * c, 40 * s}, {50 * c, 50 * s}, {45 * c - e * s, 45 * s + e * c}};
    const Vec2 flipped[3] = {wall[0], wall[2], wall[1]};
    CHECK(symhex::detail::distance_to_origin(wall) == Approx(40.0));
    CHECK(symhex::detail::distance_to_origin(flipped) == Approx(40.0));
  }
  // The same wall at θ = 0 has exactly zero area.
  const Vec2 exact[3] = {{40, 0}, {50, 0}, {45, 0}};
  CHECK(symhex::detail::distance_to_origin(exact) == Approx(40.0));
}

TEST_CASE("rigid motion: a bundled assembly tilted onto another axis and moved gives the same mesh",
          "[sweep][cli][emr]") {
  const double k[3] = {0.6, -0.3, 0.742}, t[3] = {12.5, -7.25, 3.0};
  const Motion m = make_motion(k, 37.0, t);
  for (const std::string name : {"stack", "flange", "hub_casing"}) {
    INFO(name);
    const auto dir = fresh_dir("rigid_tilt_" + name);
    const auto moved = dir / (name + ".obj");
    move_obj(bundled_example(name + ".obj"), moved, m);
    const Json ref = run_mesh(bundled_example(name + ".obj"), "rigid_ref_" + name);
    SECTION("axis detected") { check_same_mesh(ref, run_mesh(moved, "rigid_det_" + name)); }
    SECTION("axis given") { check_same_mesh(ref, run_mesh(moved, "rigid_axis_" + name, {"--axis", axis_arg(m)})); }
  }
}

TEST_CASE("rigid motion: hub_casing turned about its own axis gives the same mesh", "[sweep][cli][emr]") {
  const double k[3] = {0, 0, 1}, t[3] = {0, 0, 0};
  const Json ref = run_mesh(bundled_example("hub_casing.obj"), "rigid_spin_ref");
  for (double deg : {7.0, 13.0, 25.0}) {
    INFO(deg << " deg");
    const auto dir = fresh_dir("rigid_spin");
    const auto moved = dir / "hub_casing.obj";
    move_obj(bundled_example("hub_casing.obj"), moved, make_motion(k, deg, t));
    check_same_mesh(ref, run_mesh(moved, "rigid_spin_out", {"--axis", "0,0,0,0,0,1"}));
  }
}

namespace {

void check_same_cells(const Json& a, const Json& b) {
  check_same_cell_list(a, b);
  const auto &ga = a["_emr"]["angular_groups"], &gb = b["_emr"]["angular_groups"];
  REQUIRE(ga.size() == gb.size());
  for (std::size_t i = 0; i < ga.size(); ++i) CHECK(ga[i]["divisions"] == gb[i]["divisions"]);
}

}  // namespace

// The sector cut of a column is chosen from the pattern alone: discs_c10_c4's C10 + C4 holes
// leave three gaps of the same width per half turn (the widest), and which one the cut takes
// must not depend on where θ = 0 lies. engine5's cells must keep their numbers.
TEST_CASE("rigid motion: discs_c10_c4 and engine5 turned about the axis or tilted keep their cells and cuts",
          "[sweep][cli][decompose]") {
  for (const std::string name : {"discs_c10_c4", "engine5"}) {
    INFO(name);
    const Json ref = run_decompose(bundled_example(name + ".obj"), "rigid_dec_ref_" + name);
    for (double deg : {7.0, 29.0}) {
      INFO(deg << " deg about the axis");
      const double k[3] = {0, 0, 1}, t[3] = {0, 0, 0};
      const auto dir = fresh_dir("rigid_dec_spin_" + name);
      move_obj(bundled_example(name + ".obj"), dir / (name + ".obj"), make_motion(k, deg, t));
      const Json b = run_decompose(dir / (name + ".obj"), "rigid_dec_spin_out_" + name, {"--axis", "0,0,0,0,0,1"});
      check_same_cells(ref, b);
      const auto &ca = ref["_emr"]["columns"], &cb = b["_emr"]["columns"];
      REQUIRE(ca.size() == cb.size());
      for (std::size_t i = 0; i < ca.size(); ++i) {
        const double period = 2 * M_PI / ca[i]["order"].get<int>();
        const double d = std::remainder(cb[i]["theta0"].get<double>() - ca[i]["theta0"].get<double>() - deg * M_PI / 180, period);
        CHECK(std::abs(d) < 1e-9);
      }
    }
    const double k[3] = {0.6, -0.3, 0.742}, t[3] = {12.5, -7.25, 3.0};
    const auto dir = fresh_dir("rigid_dec_tilt_" + name);
    move_obj(bundled_example(name + ".obj"), dir / (name + ".obj"), make_motion(k, 37.0, t));
    check_same_cells(ref, run_decompose(dir / (name + ".obj"), "rigid_dec_tilt_out_" + name));
  }
}
