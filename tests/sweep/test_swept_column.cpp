#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "models/fixtures.h"
#include "models/models.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/error.h"
#include "symhex/sweep/mesh_swept_column.h"

using namespace symhex;

namespace symhex::test_column {
TriangleMesh make_chamfered_plate(int hole_segments, double* faceted_volume);  // test_slice_revolved.cpp
}

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SM = CGAL::Surface_mesh<K::Point_3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SM>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// Distance queries against one input solid.
struct SurfaceDistance {
  SM sm;
  std::unique_ptr<Tree> tree;
  explicit SurfaceDistance(const TriangleMesh& m) {
    std::vector<SM::Vertex_index> v;
    for (const Vec3& p : m.vertices) v.push_back(sm.add_vertex(K::Point_3(p.x, p.y, p.z)));
    for (const auto& t : m.triangles) sm.add_face(v[t[0]], v[t[1]], v[t[2]]);
    tree = std::make_unique<Tree>(faces(sm).first, faces(sm).second, sm);
    tree->accelerate_distance_queries();
  }
  double operator()(const Vec3& p) const { return std::sqrt(tree->squared_distance(K::Point_3(p.x, p.y, p.z))); }
};

Column make_column(int order, double theta0, const std::vector<std::int32_t>& segment_components, SweepKind kind) {
  Column c;
  c.id = 7;
  c.order = order;
  c.sweep = kind;
  c.theta0_rad = theta0;
  for (std::size_t g = 0; g < segment_components.size(); ++g) {
    ColumnSegment s;
    s.component = segment_components[g];
    s.cell = static_cast<std::int32_t>(100 + g);
    c.segments.push_back(s);
    if (std::find(c.components.begin(), c.components.end(), s.component) == c.components.end())
      c.components.push_back(s.component);
  }
  return c;
}

// Axial column: layers z = zs[k], each with C + 1 nodes from r0 to r1.
ColumnMeshInput axial_layers(double r0, double r1, int C, const std::vector<double>& zs, const std::vector<std::int32_t>& seg,
                             int M, double phase, double size) {
  ColumnMeshInput in;
  for (double z : zs) {
    std::vector<Vec2> layer;
    for (int i = 0; i <= C; ++i) layer.push_back({r0 + (r1 - r0) * i / C, z});
    in.layers.push_back(layer);
  }
  in.layer_segment = seg;
  in.group_divisions = M;
  in.phase_rad = phase;
  in.size_abs = size;
  return in;
}

std::vector<double> levels(double a, double b, int bands) {
  std::vector<double> z;
  for (int k = 0; k <= bands; ++k) z.push_back(a + (b - a) * k / bands);
  return z;
}

struct Figures {
  CheckResult check;
  double max_surface_distance = 0;
  std::size_t surface_nodes = 0;
};

// The mesh's conformity, quality and boundary-node distances. Boundary nodes on a linking side
// (is_cut) are cuts through material, not input surface, and are skipped.
template <class IsCut>
Figures analyse(const HexMesh& mesh, const TriangleMesh& input, IsCut is_cut) {
  Figures f;
  f.check = check_hex_mesh(mesh);
  std::map<std::array<std::uint32_t, 4>, int> faces;
  for (const Hex& h : mesh.hexes)
    for (const auto& fc : kHexFaces) {
      std::array<std::uint32_t, 4> key{h[fc[0]], h[fc[1]], h[fc[2]], h[fc[3]]};
      std::sort(key.begin(), key.end());
      ++faces[key];
    }
  std::vector<char> boundary(mesh.nodes.size(), 0);
  for (const auto& [key, count] : faces)
    if (count == 1)
      for (auto v : key) boundary[v] = 1;
  const SurfaceDistance dist(input);
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) {
    if (!boundary[v] || is_cut(mesh.nodes[v])) continue;
    ++f.surface_nodes;
    f.max_surface_distance = std::max(f.max_surface_distance, dist(mesh.nodes[v]));
  }
  return f;
}

