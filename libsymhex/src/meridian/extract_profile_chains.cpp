#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>

#include "meridian/mesh_adjacency.h"
#include "meridian/profile_chains.h"
#include "symhex/core/angles.h"

namespace symhex::detail {

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a, ap = p - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? std::clamp(dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& pts, double tol) {
  if (pts.size() <= 2) return pts;
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, pts.size() - 1}};
  while (!stack.empty()) {
    auto [i, j] = stack.back();
    stack.pop_back();
    double worst = -1;
    std::size_t at = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      double d = point_segment_distance(pts[k], pts[i], pts[j]);
      if (d > worst) { worst = d; at = k; }
    }
    if (worst > tol) {
      keep[at] = 1;
      stack.push_back({i, at});
      stack.push_back({at, j});
    }
  }
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (keep[k] && (out.empty() || !(out.back() == pts[k]))) out.push_back(pts[k]);
  return out;
}

namespace {

/// Turns sharper than 150° between consecutive segments (a chain that doubles back).
std::size_t count_chain_reversals(const std::vector<Vec2>& p) {
  std::size_t n = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    const double la = norm(a), lb = norm(b);
    if (la > 0 && lb > 0 && dot(a, b) < -0.8660254037844386 * la * lb) ++n;
  }
  return n;
}

/// The chain through `pts` (ordered by their distance `dist` along the meridian) without
/// reversals. Vertices of an unstructured tessellation of a surface of revolution (gmsh's
/// spheres, shrouds) sit at every meridian position, so ordering them by their image distance
/// from the start interleaves neighbours whose order along the meridian differs by less than
/// the distance's error: the chain zigzags (Ball_02's sphere: 11,857 points, 8,946 reversals)
/// with steps above the local tolerance, which the simplification keeps. Kept instead: the
/// points whose distance exceeds the last kept one's by at least `step`, doubled from the
/// local tolerance until the simplified chain has no reversal (ends always kept). A step below
/// the tessellation's meridional spacing drops no shape; faces whose chain does not reverse
/// (structured revolutions) never come here.
std::vector<Vec2> make_monotone_chain(const std::vector<Vec2>& pts, const std::vector<double>& dist, double tol,
                                      double simplify_tol) {
  const double range = dist.back() - dist.front();
  // The images' scatter across the meridian (an axis found within its tolerance tilts a flat
  // face's image into a band: laufrad's bottom disc z = -25 spans ±0.03 at r 655): the median
  // over runs of 9 consecutive points of their largest distance from their principal line.
  std::vector<double> spread;
  for (std::size_t i = 0; i + 9 <= pts.size(); i += 9) {
    Vec2 m{0, 0};
    for (std::size_t k = i; k < i + 9; ++k) m = m + pts[k] * (1.0 / 9);
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t k = i; k < i + 9; ++k) {
      const Vec2 d = pts[k] - m;
      sxx += d.x * d.x;
      sxy += d.x * d.y;
      syy += d.y * d.y;
    }
    const double phi = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const Vec2 n{-std::sin(phi), std::cos(phi)};
    double worst = 0;
    for (std::size_t k = i; k < i + 9; ++k) worst = std::max(worst, std::abs(dot(pts[k] - m, n)));
    spread.push_back(worst);
  }
  if (!spread.empty()) {
    std::nth_element(spread.begin(), spread.begin() + spread.size() / 2, spread.end());
    const double scatter = spread[spread.size() / 2];
    tol = std::max(tol, scatter);
    simplify_tol = std::max(simplify_tol, 2 * scatter);
  }
  std::vector<Vec2> best;
  for (double step = std::max(tol, 1e-12 * range); ; step *= 2) {
    std::vector<Vec2> kept{pts.front()};
    double last = dist.front();
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
      if (dist[i] - last >= step && dist.back() - dist[i] >= step) {
        kept.push_back(pts[i]);
        last = dist[i];
      }
    kept.push_back(pts.back());
    best = simplify_polyline(kept, simplify_tol);
    if (count_chain_reversals(best) == 0 || step > 0.05 * range) break;
  }
  return best;
}

struct Loop {
  std::vector<std::uint32_t> vertices;
  double winding = 0;
  double spread = 0;
  Vec2 mean;
};

}  // namespace

