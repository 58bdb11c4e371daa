// Envelope chains: the (r, z) images of cyclic and non-axisymmetric faces that lie on a surface
// of revolution (a gear's flat web and rim faces, whose outline runs round the teeth), where
// they are not already part of a footprint or of a chain of the same component.
#include <algorithm>
#include <cmath>
#include <limits>

#include "meridian/profile_chains.h"

namespace symhex::detail {

namespace {

/// Distance from p to the nearest segment of a closed loop.
double loop_distance(const Vec2& p, const std::vector<Vec2>& loop) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < loop.size(); ++i) d = std::min(d, point_segment_distance(p, loop[i], loop[(i + 1) % loop.size()]));
  return d;
}

/// Distance from p to an open polyline.
double polyline_distance(const Vec2& p, const std::vector<Vec2>& line) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) d = std::min(d, point_segment_distance(p, line[i], line[i + 1]));
  if (line.size() == 1) d = norm(p - line[0]);
  return d;
}

/// Inside a footprint: odd number of crossings over all its loops (outer and holes).
bool inside_footprint(const Vec2& p, const Footprint& f) {
  bool in = false;
  for (const auto& L : f.loops)
    for (std::size_t i = 0, j = L.size() - 1; i < L.size(); j = i++) {
      const Vec2 a = L[i], b = L[j];
      if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
  return in;
}

/// Parameter t in (0, 1) where segment ab properly crosses segment cd, or -1.
double crossing(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const Vec2 r = b - a, s = d - c;
  const double den = cross(r, s);
  if (den == 0) return -1;
  const double t = cross(c - a, s) / den, u = cross(c - a, r) / den;
  return t > 0 && t < 1 && u >= 0 && u <= 1 ? t : -1;
}

/// A footprint face's image is a curve when every triangle's vertex and edge-midpoint images
/// lie within `tol` of the line through its two farthest vertex images (a plane ⟂ axis, a
/// coaxial cylinder or cone; chord sagittas within tol).
std::vector<char> find_thin_faces(const TriangleMesh& mesh, const CylindricalFrame& frame,
                                  const MeridianComponentInput& input, double tol) {
  const std::size_t nf = input.face_role.size();
  std::vector<char> thin(nf, 0), seen(nf, 0);
  for (std::size_t f = 0; f < nf; ++f) thin[f] = input.face_role[f] == MeridianFaceRole::kFootprint ? 1 : 0;
  auto image = [&](const Vec3& p) {
    const Cylindrical c = frame.to_cylindrical(p);
    return Vec2{c.r, c.z};
  };
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::int32_t f = input.triangle_face[t];
    if (!thin[f]) continue;
    seen[f] = 1;
    const auto& tr = mesh.triangles[t];
    const Vec3 v[3] = {mesh.vertices[tr[0]], mesh.vertices[tr[1]], mesh.vertices[tr[2]]};
    const Vec2 q[3] = {image(v[0]), image(v[1]), image(v[2])};
    int a = 0, b = 1;
    double best = norm(q[1] - q[0]);
    if (norm(q[2] - q[0]) > best) { best = norm(q[2] - q[0]); a = 0; b = 2; }
    if (norm(q[2] - q[1]) > best) { best = norm(q[2] - q[1]); a = 1; b = 2; }
    if (!(best > 0)) continue;
    const Vec2 n = Vec2{-(q[b] - q[a]).y, (q[b] - q[a]).x} * (1.0 / best);
    const Vec2 samples[7] = {q[0], q[1], q[2], image((v[0] + v[1]) * 0.5), image((v[1] + v[2]) * 0.5),
                             image((v[2] + v[0]) * 0.5), image((v[0] + v[1] + v[2]) * (1.0 / 3))};
    for (const Vec2& s : samples)
      if (std::abs(dot(s - q[a], n)) > tol) { thin[f] = 0; break; }
  }
  for (std::size_t f = 0; f < nf; ++f) thin[f] = thin[f] && seen[f];
  return thin;
}

}  // namespace

