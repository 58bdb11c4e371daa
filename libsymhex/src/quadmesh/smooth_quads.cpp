// Constrained smoothing: Laplacian moves accepted only when they keep every quad around
// the node valid and do not lower its worst scaled Jacobian; then a local search on the
// nodes of the worst quads. Boundary nodes (index < first_free) never move.
#include <algorithm>
#include <cmath>

#include "quadmesh_detail.h"

namespace symhex::detail {

double quad_scaled_jacobian(const std::vector<Vec2>& nodes, const Quad& q) {
  double worst = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Vec2& p = nodes[q[k]];
    Vec2 a = nodes[q[(k + 1) % 4]] - p, b = nodes[q[(k + 3) % 4]] - p;
    double la = norm(a), lb = norm(b);
    if (!(la > 0) || !(lb > 0)) return -1.0;
    worst = std::min(worst, cross(a, b) / (la * lb));
  }
  return worst;
}

namespace {

struct Incidence {
  std::vector<std::uint32_t> start, quads;
};

Incidence build_incidence(std::size_t node_count, const std::vector<Quad>& quads) {
  Incidence inc;
  inc.start.assign(node_count + 1, 0);
  for (const Quad& q : quads)
    for (auto v : q) inc.start[v + 1]++;
  for (std::size_t i = 0; i < node_count; ++i) inc.start[i + 1] += inc.start[i];
  inc.quads.resize(inc.start.back());
  std::vector<std::uint32_t> fill(inc.start.begin(), inc.start.end() - 1);
  for (std::uint32_t q = 0; q < quads.size(); ++q)
    for (auto v : quads[q]) inc.quads[fill[v]++] = q;
  return inc;
}

struct Local {
  double min = 1, mean = 0;
};

Local local_quality(const std::vector<Vec2>& nodes, const std::vector<Quad>& quads, const Incidence& inc,
                    std::uint32_t v) {
  Local l;
  double sum = 0;
  std::uint32_t n = 0;
  for (std::uint32_t k = inc.start[v]; k < inc.start[v + 1]; ++k) {
    double sj = quad_scaled_jacobian(nodes, quads[inc.quads[k]]);
    l.min = std::min(l.min, sj);
    sum += sj;
    ++n;
  }
  l.mean = n ? sum / n : 1.0;
  return l;
}

}  // namespace

void smooth_quads(std::vector<Vec2>& nodes, const std::vector<Quad>& quads, std::uint32_t first_free,
                  int iterations) {
  if (quads.empty()) return;
  const Incidence inc = build_incidence(nodes.size(), quads);
  std::vector<std::uint32_t> movable;
  for (std::uint32_t v = first_free; v < nodes.size(); ++v)
    if (inc.start[v + 1] > inc.start[v]) movable.push_back(v);
  for (int it = 0; it < iterations; ++it) {
    double moved = 0, scale = 0;
    for (std::uint32_t v : movable) {
      // Edge neighbours: the two corners next to v in every quad around it.
      Vec2 sum{0, 0};
      int count = 0;
      for (std::uint32_t k = inc.start[v]; k < inc.start[v + 1]; ++k) {
        const Quad& q = quads[inc.quads[k]];
        int c = 0;
        while (q[c] != v) ++c;
        sum = sum + nodes[q[(c + 1) % 4]] + nodes[q[(c + 3) % 4]];
        count += 2;
      }
      const Vec2 old = nodes[v];
      const Vec2 target = sum * (1.0 / count);
      const Local before = local_quality(nodes, quads, inc, v);
      for (double step : {1.0, 0.5, 0.25}) {
        nodes[v] = old + (target - old) * step;
        Local after = local_quality(nodes, quads, inc, v);
        if (after.min > 0 && (after.min >= before.min || (after.min >= 0.6 && after.mean >= before.mean))) {
          moved = std::max(moved, norm(nodes[v] - old));
          break;
        }
        nodes[v] = old;
      }
      scale = std::max(scale, norm(target - old));
    }
    // Converged once no node moves by more than 1 % of its largest Laplacian pull.
    if (moved == 0 || moved < 1e-2 * scale) break;
  }
  // Local search on the worst quads: maximise the worst scaled Jacobian around a node.
  for (int pass = 0; pass < 3; ++pass) {
    for (std::uint32_t v : movable) {
      Local best = local_quality(nodes, quads, inc, v);
      if (best.min >= 0.5) continue;
      double h = 0;
      for (std::uint32_t k = inc.start[v]; k < inc.start[v + 1]; ++k) {
        const Quad& q = quads[inc.quads[k]];
        for (int c = 0; c < 4; ++c) h = std::max(h, norm(nodes[q[c]] - nodes[v]));
      }
      double step = 0.1 * h;
      for (int round = 0; round < 30 && step > 1e-4 * h; ++round) {
        bool improved = false;
        const Vec2 centre = nodes[v];
        for (int d = 0; d < 8; ++d) {
          double a = d * 0.78539816339744831;
          nodes[v] = centre + Vec2{std::cos(a), std::sin(a)} * step;
          Local l = local_quality(nodes, quads, inc, v);
          if (l.min > best.min) {
            best = l;
            improved = true;
            break;
          }
          nodes[v] = centre;
        }
        if (!improved) step *= 0.5;
      }
    }
  }
}

}  // namespace symhex::detail
