#pragma once
// Internals of the classify stage, shared by its translation units.
#include <array>
#include <complex>
#include <cstdint>
#include <vector>

#include "classify/surface_distance.h"
#include "symhex/classify/classify_options.h"
#include "symhex/classify/classify_result.h"
#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"
#include "symhex/core/tolerance.h"

namespace symhex::detail {

/// One component seen from the axis: everything the classification needs per vertex,
/// triangle and edge, computed once.
struct ComponentGeometry {
  const TriangleMesh* mesh = nullptr;
  std::vector<Cylindrical> vertex_cyl;
  std::vector<Vec3> normal;          ///< unit (zero for a degenerate triangle)
  std::vector<Vec3> centroid;
  std::vector<double> area;
  std::vector<double> theta;         ///< centroid θ
  std::vector<double> r;             ///< centroid r
  std::vector<double> z;             ///< centroid z
  /// The normal in the cylindrical frame at the centroid: n·e_r, n·e_θ, n·e_z (computed once,
  /// without trigonometry, from the centroid's planar coordinates).
  std::vector<double> n_r, n_theta, n_z;
  std::vector<double> span_lo, span_hi;  ///< θ range of the triangle, relative to theta (span_hi - span_lo = Δθ_T; 2π around the axis)
  std::vector<double> local_tol;     ///< model units
  std::vector<double> verify_tol;    ///< local_tol widened to the largest sagitta at the triangle's vertices (rotation checks)
  std::vector<double> min_edge;      ///< shortest edge, model units
  /// Neighbour across edge k = (v_k, v_{k+1}); -1 on a boundary or non-manifold edge.
  std::vector<std::array<std::int32_t, 3>> neighbour;
  std::vector<std::array<float, 3>> dihedral;  ///< radians, orientation-agnostic (a flipped neighbour is unflipped)

  double span(std::size_t t) const { return span_hi[t] - span_lo[t]; }
  std::size_t size() const { return area.size(); }
};

ComponentGeometry make_component_geometry(const TriangleMesh& mesh, const CylindricalFrame& frame,
                                          const Tolerance& tol, const ClassifyOptions& options);

/// Per-triangle revolution flag (after the decisive test) and the faces.
struct FaceSplit {
  std::vector<std::uint8_t> revolution;   ///< 1 when the triangle lies on a surface of revolution
  std::vector<std::uint8_t> perpendicular;///< 1 when the triangle lies in a plane ⟂ axis
  std::vector<std::uint8_t> coarse;       ///< 1 when a facet wider than Δθ_max belongs to a coarsely tessellated (irregular) circle
  std::vector<std::uint8_t> smooth;       ///< per (triangle, edge) 3 flags: edge is not sharp
  std::vector<std::uint8_t> negligible;   ///< 1 for a needle (width ≤ 1e-9·L, a boolean's sliver): joins a neighbouring face
  std::vector<int> face;                  ///< face id per triangle
  int face_count = 0;
};

FaceSplit split_faces(const ComponentGeometry& g, const SurfaceDistance& surface, const CylindricalFrame& frame,
                      const Tolerance& tol, const ClassifyOptions& options);

/// Recomputes sharp edges and faces after `revolution` changed.
void regrow_faces(const ComponentGeometry& g, const CylindricalFrame& frame, const ClassifyOptions& options,
                  FaceSplit& split);

/// Faces with class axisymmetric / pseudo-axisymmetric / non-axisymmetric, extents and loops.
std::vector<ClassifiedFace> describe_faces(const ComponentGeometry& g, const FaceSplit& split,
                                           const Tolerance& tol, const ClassifyOptions& options);

/// Features, bands, orders, verification, cyclic groups and the global order; updates the
/// faces' classes, groups and instances. Triangles of bands that survive an arbitrary
/// rotation (on a surface of revolution after all) are appended to `promote`, and nothing
/// else is done when there are any: the caller marks them, regrows the faces and calls again.
void detect_cyclic_groups(const ComponentGeometry& g, const FaceSplit& split, std::vector<std::uint32_t>& promote, const SurfaceDistance& surface,
                          const CylindricalFrame& frame, const ClassifyOptions& options, ComponentSymmetry& out);

/// Two-sided rotation check of sample triangles of `a` against `b`: every sample centroid
/// rotated by `angle` must lie on `b` within tol_a + tol_b.
struct RotationCheck {
  double worst_abs = 0;        ///< worst distance
  double worst_threshold = 0;  ///< the tolerance there
  double worst_ratio = 0;      ///< worst distance / tolerance
  std::size_t samples = 0;
  std::size_t above = 0;       ///< samples above their tolerance
  bool passed(const ClassifyOptions& o) const {
    return samples > 0 && worst_ratio <= o.outlier_factor &&
           static_cast<double>(above) <= o.outlier_fraction * static_cast<double>(samples);
  }
  void merge(const RotationCheck& c);
};
RotationCheck check_rotation(const ComponentGeometry& a, const std::vector<std::uint32_t>& samples, double angle,
                             const CylindricalFrame& frame, const ComponentGeometry& b, const SurfaceDistance& surface_b,
                             double stop_ratio = -1, double min_threshold_abs = 0);

/// Up to `count` elements of `items`, evenly spread (deterministic).
std::vector<std::uint32_t> pick_evenly(const std::vector<std::uint32_t>& items, std::size_t count);

/// In-place radix-2 FFT (size a power of two).
void fft(std::vector<std::complex<double>>& a);

/// Congruent components (rotations of one another about the axis). Separate solids are
/// placed only to within the contact tolerance (a gap or overlap below it is a contact), so
/// the two-sided check of a whole component accepts max(local, tol.contact_abs()).
std::vector<CongruentSet> find_congruent_components(const Assembly& assembly,
                                                    const std::vector<ComponentGeometry>& geometry,
                                                    const std::vector<const SurfaceDistance*>& surfaces,
                                                    const CylindricalFrame& frame, const Tolerance& tol,
                                                    const ClassifyOptions& options);

double wrap_angle(double a);  ///< into (-π, π]

/// Least-squares axis (pitch-0 linear complex) of the given triangles of each component,
/// known to lie on surfaces of revolution; `axis` when they do not determine one.
Axis refine_axis(const Assembly& assembly, const std::vector<std::vector<std::uint32_t>>& inliers, const Axis& axis,
                 const ClassifyOptions& options);

}  // namespace symhex::detail
