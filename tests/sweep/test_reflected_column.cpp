// Half-sector meshing of reflected columns (issue 9, docs/emr.md "Reflection"): the column
// mesher meshes the half cross-section [θ0, θm] of a reflected column (the bolt hole centred
// on the mirror plane halved into the boundary) and mirrors it node for node. The mesh is
// mirror-symmetric, conformal, within the quality bounds, and no larger than the whole-sector
// mesh of the same column at the same M_g.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "models/fixtures.h"
#include "models/models.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/sweep/mesh_emr.h"

using namespace symhex;

namespace {

// Plate r 15-90 (z 0-12), hub r 15-35 to z 40, 8 bolt holes r 6 on the 65 circle (the
// bundled flange's shape; tests/decompose/test_mirror.cpp reflects it by default at H = 6).
TriangleMesh make_bolted_flange() {
  using namespace models;
  Polygon2 plate, hub;
  plate.outer = make_regular_polygon({0, 0}, 90, 180);
  plate.holes.push_back(make_regular_polygon({0, 0}, 15, 180));
  for (int j = 0; j < 8; ++j) {
    const double t = division_angle(j, 8);
    plate.holes.push_back(make_regular_polygon({65 * std::cos(t), 65 * std::sin(t)}, 6, 72));
  }
  hub.outer = make_regular_polygon({0, 0}, 35, 180);
  hub.holes.push_back(make_regular_polygon({0, 0}, 15, 180));
  return extrude_layers({{plate, 0, 12}, {hub, 12, 40}});
}

// Per node the index of the node nearest its mirror image in the half-plane θ = theta, or -1
// when none lies within tol (hash grid of cell 100·tol).
std::vector<long long> mirror_nodes(const HexMesh& m, const Axis& axis, double theta, double tol) {
  const CylindricalFrame frame(axis);
  const Vec3 nrm = frame.e_y() * std::cos(theta) - frame.e_x() * std::sin(theta);
  const double cell = 100 * tol;
  auto key = [&](long long i, long long j, long long k) { return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL); };
  std::unordered_multimap<long long, std::size_t> grid;
  auto idx = [&](const Vec3& p, long long& i, long long& j, long long& k) {
    i = static_cast<long long>(std::floor(p.x / cell));
    j = static_cast<long long>(std::floor(p.y / cell));
    k = static_cast<long long>(std::floor(p.z / cell));
  };
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    long long i, j, k;
    idx(m.nodes[v], i, j, k);
    grid.emplace(key(i, j, k), v);
  }
  std::vector<long long> out(m.nodes.size(), -1);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const Vec3 p = m.nodes[v];
    const Vec3 q = p - nrm * (2 * dot(p - axis.point, nrm));
    long long i, j, k;
    idx(q, i, j, k);
    double best = tol;
    for (long long a = i - 1; a <= i + 1; ++a)
      for (long long b = j - 1; b <= j + 1; ++b)
        for (long long c = k - 1; c <= k + 1; ++c) {
          const auto range = grid.equal_range(key(a, b, c));
          for (auto it = range.first; it != range.second; ++it) {
            const double d = distance(m.nodes[it->second], q);
            if (d <= best) {
              best = d;
              out[v] = static_cast<long long>(it->second);
            }
          }
        }
  }
  return out;
}

struct Figures {
  std::size_t hexes = 0, direct = 0;
  double min_sj = 0, share = 0, volume_dev = 0;
};

// The EMR's one reflected column and a copy of the EMR with it unreflected (same M_g).
const Column& reflected_column(const Emr& e) {
  for (const Column& c : e.columns)
    if (c.reflected) return c;
  FAIL("no reflected column");
  return e.columns.front();
}

Figures check_mesh(const Assembly& a, const EmrMeshResult& r) {
  for (const auto& w : r.warnings) UNSCOPED_INFO(w);
  CHECK(r.unmeshed_cells.empty());
  const CheckResult c = check_hex_mesh(r.mesh);
  CHECK(c.duplicate_nodes == 0);
  CHECK(c.overused_faces == 0);
  CHECK(c.open_boundary_edges == 0);
  CHECK(c.misoriented_faces == 0);
  CHECK(c.inverted == 0);
  CHECK(c.pieces == 1);
  CHECK(c.min_scaled_jacobian >= 0.3);
  CHECK(c.share_scaled_jacobian_ge_0_5 >= 0.95);
  double input = 0;
  for (const Component& comp : a.components) input += comp.mesh.volume();
  const double dev = (c.volume - input) / input;
  CHECK(std::abs(dev) < 0.01);
  return {r.mesh.hex_count(), r.direct_hexahedra, c.min_scaled_jacobian, c.share_scaled_jacobian_ge_0_5, dev};
}