void require_quality(const Figures& f) {
  INFO("hexes " << f.check.hexahedra << " min SJ " << f.check.min_scaled_jacobian << " share>=0.5 "
                << f.check.share_scaled_jacobian_ge_0_5 << " dup " << f.check.duplicate_nodes << " overused "
                << f.check.overused_faces << " open " << f.check.open_boundary_edges << " misoriented "
                << f.check.misoriented_faces);
  CHECK(f.check.ok());
  CHECK(f.check.inverted == 0);
  CHECK(f.check.duplicate_nodes == 0);
  CHECK(f.check.overused_faces == 0);
  CHECK(f.check.open_boundary_edges == 0);
  CHECK(f.check.unused_nodes == 0);
  CHECK(f.check.pieces == 1);
  CHECK(f.check.min_scaled_jacobian >= 0.3);
  CHECK(f.check.share_scaled_jacobian_ge_0_5 >= 0.95);
}

// Chord deficit of an M-gon against its circle: (2π/M)²/6.
double chord_deficit(int M) { return std::pow(2 * M_PI / M, 2) / 6; }

// Faces of the master sector lying on θ = theta (all four nodes), as sorted node positions.
std::vector<std::array<Vec3, 4>> faces_on_theta(const HexMesh& mesh, double theta) {
  std::map<std::array<std::uint32_t, 4>, int> count;
  for (const Hex& h : mesh.hexes)
    for (const auto& fc : kHexFaces) {
      std::array<std::uint32_t, 4> key{h[fc[0]], h[fc[1]], h[fc[2]], h[fc[3]]};
      std::sort(key.begin(), key.end());
      ++count[key];
    }
  std::vector<std::array<Vec3, 4>> out;
  const Vec3 n{-std::sin(theta), std::cos(theta), 0};
  for (const auto& [key, c] : count) {
    if (c != 1) continue;
    bool on = true;
    for (auto v : key) on = on && std::abs(dot(mesh.nodes[v], n)) < 1e-9 && dot(mesh.nodes[v], {std::cos(theta), std::sin(theta), 0}) > 0;
    if (on) {
      std::array<Vec3, 4> f;
      for (int i = 0; i < 4; ++i) f[i] = mesh.nodes[key[i]];
      out.push_back(f);
    }
  }
  return out;
}

Vec3 rotate_z(const Vec3& p, double a) {
  return {p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a), p.z};
}

// The θ1 faces of the master are the θ0 faces rotated by 2π/n (each matched within 1e-9 L).
void check_periodic_faces(const HexMesh& master, double theta0, int n) {
  const auto f0 = faces_on_theta(master, theta0), f1 = faces_on_theta(master, theta0 + 2 * M_PI / n);
  REQUIRE(!f0.empty());
  REQUIRE(f0.size() == f1.size());
  std::size_t matched = 0;
  for (const auto& a : f0) {
    Vec3 ca{0, 0, 0};
    for (const Vec3& p : a) ca += rotate_z(p, 2 * M_PI / n) * 0.25;
    for (const auto& b : f1) {
      Vec3 cb{0, 0, 0};
      for (const Vec3& p : b) cb += p * 0.25;
      if (distance(ca, cb) < 1e-9 * 100) {
        bool all = true;
        for (const Vec3& p : a) {
          const Vec3 q = rotate_z(p, 2 * M_PI / n);
          bool found = false;
          for (const Vec3& r : b) found = found || distance(q, r) < 1e-9 * 100;
          all = all && found;
        }
        if (all) ++matched;
        break;
      }
    }
  }
  CHECK(matched == f0.size());
}

