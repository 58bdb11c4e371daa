#include <catch2/catch.hpp>
#include <cmath>

#include "hex_mesh_builders.h"
#include "symhex/check/scaled_jacobian.h"

using namespace symhex;

namespace {
std::array<Vec3, 8> unit_cube() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}
// Volume of a trilinear hex by summing 6-tet volumes over an s^3 subdivision (converges to it).
double subdivided_volume(const std::array<Vec3, 8>& c, int s) {
  auto at = [&](double u, double v, double w) {
    return c[0] * ((1 - u) * (1 - v) * (1 - w)) + c[1] * (u * (1 - v) * (1 - w)) + c[2] * (u * v * (1 - w)) +
           c[3] * ((1 - u) * v * (1 - w)) + c[4] * ((1 - u) * (1 - v) * w) + c[5] * (u * (1 - v) * w) +
           c[6] * (u * v * w) + c[7] * ((1 - u) * v * w);
  };
  double vol = 0;
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < s; ++j)
      for (int k = 0; k < s; ++k) {
        std::array<Vec3, 8> q;
        const double du[8] = {0, 1, 1, 0, 0, 1, 1, 0}, dv[8] = {0, 0, 1, 1, 0, 0, 1, 1}, dw[8] = {0, 0, 0, 0, 1, 1, 1, 1};
        for (int n = 0; n < 8; ++n) q[n] = at((i + du[n]) / s, (j + dv[n]) / s, (k + dw[n]) / s);
        // 6 tets around the 0-6 diagonal.
        const int t[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
        for (const auto& tt : t)
          vol += dot(q[tt[1]] - q[tt[0]], cross(q[tt[2]] - q[tt[0]], q[tt[3]] - q[tt[0]])) / 6.0;
      }
  return vol;
}
}  // namespace

TEST_CASE("scaled Jacobian of a unit cube, a scaled rotated box and a sheared box", "[check]") {
  CHECK(scaled_jacobian(unit_cube()) == Approx(1.0));
  auto c = unit_cube();
  const double a = 0.3;
  for (auto& p : c) p = {3 * (p.x * std::cos(a) - 2 * p.y * std::sin(a)), 3 * (p.x * std::sin(a) + 2 * p.y * std::cos(a)), 0.5 * p.z + 7};
  CHECK(scaled_jacobian(c) == Approx(1.0));
  // Shear the top by 1 in x: corner angles 45°, scaled Jacobian sin 45°.
  c = unit_cube();
  for (int k = 4; k < 8; ++k) c[k].x += 1;
  CHECK(scaled_jacobian(c) == Approx(std::sqrt(0.5)));
  CHECK(hex_volume(c) == Approx(1.0));
}

TEST_CASE("scaled Jacobian is negative for a mirrored hex and zero for a collapsed edge", "[check]") {
  auto c = unit_cube();
  for (auto& p : c) p.z = -p.z;  // mirror: inside out
  CHECK(scaled_jacobian(c) == Approx(-1.0));
  CHECK(hex_volume(c) == Approx(-1.0));
  c = unit_cube();
  c[1] = c[0];  // edge 0-1 collapsed
  CHECK(scaled_jacobian(c) == 0.0);
  // One corner pushed through the opposite face: only that corner is inverted.
  c = unit_cube();
  c[6] = {0.2, 0.2, 0.2};
  CHECK(scaled_jacobian(c) < 0.0);
}

TEST_CASE("hex volume is exact for a trilinear twisted hex", "[check]") {
  const auto c = symhex::test::make_twisted_hex(0.6);
  const double exact = hex_volume(c);
  // The subdivision error falls like 1/s^2: compare with Richardson extrapolation.
  const double v20 = subdivided_volume(c, 20), v40 = subdivided_volume(c, 40);
  CHECK(exact == Approx((4 * v40 - v20) / 3).epsilon(1e-7));
  CHECK(scaled_jacobian(c) > 0.5);
}

TEST_CASE("bilinear quad area: planar exact, warped close to a fine triangulation", "[check]") {
  CHECK(bilinear_quad_area({0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {0, 1, 0}) == Approx(2.5));
  const Vec3 q[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.3}, {0, 1, 0}};
  double fine = 0;
  const int s = 200;
  auto at = [&](double u, double v) { return q[0] * ((1 - u) * (1 - v)) + q[1] * (u * (1 - v)) + q[2] * (u * v) + q[3] * ((1 - u) * v); };
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < s; ++j) {
      Vec3 a = at(double(i) / s, double(j) / s), b = at(double(i + 1) / s, double(j) / s), c = at(double(i + 1) / s, double(j + 1) / s),
           d = at(double(i) / s, double(j + 1) / s);
      fine += 0.5 * norm(cross(b - a, c - a)) + 0.5 * norm(cross(c - a, d - a));
    }
  CHECK(bilinear_quad_area(q[0], q[1], q[2], q[3]) == Approx(fine).epsilon(1e-4));
}
