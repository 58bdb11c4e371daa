// The quad mesher's driver: validation, interval assignment over the whole planar graph,
// one discretisation per curve, then one mesh per region (mapped, submapped or free).
#include "symhex/quadmesh/mesh_quad_regions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "quadmesh_detail.h"
#include "symhex/core/error.h"
#include "symhex/core/tolerance.h"

namespace symhex {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string curve_name(const QuadMeshInput& in, int c) {
  const Curve& cv = in.curves[static_cast<std::size_t>(c)];
  return cv.name.empty() ? "curve " + std::to_string(c) : cv.name;
}
std::string region_name(const QuadMeshInput& in, std::size_t r) {
  const Region& rg = in.regions[r];
  return rg.name.empty() ? "region " + std::to_string(r) : rg.name;
}

bool finite(const Vec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// The polyline of a curve from start to end.
std::vector<Vec2> curve_polyline(const QuadMeshInput& in, int c) {
  const Curve& cv = in.curves[static_cast<std::size_t>(c)];
  std::vector<Vec2> p{in.points[static_cast<std::size_t>(cv.start)]};
  p.insert(p.end(), cv.shape.begin(), cv.shape.end());
  p.push_back(in.points[static_cast<std::size_t>(cv.end)]);
  return p;
}

double polyline_length(const std::vector<Vec2>& p) {
  double l = 0;
  for (std::size_t k = 1; k < p.size(); ++k) l += norm(p[k] - p[k - 1]);
  return l;
}

// `count` intervals equally spaced by arc length along the polyline: interior nodes only.
std::vector<Vec2> place_by_arc_length(const std::vector<Vec2>& p, int count) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + norm(p[k] - p[k - 1]);
  std::vector<Vec2> out;
  std::size_t seg = 1;
  for (int i = 1; i < count; ++i) {
    double t = s.back() * i / count;
    while (seg + 1 < p.size() && s[seg] < t) ++seg;
    double len = s[seg] - s[seg - 1];
    double f = len > 0 ? (t - s[seg - 1]) / len : 0.0;
    out.push_back(p[seg - 1] + (p[seg] - p[seg - 1]) * f);
  }
  return out;
}

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) a += cross(poly[k], poly[(k + 1) % poly.size()]);
  return 0.5 * a;
}

int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  double d = cross(b - a, c - a);
  return (d > 0) - (d < 0);
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Do segments ab and cd intersect anywhere other than at a shared endpoint?
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  bool shared = a == c || a == d || b == c || b == d;
  int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (shared) {
    // Only a collinear overlap beyond the shared point counts.
    if (o1 != 0 || o2 != 0) return false;
    Vec2 s = (a == c || a == d) ? a : b;
    Vec2 u = (s == a ? b : a) - s, v = ((s == c) ? d : c) - s;
    return dot(u, v) > 0;
  }
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

struct Segment {
  Vec2 a, b;
  int loop;
};

// Throws InputError naming the first crossing found among the region's boundary segments.
void check_simple(const std::vector<Segment>& segs, const std::string& where) {
  std::vector<std::size_t> order(segs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto xmin = [&](std::size_t i) { return std::min(segs[i].a.x, segs[i].b.x); };
  auto xmax = [&](std::size_t i) { return std::max(segs[i].a.x, segs[i].b.x); };
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return xmin(i) < xmin(j) || (xmin(i) == xmin(j) && i < j); });
  for (std::size_t u = 0; u < order.size(); ++u) {
    const Segment& s = segs[order[u]];
    double ylo = std::min(s.a.y, s.b.y), yhi = std::max(s.a.y, s.b.y);
    for (std::size_t w = u + 1; w < order.size() && xmin(order[w]) <= xmax(order[u]); ++w) {
      const Segment& t = segs[order[w]];
      if (std::max(t.a.y, t.b.y) < ylo || std::min(t.a.y, t.b.y) > yhi) continue;
      if (segments_cross(s.a, s.b, t.a, t.b)) {
        std::ostringstream m;
        m.precision(17);
        m << where << ": boundary is self-intersecting (segment (" << s.a.x << ", " << s.a.y << ")-(" << s.b.x
          << ", " << s.b.y << ") crosses (" << t.a.x << ", " << t.a.y << ")-(" << t.b.x << ", " << t.b.y << "))";
        throw InputError(m.str());
      }
    }
  }
}

// Interior angle at b of the boundary a -> b -> c walked with the region on the left.
double interior_angle(const Vec2& a, const Vec2& b, const Vec2& c) {
  Vec2 u = b - a, v = c - b;
  double turn = std::atan2(cross(u, v), dot(u, v));
  return kPi - turn;
}

Vec2 rotate(const Vec2& p, const Vec2& centre, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  Vec2 d = p - centre;
  return {centre.x + c * d.x - s * d.y, centre.y + s * d.x + c * d.y};
}

// Per region: whether it is a (sub)mapping candidate and the index direction of each use.
struct RegionPlan {
  bool structured = false;
  bool mapped = false;               // 4 ends, all else sides
  bool forced = false;               // Region::corners given: mapped, hard sides, no fallback
  std::vector<int> corner_uses;      // forced: loop-0 use index starting each side, increasing
  std::vector<int> dirs;             // per curve use of loop 0
  std::vector<std::vector<int>> loop_dirs;  // per loop, per curve use (submapping with holes)
  std::vector<int> loop_equations;   // indices into the interval constraints
  double alpha_min = kPi;
  std::vector<std::pair<Vec2, double>> exempt;  // corners below the quality bound's reach
};

}  // namespace

QuadMeshInput make_polygon_input(const std::vector<Vec2>& outer, const std::vector<std::vector<Vec2>>& holes,
                                 double size) {
  QuadMeshInput in;
  in.size = size;
  Region region;
  auto add_loop = [&](const std::vector<Vec2>& loop) {
    const int first = static_cast<int>(in.points.size());
    const int n = static_cast<int>(loop.size());
    std::vector<CurveRef> refs;
    for (int k = 0; k < n; ++k) {
      in.points.push_back(loop[static_cast<std::size_t>(k)]);
      Curve c;
      c.start = first + k;
      c.end = first + (k + 1) % std::max(n, 1);
      refs.push_back({static_cast<int>(in.curves.size()), false});
      in.curves.push_back(c);
    }
    region.loops.push_back(refs);
  };
  add_loop(outer);
  for (const auto& h : holes) add_loop(h);
  in.regions.push_back(region);
  return in;
}