// Nodes on the linking sides (r = r0 or r1 exactly) sit at list angles phase + 2πj/M.
void check_arc_nodes(const HexMesh& mesh, double r0, double r1, int M, double phase) {
  std::size_t on = 0, bad = 0;
  for (const Vec3& p : mesh.nodes) {
    const double r = std::hypot(p.x, p.y);
    if (std::abs(r - r0) > 1e-9 && std::abs(r - r1) > 1e-9) continue;
    ++on;
    const double j = (std::atan2(p.y, p.x) - phase) * M / (2 * M_PI);
    if (std::abs(j - std::round(j)) > 1e-6) ++bad;
  }
  CHECK(on > 0);
  CHECK(bad == 0);
}

struct FlangeCase {
  int n;
  double size;
};

}  // namespace

TEST_CASE("swept column: bolt-hole flanges C3, C8, C10 (axial): conformal, periodic, exact volume", "[sweep][column]") {
  for (const FlangeCase fc : {FlangeCase{3, 1.5}, FlangeCase{8, 1.5}, FlangeCase{10, 1.5}}) {
    const int n = fc.n, hs = 24;
    INFO("n = " << n);
    const auto f = models::make_flange(n, 96, hs);  // holes r = 4 at pitch 40, z 0..10
    Assembly a;
    a.components.push_back({"flange", "", 0, f.mesh});
    const double r0 = 34, r1 = 46;
    const int Kn = static_cast<int>(std::ceil(2 * M_PI * 40 / (n * fc.size)));
    const int M = n * Kn;
    const double phase = M_PI / n;  // θ0 = π/n: halfway between holes 0 and 1
    const Column col = make_column(n, phase, {0}, SweepKind::kAxial);
    const int C = 8, L = 7;
    ColumnMeshInput in = axial_layers(r0, r1, C, levels(0, 10, L), std::vector<std::int32_t>(L, 0), M, phase, fc.size);
    const auto t0 = std::chrono::steady_clock::now();
    const ColumnMeshResult res = mesh_swept_column(a, Axis{}, col, in);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    WARN("C" << n << " flange column: " << res.mesh.hex_count() << " hexes (" << res.direct_hexahedra << " direct, "
             << res.direct_quadrilaterals << " quads), " << secs << " s, " << res.mesh.hex_count() / secs
             << " hexes/s, min SJ " << res.min_scaled_jacobian);
    CHECK(res.mesh.hex_count() == n * res.direct_hexahedra);
    CHECK(res.masked_out > 0);  // the hole's inside
    CHECK(res.direct_hexahedra + res.masked_out == res.direct_quadrilaterals * L);
    const auto fig = analyse(res.mesh, f.mesh, [&](const Vec3& p) {
      const double r = std::hypot(p.x, p.y);
      return std::abs(r - r0) < 1e-9 || std::abs(r - r1) < 1e-9;
    });
    require_quality(fig);
    CHECK(res.min_scaled_jacobian == Approx(fig.check.min_scaled_jacobian).margin(1e-9));
    // Volume: the input restricted to the box r in [34, 46] (the holes lie inside it).
    const double v_in = (M_PI * (r1 * r1 - r0 * r0) - n * models::regular_polygon_area(4, hs)) * 10;
    CHECK(std::abs(fig.check.volume - v_in) / v_in <= std::max(0.01, chord_deficit(M)));
    CHECK(fig.max_surface_distance <= 4 * (1 - std::cos(M_PI / hs)) + 1e-6);
    CHECK(fig.surface_nodes > 0);
    check_arc_nodes(res.mesh, r0, r1, M, phase);
    for (int c : res.mesh.component_ids) CHECK(c == 0);
    for (int c : res.mesh.cell_ids) CHECK(c == 100);
    for (int k : res.mesh.kind_ids) CHECK(k == static_cast<int>(CellKind::kSector));
    REQUIRE(res.mesh.component_names == std::vector<std::string>{"flange"});

    // The master sector alone: its periodic faces coincide after rotation by 2π/n, and an
    // axial sweep with straight walls keeps every node's (x, y) from layer to layer.
    in.pattern = false;
    const ColumnMeshResult master = mesh_swept_column(a, Axis{}, col, in);
    CHECK(master.mesh.hex_count() == res.direct_hexahedra);
    check_periodic_faces(master.mesh, phase, n);
    std::size_t moved = 0;
    for (const Hex& h : master.mesh.hexes)
      for (int i = 0; i < 4; ++i) {
        const Vec3 p = master.mesh.nodes[h[i]], q = master.mesh.nodes[h[4 + i]];
        if (p.x != q.x || p.y != q.y) ++moved;
      }
    CHECK(moved == 0);
  }
}

