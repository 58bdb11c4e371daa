#pragma once
// A ring with n radial ports (the casing wall of engine5 in small): shared by the classify
// tests (pierced faces of revolution) and the decompose / mesh tests (the radial column).
#include <cmath>
#include <vector>

#include "models/models.h"

namespace symhex::test {

/// A ring r_in..r_out, z 0..h, `seg` facets, with n radial ports of radius rp (`port_seg`
/// facets, facet phase `port_phase`) at z = h / 2, the ports at θ = π/n + 2πj/n rotated by
/// `rotation` more. The axis is z through the origin.
inline TriangleMesh make_ported_ring(int n, int seg, int port_seg, double port_phase, double r_in = 50, double r_out = 60,
                                     double h = 60, double rp = 5, double rotation = 0) {
  const Axis y_axis{{0, 0, 0}, {0, 1, 0}}, z_axis{{0, 0, 0}, {0, 0, 1}};
  const TriangleMesh body = models::make_annulus(r_in, r_out, 0, h, seg);
  const TriangleMesh port = models::translate(
      models::rotate(models::make_cylinder(rp, r_in - 5, r_out + 5, port_seg, port_phase), y_axis, M_PI / 2), {0, 0, h / 2});
  std::vector<TriangleMesh> ports;
  for (int j = 0; j < n; ++j) ports.push_back(models::rotate(port, z_axis, models::division_angle(j, n, M_PI / n) + rotation));
  return models::subtract(body, models::merge_meshes(ports));
}

}  // namespace symhex::test
