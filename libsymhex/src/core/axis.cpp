#include "symhex/core/axis.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "symhex/core/error.h"

namespace symhex {

Axis make_axis(const Vec3& point, const Vec3& direction) {
  if (!is_finite(point) || !is_finite(direction))
    throw UsageError("axis: point and direction must be finite numbers");
  const double len = norm(direction);
  if (!(len > 0) || !std::isfinite(len)) throw UsageError("axis: direction must not be zero");
  return Axis{point, direction / len};
}

Axis parse_axis(std::string_view text) {
  std::vector<double> values;
  std::string s(text);
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t comma = s.find(',', start);
    std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const char* begin = item.c_str();
    double v = std::strtod(begin, &end);
    if (item.empty() || end == begin || *end != '\0')
      throw UsageError("--axis '" + s + "': expected PX,PY,PZ,DX,DY,DZ (six numbers), got '" + item + "'");
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != 6)
    throw UsageError("--axis '" + s + "': expected six numbers PX,PY,PZ,DX,DY,DZ, got " +
                     std::to_string(values.size()));
  try {
    return make_axis({values[0], values[1], values[2]}, {values[3], values[4], values[5]});
  } catch (const UsageError& e) {
    throw UsageError("--axis '" + s + "': " + std::string(e.what()).substr(6));
  }
}

CylindricalFrame::CylindricalFrame(const Axis& axis) : axis_(axis) {
  const Vec3& d = axis_.direction;
  // The world basis vector least aligned with d, projected: deterministic and well conditioned.
  Vec3 ref{1, 0, 0};
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  if (ay < ax && ay <= az) ref = {0, 1, 0};
  else if (az < ax && az < ay) ref = {0, 0, 1};
  e_x_ = normalized(ref - d * dot(ref, d));
  e_y_ = cross(d, e_x_);
}

Cylindrical CylindricalFrame::to_cylindrical(const Vec3& p) const {
  const Vec3 q = p - axis_.point;
  const double x = dot(q, e_x_), y = dot(q, e_y_);
  return {std::hypot(x, y), std::atan2(y, x), dot(q, axis_.direction)};
}

Vec3 CylindricalFrame::to_cartesian(const Cylindrical& c) const {
  return axis_.point + e_x_ * (c.r * std::cos(c.theta)) + e_y_ * (c.r * std::sin(c.theta)) +
         axis_.direction * c.z;
}

Vec3 CylindricalFrame::e_r(const Vec3& p) const {
  const Vec3 q = p - axis_.point;
  const double x = dot(q, e_x_), y = dot(q, e_y_);
  const double r = std::hypot(x, y);
  if (r == 0) return e_x_;
  return e_x_ * (x / r) + e_y_ * (y / r);
}

Vec3 CylindricalFrame::e_theta(const Vec3& p) const { return cross(axis_.direction, e_r(p)); }

Vec3 CylindricalFrame::rotate(const Vec3& p, double angle) const {
  // Rodrigues about the axis line.
  const Vec3 q = p - axis_.point;
  const Vec3& k = axis_.direction;
  const double c = std::cos(angle), s = std::sin(angle);
  return axis_.point + q * c + cross(k, q) * s + k * (dot(k, q) * (1 - c));
}

}  // namespace symhex
