#pragma once
// TriangleMesh <-> CGAL::Surface_mesh<Epick::Point_3>, THE surface data structure inside
// libsymhex (CGAL's PMP algorithms run on it directly). Face i of the Surface_mesh is
// triangle i of the TriangleMesh, vertex i is vertex i.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "symhex/core/assembly.h"

namespace symhex::detail {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Epick::Point_3>;

/// Builds `out` from `mesh`; returns false (and leaves `out` partial) when a triangle cannot
/// be added (a non-manifold edge or vertex, or inconsistent orientation).
bool to_surface_mesh(const TriangleMesh& mesh, SurfaceMesh& out);

/// The Surface_mesh's faces as triangles (garbage collected first if needed: indices then
/// follow the compacted order).
TriangleMesh from_surface_mesh(SurfaceMesh& mesh);

}  // namespace symhex::detail