TEST_CASE("swept column: a single port (n = 1) is one 360° cell", "[sweep][column]") {
  const int hs = 24;
  const auto f = models::make_single_port_flange(96, hs);
  Assembly a;
  a.components.push_back({"plate", "", 0, f.mesh});
  const double r0 = 34, r1 = 46, size = 1.5;
  const int M = static_cast<int>(std::ceil(2 * M_PI * 40 / size));
  const Column col = make_column(1, M_PI, {0}, SweepKind::kAxial);
  const int C = 8, L = 7;
  const ColumnMeshInput in = axial_layers(r0, r1, C, levels(0, 10, L), std::vector<std::int32_t>(L, 0), M, M_PI, size);
  const ColumnMeshResult res = mesh_swept_column(a, Axis{}, col, in);
  CHECK(res.mesh.hex_count() == res.direct_hexahedra);
  const auto fig = analyse(res.mesh, f.mesh, [&](const Vec3& p) {
    const double r = std::hypot(p.x, p.y);
    return std::abs(r - r0) < 1e-9 || std::abs(r - r1) < 1e-9;
  });
  require_quality(fig);
  const double v_in = (M_PI * (r1 * r1 - r0 * r0) - models::regular_polygon_area(4, hs)) * 10;
  CHECK(std::abs(fig.check.volume - v_in) / v_in <= std::max(0.01, chord_deficit(M)));
  CHECK(fig.max_surface_distance <= 4 * (1 - std::cos(M_PI / hs)) + 1e-6);
  check_arc_nodes(res.mesh, r0, r1, M, M_PI);
}

// Layers with the same line but other node spacing (a cap row pieced at footprint vertices):
// the cross-section maps onto every layer at the same conformal fraction of the line, not to
// the same node index, so the straight holes' walls stay straight (every node keeps its (x, y)
// from layer to layer within 2 % of the size) and the quality is that of the uniform layers.
TEST_CASE("swept column: layers spaced unlike the middle layer keep the sweep straight", "[sweep][column]") {
  const int n = 8, hs = 24;
  const auto f = models::make_flange(n, 96, hs);
  Assembly a;
  a.components.push_back({"flange", "", 0, f.mesh});
  const double r0 = 34, r1 = 46, size = 1.5, phase = M_PI / n;
  const int M = n * static_cast<int>(std::ceil(2 * M_PI * 40 / (n * size)));
  const Column col = make_column(n, phase, {0}, SweepKind::kAxial);
  const int C = 8, L = 6;
  ColumnMeshInput in = axial_layers(r0, r1, C, levels(0, 10, L), std::vector<std::int32_t>(L, 0), M, phase, size);
  // The caps' interior nodes crowd towards r0 (fraction u²), the middle layers stay uniform.
  for (int k : {0, L})
    for (int i = 1; i < C; ++i) in.layers[k][i].x = r0 + (r1 - r0) * std::pow(static_cast<double>(i) / C, 2);
  in.pattern = false;
  const ColumnMeshResult res = mesh_swept_column(a, Axis{}, col, in);
  const CheckResult c = check_hex_mesh(res.mesh);
  INFO("min SJ " << c.min_scaled_jacobian << " >= 0.5 " << c.share_scaled_jacobian_ge_0_5);
  CHECK(c.inverted == 0);
  CHECK(c.min_scaled_jacobian >= 0.45);
  CHECK(c.share_scaled_jacobian_ge_0_5 >= 0.95);
  // By node index the crowded caps would shift nodes by up to (r1 - r0)/4 = 3 against the
  // middle layers; by arc length only the piecewise-linear U of each layer differs (chords of
  // ln r between nodes spaced otherwise, and the loops' re-sliced nodes with them).
  double shift = 0;
  for (const Hex& h : res.mesh.hexes)
    for (int i = 0; i < 4; ++i) {
      const Vec3 p = res.mesh.nodes[h[i]], q = res.mesh.nodes[h[4 + i]];
      shift = std::max(shift, std::hypot(p.x - q.x, p.y - q.y));
    }
  WARN("largest (x, y) shift of a node between layers " << shift);
  CHECK(shift <= 0.02 * size);
}

