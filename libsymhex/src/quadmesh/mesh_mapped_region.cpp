// Mapped (transfinite) and submapped meshing of one-loop regions.
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <map>
#include <unordered_map>

#include "quadmesh_detail.h"
#include "symhex/core/error.h"

namespace symhex::detail {

namespace {

// Normalised arc-length parameters of the nodes of one side.
std::vector<double> side_parameters(const std::vector<Vec2>& nodes, const std::vector<std::uint32_t>& side) {
  std::vector<double> s(side.size(), 0.0);
  for (std::size_t k = 1; k < side.size(); ++k) s[k] = s[k - 1] + norm(nodes[side[k]] - nodes[side[k - 1]]);
  double total = s.back();
  for (double& v : s) v = total > 0 ? v / total : 0.0;
  return s;
}

}  // namespace

std::vector<Quad> mesh_mapped_region(std::vector<Vec2>& nodes, const std::vector<std::uint32_t>& loop,
                                     const std::vector<int>& corners) {
  const int n = static_cast<int>(loop.size());
  const int c0 = corners[0], c1 = corners[1], c2 = corners[2], c3 = corners[3];
  const int m = c1 - c0, nn = c2 - c1;
  if (m != c3 - c2 || nn != c0 + n - c3 || m < 1 || nn < 1)
    throw InternalError("mapped region: opposite sides have different counts");
  auto at = [&](int k) { return loop[static_cast<std::size_t>(((k % n) + n) % n)]; };
  std::vector<std::uint32_t> bottom, top, left, right;
  for (int i = 0; i <= m; ++i) { bottom.push_back(at(c0 + i)); top.push_back(at(c3 - i)); }
  for (int j = 0; j <= nn; ++j) { right.push_back(at(c1 + j)); left.push_back(at(c0 - j)); }
  std::vector<double> sb = side_parameters(nodes, bottom), st = side_parameters(nodes, top);
  std::vector<double> sl = side_parameters(nodes, left), sr = side_parameters(nodes, right);
  const Vec2 p00 = nodes[bottom.front()], p10 = nodes[bottom.back()];
  const Vec2 p01 = nodes[top.front()], p11 = nodes[top.back()];
  std::vector<std::uint32_t> grid(static_cast<std::size_t>((m + 1) * (nn + 1)));
  auto g = [&](int i, int j) -> std::uint32_t& { return grid[static_cast<std::size_t>(j * (m + 1) + i)]; };
  for (int i = 0; i <= m; ++i) { g(i, 0) = bottom[static_cast<std::size_t>(i)]; g(i, nn) = top[static_cast<std::size_t>(i)]; }
  for (int j = 0; j <= nn; ++j) { g(0, j) = left[static_cast<std::size_t>(j)]; g(m, j) = right[static_cast<std::size_t>(j)]; }
  for (int j = 1; j < nn; ++j) {
    for (int i = 1; i < m; ++i) {
      // (u, v) where the lines of constant i (bottom to top) and constant j (left to
      // right) cross in parameter space: the boundary's spacing carries inside.
      double db = st[static_cast<std::size_t>(i)] - sb[static_cast<std::size_t>(i)];
      double dl = sr[static_cast<std::size_t>(j)] - sl[static_cast<std::size_t>(j)];
      double u = (sb[static_cast<std::size_t>(i)] + sl[static_cast<std::size_t>(j)] * db) / (1.0 - db * dl);
      double v = sl[static_cast<std::size_t>(j)] + u * dl;
      const Vec2 b = nodes[bottom[static_cast<std::size_t>(i)]], t = nodes[top[static_cast<std::size_t>(i)]];
      const Vec2 l = nodes[left[static_cast<std::size_t>(j)]], r = nodes[right[static_cast<std::size_t>(j)]];
      Vec2 p = b * (1 - v) + t * v + l * (1 - u) + r * u -
               (p00 * ((1 - u) * (1 - v)) + p10 * (u * (1 - v)) + p11 * (u * v) + p01 * ((1 - u) * v));
      g(i, j) = static_cast<std::uint32_t>(nodes.size());
      nodes.push_back(p);
    }
  }
  std::vector<Quad> quads;
  quads.reserve(static_cast<std::size_t>(m * nn));
  for (int j = 0; j < nn; ++j)
    for (int i = 0; i < m; ++i) quads.push_back({g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)});
  return quads;
}

