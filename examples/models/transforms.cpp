#include <cmath>

#include "models/models.h"

namespace symhex::models {

namespace {
// splitmix64: a tiny, fully specified generator, so noise is identical on every platform.
std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
double next_unit(std::uint64_t& state) { return static_cast<double>(next_random(state) >> 11) * 0x1.0p-53; }
}  // namespace

Vec3 RigidMotion::apply(const Vec3& p) const { return apply_direction(p) + translation; }

Vec3 RigidMotion::apply_direction(const Vec3& d) const {
  const auto& r = rotation;
  return {r[0][0] * d.x + r[0][1] * d.y + r[0][2] * d.z, r[1][0] * d.x + r[1][1] * d.y + r[1][2] * d.z,
          r[2][0] * d.x + r[2][1] * d.y + r[2][2] * d.z};
}

RigidMotion RigidMotion::then(const RigidMotion& next) const {
  RigidMotion out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += next.rotation[i][k] * rotation[k][j];
      out.rotation[i][j] = s;
    }
  out.translation = next.apply(translation);
  return out;
}

RigidMotion make_rotation(const Axis& axis, double angle) {
  const Vec3 u = normalized(axis.direction);
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  RigidMotion m;
  m.rotation = {{{t * u.x * u.x + c, t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y},
                 {t * u.x * u.y + s * u.z, t * u.y * u.y + c, t * u.y * u.z - s * u.x},
                 {t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c}}};
  m.translation = axis.point - m.apply_direction(axis.point);
  return m;
}

RigidMotion make_translation(const Vec3& t) {
  RigidMotion m;
  m.translation = t;
  return m;
}

RigidMotion make_random_rigid_motion(std::uint64_t seed, double max_translation) {
  std::uint64_t state = seed;
  // Shoemake's uniform random unit quaternion.
  const double u1 = next_unit(state), u2 = next_unit(state), u3 = next_unit(state);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double w = a * std::sin(2 * M_PI * u2), x = a * std::cos(2 * M_PI * u2);
  const double y = b * std::sin(2 * M_PI * u3), z = b * std::cos(2 * M_PI * u3);
  RigidMotion m;
  m.rotation = {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                 {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                 {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
  for (int i = 0; i < 3; ++i) m.translation[i] = max_translation * (2 * next_unit(state) - 1);
  return m;
}

TriangleMesh transform(const TriangleMesh& mesh, const RigidMotion& motion) {
  TriangleMesh out = mesh;
  for (Vec3& v : out.vertices) v = motion.apply(v);
  return out;
}

Axis transform(const Axis& axis, const RigidMotion& motion) {
  return {motion.apply(axis.point), normalized(motion.apply_direction(axis.direction))};
}

TriangleMesh rotate(const TriangleMesh& mesh, const Axis& axis, double angle) {
  return transform(mesh, make_rotation(axis, angle));
}

TriangleMesh translate(const TriangleMesh& mesh, const Vec3& offset) {
  TriangleMesh out = mesh;
  for (Vec3& v : out.vertices) v += offset;
  return out;
}

TriangleMesh perturb(const TriangleMesh& mesh, double rel, std::uint64_t seed) {
  const BBox box = mesh.bbox();
  const double amplitude = rel * norm(box.max - box.min);
  TriangleMesh out = mesh;
  std::uint64_t state = seed;
  for (Vec3& v : out.vertices)
    for (int i = 0; i < 3; ++i) v[i] += amplitude * (2 * next_unit(state) - 1);
  return out;
}

}  // namespace symhex::models
