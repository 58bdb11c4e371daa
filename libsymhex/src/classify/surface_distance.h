#pragma once
// Point-to-surface distances against one component (CGAL AABB tree behind a pimpl, so the
// heavy headers stay in surface_distance.cpp).
#include <cstdint>
#include <memory>

#include "symhex/core/assembly.h"

namespace symhex::detail {

class SurfaceDistance {
 public:
  /// Builds the tree over the mesh, in coordinates relative to the mesh's bbox centre
  /// (keeps float32-scale offsets far from the origin from eating the precision).
  explicit SurfaceDistance(const TriangleMesh& mesh);
  ~SurfaceDistance();
  SurfaceDistance(const SurfaceDistance&) = delete;
  SurfaceDistance& operator=(const SurfaceDistance&) = delete;

  struct Hit {
    double distance = 0;
    std::int64_t triangle = -1;
  };
  /// Closest point of the surface to p: its distance and triangle.
  Hit closest(const Vec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace symhex::detail
