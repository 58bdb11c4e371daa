#include "classify/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <vector>

namespace symhex::detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Traits = CGAL::AABB_traits<K, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;
}  // namespace

struct SurfaceDistance::Impl {
  Vec3 origin;
  std::vector<Triangle> triangles;
  Tree tree;
};

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->origin = mesh.bbox().center();
  const Vec3 o = impl_->origin;
  impl_->triangles.reserve(mesh.triangles.size());
  auto pt = [&](std::uint32_t i) {
    const Vec3 v = mesh.vertices[i] - o;
    return K::Point_3(v.x, v.y, v.z);
  };
  for (const auto& t : mesh.triangles) impl_->triangles.emplace_back(pt(t[0]), pt(t[1]), pt(t[2]));
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  // Hints for the distance queries: a kd-tree over a spread subset of the triangles (every
  // triangle's would cost as much as the tree itself on large meshes; any surface point is
  // a valid hint, a nearby one only makes the query prune sooner).
  constexpr std::size_t kMaxHints = 16384;
  const std::size_t n = impl_->triangles.size(), stride = std::max<std::size_t>(1, n / kMaxHints);
  std::vector<Tree::Point_and_primitive_id> hints;
  hints.reserve(n / stride + 1);
  for (std::size_t i = 0; i < n; i += stride) {
    const Iterator it = impl_->triangles.cbegin() + static_cast<std::ptrdiff_t>(i);
    hints.emplace_back(CGAL::centroid(*it), it);
  }
  impl_->tree.accelerate_distance_queries(hints.cbegin(), hints.cend());
}

SurfaceDistance::~SurfaceDistance() = default;

SurfaceDistance::Hit SurfaceDistance::closest(const Vec3& p) const {
  Hit h;
  if (impl_->triangles.empty()) return h;
  const Vec3 q = p - impl_->origin;
  const K::Point_3 qp(q.x, q.y, q.z);
  const auto pp = impl_->tree.closest_point_and_primitive(qp);
  h.distance = std::sqrt(CGAL::squared_distance(qp, pp.first));
  h.triangle = static_cast<std::int64_t>(pp.second - impl_->triangles.cbegin());
  return h;
}

}  // namespace symhex::detail
