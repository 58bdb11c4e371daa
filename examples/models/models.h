#pragma once
// Procedural models for the bundled examples and the tests (fixture builders).
// Every builder is deterministic and returns a closed, outward, edge-manifold mesh.
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/vec3.h"

namespace symhex::models {

/// Revolves a closed (r, z) profile (counter-clockwise in the (r, z) plane, r ≥ 0) about the
/// z axis with `segments` facets around. Profile vertices with r == 0 become poles.
TriangleMesh revolve_profile(const std::vector<Vec2>& profile, int segments);

/// Writes components as one OBJ file with an `o` group per component.
void write_obj(const std::string& path, const std::vector<Component>& components);

}  // namespace symhex::models
