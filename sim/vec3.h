// Minimal 3-vector for particle transport. Units are whatever the caller uses (cm for
// positions, unit vectors for directions).
#pragma once

#include <algorithm>
#include <cmath>

namespace sdhcal::sim {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double Dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
  double Norm() const { return std::sqrt(x * x + y * y + z * z); }
  Vec3 Unit() const {
    const double n = Norm();
    return n > 0 ? Vec3{x / n, y / n, z / n} : Vec3{0, 0, 1};
  }
};

/// Two unit vectors e1, e2 that complete unit vector u to a right-handed orthonormal basis.
inline void OrthonormalBasis(const Vec3& u, Vec3* e1, Vec3* e2) {
  // Pick the axis least aligned with u to avoid a degenerate cross product.
  const Vec3 a = std::fabs(u.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 c{u.y * a.z - u.z * a.y, u.z * a.x - u.x * a.z, u.x * a.y - u.y * a.x};
  *e1 = c.Unit();
  *e2 = Vec3{u.y * e1->z - u.z * e1->y, u.z * e1->x - u.x * e1->z, u.x * e1->y - u.y * e1->x};
}

/// Direction at polar angle theta (radians) and azimuth phi around unit vector u.
inline Vec3 Rotate(const Vec3& u, double cos_theta, double phi) {
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  Vec3 e1, e2;
  OrthonormalBasis(u, &e1, &e2);
  return (u * cos_theta + e1 * (sin_theta * std::cos(phi)) + e2 * (sin_theta * std::sin(phi)))
      .Unit();
}

}  // namespace sdhcal::sim
