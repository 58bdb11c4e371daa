#pragma once
/// @file write_tet_mesh.h  Writes a tet mesh (the baseline's) as a VTK XML .vtu file.
#include <string>

#include "symhex/baseline/tet_mesh.h"

namespace symhex {

/// Writes `mesh` to `path` as a VTK XML UnstructuredGrid (version 1.0, little-endian,
/// inline base64 binary, UInt64 headers): Float64 points, VTK_TETRA (10) cells in the
/// node order of tet_mesh.h, and the Int32 cell array `component_id` when the mesh has
/// component ids. Readable by ParaView and meshio. The file name's extension is not
/// checked (callers may write to a temporary name). Throws InputError when the file
/// cannot be written, InternalError when a tet references a missing node.
void write_tet_mesh(const std::string& path, const TetMesh& mesh);

}  // namespace symhex
