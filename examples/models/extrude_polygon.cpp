#include <algorithm>
#include <cmath>
#include <map>

#include "models/detail.h"
#include "models/models.h"
#include "symhex/core/error.h"

namespace symhex::models {

double detail::twice_signed_area(const std::vector<Vec2>& loop) {
  double a = 0;
  for (std::size_t i = 0, n = loop.size(); i < n; ++i) a += cross(loop[i], loop[(i + 1) % n]);
  return a;
}

double polygon_area(const Polygon2& region) {
  double a = std::abs(detail::twice_signed_area(region.outer));
  for (const auto& h : region.holes) a -= std::abs(detail::twice_signed_area(h));
  return 0.5 * a;
}

TriangleMesh extrude_polygon(const Polygon2& region, double z0, double z1,
                             const std::vector<std::vector<Vec2>>& bottom_imprints,
                             const std::vector<std::vector<Vec2>>& top_imprints) {
  if (!(z0 < z1)) throw GeometryError("extrude_polygon: need z0 < z1");
  // Region loops oriented with the material on their left: outer counter-clockwise, holes clockwise.
  std::vector<std::vector<Vec2>> loops;
  loops.push_back(region.outer);
  if (detail::twice_signed_area(loops.back()) < 0) std::reverse(loops.back().begin(), loops.back().end());
  for (const auto& h : region.holes) {
    loops.push_back(h);
    if (detail::twice_signed_area(loops.back()) > 0) std::reverse(loops.back().begin(), loops.back().end());
  }
  std::size_t region_points = 0;
  for (const auto& l : loops) region_points += l.size();

  TriangleMesh m;
  // Vertex ids: region points get a bottom and a top vertex; imprint points only where used.
  std::vector<std::uint32_t> bottom(region_points), top(region_points);
  std::vector<Vec2> flat;
  for (const auto& l : loops) flat.insert(flat.end(), l.begin(), l.end());
  for (std::size_t i = 0; i < region_points; ++i) {
    bottom[i] = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({flat[i].x, flat[i].y, z0});
  }
  for (std::size_t i = 0; i < region_points; ++i) {
    top[i] = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({flat[i].x, flat[i].y, z1});
  }
  auto cap = [&](const std::vector<std::vector<Vec2>>& imprints, double z, const std::vector<std::uint32_t>& ids,
                 bool up) {
    std::vector<Vec2> extra;
    for (const auto& l : imprints) extra.insert(extra.end(), l.begin(), l.end());
    std::vector<std::uint32_t> extra_ids(extra.size(), UINT32_MAX);
    auto id = [&](std::uint32_t i) {
      if (i < region_points) return ids[i];
      std::uint32_t& e = extra_ids[i - region_points];
      if (e == UINT32_MAX) {
        e = static_cast<std::uint32_t>(m.vertices.size());
        m.vertices.push_back({extra[i - region_points].x, extra[i - region_points].y, z});
      }
      return e;
    };
    for (const auto& t : detail::triangulate_region(loops, imprints)) {
      if (up) m.triangles.push_back({id(t[0]), id(t[1]), id(t[2])});
      else m.triangles.push_back({id(t[0]), id(t[2]), id(t[1])});
    }
  };
  cap(bottom_imprints, z0, bottom, false);
  cap(top_imprints, z1, top, true);
  std::size_t base = 0;
  for (const auto& l : loops) {
    const std::size_t n = l.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t a0 = bottom[base + i], b0 = bottom[base + (i + 1) % n];
      const std::uint32_t a1 = top[base + i], b1 = top[base + (i + 1) % n];
      m.triangles.push_back({a0, b0, b1});
      m.triangles.push_back({a0, b1, a1});
    }
    base += n;
  }
  return m;
}

}  // namespace symhex::models

