#include <cmath>
#include <map>
#include <string>

#include "models/models.h"
#include "symhex/core/error.h"

namespace symhex::models {

CylindricalGrid::CylindricalGrid(int divisions_, std::vector<double> radii_, std::vector<double> zs_, double phase_)
    : divisions(divisions_), phase(phase_), radii(std::move(radii_)), zs(std::move(zs_)) {
  if (divisions < 3 || radii.size() < 2 || zs.size() < 2 || !(radii[0] > 0))
    throw GeometryError("CylindricalGrid: need >= 3 divisions, >= 2 radii (the first > 0) and >= 2 z levels");
  for (std::size_t i = 1; i < radii.size(); ++i)
    if (!(radii[i] > radii[i - 1])) throw GeometryError("CylindricalGrid: radii must increase");
  for (std::size_t i = 1; i < zs.size(); ++i)
    if (!(zs[i] > zs[i - 1])) throw GeometryError("CylindricalGrid: z levels must increase");
  filled.assign(static_cast<std::size_t>(divisions) * radial_cells() * axial_cells(), 0);
}

std::uint8_t& CylindricalGrid::at(int i, int k, int l) {
  i = ((i % divisions) + divisions) % divisions;
  return filled[(static_cast<std::size_t>(i) * radial_cells() + k) * axial_cells() + l];
}

std::uint8_t CylindricalGrid::at(int i, int k, int l) const {
  i = ((i % divisions) + divisions) % divisions;
  return filled[(static_cast<std::size_t>(i) * radial_cells() + k) * axial_cells() + l];
}

void CylindricalGrid::set(int i0, int count, int k0, int k1, int l0, int l1, bool value) {
  for (int a = 0; a < count; ++a)
    for (int k = k0; k < k1; ++k)
      for (int l = l0; l < l1; ++l) at(i0 + a, k, l) = value ? 1 : 0;
}

double CylindricalGrid::volume() const {
  const double s = 0.5 * std::sin(2 * M_PI / divisions);
  double v = 0;
  for (int i = 0; i < divisions; ++i)
    for (int k = 0; k < radial_cells(); ++k)
      for (int l = 0; l < axial_cells(); ++l)
        if (at(i, k, l)) v += s * (radii[k + 1] * radii[k + 1] - radii[k] * radii[k]) * (zs[l + 1] - zs[l]);
  return v;
}

TriangleMesh mesh_cylindrical_grid(const CylindricalGrid& g) {
  const int n = g.divisions, nk = g.radial_cells(), nl = g.axial_cells();
  auto filled = [&](int i, int k, int l) {
    if (k < 0 || k >= nk || l < 0 || l >= nl) return false;
    return g.at(i, k, l) != 0;
  };
  // A filled cell meeting another only along an edge makes a non-manifold boundary edge:
  // check the three kinds of 2x2 cell blocks around each grid edge.
  auto diagonal = [](bool a, bool b, bool c, bool d) { return (a && d && !b && !c) || (b && c && !a && !d); };
  for (int i = 0; i < n; ++i)
    for (int k = -1; k < nk; ++k)
      for (int l = -1; l < nl; ++l) {
        // edges along θ (cells k,k+1 × l,l+1), along z (i,i+1 × k,k+1), along r (i,i+1 × l,l+1)
        if (diagonal(filled(i, k, l), filled(i, k + 1, l), filled(i, k, l + 1), filled(i, k + 1, l + 1)) ||
            diagonal(filled(i, k, l), filled(i + 1, k, l), filled(i, k + 1, l), filled(i + 1, k + 1, l)) ||
            diagonal(filled(i, k, l), filled(i + 1, k, l), filled(i, k, l + 1), filled(i + 1, k, l + 1)))
          throw GeometryError("mesh_cylindrical_grid: cells meet along an edge only near cell (" + std::to_string(i) +
                              ", " + std::to_string(k) + ", " + std::to_string(l) + "): not edge-manifold");
      }
  TriangleMesh m;
  std::map<std::array<int, 3>, std::uint32_t> ids;
  auto v = [&](int i, int k, int l) {
    i = ((i % n) + n) % n;
    auto [it, inserted] = ids.try_emplace({i, k, l}, static_cast<std::uint32_t>(m.vertices.size()));
    if (inserted) m.vertices.push_back(ring_point(g.radii[k], i, n, g.zs[l], g.phase));
    return it->second;
  };
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < nk; ++k)
      for (int l = 0; l < nl; ++l) {
        if (!filled(i, k, l)) continue;
        const int j = i + 1;
        if (!filled(i, k + 1, l)) quad(v(i, k + 1, l), v(j, k + 1, l), v(j, k + 1, l + 1), v(i, k + 1, l + 1));
        if (!filled(i, k - 1, l)) quad(v(i, k, l), v(i, k, l + 1), v(j, k, l + 1), v(j, k, l));
        if (!filled(i, k, l + 1)) quad(v(i, k, l + 1), v(i, k + 1, l + 1), v(j, k + 1, l + 1), v(j, k, l + 1));
        if (!filled(i, k, l - 1)) quad(v(i, k, l), v(j, k, l), v(j, k + 1, l), v(i, k + 1, l));
        if (!filled(j, k, l)) quad(v(j, k, l), v(j, k, l + 1), v(j, k + 1, l + 1), v(j, k + 1, l));
        if (!filled(i - 1, k, l)) quad(v(i, k, l), v(i, k + 1, l), v(i, k + 1, l + 1), v(i, k, l + 1));
      }
  if (m.triangles.empty()) throw GeometryError("mesh_cylindrical_grid: no cell is filled");
  return m;
}

}  // namespace symhex::models