namespace {

QuadMeshResult mesh_quad_regions_once(const QuadMeshInput& in, const QuadMeshOptions& options,
                                      bool relax_structured_minima = false) {
  if (!(in.size > 0) || !std::isfinite(in.size)) throw InputError("quadmesh: size must be a positive number");
  const int np = static_cast<int>(in.points.size());
  const int nc = static_cast<int>(in.curves.size());
  BBox box;
  for (int p = 0; p < np; ++p) {
    const Vec2& v = in.points[static_cast<std::size_t>(p)];
    if (!finite(v)) throw InputError("quadmesh: point " + std::to_string(p) + " is not finite");
    box.extend({v.x, v.y, 0});
  }
  const Tolerance tol(box);
  // --- curves ---
  std::vector<std::vector<Vec2>> poly(static_cast<std::size_t>(nc));
  std::vector<double> length(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const Curve& cv = in.curves[static_cast<std::size_t>(c)];
    const std::string nm = "quadmesh: " + curve_name(in, c);
    if (cv.start < 0 || cv.start >= np || cv.end < 0 || cv.end >= np)
      throw InputError(nm + ": point index out of range");
    for (const Vec2& v : cv.shape)
      if (!finite(v)) throw InputError(nm + ": shape point is not finite");
    for (const Vec2& v : cv.nodes)
      if (!finite(v)) throw InputError(nm + ": prescribed node is not finite");
    if (cv.mode == CurveMode::kIntervals && cv.intervals < 1) throw InputError(nm + ": prescribed interval count must be >= 1");
    if (cv.start == cv.end && cv.shape.size() < 2) throw InputError(nm + ": a closed curve needs at least 2 shape points");
    poly[static_cast<std::size_t>(c)] = curve_polyline(in, c);
    length[static_cast<std::size_t>(c)] = polyline_length(poly[static_cast<std::size_t>(c)]);
    if (!(length[static_cast<std::size_t>(c)] > tol.floor_abs())) throw InputError(nm + ": zero length");
  }
  std::vector<double> curve_size(static_cast<std::size_t>(nc), 0.0);
  for (int c = 0; c < nc; ++c) curve_size[static_cast<std::size_t>(c)] = in.curves[static_cast<std::size_t>(c)].size;
  // --- regions: closure, orientation, simplicity ---
  const std::size_t nr = in.regions.size();
  std::vector<RegionPlan> plans(nr);
  for (std::size_t r = 0; r < nr; ++r) {
    const Region& rg = in.regions[r];
    const std::string where = "quadmesh: " + region_name(in, r);
    if (rg.loops.empty()) throw InputError(where + ": no boundary loop");
    std::vector<Segment> segs;
    std::vector<std::vector<Vec2>> geoms;
    double alpha_min = kPi;
    for (std::size_t l = 0; l < rg.loops.size(); ++l) {
      const auto& loop = rg.loops[l];
      if (loop.empty()) throw InputError(where + ": empty loop " + std::to_string(l));
      std::vector<Vec2> geom;
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const CurveRef& a = loop[k];
        if (a.curve < 0 || a.curve >= nc) throw InputError(where + ": curve index " + std::to_string(a.curve) + " out of range");
        const CurveRef& b = loop[(k + 1) % loop.size()];
        if (b.curve < 0 || b.curve >= nc) throw InputError(where + ": curve index " + std::to_string(b.curve) + " out of range");
        const Curve& ca = in.curves[static_cast<std::size_t>(a.curve)];
        const Curve& cb = in.curves[static_cast<std::size_t>(b.curve)];
        int a_end = a.reversed ? ca.start : ca.end, b_start = b.reversed ? cb.end : cb.start;
        if (a_end != b_start)
          throw InputError(where + ": loop " + std::to_string(l) + " is open between " + curve_name(in, a.curve) +
                           " and " + curve_name(in, b.curve));
        std::vector<Vec2> p = poly[static_cast<std::size_t>(a.curve)];
        if (a.reversed) std::reverse(p.begin(), p.end());
        geom.insert(geom.end(), p.begin(), p.end() - 1);
        double& cs = curve_size[static_cast<std::size_t>(a.curve)];
        if (rg.size > 0 && !(ca.size > 0)) cs = cs > 0 ? std::min(cs, rg.size) : rg.size;
      }
      if (geom.size() < 3)
        throw InputError(where + ": loop " + std::to_string(l) + " has fewer than 3 points");
      geoms.push_back(geom);
      for (std::size_t k = 0; k < geom.size(); ++k) {
        const Vec2& a = geom[(k + geom.size() - 1) % geom.size()];
        const Vec2& b = geom[k];
        const Vec2& c = geom[(k + 1) % geom.size()];
        if (a == b || b == c) throw InputError(where + ": repeated point in loop " + std::to_string(l));
        const double alpha = interior_angle(a, b, c);
        alpha_min = std::min(alpha_min, alpha);
        // Below asin(1/3) the bound min(0.3, 0.9 sin α) drops under 0.3: such corners are exempt.
        if (alpha < std::asin(1.0 / 3.0)) plans[r].exempt.push_back({b, alpha});
        segs.push_back({b, c, static_cast<int>(l)});
      }
    }
    check_simple(segs, where);
    for (std::size_t l = 0; l < geoms.size(); ++l) {
      double area = signed_area(geoms[l]);
      if (l == 0 && !(area > 0))
        throw InputError(where + ": outer loop is clockwise (or has no area); expected counter-clockwise");
      if (l > 0 && !(area < 0))
        throw InputError(where + ": hole " + std::to_string(l - 1) + " is counter-clockwise (or has no area); expected clockwise");
    }
    plans[r].alpha_min = alpha_min;
    if (!rg.corners.empty()) {
      if (rg.corners.size() != 4)
        throw InputError(where + ": corners must list 4 points (got " + std::to_string(rg.corners.size()) + ")");
      if (rg.loops.size() != 1) throw InputError(where + ": forced mapping (corners) needs a region with one loop");
      const auto& loop = rg.loops[0];
      std::vector<int> uses;
      for (int p : rg.corners) {
        int found = -1;
        for (std::size_t k = 0; k < loop.size() && found < 0; ++k) {
          const Curve& cv = in.curves[static_cast<std::size_t>(loop[k].curve)];
          if ((loop[k].reversed ? cv.end : cv.start) == p) found = static_cast<int>(k);
        }
        if (found < 0)
          throw InputError(where + ": corner point " + std::to_string(p) +
                           " is not a point where two curves of the outer loop meet");
        if (std::find(uses.begin(), uses.end(), found) != uses.end())
          throw InputError(where + ": corner point " + std::to_string(p) + " is listed twice");
        uses.push_back(found);
      }
      int descents = 0;
      for (std::size_t k = 0; k < 4; ++k) descents += uses[(k + 1) % 4] < uses[k];
      if (descents != 1) throw InputError(where + ": corners are not in the order of the outer loop");
      std::sort(uses.begin(), uses.end());
      plans[r].forced = plans[r].structured = plans[r].mapped = true;
      plans[r].corner_uses = uses;
    }
  }
  // --- interval problem ---
  IntervalProblem prob;
  std::vector<int> fixed(static_cast<std::size_t>(nc), 0);
  for (int c = 0; c < nc; ++c) {
    const Curve& cv = in.curves[static_cast<std::size_t>(c)];
    IntervalCurve ic;
    ic.name = curve_name(in, c);
    double h = curve_size[static_cast<std::size_t>(c)] > 0 ? curve_size[static_cast<std::size_t>(c)] : in.size;
    ic.target = std::max(length[static_cast<std::size_t>(c)] / h, 1.0);
    ic.min = cv.start == cv.end ? 3 : 1;
    prob.curves.push_back(ic);
    if (cv.mode == CurveMode::kIntervals) fixed[static_cast<std::size_t>(c)] = cv.intervals;
    if (cv.mode == CurveMode::kNodes) fixed[static_cast<std::size_t>(c)] = static_cast<int>(cv.nodes.size()) + 1;
    if (fixed[static_cast<std::size_t>(c)] > 0) {
      std::string what = cv.mode == CurveMode::kNodes ? "prescribed nodes" : "prescribed count";
      prob.constraints.push_back(make_fixed(c, fixed[static_cast<std::size_t>(c)],
                                            what + ": " + ic.name + " = " + std::to_string(fixed[static_cast<std::size_t>(c)])));
    }
  }
  for (const PeriodicPair& pp : in.periodic) {
    if (pp.source_curve < 0 || pp.source_curve >= nc || pp.target_curve < 0 || pp.target_curve >= nc || pp.source_curve == pp.target_curve)
      throw InputError("quadmesh: periodic pair with a bad curve index");
    if (in.curves[static_cast<std::size_t>(pp.target_curve)].mode == CurveMode::kNodes)
      throw InputError("quadmesh: " + curve_name(in, pp.target_curve) + ": a periodic target cannot have prescribed nodes");
    prob.constraints.push_back(make_equal(pp.source_curve, pp.target_curve,
                                          "periodic: " + curve_name(in, pp.source_curve) + " = " + curve_name(in, pp.target_curve)));
  }
  for (const CurveCountLink& link : in.links) {
    for (int c : link.curves)
      if (c < 0 || c >= nc) throw InputError("quadmesh: constraint with curve index " + std::to_string(c) + " out of range");
    auto names = [&] {
      std::string s;
      for (std::size_t k = 0; k < link.curves.size(); ++k) s += (k ? ", " : "") + curve_name(in, link.curves[k]);
      return s;
    };
    switch (link.kind) {
      case CurveCountLink::Kind::kEqual:
        for (std::size_t k = 1; k < link.curves.size(); ++k)
          prob.constraints.push_back(make_equal(link.curves[0], link.curves[k], "equal: " + names()));
        break;
      case CurveCountLink::Kind::kDivisible:
        if (link.value < 1) throw InputError("quadmesh: divisibility constraint needs a value >= 1");
        for (int c : link.curves)
          prob.constraints.push_back(make_divisible(c, link.value, "divisible by " + std::to_string(link.value) + ": " + curve_name(in, c)));
        break;
      case CurveCountLink::Kind::kRatio:
        if (link.curves.size() != 2 || link.value < 1) throw InputError("quadmesh: ratio constraint needs 2 curves and a value >= 1");
        prob.constraints.push_back(make_ratio(link.curves[0], link.curves[1], link.value,
                                              "ratio " + std::to_string(link.value) + ": " + names()));
        break;
      case CurveCountLink::Kind::kEvenSum:
        prob.constraints.push_back(make_even_sum(link.curves, "even sum: " + names()));
        break;
      case CurveCountLink::Kind::kLinkingSides:
        if (link.curves.size() < 2) throw InputError("quadmesh: a linking-sides constraint needs 2 curves or more");
        for (std::size_t k = 1; k < link.curves.size(); ++k) {
          const int t = link.curves[k];
          if (in.curves[static_cast<std::size_t>(t)].mode == CurveMode::kNodes)
            throw InputError("quadmesh: " + curve_name(in, t) + ": a linking side following " +
                             curve_name(in, link.curves[0]) + " cannot have prescribed nodes");
          if (t == link.curves[0]) throw InputError("quadmesh: " + curve_name(in, t) + " links to itself");
          prob.constraints.push_back(make_equal(link.curves[0], t, "linking sides: " + names()));
        }
        break;
      case CurveCountLink::Kind::kArcs:
        if (link.curves.size() < 2 || link.value < 1)
          throw InputError("quadmesh: an arcs constraint needs the division curve, 1 arc or more and a value >= 1");
        for (std::size_t k = 1; k < link.curves.size(); ++k)
          prob.constraints.push_back(make_ratio(link.curves[0], link.curves[k], link.value,
                                                "arcs = M_g / " + std::to_string(link.value) + ": " + names()));
        break;
    }
  }
  for (std::size_t r = 0; r < nr; ++r) {
    const Region& rg = in.regions[r];
    if (plans[r].forced) {
      // Forced mapping: opposite side sums equal, hard (parity of the loop follows).
      const auto& loop = rg.loops[0];
      const auto& u = plans[r].corner_uses;
      std::vector<std::vector<int>> side(4);
      for (int k = 0; k < 4; ++k)
        for (int q = u[static_cast<std::size_t>(k)]; q != u[static_cast<std::size_t>((k + 1) % 4)];
             q = (q + 1) % static_cast<int>(loop.size()))
          side[static_cast<std::size_t>(k)].push_back(loop[static_cast<std::size_t>(q)].curve);
      auto names = [&](const std::vector<int>& cs) {
        std::string t;
        for (std::size_t k = 0; k < cs.size(); ++k) t += (k ? " + " : "") + curve_name(in, cs[k]);
        return t;
      };
      for (int k = 0; k < 2; ++k) {
        const auto& a = side[static_cast<std::size_t>(k)];
        const auto& b = side[static_cast<std::size_t>(k + 2)];
        prob.constraints.push_back(make_loop_equation(
            a, b, true, region_name(in, r) + ": mapped opposite sides " + names(a) + " = " + names(b)));
      }
      continue;
    }
    for (std::size_t l = 0; l < rg.loops.size(); ++l) {
      std::vector<int> cs;
      for (const CurveRef& ref : rg.loops[l]) cs.push_back(ref.curve);
      std::string lab = region_name(in, r) + (l == 0 ? " outer loop" : " hole " + std::to_string(l - 1)) +
                        ": even count (all-quad split)";
      prob.constraints.push_back(make_even_sum(cs, lab));
    }
    auto tangent_in = [&](const CurveRef& ref) {  // direction arriving at the use's end
      const auto& p = poly[static_cast<std::size_t>(ref.curve)];
      return ref.reversed ? p[0] - p[1] : p[p.size() - 1] - p[p.size() - 2];
    };
    auto tangent_out = [&](const CurveRef& ref) {
      const auto& p = poly[static_cast<std::size_t>(ref.curve)];
      return ref.reversed ? p[p.size() - 2] - p[p.size() - 1] : p[1] - p[0];
    };
    auto junction_turn = [&](const std::vector<CurveRef>& loop, std::size_t k) {
      Vec2 u = tangent_in(loop[(k + loop.size() - 1) % loop.size()]), v = tangent_out(loop[k]);
      return std::atan2(cross(u, v), dot(u, v));  // left turn, (-π, π]
    };
    // Free region: sharp corners should be triangle vertices of the split, not skipped
    // nodes, so ask (softly) for an even count between consecutive sharp corners.
    auto add_free_soft = [&] {
      for (std::size_t l = 0; l < rg.loops.size(); ++l) {
        const auto& loop = rg.loops[l];
        std::vector<std::size_t> sharp;
        for (std::size_t k = 0; k < loop.size(); ++k)
          if (std::abs(junction_turn(loop, k)) > options.sharp_corner_rad) sharp.push_back(k);
        if (sharp.size() < 2) continue;
        for (std::size_t a = 0; a < sharp.size(); ++a) {
          std::vector<int> between;
          for (std::size_t k = sharp[a]; k != sharp[(a + 1) % sharp.size()]; k = (k + 1) % loop.size())
            between.push_back(loop[k].curve);
          IntervalConstraint c = make_even_sum(between, region_name(in, r) + ": even count between sharp corners");
          c.hard = false;
          c.weight = options.soft_weight;
          prob.constraints.push_back(c);
        }
      }
    };
    // (Sub)mapping candidates: corners classified from the curve end tangents. One loop:
    // mapped or submapped; with holes: submapped, every hole classified in the frame of
    // the outer loop (its first direction from the angle to the outer loop's first use).
    const bool candidate = rg.loops.size() == 1 ? (options.allow_mapped || options.allow_submapped) : options.allow_submapped;
    if (!candidate) {
      add_free_soft();
      continue;
    }
    std::vector<std::vector<int>> loop_dirs(rg.loops.size());
    bool ok = true;
    int ends = 0;
    for (std::size_t l = 0; l < rg.loops.size() && ok; ++l) {
      const auto& loop = rg.loops[l];
      const std::size_t m = loop.size();
      std::vector<int> turn(m);
      int total = 0;
      for (std::size_t k = 0; k < m && ok; ++k) {
        double t = junction_turn(loop, k);
        int q = static_cast<int>(std::lround(t / (kPi / 2)));
        if (std::abs(t - q * kPi / 2) > options.corner_tolerance_rad) ok = false;
        if (q == -2 && t > 0) q = 2;
        if (q == 2) ok = false;  // a cusp: not a corner type
        turn[k] = q;
        total += q;
        if (l == 0) ends += q == 1;
      }
      if (!ok || total != (l == 0 ? 4 : -4)) {
        ok = false;
        break;
      }
      int d = 0;
      if (l > 0) {
        const Vec2 u = tangent_out(rg.loops[0][0]), v = tangent_out(loop[0]);
        const double t = std::atan2(cross(u, v), dot(u, v));
        const int q = static_cast<int>(std::lround(t / (kPi / 2)));
        if (std::abs(t - q * kPi / 2) > options.corner_tolerance_rad) {
          ok = false;
          break;
        }
        d = ((q % 4) + 4) % 4;
      }
      // Directions start at the loop's first junction, so each side begins at a turn.
      loop_dirs[l].assign(m, 0);
      for (std::size_t k = 0; k < m; ++k) {
        if (k > 0) d = (d + turn[k] + 4) % 4;
        loop_dirs[l][k] = d;
      }
    }
    if (!ok) {
      if (rg.loops.size() > 1) add_free_soft();
      continue;
    }
    RegionPlan& plan = plans[r];
    plan.dirs = loop_dirs[0];
    plan.loop_dirs = loop_dirs;
    plan.mapped = rg.loops.size() == 1 && ends == 4;
    if (plan.mapped ? !options.allow_mapped : !options.allow_submapped) continue;
    plan.structured = true;
    const std::string nm = region_name(in, r);
    for (std::size_t l = 0; l < rg.loops.size(); ++l) {
      std::vector<int> plus_i, minus_i, plus_j, minus_j;
      for (std::size_t k = 0; k < rg.loops[l].size(); ++k) {
        int c = rg.loops[l][k].curve;
        int dk = loop_dirs[l][k];
        (dk == 0 ? plus_i : dk == 1 ? plus_j : dk == 2 ? minus_i : minus_j).push_back(c);
      }
      const std::string where = rg.loops.size() == 1 ? nm : nm + (l == 0 ? " outer loop" : " hole " + std::to_string(l - 1));
      plan.loop_equations.push_back(static_cast<int>(prob.constraints.size()));
      prob.constraints.push_back(make_loop_equation(plus_i, minus_i, false, where + ": loop equation i"));
      prob.constraints.back().weight = options.soft_weight;
      plan.loop_equations.push_back(static_cast<int>(prob.constraints.size()));
      prob.constraints.push_back(make_loop_equation(plus_j, minus_j, false, where + ": loop equation j"));
      prob.constraints.back().weight = options.soft_weight;
    }
  }
  // The triangle split needs 3 coarse nodes per loop: raise free curves' minima (region
  // order, loop order). relax_structured_minima (a retry) leaves (sub)mapping candidates
  // alone: a slot face of 1 x 1 intervals can be mapped, never split.
  for (std::size_t r = 0; r < nr; ++r) {
    if (plans[r].forced || (relax_structured_minima && plans[r].structured)) continue;
    for (const auto& loop : in.regions[r].loops) {
      int sum = 0;
      std::vector<int> free_curves;
      for (const CurveRef& ref : loop) {
        const int c = ref.curve;
        if (fixed[static_cast<std::size_t>(c)] > 0) sum += fixed[static_cast<std::size_t>(c)];
        else { sum += prob.curves[static_cast<std::size_t>(c)].min; free_curves.push_back(c); }
      }
      for (std::size_t k = 0; sum < 6 && !free_curves.empty(); k = (k + 1) % free_curves.size()) {
        prob.curves[static_cast<std::size_t>(free_curves[k])].min++;
        ++sum;
      }
    }
  }
  IntervalSolution sol = solve_intervals(prob, options.intervals);
  // A submap's loop equations only balance the loop; they do not keep two sides that face
  // each other across the region apart in the integer plane (a slot's bottom on the row of
  // the arc below it when the slot's walls take all the rows of the periodic sides: the
  // grid degenerates and the region falls back to a poor free mesh). Where the solution
  // puts such a pair (a +i and a −i use, or a +j and a −j use, overlapping along their
  // direction, each on the other's interior side in the plane) less than one interval
  // apart, ask (softly, as the loop equations) for one interval at least, with a slack
  // count >= 1, and solve again. Regions whose sides all stay apart are untouched.
  {
    bool added = false;
    for (std::size_t r = 0; r < nr; ++r) {
      RegionPlan& plan = plans[r];
      if (!plan.structured || plan.mapped || plan.forced || in.regions[r].loops.size() != 1) continue;
      bool balanced = true;
      for (int v : sol.violated_soft)
        if (std::find(plan.loop_equations.begin(), plan.loop_equations.end(), v) != plan.loop_equations.end()) balanced = false;
      if (!balanced) continue;
      const auto& loop = in.regions[r].loops[0];
      const std::size_t m = loop.size();
      std::vector<std::map<int, int>> ci(m + 1), cj(m + 1);  // integer (i, j) of each junction, per curve coefficient
      for (std::size_t k = 0; k < m; ++k) {
        ci[k + 1] = ci[k];
        cj[k + 1] = cj[k];
        const int c = loop[k].curve, d = plan.dirs[k];
        if (d == 0) ci[k + 1][c] += 1;
        if (d == 2) ci[k + 1][c] -= 1;
        if (d == 1) cj[k + 1][c] += 1;
        if (d == 3) cj[k + 1][c] -= 1;
      }
      auto eval = [&](const std::map<int, int>& e) {
        long v = 0;
        for (const auto& [c, a] : e) v += static_cast<long>(a) * sol.counts[static_cast<std::size_t>(c)];
        return v;
      };
      auto ends_of = [&](std::size_t k, Vec2& a, Vec2& b) {
        const auto& p = poly[static_cast<std::size_t>(loop[k].curve)];
        a = loop[k].reversed ? p.back() : p.front();
        b = loop[k].reversed ? p.front() : p.back();
      };
      for (int axis = 0; axis < 2; ++axis) {  // 0: +i / −i uses (apart in j), 1: +j / −j uses (apart in i)
        const auto& along = axis == 0 ? ci : cj;
        for (std::size_t a = 0; a < m; ++a) {
          if (plan.dirs[a] != axis) continue;
          for (std::size_t b = 0; b < m; ++b) {
            if (plan.dirs[b] != axis + 2) continue;
            const long a0 = eval(along[a]), a1 = eval(along[a + 1]), b1 = eval(along[b]), b0 = eval(along[b + 1]);
            if (std::min(a1, b1) - std::max(a0, b0) <= 0) continue;  // no overlap along the direction
            std::map<int, int> sep = axis == 0 ? cj[b] : ci[a];  // J_b − J_a, or I_a − I_b
            for (const auto& [c, v] : (axis == 0 ? cj[a] : ci[b])) sep[c] -= v;
            if (eval(sep) >= 1) continue;
            Vec2 pa0, pa1, pb0, pb1;
            ends_of(a, pa0, pa1);
            ends_of(b, pb0, pb1);
            const Vec2 ma = (pa0 + pa1) * 0.5, mb = (pb0 + pb1) * 0.5;
            if (!(cross(pa1 - pa0, mb - ma) > 0 && cross(pb1 - pb0, ma - mb) > 0)) continue;
            IntervalCurve slack;
            slack.name = region_name(in, r) + ": rows between facing sides";
            slack.target = 1;
            slack.min = 1;
            slack.weight = 1e-3;
            const int s_idx = static_cast<int>(prob.curves.size());
            prob.curves.push_back(slack);
            IntervalConstraint con;
            for (const auto& [c, v] : sep)
              if (v != 0) {
                con.curves.push_back(c);
                con.coefficients.push_back(v);
              }
            con.curves.push_back(s_idx);
            con.coefficients.push_back(-1);
            con.hard = false;
            con.weight = options.soft_weight;
            con.label = region_name(in, r) + ": facing sides " + curve_name(in, loop[a].curve) + " and " +
                        curve_name(in, loop[b].curve) + " one interval apart";
            plan.loop_equations.push_back(static_cast<int>(prob.constraints.size()));
            prob.constraints.push_back(std::move(con));
            added = true;
          }
        }
      }
    }
    if (added) sol = solve_intervals(prob, options.intervals);
  }
  for (int v : sol.violated_soft)
    for (auto& plan : plans)
      if (std::find(plan.loop_equations.begin(), plan.loop_equations.end(), v) != plan.loop_equations.end())
        plan.structured = false;
  sol.counts.resize(static_cast<std::size_t>(nc));  // without the slack counts
  // --- discretise every curve once ---
  QuadMeshResult res;
  res.curve_counts = sol.counts;
  std::vector<Vec2>& nodes = res.mesh.nodes;
  std::vector<std::int64_t> point_node(static_cast<std::size_t>(np), -1);
  for (int c = 0; c < nc; ++c) {
    for (int p : {in.curves[static_cast<std::size_t>(c)].start, in.curves[static_cast<std::size_t>(c)].end}) {
      if (point_node[static_cast<std::size_t>(p)] < 0) {
        point_node[static_cast<std::size_t>(p)] = static_cast<std::int64_t>(nodes.size());
        nodes.push_back(in.points[static_cast<std::size_t>(p)]);
      }
    }
  }
  // Order: periodic targets after their sources (chains resolved by repetition).
  std::vector<const PeriodicPair*> target_of(static_cast<std::size_t>(nc), nullptr);
  for (const PeriodicPair& pp : in.periodic) {
    if (target_of[static_cast<std::size_t>(pp.target_curve)]) throw InputError("quadmesh: " + curve_name(in, pp.target_curve) + " is the target of two periodic pairs");
    target_of[static_cast<std::size_t>(pp.target_curve)] = &pp;
  }
  // Linking sides: a follower copies the normalised spacing of its source.
  std::vector<int> follows(static_cast<std::size_t>(nc), -1);
  for (const CurveCountLink& link : in.links) {
    if (link.kind != CurveCountLink::Kind::kLinkingSides) continue;
    for (std::size_t k = 1; k < link.curves.size(); ++k) {
      const int t = link.curves[k];
      if (target_of[static_cast<std::size_t>(t)] || follows[static_cast<std::size_t>(t)] >= 0)
        throw InputError("quadmesh: " + curve_name(in, t) + " follows two sources (linking sides / periodic)");
      follows[static_cast<std::size_t>(t)] = link.curves[0];
    }
  }
  auto parameters = [&](int c, const std::vector<Vec2>& inner) {
    std::vector<Vec2> p{in.points[static_cast<std::size_t>(in.curves[static_cast<std::size_t>(c)].start)]};
    p.insert(p.end(), inner.begin(), inner.end());
    p.push_back(in.points[static_cast<std::size_t>(in.curves[static_cast<std::size_t>(c)].end)]);
    std::vector<double> s(p.size(), 0.0);
    for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + norm(p[k] - p[k - 1]);
    for (double& v : s) v /= s.back();
    return s;
  };
  auto place_at = [&](int c, const std::vector<double>& t) {  // interior nodes at normalised parameters
    const auto& p = poly[static_cast<std::size_t>(c)];
    std::vector<double> s(p.size(), 0.0);
    for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + norm(p[k] - p[k - 1]);
    std::vector<Vec2> out;
    std::size_t seg = 1;
    for (std::size_t i = 1; i + 1 < t.size(); ++i) {
      const double at = s.back() * t[i];
      while (seg + 1 < p.size() && s[seg] < at) ++seg;
      const double len = s[seg] - s[seg - 1];
      const double f = len > 0 ? (at - s[seg - 1]) / len : 0.0;
      out.push_back(p[seg - 1] + (p[seg] - p[seg - 1]) * f);
    }
    return out;
  };
  std::vector<std::vector<Vec2>> interior(static_cast<std::size_t>(nc));
  std::vector<char> done(static_cast<std::size_t>(nc), 0);
  const double match_tol = std::max(1e3 * tol.floor_abs(), 1e-9 * tol.diagonal());
  for (int sweep = 0, left = nc; left > 0; ++sweep) {
    if (sweep > nc) throw InputError("quadmesh: periodic pairs or linking sides form a cycle");
    for (int c = 0; c < nc; ++c) {
      if (done[static_cast<std::size_t>(c)]) continue;
      const Curve& cv = in.curves[static_cast<std::size_t>(c)];
      const int count = sol.counts[static_cast<std::size_t>(c)];
      if (const PeriodicPair* pp = target_of[static_cast<std::size_t>(c)]) {
        if (!done[static_cast<std::size_t>(pp->source_curve)]) continue;
        const Curve& sc = in.curves[static_cast<std::size_t>(pp->source_curve)];
        Vec2 s0 = rotate(in.points[static_cast<std::size_t>(sc.start)], pp->centre, pp->angle_rad);
        Vec2 s1 = rotate(in.points[static_cast<std::size_t>(sc.end)], pp->centre, pp->angle_rad);
        if (norm(s0 - in.points[static_cast<std::size_t>(cv.start)]) > match_tol ||
            norm(s1 - in.points[static_cast<std::size_t>(cv.end)]) > match_tol)
          throw InputError("quadmesh: periodic pair " + curve_name(in, pp->source_curve) + " -> " + curve_name(in, c) +
                           ": the rotated source endpoints are not the target endpoints");
        for (const Vec2& p : interior[static_cast<std::size_t>(pp->source_curve)])
          interior[static_cast<std::size_t>(c)].push_back(rotate(p, pp->centre, pp->angle_rad));
      } else if (follows[static_cast<std::size_t>(c)] >= 0) {
        const int src = follows[static_cast<std::size_t>(c)];
        if (!done[static_cast<std::size_t>(src)]) continue;
        interior[static_cast<std::size_t>(c)] = place_at(c, parameters(src, interior[static_cast<std::size_t>(src)]));
      } else if (cv.mode == CurveMode::kNodes) {
        interior[static_cast<std::size_t>(c)] = cv.nodes;
      } else {
        interior[static_cast<std::size_t>(c)] = place_by_arc_length(poly[static_cast<std::size_t>(c)], count);
      }
      done[static_cast<std::size_t>(c)] = 1;
      --left;
    }
  }
  res.curve_nodes.resize(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const Curve& cv = in.curves[static_cast<std::size_t>(c)];
    auto& cn = res.curve_nodes[static_cast<std::size_t>(c)];
    cn.push_back(static_cast<std::uint32_t>(point_node[static_cast<std::size_t>(cv.start)]));
    for (const Vec2& p : interior[static_cast<std::size_t>(c)]) {
      cn.push_back(static_cast<std::uint32_t>(nodes.size()));
      nodes.push_back(p);
    }
    cn.push_back(static_cast<std::uint32_t>(point_node[static_cast<std::size_t>(cv.end)]));
  }
  // --- regions ---
  for (std::size_t r = 0; r < nr; ++r) {
    const Region& rg = in.regions[r];
    const RegionPlan& plan = plans[r];
    detail::RegionBoundary boundary;
    std::vector<int> curve_offset;  // fine position of each use of loop 0
    for (std::size_t l = 0; l < rg.loops.size(); ++l) {
      std::vector<std::uint32_t> fine;
      for (const CurveRef& ref : rg.loops[l]) {
        if (l == 0) curve_offset.push_back(static_cast<int>(fine.size()));
        std::vector<std::uint32_t> cn = res.curve_nodes[static_cast<std::size_t>(ref.curve)];
        if (ref.reversed) std::reverse(cn.begin(), cn.end());
        fine.insert(fine.end(), cn.begin(), cn.end() - 1);
      }
      boundary.loops.push_back(fine);
    }
    const std::size_t node_mark = nodes.size();
    std::vector<Quad> quads;
    std::string method;
    double best = -2;
    if (plan.forced) {
      std::vector<int> corners;
      for (int u : plan.corner_uses) corners.push_back(curve_offset[static_cast<std::size_t>(u)]);
      quads = detail::mesh_mapped_region(nodes, boundary.loops[0], corners);
      best = 1.0;
      for (const Quad& q : quads) best = std::min(best, detail::quad_scaled_jacobian(nodes, q));
      if (!(best > 0))
        throw QuadRegionError(rg.label, "quadmesh: " + region_name(in, r) +
                            ": the forced mapping between the given corners inverts or degenerates a quad "
                            "(min scaled Jacobian " + std::to_string(best) + "); move the corners or split the region");
      method = "mapped";
    } else if (plan.structured) {
      const auto& fine = boundary.loops[0];
      if (plan.mapped) {
        std::vector<int> corners;
        for (std::size_t k = 0; k < plan.dirs.size(); ++k)
          if (plan.dirs[k] != plan.dirs[(k + plan.dirs.size() - 1) % plan.dirs.size()])
            corners.push_back(curve_offset[k]);
        quads = detail::mesh_mapped_region(nodes, fine, corners);
        method = "mapped";
      } else {
        std::vector<std::vector<int>> dirs(rg.loops.size());
        for (std::size_t l = 0; l < rg.loops.size(); ++l)
          for (std::size_t k = 0; k < rg.loops[l].size(); ++k) {
            int len = static_cast<int>(res.curve_nodes[static_cast<std::size_t>(rg.loops[l][k].curve)].size()) - 1;
            dirs[l].insert(dirs[l].end(), static_cast<std::size_t>(len), plan.loop_dirs[l][k]);
          }
        if (detail::mesh_submapped_region(nodes, boundary.loops, dirs, quads)) method = "submapped";
      }
      for (const Quad& q : quads) best = std::min(best < -1.5 ? 1.0 : best, detail::quad_scaled_jacobian(nodes, q));
      if (method.empty() || quads.empty()) best = -2;
      // A poor submap (its harmonic interior skewed next to a reversal, e.g. a slot's bottom
      // corner above a thin ligament) is smoothed as a free mesh is: interior nodes only,
      // never lowering the smallest scaled Jacobian around a moved node.
      if (method == "submapped" && best > 0 && best < 0.5) {
        detail::smooth_quads(nodes, quads, static_cast<std::uint32_t>(node_mark), options.smoothing_iterations);
        best = 1.0;
        for (const Quad& q : quads) best = std::min(best, detail::quad_scaled_jacobian(nodes, q));
      }
    }
    // A meridian region touching the axis: the half O-grid, if better than a poor
    // structured attempt.
    if (!plan.forced && best < 0.3 && in.meridian && rg.loops.size() == 1) {
      const auto& loop = rg.loops[0];
      const std::size_t m = loop.size();
      std::vector<char> on(m, 0);
      for (std::size_t k = 0; k < m; ++k) {
        bool all = true;
        for (const Vec2& p : poly[static_cast<std::size_t>(loop[k].curve)]) all = all && std::abs(p.x) <= match_tol;
        on[k] = all;
      }
      int runs = 0;
      std::size_t k0 = 0, run = 0;
      for (std::size_t k = 0; k < m; ++k) {
        run += on[k];
        if (on[k] && !on[(k + m - 1) % m]) {
          ++runs;
          k0 = k;
        }
      }
      if (runs == 1 && run < m) {
        const CurveRef& a = loop[k0];
        const CurveRef& b = loop[(k0 + run - 1) % m];
        const Curve& ca = in.curves[static_cast<std::size_t>(a.curve)];
        const Curve& cb = in.curves[static_cast<std::size_t>(b.curve)];
        const Vec2 top = in.points[static_cast<std::size_t>(a.reversed ? ca.end : ca.start)];
        const Vec2 bottom = in.points[static_cast<std::size_t>(b.reversed ? cb.start : cb.end)];
        int edges = 0;
        for (std::size_t k = 0; k < run; ++k) edges += sol.counts[static_cast<std::size_t>(loop[(k0 + k) % m].curve)];
        if (bottom.y < top.y) {
          std::vector<Vec2> keep_nodes(nodes.begin() + static_cast<std::ptrdiff_t>(node_mark), nodes.end());
          nodes.resize(node_mark);
          std::vector<Quad> oq;
          double obest = -2;
          if (detail::mesh_axis_ogrid(nodes, boundary.loops[0], curve_offset[k0], edges, oq)) {
            detail::smooth_quads(nodes, oq, static_cast<std::uint32_t>(node_mark), options.smoothing_iterations);
            obest = 1;
            for (const Quad& q : oq) obest = std::min(obest, detail::quad_scaled_jacobian(nodes, q));
          }
          if (obest > best && obest > 0) {
            quads = oq;
            method = "ogrid";
            best = obest;
          } else {
            nodes.resize(node_mark);
            nodes.insert(nodes.end(), keep_nodes.begin(), keep_nodes.end());
          }
        }
      }
    }
    // A poor structured mesh loses against the free mesh (never a forced mapping).
    if (!plan.forced && best < 0.3) {
      std::vector<Vec2> keep_nodes;
      std::vector<Quad> keep_quads;
      std::string keep_method = method;
      if (best > 0) {
        keep_nodes.assign(nodes.begin() + static_cast<std::ptrdiff_t>(node_mark), nodes.end());
        keep_quads = quads;
      }
      nodes.resize(node_mark);
      const double h = rg.size > 0 ? rg.size : in.size;
      std::vector<Quad> fq;
      try {
        fq = detail::mesh_free_region_best(nodes, boundary, h, options.smoothing_iterations, 20000);
      } catch (const GeometryError& e) {
        if (best <= 0) throw QuadRegionError(rg.label, "quadmesh: " + region_name(in, r) + ": " + e.what());
        fq.clear();
      }
      double fbest = fq.empty() ? -2 : 1.0;
      for (const Quad& q : fq) fbest = std::min(fbest, detail::quad_scaled_jacobian(nodes, q));
      if (fbest >= best) {
        quads = fq;
        method = "free";
        best = fbest;
      } else {
        nodes.resize(node_mark);
        nodes.insert(nodes.end(), keep_nodes.begin(), keep_nodes.end());
        quads = keep_quads;
        method = keep_method;
      }
    }
    if (best <= 0)
      throw QuadRegionError(rg.label, "quadmesh: " + region_name(in, r) + ": cannot mesh without an inverted quad (min scaled Jacobian " +
                          std::to_string(best) + ")");
    RegionMeshReport rep;
    rep.name = region_name(in, r);
    rep.method = method;
    rep.quads = quads.size();
    rep.min_scaled_jacobian = best;
    rep.min_corner_angle_rad = plan.alpha_min;
    for (const auto& [p, a] : plan.exempt) {
      rep.exempt_corners.push_back(p);
      rep.exempt_corner_angles_rad.push_back(a);
    }
    res.regions.push_back(rep);
    res.mesh.quads.insert(res.mesh.quads.end(), quads.begin(), quads.end());
    res.mesh.region_ids.insert(res.mesh.region_ids.end(), quads.size(), rg.label);
  }
  res.quality = measure_quad_quality(res.mesh);
  return res;
}

