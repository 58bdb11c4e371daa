// The CGAL-backed checks of validation: exact collinearity and self-intersection.
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <iterator>
#include <utility>

#include "detail/to_surface_mesh.h"
#include "io/validate_support.h"

namespace symhex::detail {

bool is_collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return CGAL::collinear(Epick::Point_3(a.x, a.y, a.z), Epick::Point_3(b.x, b.y, b.z), Epick::Point_3(c.x, c.y, c.z));
}

std::optional<std::array<std::size_t, 2>> find_self_intersection(const TriangleMesh& mesh) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  SurfaceMesh sm;
  if (!to_surface_mesh(mesh, sm)) return std::nullopt;  // topology is checked (and reported) before
  if (!PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(sm)) return std::nullopt;
  // The witness, sequentially so that the reported pair is deterministic.
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections<CGAL::Sequential_tag>(sm, std::back_inserter(pairs), CGAL::parameters::maximum_number(1));
  if (pairs.empty()) return std::array<std::size_t, 2>{0, 0};
  std::size_t f = pairs.front().first.idx(), g = pairs.front().second.idx();
  if (f > g) std::swap(f, g);
  return std::array<std::size_t, 2>{f, g};
}

}  // namespace symhex::detail
