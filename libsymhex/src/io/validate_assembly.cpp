#include "symhex/io/validate_assembly.h"

#include <cmath>
#include <cstdio>

#include "io/validate_support.h"
#include "symhex/core/error.h"

namespace symhex {

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string edge_str(std::uint32_t a, std::uint32_t b) {
  return "(" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

// `file[:line]: component 'name': what`, the line being that of triangle `tri` when known.
[[noreturn]] void fail(const Component& c, std::size_t tri, const std::string& what) {
  std::string where = c.source;
  if (tri != static_cast<std::size_t>(-1) && tri < c.triangle_lines.size() && c.triangle_lines[tri] > 0)
    where += ":" + std::to_string(c.triangle_lines[tri]);
  throw InputError(where + ": component '" + c.name + "': " + what);
}
constexpr std::size_t kNoTri = static_cast<std::size_t>(-1);

std::string such(std::size_t n, const char* what) {
  return n > 1 ? " (" + std::to_string(n) + " " + what + ")" : std::string();
}

void check_component(const Component& c, const ValidateOptions& options, const Tolerance& tol) {
  const TriangleMesh& m = c.mesh;
  if (m.triangles.empty()) fail(c, kNoTri, "no triangles");
  const std::size_t nv = m.vertices.size();
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    for (std::uint32_t v : tri)
      if (v >= nv)
        fail(c, t, "triangle " + std::to_string(t) + " references vertex " + std::to_string(v) + ", only " +
                       std::to_string(nv) + " defined");
    for (std::uint32_t v : tri)
      if (!is_finite(m.vertices[v]))
        fail(c, t, "triangle " + std::to_string(t) + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      const std::uint32_t v = tri[0] == tri[1] || tri[0] == tri[2] ? tri[0] : tri[1];
      fail(c, t, "triangle " + std::to_string(t) + " is degenerate: vertex " + std::to_string(v) + " repeated");
    }
  }
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    if (detail::is_collinear(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]])) {
      std::size_t n = 0;
      for (const auto& u : m.triangles)
        if (detail::is_collinear(m.vertices[u[0]], m.vertices[u[1]], m.vertices[u[2]])) ++n;
      fail(c, t, "triangle " + std::to_string(t) + " is degenerate: zero area, its vertices are collinear" +
                     such(n, "zero-area triangles"));
    }
  }
  const detail::EdgeReport e = detail::analyze_edges(m);
  if (e.non_manifold)
    fail(c, e.first_non_manifold.tri,
         "edge " + edge_str(e.first_non_manifold.a, e.first_non_manifold.b) + " is shared by " +
             std::to_string(e.non_manifold_count) + " triangles (non-manifold) at triangle " +
             std::to_string(e.first_non_manifold.tri) + such(e.non_manifold, "non-manifold edges"));
  if (e.boundary)
    fail(c, e.first_boundary.tri,
         "mesh is open: " + std::to_string(e.boundary) + " boundary edge" + (e.boundary > 1 ? "s" : "") + ", first " +
             edge_str(e.first_boundary.a, e.first_boundary.b) + " at triangle " + std::to_string(e.first_boundary.tri));
  if (e.misoriented)
    fail(c, e.first_misoriented.tri,
         "inconsistent orientation: triangles " + std::to_string(e.first_misoriented.tri) + " and " +
             std::to_string(e.misoriented_other) + " run edge " +
             edge_str(e.first_misoriented.a, e.first_misoriented.b) + " in the same direction" +
             such(e.misoriented, "such edges"));
  const double volume = m.volume();
  const double area = m.area();
  if (!(std::abs(volume) > tol.floor_abs() * area))
    fail(c, kNoTri, "encloses zero volume (volume " + fmt(volume) + ", area " + fmt(area) + ")");
  if (volume < 0)
    fail(c, kNoTri, "inside-out: enclosed volume is " + fmt(volume) + " (normals point inward; --repair reverses them)");
  if (options.check_self_intersection) {
    if (auto pair = detail::find_self_intersection(m))
      fail(c, (*pair)[0],
           "self-intersects: triangles " + std::to_string((*pair)[0]) + " and " + std::to_string((*pair)[1]) +
               " intersect");
  }
}

}  // namespace

std::vector<std::string> ValidateResult::repairs() const {
  std::vector<std::string> r;
  for (const ComponentValidation& c : components)
    for (const std::string& line : c.repairs) r.push_back("component '" + c.name + "': " + line);
  return r;
}

ValidateResult validate_assembly(Assembly& assembly, const ValidateOptions& options) {
  ValidateResult result;
  if (assembly.components.empty()) throw InputError("no components in the input");
  const Tolerance tol = make_tolerance(assembly.bbox(), options.tolerance);
  for (Component& c : assembly.components) {
    ComponentValidation v;
    v.name = c.name;
    if (options.repair && !c.mesh.triangles.empty()) v.repairs = detail::repair_component(c, tol);
    check_component(c, options, tol);
    result.components.push_back(std::move(v));
  }
  return result;
}

}  // namespace symhex
