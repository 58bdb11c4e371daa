// Footprints of a component: the (r, z) union of its footprint triangles' images, built
// from the outline segments only (see compute_footprints.h), with the Polygon_set_2 join
// of every image kept as the reference and the fallback.
#include "meridian/compute_footprints.h"

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <numeric>

#include "meridian/profile_chains.h"

namespace symhex::detail {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using SegTraits = CGAL::Arr_segment_traits_2<K>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegTraits, int>;

/// Per arrangement face: how many images cover it, and the union region it belongs to.
struct FaceInfo {
  int count = INT_MIN;
  int region = -1;
};
using Dcel = CGAL::Arr_extended_dcel<Traits, char, char, FaceInfo>;
using Arr = CGAL::Arrangement_2<Traits, Dcel>;

using PolygonSet = CGAL::Polygon_set_2<K>;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<K>;

/// Loops of one union region: the outer one (counter-clockwise) first, holes (clockwise) after.
using RegionLoops = std::vector<std::vector<Vec2>>;
using ExactLoop = std::vector<Point>;
using ExactRegion = std::vector<ExactLoop>;

Point to_point(const Vec2& p) { return Point(p.x, p.y); }
Vec2 to_vec(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

double signed_area(const std::vector<Vec2>& L) {
  double a = 0;
  for (std::size_t i = 0; i < L.size(); ++i) a += cross(L[i], L[(i + 1) % L.size()]);
  return 0.5 * a;
}

bool less_xy(const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

/// Point-in-loop by crossings, with the loop's edges bucketed by z: fast for many points.
class LoopLocator {
 public:
  explicit LoopLocator(const std::vector<Vec2>& loop) : loop_(loop) {
    if (loop_.empty()) return;
    y0_ = y1_ = loop_[0].y;
    for (const Vec2& p : loop_) { y0_ = std::min(y0_, p.y); y1_ = std::max(y1_, p.y); }
    buckets_.resize(std::max<std::size_t>(1, loop_.size() / 4));
    const double span = y1_ - y0_;
    scale_ = span > 0 ? buckets_.size() / span : 0;
    for (std::size_t i = 0; i < loop_.size(); ++i) {
      const Vec2 a = loop_[i], b = loop_[(i + 1) % loop_.size()];
      const std::size_t b0 = bucket(std::min(a.y, b.y)), b1 = bucket(std::max(a.y, b.y));
      for (std::size_t k = b0; k <= b1; ++k) buckets_[k].push_back(static_cast<std::uint32_t>(i));
    }
  }
  bool contains(const Vec2& p) const {
    if (loop_.empty() || p.y < y0_ || p.y > y1_) return false;
    bool in = false;
    for (std::uint32_t i : buckets_[bucket(p.y)]) {
      const Vec2 a = loop_[i], b = loop_[(i + 1) % loop_.size()];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
    return in;
  }

 private:
  std::size_t bucket(double y) const {
    const double k = std::floor((y - y0_) * scale_);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(buckets_.size() - 1)));
  }
  const std::vector<Vec2>& loop_;
  double y0_ = 0, y1_ = 0, scale_ = 0;
  std::vector<std::vector<std::uint32_t>> buckets_;
};

/// The same union gives the same loops whichever way it was built: vertices between two
/// collinear segments dropped (exactly), each loop started at its lexicographically smallest
/// vertex, holes and regions ordered by that vertex; then converted to doubles.
std::vector<RegionLoops> canonical_regions(std::vector<ExactRegion> regions) {
  auto simplify = [](ExactLoop L) {
    for (bool changed = true; changed && L.size() > 3;) {
      changed = false;
      ExactLoop kept;
      for (std::size_t i = 0; i < L.size(); ++i) {
        const Point& a = kept.empty() ? L[(i + L.size() - 1) % L.size()] : kept.back();
        const Point& b = L[i];
        const Point& c = L[(i + 1) % L.size()];
        if (a == b || CGAL::orientation(a, b, c) == CGAL::COLLINEAR) changed = true;
        else kept.push_back(b);
      }
      if (kept.size() < 3) break;
      L = std::move(kept);
    }
    // Start at the smallest vertex; a vertex met twice (a pinch) by the smaller successor.
    std::size_t best = 0;
    for (std::size_t i = 1; i < L.size(); ++i) {
      const auto cmp = CGAL::compare_xy(L[i], L[best]);
      if (cmp == CGAL::SMALLER ||
          (cmp == CGAL::EQUAL && CGAL::compare_xy(L[(i + 1) % L.size()], L[(best + 1) % L.size()]) == CGAL::SMALLER))
        best = i;
    }
    std::rotate(L.begin(), L.begin() + best, L.end());
    return L;
  };
  auto first_less = [](const ExactLoop& a, const ExactLoop& b) {
    if (a.empty() || b.empty()) return a.size() < b.size();
    const auto cmp = CGAL::compare_xy(a[0], b[0]);
    if (cmp != CGAL::EQUAL) return cmp == CGAL::SMALLER;
    return a.size() > 1 && b.size() > 1 && CGAL::compare_xy(a[1], b[1]) == CGAL::SMALLER;
  };
  for (auto& R : regions) {
    for (auto& L : R) L = simplify(std::move(L));
    if (R.size() > 2) std::sort(R.begin() + 1, R.end(), first_less);
  }
  std::sort(regions.begin(), regions.end(), [&](const ExactRegion& a, const ExactRegion& b) {
    if (a.empty() || b.empty()) return a.size() < b.size();
    return first_less(a[0], b[0]);
  });
  std::vector<RegionLoops> out;
  for (const auto& R : regions) {
    RegionLoops loops;
    for (const auto& L : R) {
      loops.emplace_back();
      for (const Point& p : L) loops.back().push_back(to_vec(p));
    }
    out.push_back(std::move(loops));
  }
  return out;
}

/// Loops of the union regions to footprints: cleaned loops, area, the faces whose images
/// lie in each region's outer loop, and the gcd of their orders.
std::vector<Footprint> make_footprints(const std::vector<RegionLoops>& regions, const FootprintTriangles& tris,
                                       std::int32_t component, const MeridianComponentInput& in,
                                       const Tolerance& tol) {
  // The images of the instances of a pattern coincide up to rounding: drop vertices closer
  // than the floor to their predecessor and those on a straight line within it.
  const double eps = 10 * tol.floor_abs();
  auto clean = [&](std::vector<Vec2> L) {
    for (bool changed = true; changed && L.size() > 3;) {
      changed = false;
      for (std::size_t i = 0; i < L.size() && L.size() > 3; ++i) {
        const Vec2 a = L[(i + L.size() - 1) % L.size()], b = L[i], c = L[(i + 1) % L.size()];
        if (norm(b - a) <= eps || point_segment_distance(b, a, c) <= eps) {
          L.erase(L.begin() + i);
          changed = true;
          --i;
        }
      }
    }
    return L;
  };
  std::vector<Footprint> out;
  for (const RegionLoops& loops : regions) {
    if (loops.empty()) continue;
    Footprint fp;
    fp.component = component;
    for (const auto& L : loops) {
      fp.loops.push_back(clean(L));
      fp.area += signed_area(L);
    }
    const LoopLocator outer(loops.front());
    std::vector<std::int32_t> faces;
    for (std::size_t k = 0; k < tris.images.size(); ++k) {
      const auto& T = tris.images[k];
      if (outer.contains((T[0] + T[1] + T[2]) * (1.0 / 3))) faces.push_back(tris.face[k]);
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    fp.faces = faces;
    int order = 0;
    for (auto f : faces) order = std::gcd(order, in.face_order.empty() ? 1 : std::max(1, in.face_order[f]));
    fp.order = std::max(order, 1);
    out.push_back(std::move(fp));
  }
  return out;
}

}  // namespace

FootprintTriangles collect_footprint_triangles(const TriangleMesh& mesh, const CylindricalFrame& frame,
                                               const MeridianComponentInput& in, const Tolerance& tol) {
  FootprintTriangles out;
  const double min_area = tol.floor_abs() * tol.floor_abs() * 16;
  std::vector<Vec2> img(mesh.vertices.size());
  std::vector<char> done(mesh.vertices.size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::int32_t f = in.triangle_face[t];
    if (in.face_role[f] != MeridianFaceRole::kFootprint) continue;
    Vec2 q[3];
    for (int k = 0; k < 3; ++k) {
      const auto v = mesh.triangles[t][k];
      if (!done[v]) {
        const Cylindrical c = frame.to_cylindrical(mesh.vertices[v]);
        img[v] = {c.r, c.z};
        done[v] = 1;
      }
      q[k] = img[v];
    }
    const double a = 0.5 * cross(q[1] - q[0], q[2] - q[0]);
    if (std::abs(a) <= min_area) continue;
    if (a > 0) out.images.push_back({q[0], q[1], q[2]});
    else out.images.push_back({q[0], q[2], q[1]});
    out.face.push_back(f);
  }
  return out;
}

std::vector<Footprint> compute_footprints_by_join(const TriangleMesh& mesh, std::int32_t component,
                                                  const CylindricalFrame& frame, const MeridianComponentInput& in,
                                                  const Tolerance& tol) {
  const FootprintTriangles tris = collect_footprint_triangles(mesh, frame, in, tol);
  if (tris.images.empty()) return {};
  std::vector<Polygon> polys;
  for (const auto& T : tris.images) {
    Polygon poly;
    for (const Vec2& p : T) poly.push_back(to_point(p));
    polys.push_back(poly);
  }
  PolygonSet ps;
  ps.join(polys.begin(), polys.end());
  std::vector<PolygonWithHoles> pwh;
  ps.polygons_with_holes(std::back_inserter(pwh));
  std::vector<ExactRegion> regions;
  for (const auto& p : pwh) {
    ExactRegion loops(1);
    for (auto v = p.outer_boundary().vertices_begin(); v != p.outer_boundary().vertices_end(); ++v) loops[0].push_back(*v);
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) loops.emplace_back(h->vertices_begin(), h->vertices_end());
    regions.push_back(std::move(loops));
  }
  return make_footprints(canonical_regions(std::move(regions)), tris, component, in, tol);
}

std::vector<Footprint> compute_footprints(const TriangleMesh& mesh, std::int32_t component,
                                          const CylindricalFrame& frame, const MeridianComponentInput& in,
                                          const Tolerance& tol) {
  const FootprintTriangles tris = collect_footprint_triangles(mesh, frame, in, tol);
  if (tris.images.empty()) return {};
  // 1. The change of the cover count across each image edge, left minus right of the edge
  //    taken from its lexicographically smaller end; coinciding edges are summed. Zero for
  //    an interior edge whose two images lie on both sides, ±1 on a boundary, ±2 on a fold.
  std::map<std::array<double, 4>, std::size_t> index;
  std::vector<std::array<Vec2, 2>> segments;
  std::vector<int> change;
  for (const auto& T : tris.images)
    for (int k = 0; k < 3; ++k) {
      const Vec2 p = T[k], q = T[(k + 1) % 3];  // the image lies on the left of p -> q
      const bool forward = less_xy(p, q);
      const Vec2 lo = forward ? p : q, hi = forward ? q : p;
      // + 0.0 turns -0 into +0, so that the key does not tell them apart.
      const std::array<double, 4> key{lo.x + 0.0, lo.y + 0.0, hi.x + 0.0, hi.y + 0.0};
      auto [it, added] = index.emplace(key, segments.size());
      if (added) {
        segments.push_back({lo, hi});
        change.push_back(0);
      }
      change[it->second] += forward ? 1 : -1;
    }
  std::vector<Traits::Curve_2> curves;
  std::vector<int> curve_change;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (change[i] == 0) continue;
    curves.emplace_back(SegTraits::Curve_2(to_point(segments[i][0]), to_point(segments[i][1])),
                        static_cast<int>(curve_change.size()));
    curve_change.push_back(change[i]);
  }
  // 2. One exact arrangement of the outline segments; cover counts from the unbounded face.
  Arr arr;
  CGAL::insert(arr, curves.begin(), curves.end());
  // The extended DCEL leaves its data uninitialised.
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) f->set_data(FaceInfo{});
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h) h->set_data(0);
  auto left_minus_right = [&](Arr::Halfedge_const_handle h) {
    int s = 0;
    for (auto it = h->curve().data().begin(); it != h->curve().data().end(); ++it) s += curve_change[*it];
    return h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? s : -s;
  };
  bool consistent = true;
  std::vector<Arr::Face_handle> queue{arr.unbounded_face()};
  arr.unbounded_face()->data().count = 0;
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const Arr::Face_handle f = queue[qi];
    auto visit = [&](Arr::Ccb_halfedge_circulator circ) {
      auto h = circ;
      do {
        const Arr::Face_handle g = h->twin()->face();
        const int expect = f->data().count - left_minus_right(h);
        if (g->data().count == INT_MIN) {
          g->data().count = expect;
          queue.push_back(g);
        } else if (g->data().count != expect) {
          consistent = false;
        }
      } while (++h != circ);
    };
    if (!f->is_unbounded()) visit(f->outer_ccb());
    for (auto ic = f->inner_ccbs_begin(); ic != f->inner_ccbs_end(); ++ic) visit(*ic);
  }
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
    if (f->data().count < 0) consistent = false;
  // Cannot happen with exact arithmetic; kept so that a surprise costs time, not a wrong footprint.
  if (!consistent) return compute_footprints_by_join(mesh, component, frame, in, tol);

  // 3. Regions: covered faces joined across edges covered on both sides, in face order.
  auto covered = [](Arr::Face_const_handle f) { return f->data().count > 0; };
  int regions = 0;
  for (auto f0 = arr.faces_begin(); f0 != arr.faces_end(); ++f0) {
    if (!covered(f0) || f0->data().region >= 0) continue;
    std::vector<Arr::Face_handle> stack{f0};
    f0->data().region = regions;
    while (!stack.empty()) {
      const Arr::Face_handle f = stack.back();
      stack.pop_back();
      auto visit = [&](Arr::Ccb_halfedge_circulator circ) {
        auto h = circ;
        do {
          const Arr::Face_handle g = h->twin()->face();
          if (covered(g) && g->data().region < 0) {
            g->data().region = regions;
            stack.push_back(g);
          }
        } while (++h != circ);
      };
      if (!f->is_unbounded()) visit(f->outer_ccb());
      for (auto ic = f->inner_ccbs_begin(); ic != f->inner_ccbs_end(); ++ic) visit(*ic);
    }
    ++regions;
  }
  // 4. Boundary loops (covered on the left), walked through covered faces around each vertex.
  auto on_boundary = [&](Arr::Halfedge_const_handle h) { return covered(h->face()) && !covered(h->twin()->face()); };
  std::vector<ExactRegion> loops(regions);
  const std::size_t guard = arr.number_of_halfedges();
  for (auto h0 = arr.halfedges_begin(); h0 != arr.halfedges_end(); ++h0) {
    if (!on_boundary(h0) || h0->data()) continue;
    ExactLoop loop;
    Arr::Halfedge_handle h = h0;
    do {
      h->set_data(1);
      loop.push_back(h->source()->point());
      Arr::Halfedge_handle n = h->next();
      for (std::size_t k = 0; !on_boundary(n) && k < guard; ++k) n = n->twin()->next();
      h = n;
    } while (h != h0 && loop.size() <= guard);
    loops[h0->face()->data().region].push_back(std::move(loop));
  }
  for (auto& R : loops) {
    // The outer loop first: the one of largest (positive) area.
    std::vector<double> area;
    for (const auto& L : R) {
      double a = 0;
      for (std::size_t i = 0; i < L.size(); ++i) a += cross(to_vec(L[i]), to_vec(L[(i + 1) % L.size()]));
      area.push_back(a);
    }
    const auto outer = std::max_element(area.begin(), area.end()) - area.begin();
    if (!R.empty()) std::rotate(R.begin(), R.begin() + outer, R.begin() + outer + 1);
  }
  return make_footprints(canonical_regions(std::move(loops)), tris, component, in, tol);
}

}  // namespace symhex::detail
