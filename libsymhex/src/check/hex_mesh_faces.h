#pragma once
// Face topology of a hex mesh, shared by check_hex_mesh and check_hex_mesh_against.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "symhex/core/hex_mesh.h"

namespace symhex::detail {

/// A face of a hex: hex index and local face (kHexFaces index).
struct HexFaceRef {
  std::uint32_t hex;
  std::uint32_t face;
};

struct HexMeshFaces {
  std::vector<HexFaceRef> boundary;  ///< faces used by exactly one hex, ascending (hex, face)
  std::size_t interior = 0;          ///< faces used by exactly two hexes
  std::size_t overused = 0;          ///< distinct faces used by more than two
  std::size_t misoriented = 0;       ///< two-hex faces with the same orientation in both
  std::vector<std::uint32_t> overused_examples;  ///< one hex per overused face
  std::vector<std::uint32_t> piece_of_hex;       ///< 0-based piece label (smallest hex first)
  std::size_t pieces = 0;
};

/// Groups the 6·H faces by their sorted node ids (counting sort on the smallest id, then a small
/// sort per bucket), labels pieces by union-find through shared faces.
HexMeshFaces collect_hex_mesh_faces(const HexMesh& mesh, std::size_t max_examples);

/// InternalError unless every node index is in range and every id vector is empty or one per hex.
void validate_hex_mesh_for_check(const HexMesh& mesh);

}  // namespace symhex::detail
