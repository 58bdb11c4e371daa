#include "sweep/trace_curve_faces.h"

#include <algorithm>
#include <cmath>

#include "symhex/core/error.h"

namespace symhex::detail {

namespace {

double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

}  // namespace

std::vector<std::vector<CurveRef>> trace_curve_faces(const std::vector<Vec2>& points, const std::vector<Curve>& curves,
                                                     const std::vector<int>& use, const std::string& name) {
  struct Dart { int curve; bool rev; int from, to; double angle; };
  std::vector<Dart> darts;
  auto polyline = [&](int c, bool rev) {
    std::vector<Vec2> p{points[curves[c].start]};
    if (curves[c].mode == CurveMode::kNodes) p.insert(p.end(), curves[c].nodes.begin(), curves[c].nodes.end());
    else p.insert(p.end(), curves[c].shape.begin(), curves[c].shape.end());
    p.push_back(points[curves[c].end]);
    if (rev) std::reverse(p.begin(), p.end());
    return p;
  };
  for (int c : use)
    for (bool rev : {false, true}) {
      const auto p = polyline(c, rev);
      const Vec2 d = p[1] - p[0];
      darts.push_back({c, rev, rev ? curves[c].end : curves[c].start, rev ? curves[c].start : curves[c].end, std::atan2(d.y, d.x)});
    }
  std::vector<std::vector<int>> out_at(points.size());
  for (std::size_t i = 0; i < darts.size(); ++i) out_at[darts[i].from].push_back(static_cast<int>(i));
  for (auto& v : out_at) std::sort(v.begin(), v.end(), [&](int a, int b) { return darts[a].angle < darts[b].angle; });
  std::vector<char> done(darts.size(), 0);
  std::vector<std::vector<CurveRef>> faces;
  for (std::size_t d0 = 0; d0 < darts.size(); ++d0) {
    if (done[d0]) continue;
    std::vector<CurveRef> loop;
    std::vector<Vec2> poly;
    int d = static_cast<int>(d0);
    for (std::size_t guard = 0; !done[d] && guard <= darts.size(); ++guard) {
      done[d] = 1;
      loop.push_back({darts[d].curve, darts[d].rev});
      const auto p = polyline(darts[d].curve, darts[d].rev);
      poly.insert(poly.end(), p.begin(), p.end() - 1);
      // Next: at the end point, the outgoing dart just clockwise of the twin.
      const int twin = d ^ 1;
      const auto& around = out_at[darts[d].to];
      const auto it = std::find(around.begin(), around.end(), twin);
      if (it == around.end()) throw InternalError(name + ": broken cross-section graph");
      const std::size_t k = static_cast<std::size_t>(it - around.begin());
      d = around[(k + around.size() - 1) % around.size()];
    }
    if (d != static_cast<int>(d0)) throw InternalError(name + ": a cross-section face does not close");
    if (signed_area(poly) > 0) faces.push_back(std::move(loop));
  }
  return faces;
}

std::vector<Vec2> face_polygon(const std::vector<Vec2>& points, const std::vector<Curve>& curves,
                               const std::vector<CurveRef>& face) {
  std::vector<Vec2> poly;
  for (const CurveRef& r : face) {
    const Curve& c = curves[r.curve];
    std::vector<Vec2> p{points[c.start]};
    if (c.mode == CurveMode::kNodes) p.insert(p.end(), c.nodes.begin(), c.nodes.end());
    else p.insert(p.end(), c.shape.begin(), c.shape.end());
    p.push_back(points[c.end]);
    if (r.reversed) std::reverse(p.begin(), p.end());
    poly.insert(poly.end(), p.begin(), p.end() - 1);
  }
  return poly;
}

}  // namespace symhex::detail