bool mesh_submapped_region(std::vector<Vec2>& nodes, const std::vector<std::uint32_t>& loop,
                           const std::vector<int>& dirs, std::vector<Quad>& quads) {
  static const int kDi[4] = {1, 0, -1, 0}, kDj[4] = {0, 1, 0, -1};
  const std::size_t n = loop.size();
  std::vector<int> I(n + 1), J(n + 1);
  I[0] = J[0] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    I[k + 1] = I[k] + kDi[dirs[k]];
    J[k + 1] = J[k] + kDj[dirs[k]];
  }
  if (I[n] != 0 || J[n] != 0) return false;
  const int i0 = *std::min_element(I.begin(), I.end()), i1 = *std::max_element(I.begin(), I.end());
  const int j0 = *std::min_element(J.begin(), J.end()), j1 = *std::max_element(J.begin(), J.end());
  const int w = i1 - i0, h = j1 - j0;
  if (w < 1 || h < 1) return false;
  const long long gw = w + 1;
  auto key = [&](int i, int j) { return static_cast<long long>(j - j0) * gw + (i - i0); };
  std::unordered_map<long long, std::uint32_t> boundary;
  for (std::size_t k = 0; k < n; ++k)
    if (!boundary.emplace(key(I[k], J[k]), loop[k]).second) return false;  // index polygon touches itself
  // Winding number of every cell from the vertical edges (ray to +i).
  std::vector<int> wind(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  std::vector<std::vector<std::pair<int, int>>> rows(static_cast<std::size_t>(h));
  for (std::size_t k = 0; k < n; ++k) {
    if (dirs[k] == 1) rows[static_cast<std::size_t>(J[k] - j0)].push_back({I[k] - i0, +1});
    if (dirs[k] == 3) rows[static_cast<std::size_t>(J[k + 1] - j0)].push_back({I[k] - i0, -1});
  }
  for (int j = 0; j < h; ++j) {
    std::vector<int> acc(static_cast<std::size_t>(w + 1), 0);
    for (auto& [x, s] : rows[static_cast<std::size_t>(j)]) acc[static_cast<std::size_t>(x)] += s;
    int suffix = 0;
    for (int i = w - 1; i >= 0; --i) {
      suffix += acc[static_cast<std::size_t>(i + 1)];
      if (suffix != 0 && suffix != 1) return false;
      wind[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)] = suffix;
    }
  }
  auto inside = [&](int ci, int cj) {
    if (ci < 0 || cj < 0 || ci >= w || cj >= h) return false;
    return wind[static_cast<std::size_t>(cj) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ci)] == 1;
  };
  // Grid points: boundary ones map to loop nodes, interior ones are unknowns.
  std::vector<std::int64_t> id(static_cast<std::size_t>((w + 1) * (h + 1)), -1);
  std::vector<std::pair<int, int>> unknowns;
  for (int j = 0; j <= h; ++j) {
    for (int i = 0; i <= w; ++i) {
      int cells = inside(i - 1, j - 1) + inside(i, j - 1) + inside(i - 1, j) + inside(i, j);
      if (cells == 0) continue;
      auto it = boundary.find(key(i + i0, j + j0));
      std::size_t gk = static_cast<std::size_t>(j) * static_cast<std::size_t>(w + 1) + static_cast<std::size_t>(i);
      if (it != boundary.end()) {
        id[gk] = it->second;
      } else {
        if (cells != 4) return false;
        id[gk] = -2 - static_cast<std::int64_t>(unknowns.size());
        unknowns.push_back({i, j});
      }
    }
  }
  auto gid = [&](int i, int j) { return id[static_cast<std::size_t>(j) * static_cast<std::size_t>(w + 1) + static_cast<std::size_t>(i)]; };
  // Harmonic map: every interior node the average of its four grid neighbours.
  const int u = static_cast<int>(unknowns.size());
  std::vector<Vec2> pos(unknowns.size());
  if (u > 0) {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd bx = Eigen::VectorXd::Zero(u), by = Eigen::VectorXd::Zero(u);
    static const int ni[4] = {1, -1, 0, 0}, nj[4] = {0, 0, 1, -1};
    for (int r = 0; r < u; ++r) {
      auto [i, j] = unknowns[static_cast<std::size_t>(r)];
      trip.emplace_back(r, r, 4.0);
      for (int d = 0; d < 4; ++d) {
        std::int64_t v = gid(i + ni[d], j + nj[d]);
        if (v >= 0) {
          bx[r] += nodes[static_cast<std::size_t>(v)].x;
          by[r] += nodes[static_cast<std::size_t>(v)].y;
        } else {
          trip.emplace_back(r, static_cast<int>(-2 - v), -1.0);
        }
      }
    }
    Eigen::SparseMatrix<double> A(u, u);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) return false;
    Eigen::VectorXd x = solver.solve(bx), y = solver.solve(by);
    for (int r = 0; r < u; ++r) pos[static_cast<std::size_t>(r)] = {x[r], y[r]};
  }
  const std::uint32_t base = static_cast<std::uint32_t>(nodes.size());
  nodes.insert(nodes.end(), pos.begin(), pos.end());
  auto node = [&](int i, int j) {
    std::int64_t v = gid(i, j);
    return v >= 0 ? static_cast<std::uint32_t>(v) : base + static_cast<std::uint32_t>(-2 - v);
  };
  quads.clear();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (inside(i, j)) quads.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  return true;
}

}  // namespace symhex::detail