namespace symhex::models {

namespace {
// Even-odd point in region (outer + holes).
bool inside_region(const Polygon2& r, Vec2 p) {
  bool in = false;
  auto scan = [&](const std::vector<Vec2>& l) {
    for (std::size_t i = 0, n = l.size(); i < n; ++i) {
      const Vec2 a = l[i], b = l[(i + 1) % n];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
  };
  scan(r.outer);
  for (const auto& h : r.holes) scan(h);
  return in;
}
}  // namespace

TriangleMesh extrude_layers(const std::vector<ExtrusionLayer>& layers) {
  if (layers.empty()) throw GeometryError("extrude_layers: no layer");
  for (std::size_t k = 0; k < layers.size(); ++k) {
    if (!(layers[k].z0 < layers[k].z1)) throw GeometryError("extrude_layers: layer " + std::to_string(k) + " has z0 >= z1");
    if (k > 0 && layers[k].z0 != layers[k - 1].z1)
      throw GeometryError("extrude_layers: layer " + std::to_string(k) + " does not start where layer " +
                          std::to_string(k - 1) + " ends");
  }
  // Oriented loops per layer: material on the left.
  std::vector<std::vector<std::vector<Vec2>>> loops(layers.size());
  for (std::size_t k = 0; k < layers.size(); ++k) {
    loops[k].push_back(layers[k].region.outer);
    if (detail::twice_signed_area(loops[k].back()) < 0) std::reverse(loops[k].back().begin(), loops[k].back().end());
    for (const auto& h : layers[k].region.holes) {
      loops[k].push_back(h);
      if (detail::twice_signed_area(loops[k].back()) > 0) std::reverse(loops[k].back().begin(), loops[k].back().end());
    }
  }
  TriangleMesh m;
  std::map<std::array<double, 3>, std::uint32_t> ids;
  auto id = [&](Vec2 p, double z) {
    auto [it, inserted] = ids.try_emplace({p.x, p.y, z}, static_cast<std::uint32_t>(m.vertices.size()));
    if (inserted) m.vertices.push_back({p.x, p.y, z});
    return it->second;
  };
  for (std::size_t plane = 0; plane <= layers.size(); ++plane) {
    const ExtrusionLayer* below = plane > 0 ? &layers[plane - 1] : nullptr;
    const ExtrusionLayer* above = plane < layers.size() ? &layers[plane] : nullptr;
    const double z = above ? above->z0 : below->z1;
    std::vector<std::vector<Vec2>> plane_loops;
    for (const ExtrusionLayer* l : {below, above}) {
      if (!l) continue;
      for (const auto& loop : loops[l - layers.data()]) {
        bool repeated = false;
        for (const auto& q : plane_loops) repeated = repeated || q == loop;
        if (!repeated) plane_loops.push_back(loop);
      }
    }
    std::vector<Vec2> flat;
    for (const auto& l : plane_loops) flat.insert(flat.end(), l.begin(), l.end());
    for (const auto& t : detail::triangulate_loops(plane_loops)) {
      const Vec2 c = (flat[t[0]] + flat[t[1]] + flat[t[2]]) * (1.0 / 3);
      const bool in_below = below && inside_region(below->region, c);
      const bool in_above = above && inside_region(above->region, c);
      if (in_below == in_above) continue;
      const std::uint32_t a = id(flat[t[0]], z), b = id(flat[t[1]], z), d = id(flat[t[2]], z);
      if (in_below) m.triangles.push_back({a, b, d});  // top of the material below
      else m.triangles.push_back({a, d, b});           // bottom of the material above
    }
  }
  for (std::size_t k = 0; k < layers.size(); ++k)
    for (const auto& l : loops[k])
      for (std::size_t i = 0, n = l.size(); i < n; ++i) {
        const std::uint32_t a0 = id(l[i], layers[k].z0), b0 = id(l[(i + 1) % n], layers[k].z0);
        const std::uint32_t a1 = id(l[i], layers[k].z1), b1 = id(l[(i + 1) % n], layers[k].z1);
        m.triangles.push_back({a0, b0, b1});
        m.triangles.push_back({a0, b1, a1});
      }
  return m;
}

}  // namespace symhex::models