std::vector<ProfileChain> extract_envelope_chains(const TriangleMesh& mesh, std::int32_t component,
                                                  const CylindricalFrame& frame, const MeridianComponentInput& input,
                                                  const std::vector<Footprint>& footprints,
                                                  const std::vector<ProfileChain>& chains, const Tolerance& tolerance,
                                                  double simplify_factor) {
  const double cover_tol = tolerance.contact_abs();
  const std::vector<char> thin = find_thin_faces(mesh, frame, input, 0.1 * tolerance.contact_abs());
  if (std::none_of(thin.begin(), thin.end(), [](char c) { return c != 0; })) return {};
  // The thin faces' chains, made as if they were faces of revolution.
  MeridianComponentInput as_revolution = input;
  for (std::size_t f = 0; f < thin.size(); ++f)
    as_revolution.face_role[f] = thin[f] ? MeridianFaceRole::kRevolution : MeridianFaceRole::kFootprint;
  const std::vector<ProfileChain> raw =
      extract_profile_chains(mesh, component, frame, as_revolution, tolerance, simplify_factor);

  std::vector<const Footprint*> own;
  for (const auto& f : footprints)
    if (f.component == component) own.push_back(&f);
  std::vector<std::vector<Vec2>> kept_lines;  // chains of the component and kept pieces
  for (const auto& c : chains)
    if (c.component == component && !c.points.empty()) kept_lines.push_back(c.points);
  auto covered = [&](const Vec2& p) {
    for (const Footprint* f : own) {
      if (inside_footprint(p, *f)) return true;
      for (const auto& L : f->loops)
        if (loop_distance(p, L) <= cover_tol) return true;
    }
    for (const auto& L : kept_lines)
      if (polyline_distance(p, L) <= cover_tol) return true;
    return false;
  };

  std::vector<ProfileChain> out;
  for (const ProfileChain& c : raw) {
    if (c.closed_meridian || c.points.size() < 2) continue;
    // Split each segment where coverage can change: at the projections of nearby footprint and
    // chain vertices (where a collinear overlap begins or ends) and at crossings with footprint
    // edges; keep the sub-intervals whose midpoint is uncovered, so that a kept piece ends on
    // the vertex where its neighbour begins.
    std::vector<std::vector<Vec2>> pieces;
    std::vector<Vec2> current;
    auto flush = [&]() {
      double len = 0;
      for (std::size_t i = 0; i + 1 < current.size(); ++i) len += norm(current[i + 1] - current[i]);
      if (current.size() >= 2 && len > cover_tol) pieces.push_back(current);
      current.clear();
    };
    for (std::size_t i = 0; i + 1 < c.points.size(); ++i) {
      const Vec2 a = c.points[i], b = c.points[i + 1];
      const double len = norm(b - a);
      if (!(len > 0)) continue;
      const Vec2 d = (b - a) * (1.0 / len);
      std::vector<double> ts{0.0, 1.0};
      auto add_near = [&](const Vec2& v) {
        if (point_segment_distance(v, a, b) > cover_tol) return;
        ts.push_back(std::clamp(dot(v - a, d) / len, 0.0, 1.0));
      };
      for (const Footprint* f : own)
        for (const auto& L : f->loops)
          for (std::size_t k = 0; k < L.size(); ++k) {
            add_near(L[k]);
            const double t = crossing(a, b, L[k], L[(k + 1) % L.size()]);
            if (t > 0) ts.push_back(t);
          }
      for (const auto& L : kept_lines)
        for (const Vec2& v : L) add_near(v);
      std::sort(ts.begin(), ts.end());
      ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
      for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
        const Vec2 p = a + (b - a) * ts[k], q = a + (b - a) * ts[k + 1];
        if (covered((p + q) * 0.5)) {
          flush();
          continue;
        }
        if (current.empty()) current.push_back(p);
        if (!(current.back() == q)) current.push_back(q);
      }
    }
    flush();
    for (auto& piece : pieces) {
      ProfileChain e = c;
      e.points = simplify_polyline(piece, simplify_factor * c.tolerance_abs);
      e.partial = true;
      e.envelope = true;
      double piece_len = 0, chain_len = 0;
      for (std::size_t i = 0; i + 1 < e.points.size(); ++i) piece_len += norm(e.points[i + 1] - e.points[i]);
      for (std::size_t i = 0; i + 1 < c.points.size(); ++i) chain_len += norm(c.points[i + 1] - c.points[i]);
      e.face_area = chain_len > 0 ? c.face_area * piece_len / chain_len : 0;
      kept_lines.push_back(e.points);
      out.push_back(std::move(e));
    }
  }
  return out;
}

}  // namespace symhex::detail