TEST_CASE("swept column: blind holes are masked out in the drilled segment only", "[sweep][column]") {
  const int n = 8, hs = 24;
  const double depth = 6, zb = 10 - depth;
  const auto f = models::make_blind_holes(n, 96, hs, depth);
  Assembly a;
  a.components.push_back({"plate", "", 0, f.mesh});
  const double r0 = 34, r1 = 46, size = 1.5, phase = M_PI / n;
  const int M = n * static_cast<int>(std::ceil(2 * M_PI * 40 / (n * size)));
  Column col = make_column(n, phase, {0, 0}, SweepKind::kAxial);
  std::vector<double> zs = levels(0, zb, 3);
  for (double z : levels(zb, 10, 4)) if (z > zb) zs.push_back(z);
  const std::vector<std::int32_t> seg = {0, 0, 0, 1, 1, 1, 1};
  const ColumnMeshInput in = axial_layers(r0, r1, 8, zs, seg, M, phase, size);
  const ColumnMeshResult res = mesh_swept_column(a, Axis{}, col, in);
  const auto fig = analyse(res.mesh, f.mesh, [&](const Vec3& p) {
    const double r = std::hypot(p.x, p.y);
    return std::abs(r - r0) < 1e-9 || std::abs(r - r1) < 1e-9;
  });
  require_quality(fig);
  const double v_in = M_PI * (r1 * r1 - r0 * r0) * 10 - n * models::regular_polygon_area(4, hs) * depth;
  CHECK(std::abs(fig.check.volume - v_in) / v_in <= std::max(0.01, chord_deficit(M)));
  CHECK(fig.max_surface_distance <= 4 * (1 - std::cos(M_PI / hs)) + 1e-6);
  // Hexes over the hole of the master sector (centre at 2π/n, r 40): present below zb, none above.
  const Vec3 hc{40 * std::cos(2 * M_PI / n), 40 * std::sin(2 * M_PI / n), 0};
  std::size_t below = 0, above = 0;
  for (const Hex& h : res.mesh.hexes) {
    Vec3 c{0, 0, 0};
    for (auto v : h) c += res.mesh.nodes[v] * 0.125;
    if (std::hypot(c.x - hc.x, c.y - hc.y) < 3.5) (c.z < zb ? below : above)++;
  }
  CHECK(above == 0);
  CHECK(below > 0);
  CHECK(below % 3 == 0);
  // What was masked: the hole's quads in each of the 4 drilled bands, and nothing else.
  CHECK(res.masked_out == below / 3 * 4);
  CHECK(res.direct_hexahedra + res.masked_out == res.direct_quadrilaterals * 7);
}