// Free regions below the 0.5 target, by index.
std::vector<std::size_t> find_poor_free_regions(const QuadMeshResult& res) {
  std::vector<std::size_t> poor;
  for (std::size_t r = 0; r < res.regions.size(); ++r)
    if (res.regions[r].method == "free" && res.regions[r].min_scaled_jacobian < 0.5) poor.push_back(r);
  return poor;
}

bool is_better(const QuadQuality& a, const QuadQuality& b) {
  return a.min_scaled_jacobian > b.min_scaled_jacobian ||
         (a.min_scaled_jacobian == b.min_scaled_jacobian && a.share_ge_0_5 > b.share_ge_0_5);
}

bool meets_bounds(const QuadQuality& q, const QuadMeshOptions& options) {
  return q.min_scaled_jacobian >= options.accept_min_scaled_jacobian && q.share_ge_0_5 >= options.accept_share_ge_0_5;
}

// The element-count rule: a mesh within the bounds beats one outside them; among meshes
// within them the fewest quads win (then the better quality). Outside them: one above the
// minimum bound beats one below it; above it the larger share >= 0.5 wins (the share of
// the swept hexes is what is left to gain), below it the larger minimum.
bool is_preferred(const QuadMeshResult& a, const QuadMeshResult& b, const QuadMeshOptions& options) {
  const bool ma = meets_bounds(a.quality, options), mb = meets_bounds(b.quality, options);
  if (ma != mb) return ma;
  if (ma) {
    if (a.mesh.quads.size() != b.mesh.quads.size()) return a.mesh.quads.size() < b.mesh.quads.size();
    return is_better(a.quality, b.quality);
  }
  const bool ka = a.quality.min_scaled_jacobian >= options.accept_min_scaled_jacobian;
  const bool kb = b.quality.min_scaled_jacobian >= options.accept_min_scaled_jacobian;
  if (ka != kb) return ka;
  if (ka && a.quality.share_ge_0_5 != b.quality.share_ge_0_5) return a.quality.share_ge_0_5 > b.quality.share_ge_0_5;
  return is_better(a.quality, b.quality);
}

