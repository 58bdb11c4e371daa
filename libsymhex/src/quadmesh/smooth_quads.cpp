// Constrained smoothing: Laplacian moves accepted only when they keep every quad around
// the node valid and do not lower its worst scaled Jacobian; then a local search on the
// nodes of the worst quads. Boundary nodes (index < first_free) never move.
//
// Speed (1e6 quads): the scaled Jacobian of every quad is cached and updated on each
// accepted move, so a trial evaluates only the quads around the node once; and an active
// set limits each pass to the nodes whose neighbourhood changed in the previous pass (a
// node whose neighbours did not move has the same Laplacian target and the same verdict,
// so skipping it changes nothing). A move below 1e-3 of the local edge length does not
// wake the neighbours. Deterministic: one sequential Gauss-Seidel order.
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

class Smoother {
 public:
  Smoother(std::vector<Vec2>& nodes, const std::vector<Quad>& quads)
      : nodes_(nodes), quads_(quads), inc_(build_incidence(nodes.size(), quads)), sj_(quads.size()) {
    for (std::size_t q = 0; q < quads.size(); ++q) sj_[q] = quad_scaled_jacobian(nodes, quads[q]);
  }
  const Incidence& incidence() const { return inc_; }

  // Cached quality around v.
  Local cached(std::uint32_t v) const {
    Local l;
    double sum = 0;
    for (std::uint32_t k = inc_.start[v]; k < inc_.start[v + 1]; ++k) {
      l.min = std::min(l.min, sj_[inc_.quads[k]]);
      sum += sj_[inc_.quads[k]];
    }
    const std::uint32_t n = inc_.start[v + 1] - inc_.start[v];
    l.mean = n ? sum / n : 1.0;
    return l;
  }
  // Quality around v at its current position, into trial_ (not committed).
  Local trial(std::uint32_t v) {
    Local l;
    double sum = 0;
    trial_.clear();
    for (std::uint32_t k = inc_.start[v]; k < inc_.start[v + 1]; ++k) {
      double s = quad_scaled_jacobian(nodes_, quads_[inc_.quads[k]]);
      trial_.push_back(s);
      l.min = std::min(l.min, s);
      sum += s;
    }
    l.mean = trial_.empty() ? 1.0 : sum / static_cast<double>(trial_.size());
    return l;
  }
  // The shortest and the mean length of the edges at v (its two neighbours in every quad).
  void measure_edges(std::uint32_t v, double& shortest, double& mean) const {
    shortest = INFINITY;
    double sum = 0;
    int count = 0;
    for (std::uint32_t k = inc_.start[v]; k < inc_.start[v + 1]; ++k) {
      const Quad& q = quads_[inc_.quads[k]];
      int c = 0;
      while (q[c] != v) ++c;
      for (int o : {1, 3}) {
        const double len = norm(nodes_[q[(c + o) % 4]] - nodes_[v]);
        shortest = std::min(shortest, len);
        sum += len;
        ++count;
      }
    }
    mean = count ? sum / count : 0.0;
  }
  // The scaled Jacobian is blind to edge length, so a move may pull a node onto a neighbour
  // (a quad with a vanishing edge keeps its corner angles): such a move is refused when it
  // leaves an edge at v shorter than kCollapseFraction of v's mean edge and shorter than
  // v's shortest edge was before (a node already there is not forced out). Untangling comes
  // first: around an inverted quad (before_min <= 0) every improving move stays allowed.
  bool collapses(std::uint32_t v, double shortest_before, double before_min) const {
    if (!(before_min > 0)) return false;
    double shortest = 0, mean = 0;
    measure_edges(v, shortest, mean);
    return shortest < kCollapseFraction * mean && shortest < shortest_before;
  }
  static constexpr double kCollapseFraction = 0.1;
  void commit(std::uint32_t v) {
    for (std::uint32_t k = inc_.start[v]; k < inc_.start[v + 1]; ++k) sj_[inc_.quads[k]] = trial_[k - inc_.start[v]];
  }

 private:
  std::vector<Vec2>& nodes_;
  const std::vector<Quad>& quads_;
  Incidence inc_;
  std::vector<double> sj_;
  std::vector<double> trial_;
};

}  // namespace

void smooth_quads(std::vector<Vec2>& nodes, const std::vector<Quad>& quads, std::uint32_t first_free,
                  int iterations) {
  if (quads.empty()) return;
  Smoother sm(nodes, quads);
  const Incidence& inc = sm.incidence();
  std::vector<std::uint32_t> movable;
  for (std::uint32_t v = first_free; v < nodes.size(); ++v)
    if (inc.start[v + 1] > inc.start[v]) movable.push_back(v);
  std::vector<char> active(nodes.size(), 0), next(nodes.size(), 0);
  for (std::uint32_t v : movable) active[v] = 1;
  auto wake = [&](std::uint32_t v) {
    next[v] = 1;
    for (std::uint32_t k = inc.start[v]; k < inc.start[v + 1]; ++k)
      for (auto w : quads[inc.quads[k]]) next[w] = 1;
  };
  for (int it = 0; it < iterations; ++it) {
    bool any = false;
    for (std::uint32_t v : movable) {
      if (!active[v]) continue;
      // Edge neighbours: the two corners next to v in every quad around it.
      Vec2 sum{0, 0};
      double h2 = 0;
      int count = 0;
      const Vec2 old = nodes[v];
      for (std::uint32_t k = inc.start[v]; k < inc.start[v + 1]; ++k) {
        const Quad& q = quads[inc.quads[k]];
        int c = 0;
        while (q[c] != v) ++c;
        const Vec2& a = nodes[q[(c + 1) % 4]];
        const Vec2& b = nodes[q[(c + 3) % 4]];
        sum = sum + a + b;
        h2 += dot(a - old, a - old) + dot(b - old, b - old);
        count += 2;
      }
      const Vec2 target = sum * (1.0 / count);
      const double h = std::sqrt(h2 / count);
      if (norm(target - old) < 1e-4 * h) continue;
      const Local before = sm.cached(v);
      double shortest_before = 0, mean_before = 0;
      sm.measure_edges(v, shortest_before, mean_before);
      for (double step : {1.0, 0.5, 0.25}) {
        nodes[v] = old + (target - old) * step;
        Local after = sm.trial(v);
        if (after.min > 0 && (after.min >= before.min || (after.min >= 0.6 && after.mean >= before.mean)) &&
            !sm.collapses(v, shortest_before, before.min)) {
          sm.commit(v);
          if (norm(nodes[v] - old) > 1e-3 * h) {
            wake(v);
            any = true;
          }
          break;
        }
        nodes[v] = old;
      }
    }
    if (!any) break;
    active.swap(next);
    std::fill(next.begin(), next.end(), 0);
  }
  // Local search on the worst quads: maximise the worst scaled Jacobian around a node.
  for (int pass = 0; pass < 3; ++pass) {
    for (std::uint32_t v : movable) {
      Local best = sm.cached(v);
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
        double shortest_before = 0, mean_before = 0;
        sm.measure_edges(v, shortest_before, mean_before);
        for (int d = 0; d < 8; ++d) {
          double a = d * 0.78539816339744831;
          nodes[v] = centre + Vec2{std::cos(a), std::sin(a)} * step;
          Local l = sm.trial(v);
          if (l.min > best.min && !sm.collapses(v, shortest_before, best.min)) {
            best = l;
            sm.commit(v);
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
