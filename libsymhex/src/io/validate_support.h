#pragma once
// Internals shared by validate_assembly and its repair.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/tolerance.h"

namespace symhex::detail {

/// One undirected edge and the triangles using it, with the direction each uses it in.
struct EdgeUse {
  std::uint32_t a, b;         ///< a < b
  std::uint32_t tri;          ///< triangle index
  bool forward;               ///< the triangle runs a -> b
};

/// Edge incidence of a mesh, sorted by (a, b, tri): equal edges are adjacent.
std::vector<EdgeUse> collect_edge_uses(const TriangleMesh& mesh);

/// Summary of the edge topology: counts and the first offender of each kind (the one with
/// the lowest triangle index).
struct EdgeReport {
  std::size_t boundary = 0, non_manifold = 0, misoriented = 0;
  EdgeUse first_boundary{}, first_non_manifold{}, first_misoriented{};
  std::uint32_t non_manifold_count = 0;          ///< triangles on first_non_manifold
  std::uint32_t misoriented_other = 0;           ///< the second triangle on first_misoriented
};
EdgeReport analyze_edges(const TriangleMesh& mesh);

/// Exact (CGAL Epick) collinearity: a zero-area triangle.
bool is_collinear(const Vec3& a, const Vec3& b, const Vec3& c);

/// A pair of intersecting triangles (not sharing an edge or vertex legitimately), or nullopt.
/// The mesh must be edge-manifold and non-degenerate.
std::optional<std::array<std::size_t, 2>> find_self_intersection(const TriangleMesh& mesh);

/// The --repair steps on one component; returns one line per change (without the
/// component prefix). Keeps Component::triangle_lines in step with the triangles.
std::vector<std::string> repair_component(Component& component, const Tolerance& tolerance);

}  // namespace symhex::detail