// A sharp corner inside a free curve's polyline (a slot's U-shaped wall traced as one
// curve) is no junction: the corner classification cannot see it, so the region is never
// (sub)mapped, and arc-length nodes may cut the corner off. Such curves are split at
// their shape vertices turning more than options.shape_corner_rad: the first piece keeps
// the curve's index, further pieces are appended, each loop use is replaced by its
// pieces. Only kFree curves that no periodic pair or count link names are split (their
// counts are the solver's own); `pieces[c]` lists curve c's pieces in start → end order.
QuadMeshInput split_curves_at_corners(const QuadMeshInput& in, const QuadMeshOptions& options,
                                      std::vector<std::vector<int>>& pieces) {
  const int nc = static_cast<int>(in.curves.size()), np = static_cast<int>(in.points.size());
  pieces.assign(static_cast<std::size_t>(nc), {});
  for (int c = 0; c < nc; ++c) pieces[static_cast<std::size_t>(c)] = {c};
  if (!(options.shape_corner_rad > 0)) return in;
  for (const Region& rg : in.regions)
    for (const auto& loop : rg.loops)
      for (const CurveRef& ref : loop)
        if (ref.curve < 0 || ref.curve >= nc) return in;  // malformed: validation reports it
  std::vector<char> named(static_cast<std::size_t>(nc), 0);
  for (const PeriodicPair& pp : in.periodic)
    for (int c : {pp.source_curve, pp.target_curve})
      if (c >= 0 && c < nc) named[static_cast<std::size_t>(c)] = 1;
  for (const CurveCountLink& link : in.links)
    for (int c : link.curves)
      if (c >= 0 && c < nc) named[static_cast<std::size_t>(c)] = 1;
  QuadMeshInput out = in;
  bool any = false;
  for (int c = 0; c < nc; ++c) {
    const Curve cv = in.curves[static_cast<std::size_t>(c)];
    if (named[static_cast<std::size_t>(c)] || cv.mode != CurveMode::kFree || cv.shape.empty()) continue;
    if (cv.start < 0 || cv.start >= np || cv.end < 0 || cv.end >= np) continue;
    std::vector<Vec2> p{in.points[static_cast<std::size_t>(cv.start)]};
    p.insert(p.end(), cv.shape.begin(), cv.shape.end());
    p.push_back(in.points[static_cast<std::size_t>(cv.end)]);
    bool finite_all = true;
    for (const Vec2& v : p) finite_all = finite_all && finite(v);
    if (!finite_all) continue;
    std::vector<std::size_t> cuts;  // indices into p of the corners
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
      const Vec2 u = p[k] - p[k - 1], v = p[k + 1] - p[k];
      if (u == Vec2{0, 0} || v == Vec2{0, 0}) continue;
      if (std::abs(std::atan2(cross(u, v), dot(u, v))) > options.shape_corner_rad) cuts.push_back(k);
    }
    if (cuts.empty()) continue;
    any = true;
    const std::string base = curve_name(in, c);
    cuts.push_back(p.size() - 1);
    std::size_t from = 0;
    int from_point = cv.start;
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      Curve piece = cv;
      piece.start = from_point;
      if (k + 1 < cuts.size()) {
        piece.end = static_cast<int>(out.points.size());
        out.points.push_back(p[cuts[k]]);
      } else {
        piece.end = cv.end;
      }
      piece.shape.assign(p.begin() + static_cast<std::ptrdiff_t>(from + 1), p.begin() + static_cast<std::ptrdiff_t>(cuts[k]));
      piece.name = base + " piece " + std::to_string(k);
      if (k == 0) {
        out.curves[static_cast<std::size_t>(c)] = piece;
      } else {
        pieces[static_cast<std::size_t>(c)].push_back(static_cast<int>(out.curves.size()));
        out.curves.push_back(piece);
      }
      from = cuts[k];
      from_point = piece.end;
    }
  }
  if (!any) return in;
  for (Region& rg : out.regions)
    for (auto& loop : rg.loops) {
      std::vector<CurveRef> refs;
      for (const CurveRef& ref : loop) {
        const auto& pc = pieces[static_cast<std::size_t>(ref.curve)];
        if (ref.reversed)
          for (auto it = pc.rbegin(); it != pc.rend(); ++it) refs.push_back({*it, true});
        else
          for (int q : pc) refs.push_back({q, false});
      }
      loop = refs;
    }
  return out;
}

