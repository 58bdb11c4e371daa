#include "symhex/core/assembly.h"

namespace symhex {

BBox TriangleMesh::bbox() const {
  BBox b;
  for (const Vec3& v : vertices) b.extend(v);
  return b;
}

Vec3 TriangleMesh::triangle_normal(std::size_t t) const {
  const auto& tri = triangles[t];
  const Vec3& a = vertices[tri[0]];
  return cross(vertices[tri[1]] - a, vertices[tri[2]] - a);
}

double TriangleMesh::volume() const {
  // Divergence theorem about the bbox centre: smaller cancellation error far from the origin.
  const Vec3 c = bbox().center();
  double v = 0;
  for (const auto& tri : triangles) {
    const Vec3 a = vertices[tri[0]] - c, b = vertices[tri[1]] - c, d = vertices[tri[2]] - c;
    v += dot(a, cross(b, d));
  }
  return v / 6.0;
}

double TriangleMesh::area() const {
  double a = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) a += 0.5 * norm(triangle_normal(t));
  return a;
}

BBox Assembly::bbox() const {
  BBox b;
  for (const Component& c : components) b.merge(c.mesh.bbox());
  return b;
}

std::size_t Assembly::triangle_count() const {
  std::size_t n = 0;
  for (const Component& c : components) n += c.mesh.triangles.size();
  return n;
}

}  // namespace symhex