TEST_CASE("swept column: counterbored holes give two loops and masks per segment", "[sweep][column]") {
  const int n = 8, hs = 24;
  const double cb_r = 6, cb_d = 3, zc = 10 - cb_d;
  const auto f = models::make_counterbored_holes(n, 96, hs, cb_r, cb_d);
  Assembly a;
  a.components.push_back({"plate", "", 0, f.mesh});
  const double r0 = 32, r1 = 48, size = 1.2, phase = M_PI / n;
  const int M = n * static_cast<int>(std::ceil(2 * M_PI * 40 / (n * size)));
  const Column col = make_column(n, phase, {0, 0}, SweepKind::kAxial);
  std::vector<double> zs = levels(0, zc, 5);
  for (double z : levels(zc, 10, 3)) if (z > zc) zs.push_back(z);
  const std::vector<std::int32_t> seg = {0, 0, 0, 0, 0, 1, 1, 1};
  const ColumnMeshInput in = axial_layers(r0, r1, 12, zs, seg, M, phase, size);
  const ColumnMeshResult res = mesh_swept_column(a, Axis{}, col, in);
  const auto fig = analyse(res.mesh, f.mesh, [&](const Vec3& p) {
    const double r = std::hypot(p.x, p.y);
    return std::abs(r - r0) < 1e-9 || std::abs(r - r1) < 1e-9;
  });
  require_quality(fig);
  const double v_in = M_PI * (r1 * r1 - r0 * r0) * 10 -
                      n * (models::regular_polygon_area(4, hs) * zc + models::regular_polygon_area(cb_r, hs) * cb_d);
  CHECK(std::abs(fig.check.volume - v_in) / v_in <= std::max(0.01, chord_deficit(M)));
  CHECK(fig.max_surface_distance <= cb_r * (1 - std::cos(M_PI / hs)) + 1e-6);
  // The annulus 4 < ρ < 6 around the hole is material below zc only; ρ < 4 never.
  const Vec3 hc{40 * std::cos(2 * M_PI / n), 40 * std::sin(2 * M_PI / n), 0};
  std::size_t ring_below = 0, ring_above = 0, core = 0;
  for (const Hex& h : res.mesh.hexes) {
    Vec3 c{0, 0, 0};
    for (auto v : h) c += res.mesh.nodes[v] * 0.125;
    const double rho = std::hypot(c.x - hc.x, c.y - hc.y);
    if (rho < 3.5) ++core;
    if (rho > 4.3 && rho < 5.5) (c.z < zc ? ring_below : ring_above)++;
  }
  CHECK(core == 0);
  CHECK(ring_above == 0);
  CHECK(ring_below > 0);
}

