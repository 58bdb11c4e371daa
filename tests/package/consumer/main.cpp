// A research mesher's view of symhex: only the installed headers and symhex::symhex.
#include <cmath>
#include <cstdio>
#include <symhex/core/axis.h>
#include <symhex/core/hex_mesh.h>

int main() {
  const symhex::Axis axis = symhex::parse_axis("1,2,3,0,0,2");
  const symhex::CylindricalFrame frame(axis);
  const symhex::Vec3 p = frame.to_cartesian({2.0, 0.5, 4.0});
  const symhex::Cylindrical c = frame.to_cylindrical(p);
  symhex::HexMesh mesh;
  mesh.nodes = {{0, 0, 0}, {0, 0, 0}};
  mesh.hexes = {{0, 1, 0, 1, 0, 1, 0, 1}};
  const std::size_t merged = symhex::merge_coincident_nodes(mesh, 1e-9);
  const bool ok = std::abs(c.r - 2.0) < 1e-12 && std::abs(c.theta - 0.5) < 1e-12 &&
                  std::abs(c.z - 4.0) < 1e-12 && merged == 1;
  std::printf("r=%g theta=%g z=%g merged=%zu %s\n", c.r, c.theta, c.z, merged, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
