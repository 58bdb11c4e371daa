#include "detail/to_surface_mesh.h"

namespace symhex::detail {

bool to_surface_mesh(const TriangleMesh& mesh, SurfaceMesh& out) {
  out.clear();
  out.reserve(static_cast<SurfaceMesh::size_type>(mesh.vertices.size()),
              static_cast<SurfaceMesh::size_type>(3 * mesh.triangles.size() / 2),
              static_cast<SurfaceMesh::size_type>(mesh.triangles.size()));
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) v.push_back(out.add_vertex(Epick::Point_3(p.x, p.y, p.z)));
  for (const auto& t : mesh.triangles)
    if (out.add_face(v[t[0]], v[t[1]], v[t[2]]) == SurfaceMesh::null_face()) return false;
  return true;
}

TriangleMesh from_surface_mesh(SurfaceMesh& mesh) {
  if (mesh.has_garbage()) mesh.collect_garbage();
  TriangleMesh out;
  out.vertices.reserve(mesh.number_of_vertices());
  for (auto vi : mesh.vertices()) {
    const auto& p = mesh.point(vi);
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  out.triangles.reserve(mesh.number_of_faces());
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (auto vi : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) tri[k] = static_cast<std::uint32_t>(vi.idx());
      ++k;
    }
    if (k == 3) out.triangles.push_back(tri);
  }
  return out;
}

}  // namespace symhex::detail
