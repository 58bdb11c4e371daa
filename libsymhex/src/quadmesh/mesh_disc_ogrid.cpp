// O-grid (butterfly) of a disc: a central square block plus four blocks out to the rim.
#include "symhex/quadmesh/mesh_disc_ogrid.h"

#include <cmath>
#include <string>

#include "quadmesh_detail.h"
#include "symhex/core/error.h"

namespace symhex {

namespace {

constexpr double kPi = 3.14159265358979323846;

QuadMesh build_ogrid(const std::vector<Vec2>& rim, const Vec2& centre, const DiscOgridOptions& options) {
  const int n = static_cast<int>(rim.size());
  if (n < 4 || n % 4 != 0)
    throw GeometryError("O-grid: the rim node count must be a positive multiple of 4, got " + std::to_string(n));
  if (!(options.inner_fraction > 0 && options.inner_fraction < 0.7071))
    throw GeometryError("O-grid: inner_fraction must lie in (0, 0.707)");
  const int m = n / 4;
  double radius = 0;
  for (const Vec2& p : rim) radius += norm(p - centre);
  radius /= n;
  int rings = options.rings;
  if (rings <= 0) {
    double gap = radius * (1.0 - options.inner_fraction * std::sqrt(2.0));
    rings = std::max(1, static_cast<int>(std::lround(gap / (2 * kPi * radius / n))));
  }
  QuadMesh mesh;
  mesh.nodes = rim;
  auto add = [&](const Vec2& p) {
    mesh.nodes.push_back(p);
    return static_cast<std::uint32_t>(mesh.nodes.size() - 1);
  };
  int corner_rim[4];
  Vec2 inner[4];
  for (int s = 0; s < 4; ++s) {
    corner_rim[s] = ((s * m - m / 2) % n + n) % n;  // s = 0 near -45°, then CCW
    inner[s] = centre + (rim[static_cast<std::size_t>(corner_rim[s])] - centre) * (options.inner_fraction * std::sqrt(2.0));
  }
  // Central square: i from inner[3] to inner[0], j from inner[3] to inner[2].
  std::vector<std::uint32_t> sq(static_cast<std::size_t>((m + 1) * (m + 1)));
  auto sqid = [&](int i, int j) -> std::uint32_t& { return sq[static_cast<std::size_t>(j * (m + 1) + i)]; };
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) {
      double u = static_cast<double>(i) / m, v = static_cast<double>(j) / m;
      sqid(i, j) = add(inner[3] * ((1 - u) * (1 - v)) + inner[0] * (u * (1 - v)) + inner[1] * (u * v) + inner[2] * ((1 - u) * v));
    }
  auto square_side = [&](int s, int t) {  // node t of the square side from inner[s] to inner[s+1]
    switch (s) {
      case 0: return sqid(m, t);
      case 1: return sqid(m - t, m);
      case 2: return sqid(0, m - t);
      default: return sqid(t, 0);
    }
  };
  // Radial lines from inner[s] to the rim corner, shared by blocks s-1 and s.
  std::vector<std::vector<std::uint32_t>> radial(4);
  for (int s = 0; s < 4; ++s) {
    const Vec2 a = inner[s], b = rim[static_cast<std::size_t>(corner_rim[s])];
    radial[static_cast<std::size_t>(s)].push_back(square_side(s, 0));
    for (int k = 1; k < rings; ++k) radial[static_cast<std::size_t>(s)].push_back(add(a + (b - a) * (static_cast<double>(k) / rings)));
    radial[static_cast<std::size_t>(s)].push_back(static_cast<std::uint32_t>(corner_rim[s]));
  }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) mesh.quads.push_back({sqid(i, j), sqid(i + 1, j), sqid(i + 1, j + 1), sqid(i, j + 1)});
  for (int s = 0; s < 4; ++s) {
    const int s1 = (s + 1) % 4;
    std::vector<std::uint32_t> id(static_cast<std::size_t>((m + 1) * (rings + 1)));
    auto bid = [&](int t, int k) -> std::uint32_t& { return id[static_cast<std::size_t>(k * (m + 1) + t)]; };
    for (int t = 0; t <= m; ++t) {
      bid(t, 0) = square_side(s, t);
      bid(t, rings) = static_cast<std::uint32_t>((corner_rim[s] + t) % n);
    }
    for (int k = 0; k <= rings; ++k) {
      bid(0, k) = radial[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)];
      bid(m, k) = radial[static_cast<std::size_t>(s1)][static_cast<std::size_t>(k)];
    }
    const Vec2 p00 = mesh.nodes[bid(0, 0)], p10 = mesh.nodes[bid(m, 0)];
    const Vec2 p01 = mesh.nodes[bid(0, rings)], p11 = mesh.nodes[bid(m, rings)];
    for (int k = 1; k < rings; ++k)
      for (int t = 1; t < m; ++t) {
        double u = static_cast<double>(t) / m, v = static_cast<double>(k) / rings;
        Vec2 p = mesh.nodes[bid(t, 0)] * (1 - v) + mesh.nodes[bid(t, rings)] * v + mesh.nodes[bid(0, k)] * (1 - u) +
                 mesh.nodes[bid(m, k)] * u -
                 (p00 * ((1 - u) * (1 - v)) + p10 * (u * (1 - v)) + p11 * (u * v) + p01 * ((1 - u) * v));
        bid(t, k) = add(p);
      }
    for (int k = 0; k < rings; ++k)
      for (int t = 0; t < m; ++t) mesh.quads.push_back({bid(t, k), bid(t, k + 1), bid(t + 1, k + 1), bid(t + 1, k)});
  }
  mesh.region_ids.assign(mesh.quads.size(), 0);
  for (const Quad& q : mesh.quads)
    if (detail::quad_scaled_jacobian(mesh.nodes, q) <= 0)
      throw GeometryError("O-grid: the rim is not star-shaped enough for a butterfly (an inverted quad)");
  return mesh;
}

}  // namespace

QuadMesh mesh_disc_ogrid(int rim_nodes, double radius, const DiscOgridOptions& options) {
  if (!(radius > 0) || !std::isfinite(radius)) throw GeometryError("O-grid: radius must be positive");
  if (rim_nodes < 4 || rim_nodes % 4 != 0)
    throw GeometryError("O-grid: the rim node count must be a positive multiple of 4, got " + std::to_string(rim_nodes));
  std::vector<Vec2> rim;
  for (int k = 0; k < rim_nodes; ++k) {
    double a = 2 * kPi * k / rim_nodes;
    rim.push_back({options.centre.x + radius * std::cos(a), options.centre.y + radius * std::sin(a)});
  }
  return build_ogrid(rim, options.centre, options);
}

QuadMesh mesh_disc_ogrid(const std::vector<Vec2>& rim, const DiscOgridOptions& options) {
  // Area centroid of the rim polygon.
  double a = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < rim.size(); ++k) {
    const Vec2& p = rim[k];
    const Vec2& q = rim[(k + 1) % rim.size()];
    double w = cross(p, q);
    a += w;
    cx += (p.x + q.x) * w;
    cy += (p.y + q.y) * w;
  }
  if (!(a > 0)) throw GeometryError("O-grid: the rim must be counter-clockwise with positive area");
  return build_ogrid(rim, {cx / (3 * a), cy / (3 * a)}, options);
}

}  // namespace symhex
