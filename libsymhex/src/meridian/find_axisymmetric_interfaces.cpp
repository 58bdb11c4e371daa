#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "symhex/core/error.h"
#include "meridian/profile_chains.h"

namespace symhex::detail {


namespace {

struct Segment {
  Vec2 a, b;
  std::int32_t component, face;
};

std::vector<Segment> chain_segments(const std::vector<ProfileChain>& chains, std::int32_t component) {
  std::vector<Segment> s;
  for (const auto& c : chains)
    if (c.component == component)
      for (std::size_t i = 0; i + 1 < c.points.size(); ++i)
        if (!(c.points[i] == c.points[i + 1])) s.push_back({c.points[i], c.points[i + 1], c.component, c.face});
  return s;
}

}  // namespace

std::vector<AxisymmetricInterface> find_axisymmetric_interfaces(const std::vector<ComponentProfile>& profiles,
                                                                const std::vector<ProfileChain>& chains,
                                                                const std::vector<std::string>& names,
                                                                const Tolerance& tolerance,
                                                                std::vector<NearContact>* near_contacts) {
  const double tol = tolerance.contact_abs();
  const double reach = kNearContactFactor * tol;
  std::map<std::array<std::int32_t, 4>, NearContact> near;
  std::map<std::pair<std::int32_t, std::int32_t>, double> face_length, face_coverage;
  std::map<std::pair<std::int32_t, std::int32_t>, bool> face_partial;
  for (const auto& c : chains) {
    double len = 0;
    for (std::size_t i = 0; i + 1 < c.points.size(); ++i) len += norm(c.points[i + 1] - c.points[i]);
    face_length[{c.component, c.face}] += len;
    face_coverage.emplace(std::make_pair(c.component, c.face), c.coverage_rad);
    face_partial.emplace(std::make_pair(c.component, c.face), c.partial);
  }
  std::map<std::array<std::int32_t, 4>, AxisymmetricInterface> found;
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    const auto si = chain_segments(chains, static_cast<std::int32_t>(i));
    if (si.empty()) continue;
    for (std::size_t j = i + 1; j < profiles.size(); ++j) {
      const auto sj = chain_segments(chains, static_cast<std::int32_t>(j));
      if (sj.empty()) continue;
      // Grid over j's segments.
      double cell = tol * 4;
      double total = 0;
      for (const auto& s : sj) total += norm(s.b - s.a);
      cell = std::max(cell, total / sj.size());
      std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
      auto key = [&](std::int64_t x, std::int64_t y) { return x * 73856093LL ^ y * 19349663LL; };
      auto cells = [&](const Vec2& a, const Vec2& b, auto&& fn) {
        const std::int64_t x0 = static_cast<std::int64_t>(std::floor((std::min(a.x, b.x) - reach) / cell));
        const std::int64_t x1 = static_cast<std::int64_t>(std::floor((std::max(a.x, b.x) + reach) / cell));
        const std::int64_t y0 = static_cast<std::int64_t>(std::floor((std::min(a.y, b.y) - reach) / cell));
        const std::int64_t y1 = static_cast<std::int64_t>(std::floor((std::max(a.y, b.y) + reach) / cell));
        for (auto x = x0; x <= x1; ++x)
          for (auto y = y0; y <= y1; ++y) fn(key(x, y));
      };
      for (std::uint32_t k = 0; k < sj.size(); ++k) cells(sj[k].a, sj[k].b, [&](std::int64_t c) { grid[c].push_back(k); });
      std::vector<std::uint32_t> stamp(sj.size(), UINT32_MAX);
      for (std::uint32_t k = 0; k < si.size(); ++k) {
        const Segment& A = si[k];
        const double la = norm(A.b - A.a);
        if (!(la > 0)) continue;
        const Vec2 da = (A.b - A.a) * (1.0 / la);
        cells(A.a, A.b, [&](std::int64_t c) {
          auto it = grid.find(c);
          if (it == grid.end()) return;
          for (std::uint32_t m : it->second) {
            if (stamp[m] == k) continue;
            stamp[m] = k;
            const Segment& B = sj[m];
            const double tb0 = dot(B.a - A.a, da), tb1 = dot(B.b - A.a, da);
            const double ta = std::max(0.0, std::min(tb0, tb1)), tbb = std::min(la, std::max(tb0, tb1));
            if (tbb - ta <= tol) continue;
            const Vec2 P = A.a + da * ta, Q = A.a + da * tbb;
            const double d1 = point_segment_distance(P, B.a, B.b), d2 = point_segment_distance(Q, B.a, B.b);
            // Two partial faces may share an (r, z) image at different angles: whether they
            // touch is a 3D question (the interfaces stage), not the meridian's.
            const bool pa = face_partial[{A.component, A.face}], pb = face_partial[{B.component, B.face}];
            if (pa && pb) continue;
            if (std::max(d1, d2) > tol) {
              // Facing surfaces of two full faces running parallel just beyond the contact
              // tolerance: almost certainly meant to touch (a modelling gap): reported.
              const double l_b = norm(B.b - B.a);
              const bool parallel = l_b > 0 && std::abs(cross(da, (B.b - B.a) * (1.0 / l_b))) * (tbb - ta) <= tol;
              if (!pa && !pb && parallel && std::max(d1, d2) <= reach && dot(da, B.b - B.a) < 0) {
                auto& nc = near[{A.component, A.face, B.component, B.face}];
                const double gap = std::min(d1, d2);
                if (nc.components[0] < 0 || gap < nc.gap_abs) {
                  nc.components = {A.component, B.component};
                  nc.faces = {A.face, B.face};
                  nc.gap_abs = gap;
                  nc.witness = d1 <= d2 ? P : Q;
                }
              }
              continue;
            }
            if (dot(da, B.b - B.a) > 0) {
              // Same direction: material on the same side. Either an overlap (caught with its
              // area by the arrangement's check) or a part thinner than the contact tolerance
              // lying on the other (a shim): not an interface either way.
              continue;
            }
            auto& f = found[{A.component, A.face, B.component, B.face}];
            f.components = {A.component, B.component};
            f.faces = {A.face, B.face};
            f.segments.push_back({P, Q});
            const double len = tbb - ta;
            f.length += len;
            const double cov = std::min(face_coverage[{A.component, A.face}], face_coverage[{B.component, B.face}]);
            f.area += cov * 0.5 * (P.x + Q.x) * len;
            f.max_deviation_abs = std::max({f.max_deviation_abs, d1, d2});
          }
        });
      }
    }
  }
  if (near_contacts)
    for (auto& [key, nc] : near)
      if (!found.count(key)) near_contacts->push_back(nc);
  std::vector<AxisymmetricInterface> out;
  for (auto& [key, f] : found) {
    const double la = face_length[{f.components[0], f.faces[0]}], lb = face_length[{f.components[1], f.faces[1]}];
    const double slack = 2 * tol + 1e-6 * std::max(la, lb);
    const bool full_a = std::abs(f.length - la) <= slack, full_b = std::abs(f.length - lb) <= slack;
    f.match = full_a && full_b ? InterfaceMatch::kExactMatch : (full_a || full_b ? InterfaceMatch::kEngulfed : InterfaceMatch::kOverlap);
    f.exact = f.max_deviation_abs <= 4 * tolerance.floor_abs();
    const bool pa = face_partial[{f.components[0], f.faces[0]}], pb = face_partial[{f.components[1], f.faces[1]}];
    f.kind = pa || pb ? "axisymmetric-pseudo-axisymmetric" : "axisymmetric-axisymmetric";
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace symhex::detail