// Meshes the reflected EMR and the same EMR with the column unreflected; checks both, the
// symmetry of the reflected one (node for node, hex for hex) and that it is no larger.
void check_reflected_against_whole(const Assembly& a, const Emr& e, const std::string& what) {
  INFO(what);
  const Column& col = reflected_column(e);
  Emr whole = e;
  for (Column& c : whole.columns) c.reflected = false;
  const EmrMeshResult rr = mesh_emr(a, e), rw = mesh_emr(a, whole);
  CHECK(rr.group_divisions == rw.group_divisions);
  for (const auto& w : rr.warnings) CHECK(w.find("meshed as a whole sector") == std::string::npos);
  const Figures fr = check_mesh(a, rr), fw = check_mesh(a, rw);
  WARN(what << ": reflected " << fr.hexes << " hexes (direct " << fr.direct << "), min SJ " << fr.min_sj << ", "
            << fr.share * 100 << " % >= 0.5, volume " << fr.volume_dev * 100 << " %; whole sector " << fw.hexes
            << " hexes (direct " << fw.direct << "), min SJ " << fw.min_sj << ", " << fw.share * 100
            << " % >= 0.5, volume " << fw.volume_dev * 100 << " %; M_g " << rr.group_divisions.at(col.angular_group));
  CHECK(fr.hexes <= fw.hexes);
  CHECK(fr.direct < fw.direct);  // the half sector's hexes are the generated ones
  // Mirror-symmetric node for node: every node's image in θm is a node within 1e-9 L, and
  // every hex's image is a hex.
  const double L = a.bbox().diagonal();
  const auto img = mirror_nodes(rr.mesh, e.axis, col.mirror_theta_rad, 1e-9 * L);
  std::size_t missing = 0;
  for (long long v : img) missing += v < 0;
  CHECK(missing == 0);
  if (missing == 0) {
    auto corner_set = [](std::array<std::uint32_t, 8> h) {
      std::sort(h.begin(), h.end());
      return h;
    };
    std::vector<std::array<std::uint32_t, 8>> hexes, images;
    for (const Hex& h : rr.mesh.hexes) {
      std::array<std::uint32_t, 8> a8, b8;
      for (int i = 0; i < 8; ++i) {
        a8[i] = h[i];
        b8[i] = static_cast<std::uint32_t>(img[h[i]]);
      }
      hexes.push_back(corner_set(a8));
      images.push_back(corner_set(b8));
    }
    std::sort(hexes.begin(), hexes.end());
    std::sort(images.begin(), images.end());
    CHECK(hexes == images);
  }
  // Deterministic.
  const EmrMeshResult again = mesh_emr(a, e);
  CHECK(again.mesh.hexes == rr.mesh.hexes);
  bool same = again.mesh.nodes.size() == rr.mesh.nodes.size();
  for (std::size_t i = 0; same && i < again.mesh.nodes.size(); ++i) same = again.mesh.nodes[i] == rr.mesh.nodes[i];
  CHECK(same);
}

}  // namespace

TEST_CASE("reflected column: the bolted flange at H 6 is meshed as a half sector and its mirror image", "[sweep][reflect]") {
  DecomposeOptions o;
  o.size_abs = 6;  // M_g 96 = 12 x 8: reflected by default, the same M_g as unreflected
  const Assembly a = test::make_single_assembly(make_bolted_flange(), "flange");
  const auto run = test::run_decompose(a, o, true, false);
  REQUIRE(run.fine.columns.size() == 1);
  REQUIRE(run.fine.columns[0].reflected);
  check_reflected_against_whole(a, run.fine, "flange H 6");
}

TEST_CASE("reflected column: counterbored and blind holes centred on the mirror plane", "[sweep][reflect]") {
  // Counterbore: two nested loops (bore r 6, through hole r 3) both cut by the mirror line;
  // blind holes: a loop material in some layers only (masked), cut by the line.
  models::PlateParams p;
  p.hole_radius = 3;
  const models::Fixture cb = models::make_counterbored_holes(6, 120, 48, 6, 4, p);
  const models::Fixture bl = models::make_blind_holes(6, 120, 48, 6, p);
  for (const auto* f : {&cb, &bl}) {
    const std::string what = f == &cb ? "counterbored C6" : "blind C6";
    DecomposeOptions o;
    o.reflection_may_raise_divisions = true;
    const Assembly a = test::make_single_assembly(f->mesh, "plate");
    const auto run = test::run_decompose(a, o, true, false);
    INFO(what);
    bool any = false;
    for (const Column& c : run.fine.columns) any = any || c.reflected;
    REQUIRE(any);
    check_reflected_against_whole(a, run.fine, what);
  }
}
