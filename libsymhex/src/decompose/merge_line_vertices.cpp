// merge_line_vertices: vertices within the contact tolerance of each other on a sub-strip line
// become one (decompose_detail.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "decompose/decompose_detail.h"

namespace symhex::detail {

int merge_line_vertices(std::vector<Vec2>& vertices, std::vector<CutSegment>& cuts, const std::vector<MergeLine>& lines,
                        double tol_abs) {
  if (lines.empty() || !(tol_abs > 0)) return 0;
  auto key = [](const Vec2& p) { return std::make_pair(p.x, p.y); };
  std::map<std::pair<double, double>, Vec2> moved;  // keyed by coordinates (deterministic)
  for (const MergeLine& l : lines) {
    auto S = [&](const Vec2& p) { return l.radial ? p.y : p.x; };
    auto E = [&](const Vec2& p) { return l.radial ? p.x : p.y; };
    std::vector<Vec2> near;
    auto consider = [&](Vec2 p) {
      auto it = moved.find(key(p));
      if (it != moved.end()) p = it->second;
      if (std::abs(S(p) - l.s) <= tol_abs && E(p) >= l.e_lo - tol_abs && E(p) <= l.e_hi + tol_abs) near.push_back(p);
    };
    for (const Vec2& v : vertices) consider(v);
    for (const CutSegment& c : cuts) {
      consider(c.a);
      consider(c.b);
    }
    std::sort(near.begin(), near.end(), [&](const Vec2& a, const Vec2& b) {
      return E(a) != E(b) ? E(a) < E(b) : S(a) < S(b);
    });
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (std::size_t i = 0; i < near.size();) {
      std::size_t j = i + 1;
      while (j < near.size() && E(near[j]) - E(near[i]) <= tol_abs) ++j;
      if (j - i > 1) {
        std::size_t best = i;
        for (std::size_t k = i + 1; k < j; ++k)
          if (std::abs(S(near[k]) - l.s) < std::abs(S(near[best]) - l.s)) best = k;
        for (std::size_t k = i; k < j; ++k)
          if (k != best) moved[key(near[k])] = near[best];
      }
      i = j;
    }
  }
  if (moved.empty()) return 0;
  // Chains of moves (a point moved onto one moved later) end on their last target.
  auto target = [&](Vec2 p) {
    for (int guard = 0; guard < 16; ++guard) {
      auto it = moved.find(key(p));
      if (it == moved.end() || it->second == p) break;
      p = it->second;
    }
    return p;
  };
  int count = 0;
  for (Vec2& v : vertices) {
    const Vec2 t = target(v);
    if (!(t == v)) { v = t; ++count; }
  }
  for (CutSegment& c : cuts)
    for (Vec2* p : {&c.a, &c.b}) {
      const Vec2 t = target(*p);
      if (!(t == *p)) { *p = t; ++count; }
    }
  return count;
}

}  // namespace symhex::detail