TEST_CASE("swept column: radial ports through a casing wall (radial sweep, blended sections)", "[sweep][column]") {
  const int n = 6, N = 48;
  const TriangleMesh wall = models::make_annulus(100, 110, 0, 80, N);
  std::vector<TriangleMesh> ports;
  const TriangleMesh port = models::translate(
      models::rotate(models::make_cylinder(8, 90, 120, N, M_PI / N), Axis{{0, 0, 0}, {0, 1, 0}}, M_PI / 2), {0, 0, 40});
  for (int j = 0; j < n; ++j) ports.push_back(models::rotate(port, Axis{}, 2 * M_PI * j / n));
  const TriangleMesh casing = models::subtract(wall, models::merge_meshes(ports));
  Assembly a;
  a.components.push_back({"casing", "", 0, casing});
  const double size = 2.0, phase = M_PI / n, z0 = 20, z1 = 60;
  const int M = n * static_cast<int>(std::ceil(2 * M_PI * 105 / (n * size)));
  const Column col = make_column(n, phase, {0}, SweepKind::kRadial);
  ColumnMeshInput in;
  const int C = 20, L = 5;
  for (int k = 0; k <= L; ++k) {
    std::vector<Vec2> layer;
    for (int i = 0; i <= C; ++i) layer.push_back({100 + 10.0 * k / L, z0 + (z1 - z0) * i / C});
    in.layers.push_back(layer);
  }
  in.layer_segment.assign(L, 0);
  in.group_divisions = M;
  in.phase_rad = phase;
  in.size_abs = size;
  const ColumnMeshResult res = mesh_swept_column(a, Axis{}, col, in);
  const auto fig = analyse(res.mesh, casing, [&](const Vec3& p) {
    return std::abs(p.z - z0) < 1e-9 || std::abs(p.z - z1) < 1e-9;
  });
  require_quality(fig);
  // The casing between z0 and z1: its volume minus the two intact end slabs (faceted rings).
  const double ring = models::regular_polygon_area(110, N) - models::regular_polygon_area(100, N);
  const double v_in = casing.volume() - ring * (80 - (z1 - z0));
  const double deficit = std::max(chord_deficit(M), chord_deficit(N));
  CHECK(std::abs(fig.check.volume - v_in) / v_in <= std::max(0.01, deficit));
  CHECK(fig.max_surface_distance <= 110 * (1 - std::cos(M_PI / N)) + 1e-6);
  // The port's section narrows in θ from the bore to the rim, so its loop nodes move per
  // layer: no node of the master sector's port (θ = 2π/n) lies inside the port, and on every
  // layer some lie on its wall (the outer cap's loop comes from a slice nudged a quarter band
  // inwards, the faceted rim touching r = 110 only at its vertices: 0.03 off there).
  CHECK(fig.surface_nodes > 0);
  const double tp = 2 * M_PI / n;
  std::map<long, std::size_t> on_wall;
  std::size_t inside_port = 0;
  for (const Vec3& p : res.mesh.nodes) {
    const double along = p.x * std::cos(tp) + p.y * std::sin(tp), across = -p.x * std::sin(tp) + p.y * std::cos(tp);
    if (along <= 0) continue;
    const double d = std::hypot(across, p.z - 40);
    if (d < 8 * std::cos(M_PI / N) - 1e-6) ++inside_port;
    if (d < 8 + 0.05) ++on_wall[std::lround(std::hypot(p.x, p.y) * 1000)];
  }
  CHECK(inside_port == 0);
  CHECK(on_wall.size() == static_cast<std::size_t>(L + 1));
}

namespace {
ColumnMeshResult mesh_chamfered(TriangleMesh& plate, int hs) {
  plate = symhex::test_column::make_chamfered_plate(hs, nullptr);
  Assembly a;
  a.components.push_back({"plate", "", 0, plate});
  const double size = 1.5;
  const int M = static_cast<int>(std::ceil(2 * M_PI * 40 / size));
  const ColumnMeshInput in =
      axial_layers(30, 50, 14, levels(0, 10, 10), std::vector<std::int32_t>(10, 0), M, M_PI, size);
  return mesh_swept_column(a, Axis{}, make_column(1, M_PI, {0}, SweepKind::kOblique), in);
}
}  // namespace

// The loop grows from radius 4 to 6 over two layers of thickness 1 (45° chamfer, size 1.5).
// Measured min scaled Jacobian: 0.078 with the plain harmonic blend of the loop displacements
// (the first ring of quads squeezed against the unmoved interior), 0.335 (99.85 % >= 0.5) with
// the similarity part of each loop's displacement carried by its harmonic weight and the
// node-wise improvement of the worst hexes on the moved layers.
TEST_CASE("swept column: the chamfered hole meets the quality bounds", "[sweep][column]") {
  TriangleMesh plate;
  const ColumnMeshResult res = mesh_chamfered(plate, 32);
  const CheckResult c = check_hex_mesh(res.mesh);
  CHECK(c.min_scaled_jacobian >= 0.3);
  CHECK(c.share_scaled_jacobian_ge_0_5 >= 0.95);
}