// The result over the input's own curves: pieces' nodes and counts joined.
void join_curve_pieces(QuadMeshResult& res, const std::vector<std::vector<int>>& pieces) {
  const std::size_t nc = pieces.size();
  if (res.curve_nodes.size() == nc) return;
  std::vector<std::vector<std::uint32_t>> nodes(nc);
  std::vector<int> counts(nc, 0);
  for (std::size_t c = 0; c < nc; ++c)
    for (int q : pieces[c]) {
      const auto& ids = res.curve_nodes[static_cast<std::size_t>(q)];
      nodes[c].insert(nodes[c].end(), ids.begin() + (nodes[c].empty() ? 0 : 1), ids.end());
      counts[c] += res.curve_counts[static_cast<std::size_t>(q)];
    }
  res.curve_nodes = std::move(nodes);
  res.curve_counts = std::move(counts);
}

QuadMeshResult mesh_quad_regions_retried(const QuadMeshInput& in, const QuadMeshOptions& options) {
  QuadMeshResult best = mesh_quad_regions_once(in, options);
  // A mesh within the quality bounds is kept as it is: the size asked for. Otherwise the
  // poor free regions (coarse prescribed boundaries around free hole loops are sensitive
  // to the loops' counts and the lattice) are meshed again with their sizes (and their
  // own free curves') scaled, in a fixed order, and is_preferred picks: the fewest quads
  // among the meshes within the bounds, else the best quality.
  if (meets_bounds(best.quality, options)) return best;
  const std::vector<std::size_t> poor = find_poor_free_regions(best);
  if (poor.empty() || best.mesh.quads.size() > options.max_retry_quads) return best;
  // Only the poor regions' interiors and their own loops change: a curve used by any
  // other region keeps its count (it is pinned to its size in the original input), and
  // only closed curves (hole loops) and curves used by poor regions alone are rescaled.
  std::vector<int> uses(in.curves.size(), 0), poor_uses(in.curves.size(), 0);
  std::vector<double> region_min_size(in.curves.size(), 0.0);
  std::vector<char> is_poor(in.regions.size(), 0);
  for (std::size_t r : poor) is_poor[r] = 1;
  for (std::size_t r = 0; r < in.regions.size(); ++r)
    for (const auto& loop : in.regions[r].loops)
      for (const CurveRef& ref : loop) {
        const std::size_t c = static_cast<std::size_t>(ref.curve);
        ++uses[c];
        poor_uses[c] += is_poor[r];
        const double rs = in.regions[r].size;
        if (rs > 0) region_min_size[c] = region_min_size[c] > 0 ? std::min(region_min_size[c], rs) : rs;
      }
  for (double factor : options.retry_size_factors) {
    QuadMeshInput v = in;
    for (std::size_t c = 0; c < v.curves.size(); ++c) {
      Curve& cv = v.curves[c];
      if (!poor_uses[c] || cv.mode != CurveMode::kFree) continue;
      const double own = cv.size > 0 ? cv.size : region_min_size[c] > 0 ? region_min_size[c] : in.size;
      const bool rescale = cv.start == cv.end || poor_uses[c] == uses[c];
      cv.size = rescale ? own * factor : own;
    }
    for (std::size_t r : poor) v.regions[r].size = factor * (in.regions[r].size > 0 ? in.regions[r].size : in.size);
    QuadMeshResult r;
    try {
      r = mesh_quad_regions_once(v, options);
    } catch (const Error&) {
      continue;
    }
    if (is_preferred(r, best, options)) best = std::move(r);
  }
  // The connectivity before more elements: the (sub)map loop equations made (nearly) hard
  // and the free split's minimum counts dropped for (sub)mapping candidates, so a face the
  // interval costs left free (a slot face whose sizes disagree with the prescribed counts)
  // is tried structured.
  if (options.retry_soft_weight_scale > 1) {
    QuadMeshOptions stiff = options;
    stiff.soft_weight *= options.retry_soft_weight_scale;
    try {
      QuadMeshResult r = mesh_quad_regions_once(in, stiff, true);
      if (is_preferred(r, best, options)) best = std::move(r);
    } catch (const Error&) {
    }
  }
  return best;
}

}  // namespace

QuadMeshResult mesh_quad_regions(const QuadMeshInput& in, const QuadMeshOptions& options) {
  std::vector<std::vector<int>> pieces;
  const QuadMeshInput split = split_curves_at_corners(in, options, pieces);
  if (split.curves.size() == in.curves.size()) return mesh_quad_regions_retried(in, options);
  // The corners as nodes can also make a free fallback worse (a sliver next to a nearly
  // straight run of corner and polyline nodes): when the split input cannot be meshed,
  // the input as given is meshed instead (its own errors, naming its own curves).
  QuadMeshResult res;
  try {
    res = mesh_quad_regions_retried(split, options);
  } catch (const Error&) {
    return mesh_quad_regions_retried(in, options);
  }
  join_curve_pieces(res, pieces);
  return res;
}

}  // namespace symhex
