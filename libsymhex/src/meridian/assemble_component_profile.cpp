#include <algorithm>
#include <cmath>
#include <numeric>

#include "meridian/profile_chains.h"

namespace symhex::detail {

namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { return p[x] == x ? x : p[x] = find(p[x]); }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

double signed_area(const std::vector<Vec2>& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) a += cross(loop[i], loop[(i + 1) % loop.size()]);
  return 0.5 * a;
}

double first_moment_r(const std::vector<Vec2>& loop) {  // ∫∫ r dA, signed
  double m = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    m += (a.x + b.x) * cross(a, b);
  }
  return m / 6.0;
}

bool point_in_loop(const Vec2& p, const std::vector<Vec2>& loop) {
  bool in = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2 a = loop[i], b = loop[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

ComponentProfile assemble_component_profile(const std::vector<ProfileChain>& all_chains, std::int32_t component,
                                            bool all_faces_revolution, const Tolerance& tolerance) {
  ComponentProfile prof;
  prof.component = component;
  std::vector<const ProfileChain*> chains;
  for (const auto& c : all_chains)
    if (c.component == component) {
      if (c.closed_meridian) {
        prof.problem = "face " + std::to_string(c.face) + " is closed with a closed meridian (a torus): not supported yet";
        return prof;
      }
      chains.push_back(&c);
    }
  if (chains.empty()) {
    prof.problem = "no face of revolution";
    return prof;
  }
  const int n = static_cast<int>(chains.size());
  auto end_point = [&](int e) { return e % 2 == 0 ? chains[e / 2]->points.front() : chains[e / 2]->points.back(); };
  auto end_tol = [&](int e) { return std::max(chains[e / 2]->tolerance_abs, 10 * tolerance.floor_abs()); };
  UnionFind uf(2 * n);
  for (int i = 0; i < 2 * n; ++i)
    for (int j = i + 1; j < 2 * n; ++j)
      if (norm(end_point(i) - end_point(j)) <= std::max(end_tol(i), end_tol(j))) uf.unite(i, j);
  // Cluster representatives: the mean of the end points.
  std::vector<Vec2> rep(2 * n, {0, 0});
  std::vector<int> count(2 * n, 0);
  std::vector<double> ctol(2 * n, 0);
  for (int e = 0; e < 2 * n; ++e) {
    rep[uf.find(e)] = rep[uf.find(e)] + end_point(e);
    count[uf.find(e)]++;
    ctol[uf.find(e)] = std::max(ctol[uf.find(e)], end_tol(e));
  }
  for (int e = 0; e < 2 * n; ++e)
    if (count[e]) {
      rep[e] = rep[e] * (1.0 / count[e]);
      if (rep[e].x <= ctol[e]) rep[e].x = 0;  // on the axis
    }
  // Graph: node = cluster; edge = chain (id >= 0) or axis segment (-1 - k).
  struct Link { int other; int chain; bool forward; };
  std::vector<std::vector<Link>> links(2 * n);
  for (int c = 0; c < n; ++c) {
    int a = uf.find(2 * c), b = uf.find(2 * c + 1);
    if (a == b) continue;  // a degenerate chain
    links[a].push_back({b, c, true});
    links[b].push_back({a, c, false});
  }
  std::vector<int> axis_nodes;
  for (int e = 0; e < 2 * n; ++e)
    if (count[e] && rep[e].x == 0 && links[e].size() == 1) axis_nodes.push_back(e);
  std::sort(axis_nodes.begin(), axis_nodes.end(), [&](int a, int b) { return rep[a].y < rep[b].y; });
  if (axis_nodes.size() % 2 == 1) {
    prof.problem = "odd number of profile ends on the axis";
  } else {
    for (std::size_t i = 0; i + 1 < axis_nodes.size(); i += 2) {
      links[axis_nodes[i]].push_back({axis_nodes[i + 1], -1, true});
      links[axis_nodes[i + 1]].push_back({axis_nodes[i], -1, false});
    }
  }
  bool closed = prof.problem.empty();
  for (int e = 0; e < 2 * n && closed; ++e)
    if (count[e] && links[e].size() != 2) {
      closed = false;
      prof.problem = "profile not closed near (r, z) = (" + std::to_string(rep[e].x) + ", " +
                     std::to_string(rep[e].y) + "): " + std::to_string(links[e].size()) + " chains meet there";
    }
  if (!closed) return prof;

  // Trace cycles.
  std::vector<char> used_chain(n, 0);
  std::vector<std::vector<char>> used_link(2 * n);
  for (int e = 0; e < 2 * n; ++e) used_link[e].assign(links[e].size(), 0);
  for (int start = 0; start < 2 * n; ++start) {
    if (!count[start]) continue;
    for (std::size_t li = 0; li < links[start].size(); ++li) {
      if (used_link[start][li]) continue;
      std::vector<Vec2> loop;
      std::vector<std::int32_t> faces;
      int node = start;
      std::size_t l = li;
      while (true) {
        used_link[node][l] = 1;
        const Link lk = links[node][l];
        // mark the reverse link used
        for (std::size_t r = 0; r < links[lk.other].size(); ++r)
          if (!used_link[lk.other][r] && links[lk.other][r].chain == lk.chain && links[lk.other][r].other == node) {
            used_link[lk.other][r] = 1;
            break;
          }
        loop.push_back(rep[node]);
        if (lk.chain >= 0) {
          const auto& pts = chains[lk.chain]->points;
          const std::int32_t face = chains[lk.chain]->face;
          faces.push_back(face);
          if (lk.forward)
            for (std::size_t k = 1; k + 1 < pts.size(); ++k) { loop.push_back(pts[k]); faces.push_back(face); }
          else
            for (std::size_t k = pts.size() - 2; k >= 1; --k) { loop.push_back(pts[k]); faces.push_back(face); }
        } else {
          faces.push_back(-1);
        }
        node = lk.other;
        if (node == start) break;
        l = 0;
        while (l < links[node].size() && used_link[node][l]) ++l;
        if (l == links[node].size()) break;
      }
      if (loop.size() >= 3) {
        prof.loops.push_back(std::move(loop));
        prof.segment_faces.push_back(std::move(faces));
      }
    }
  }
  // Orientation by nesting: outer loops CCW, holes CW.
  for (std::size_t i = 0; i < prof.loops.size(); ++i) {
    int depth = 0;
    for (std::size_t j = 0; j < prof.loops.size(); ++j)
      if (i != j && point_in_loop(prof.loops[i][0], prof.loops[j])) ++depth;
    const bool want_ccw = depth % 2 == 0;
    if ((signed_area(prof.loops[i]) > 0) != want_ccw) {
      auto& L = prof.loops[i];
      auto& F = prof.segment_faces[i];
      // Reverse the loop keeping segment i: points[i] -> points[i+1] labelled F[i].
      std::vector<Vec2> rl(L.rbegin(), L.rend());
      std::vector<std::int32_t> rf(F.size());
      const std::size_t m = L.size();
      for (std::size_t k = 0; k < m; ++k) rf[k] = F[(2 * m - 2 - k) % m];
      L = std::move(rl);
      F = std::move(rf);
    }
  }
  // Corner classification: the interior angle on the material side (left of the loop).
  for (const auto& L : prof.loops) {
    std::vector<double> angles;
    std::vector<CornerType> types;
    for (std::size_t i = 0; i < L.size(); ++i) {
      const Vec2 in = L[i] - L[(i + L.size() - 1) % L.size()], out = L[(i + 1) % L.size()] - L[i];
      const double turn = std::atan2(cross(in, out), dot(in, out));  // left turn > 0
      const double alpha = M_PI - turn;
      angles.push_back(alpha);
      const double k = std::round(alpha / (M_PI / 2));  // 1 end, 2 side, 3 corner, 4 reversal
      types.push_back(k <= 1 ? CornerType::kEnd : k == 2 ? CornerType::kSide : k == 3 ? CornerType::kCorner : CornerType::kReversal);
    }
    prof.corner_angles.push_back(std::move(angles));
    prof.corner_types.push_back(std::move(types));
  }
  double moment = 0;
  for (const auto& L : prof.loops) moment += first_moment_r(L);
  prof.revolved_volume = 2 * M_PI * moment;
  prof.complete = all_faces_revolution && !prof.loops.empty();
  if (!all_faces_revolution) prof.problem = "component has cyclic or non-axisymmetric faces";
  return prof;
}

}  // namespace symhex::detail