std::vector<ProfileChain> extract_profile_chains(const TriangleMesh& mesh, std::int32_t component,
                                                 const CylindricalFrame& frame,
                                                 const MeridianComponentInput& input,
                                                 const Tolerance& tolerance, double simplify_factor) {
  const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  std::vector<Vec2> img(nv);
  std::vector<double> theta(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    Cylindrical c = frame.to_cylindrical(mesh.vertices[v]);
    img[v] = {c.r, c.z};
    theta[v] = c.theta;
  }
  const auto nb = build_triangle_neighbours(mesh);
  // Turning angle of the surface across edge ab in the meridian plane: the facet normals
  // without their circumferential parts (the circumferential facet angle says nothing about
  // how well the vertices' images follow the profile).
  auto meridional_turn = [&](std::int32_t t, std::int32_t o, std::uint32_t a, std::uint32_t b) {
    const Vec3 et = frame.e_theta((mesh.vertices[a] + mesh.vertices[b]) * 0.5);
    Vec3 n1 = mesh.triangle_normal(t), n2 = mesh.triangle_normal(o);
    n1 -= et * dot(n1, et);
    n2 -= et * dot(n2, et);
    const double l1 = norm(n1), l2 = norm(n2);
    if (!(l1 > 0) || !(l2 > 0)) return 0.0;
    return std::acos(std::clamp(dot(n1, n2) / (l1 * l2), -1.0, 1.0));
  };
  auto image_extent = [&](std::int32_t t) {
    const auto& tr = mesh.triangles[t];
    return std::max({norm(img[tr[0]] - img[tr[1]]), norm(img[tr[1]] - img[tr[2]]), norm(img[tr[2]] - img[tr[0]])});
  };
  std::vector<char> seen(nt, 0);
  std::vector<ProfileChain> chains;

  // Vertex adjacency restricted to a patch, built per patch.
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (seen[seed]) continue;
    const std::int32_t face = input.triangle_face[seed];
    if (input.face_role[face] != MeridianFaceRole::kRevolution) continue;
    // Grow the connected patch of this face.
    std::vector<std::int32_t> patch{static_cast<std::int32_t>(seed)};
    seen[seed] = 1;
    for (std::size_t i = 0; i < patch.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        std::int32_t o = nb[patch[i]][k];
        if (o >= 0 && !seen[o] && input.triangle_face[o] == face) { seen[o] = 1; patch.push_back(o); }
      }

    // Local tolerance from the meridional chord sagitta of the patch's interior edges.
    double sagitta = 0, area = 0;
    std::map<std::uint32_t, std::uint32_t> local;  // vertex -> local index
    std::vector<std::uint32_t> verts;
    std::multimap<std::uint32_t, std::uint32_t> boundary;  // start -> end vertex
    for (std::int32_t t : patch) {
      area += 0.5 * norm(mesh.triangle_normal(t));
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
        if (local.emplace(a, static_cast<std::uint32_t>(verts.size())).second) verts.push_back(a);
        const std::int32_t o = nb[t][k];
        if (o < 0 || input.triangle_face[o] != face) boundary.emplace(a, b);
        else if (o > t) sagitta = std::max(sagitta, chord_sagitta(std::min(image_extent(t), image_extent(o)), meridional_turn(t, o, a, b)));
      }
    }
    const double tol = tolerance.local(sagitta);
    const double circle_tol = std::max(tol, 10 * tolerance.floor_abs());

    // Boundary loops.
    std::vector<Loop> loops;
    while (!boundary.empty()) {
      Loop loop;
      auto it = boundary.begin();
      const std::uint32_t start = it->first;
      std::uint32_t cur = start;
      while (it != boundary.end()) {
        const std::uint32_t next = it->second;
        loop.vertices.push_back(cur);
        loop.winding += wrap_angle_pi(theta[next] - theta[cur]);
        boundary.erase(it);
        cur = next;
        if (cur == start) break;
        it = boundary.find(cur);
      }
      Vec2 sum{0, 0};
      for (auto v : loop.vertices) sum = sum + img[v];
      loop.mean = sum * (1.0 / loop.vertices.size());
      for (auto v : loop.vertices) loop.spread = std::max(loop.spread, norm(img[v] - loop.mean));
      loops.push_back(std::move(loop));
    }
    double total_winding = 0;
    std::vector<int> circles;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      total_winding += loops[i].winding;
      if (std::abs(loops[i].winding) > M_PI && loops[i].spread <= circle_tol) circles.push_back(static_cast<int>(i));
    }
    double r_min = std::numeric_limits<double>::infinity();
    for (auto v : verts) r_min = std::min(r_min, img[v].x);
    const double axis_tol = std::max(tol, 10 * tolerance.floor_abs());
    // A closed face covers the axis only if it reaches it (a sphere); a torus-like closed
    // face has a closed meridian, which a chain between two ends cannot represent.
    if (loops.empty() && r_min > axis_tol) {
      ProfileChain closed;
      closed.component = component;
      closed.face = face;
      closed.closed_meridian = true;
      chains.push_back(std::move(closed));
      continue;
    }
    const bool covers_axis = std::abs(total_winding) > M_PI || loops.empty();

    // Geodesic distance in the (r, z) image from the start circle (or an extreme vertex).
    const std::size_t n = verts.size();
    std::vector<std::vector<std::pair<std::uint32_t, double>>> adj(n);
    for (std::int32_t t : patch)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
        const double w = norm(img[a] - img[b]);
        adj[local[a]].push_back({local[b], w});
        adj[local[b]].push_back({local[a], w});
      }
    auto dijkstra = [&](const std::vector<std::uint32_t>& sources) {
      std::vector<double> d(n, std::numeric_limits<double>::infinity());
      using Item = std::pair<double, std::uint32_t>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
      for (auto s : sources) { d[s] = 0; q.push({0, s}); }
      while (!q.empty()) {
        auto [dist, u] = q.top();
        q.pop();
        if (dist > d[u]) continue;
        for (auto [v, w] : adj[u])
          if (dist + w < d[v]) { d[v] = dist + w; q.push({d[v], v}); }
      }
      return d;
    };
    std::vector<std::uint32_t> sources;
    int start_circle = -1, end_circle = -1;
    if (!circles.empty()) {
      start_circle = circles[0];
      for (auto v : loops[start_circle].vertices) sources.push_back(local[v]);
    } else {
      // Double sweep: the vertex farthest (in the image) from an arbitrary one is an end.
      std::vector<double> d0 = dijkstra({0});
      sources.push_back(static_cast<std::uint32_t>(std::max_element(d0.begin(), d0.end()) - d0.begin()));
    }
    std::vector<double> dist = dijkstra(sources);
    if (circles.size() >= 2) {
      // The end circle is the one farthest from the start.
      double best = -1;
      for (std::size_t i = 1; i < circles.size(); ++i) {
        double d = 0;
        for (auto v : loops[circles[i]].vertices) d = std::max(d, dist[local[v]]);
        if (d > best) { best = d; end_circle = circles[i]; }
      }
    }
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return dist[a] < dist[b]; });

    std::vector<Vec2> pts;
    std::vector<double> pdist;  // each point's distance from the start (for make_monotone_chain)
    if (start_circle >= 0) { pts.push_back(loops[start_circle].mean); pdist.push_back(0); }
    std::vector<char> on_end(n, 0), on_start(n, 0);
    if (start_circle >= 0) for (auto v : loops[start_circle].vertices) on_start[local[v]] = 1;
    if (end_circle >= 0) for (auto v : loops[end_circle].vertices) on_end[local[v]] = 1;
    for (std::uint32_t li : order)
      if (!on_start[li] && !on_end[li]) { pts.push_back(img[verts[li]]); pdist.push_back(dist[li]); }
    if (end_circle >= 0) {
      pts.push_back(loops[end_circle].mean);
      pdist.push_back(pdist.empty() ? 0 : pdist.back());
    }
    // A face covering the axis reaches it at its ends without a circle: the extreme vertex
    // (a pole) goes onto the axis when it is within the tolerance of it, else a point on the
    // axis closes the chain.
    if (covers_axis && start_circle < 0) {
      if (pts.front().x <= axis_tol) pts.front().x = 0;
      else { pts.insert(pts.begin(), Vec2{0.0, pts.front().y}); pdist.insert(pdist.begin(), pdist.front()); }
    }
    if (covers_axis && end_circle < 0) {
      if (pts.back().x <= axis_tol) pts.back().x = 0;
      else { pts.push_back({0.0, pts.back().y}); pdist.push_back(pdist.back()); }
    }

    // Orient the chain with the material on its left: the face's outward normals, taken in
    // the meridian plane, point to the right of the chain.
    Vec2 outward{0, 0};
    for (std::int32_t t : patch) {
      const auto& tr = mesh.triangles[t];
      const Vec3 c = (mesh.vertices[tr[0]] + mesh.vertices[tr[1]] + mesh.vertices[tr[2]]) * (1.0 / 3);
      const Vec3 n = mesh.triangle_normal(t);
      outward = outward + Vec2{dot(n, frame.e_r(c)), dot(n, frame.e_z())};
    }
    double side = 0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 d = pts[i + 1] - pts[i];
      side += dot(Vec2{d.y, -d.x}, outward);
    }
    if (side < 0) {
      std::reverse(pts.begin(), pts.end());
      std::reverse(pdist.begin(), pdist.end());
      for (double& d : pdist) d = -d;
    }
    // The chain as ordered, unless it doubles back (then the monotone chain through it).
    std::vector<Vec2> simplified = simplify_polyline(pts, simplify_factor * tol);
    if (pts.size() >= 3 && count_chain_reversals(simplified) > 0)
      simplified = make_monotone_chain(pts, pdist, tol, simplify_factor * tol);

    ProfileChain chain;
    chain.component = component;
    chain.face = face;
    chain.points = std::move(simplified);
    chain.tolerance_abs = tol;
    chain.face_area = area;
    double revolved = 0;
    for (std::size_t i = 0; i + 1 < chain.points.size(); ++i) {
      const Vec2 a = chain.points[i], b = chain.points[i + 1];
      revolved += 2 * M_PI * 0.5 * (a.x + b.x) * norm(b - a);
    }
    chain.coverage_rad = revolved > 0 ? std::min(2 * M_PI, 2 * M_PI * area / revolved) : 2 * M_PI;
    chain.partial = static_cast<std::size_t>(face) < input.face_partial.size() ? input.face_partial[face] != 0
                                                                              : chain.coverage_rad < 0.9 * 2 * M_PI;
    if (chain.points.size() >= 2) chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace symhex::detail
