#include "classify/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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
  impl_->tree.accelerate_distance_queries();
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