TEST_CASE("swept column: a chamfered hole (oblique: loop nodes follow the cone, interior blended)", "[sweep][column]") {
  const int hs = 32;
  double faceted = 0;
  const TriangleMesh plate = symhex::test_column::make_chamfered_plate(hs, &faceted);
  Assembly a;
  a.components.push_back({"plate", "", 0, plate});
  const double r0 = 30, r1 = 50, size = 1.5;
  const int M = static_cast<int>(std::ceil(2 * M_PI * 40 / size));
  const Column col = make_column(1, M_PI, {0}, SweepKind::kOblique);
  const int C = 14, L = 10;
  const ColumnMeshInput in = axial_layers(r0, r1, C, levels(0, 10, L), std::vector<std::int32_t>(L, 0), M, M_PI, size);
  const ColumnMeshResult res = mesh_swept_column(a, Axis{}, col, in);

  const auto fig = analyse(res.mesh, plate, [&](const Vec3& p) {
    const double r = std::hypot(p.x, p.y);
    return std::abs(r - r0) < 1e-9 || std::abs(r - r1) < 1e-9;
  });
  // Conformal and valid; the quality bounds also in the case above.
  CHECK(fig.check.ok());
  CHECK(fig.check.inverted == 0);
  CHECK(fig.check.min_scaled_jacobian >= 0.3);
  CHECK(fig.check.share_scaled_jacobian_ge_0_5 >= 0.95);
  const double a1 = models::regular_polygon_area(4, hs), a2 = models::regular_polygon_area(6, hs);
  const double v_in = M_PI * (r1 * r1 - r0 * r0) * 10 - (a1 * 8 + 2.0 / 3.0 * (a1 + a2 + std::sqrt(a1 * a2)));
  CHECK(std::abs(fig.check.volume - v_in) / v_in <= std::max(0.01, chord_deficit(M)));
  CHECK(fig.max_surface_distance <= 6 * (1 - std::cos(M_PI / hs)) + 1e-6);
  // The top layer's hole is the chamfer's wide end: boundary nodes at z = 10 near the hole
  // lie at ρ ≈ 6, at z = 5 at ρ ≈ 4.
  double rho_top = 0, rho_mid = 0;
  for (const Vec3& p : res.mesh.nodes) {
    const double rho = std::hypot(p.x - 40, p.y);
    if (rho > 7) continue;
    if (std::abs(p.z - 10) < 1e-9) rho_top = rho_top == 0 ? rho : std::min(rho_top, rho);
    if (std::abs(p.z - 5) < 1e-9) rho_mid = rho_mid == 0 ? rho : std::min(rho_mid, rho);
  }
  CHECK(rho_top == Approx(6).margin(6 * (1 - std::cos(M_PI / hs)) + 1e-6));
  CHECK(rho_mid == Approx(4).margin(4 * (1 - std::cos(M_PI / hs)) + 1e-4));
}

TEST_CASE("swept column: bad inputs are rejected with the column named", "[sweep][column]") {
  const auto f = models::make_flange(8, 96, 24);
  Assembly a;
  a.components.push_back({"flange", "", 0, f.mesh});
  const double phase = M_PI / 8;
  Column col = make_column(8, phase, {0}, SweepKind::kAxial);
  ColumnMeshInput in = axial_layers(34, 46, 8, levels(0, 10, 4), {0, 0, 0, 0}, 8 * 17, phase, 1.5);
  in.group_divisions = 8 * 17 + 1;
  CHECK_THROWS_WITH(mesh_swept_column(a, Axis{}, col, in), Catch::Contains("column 7") && Catch::Contains("multiple"));
  in.group_divisions = 8 * 17;
  col.theta0_rad = phase + 0.001;
  CHECK_THROWS_WITH(mesh_swept_column(a, Axis{}, col, in), Catch::Contains("not a node of the group's angle list"));
  col.theta0_rad = 0;  // through hole 0: the feature is cut by the sector boundary
  in.phase_rad = 0;
  CHECK_THROWS_AS(mesh_swept_column(a, Axis{}, col, in), GeometryError);
  col.theta0_rad = phase;
  in.phase_rad = phase;
  in.layer_segment = {0, 0, 0};
  CHECK_THROWS_WITH(mesh_swept_column(a, Axis{}, col, in), Catch::Contains("layer_segment"));
}
