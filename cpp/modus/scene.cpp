#include "modus/scene.hpp"

#include <algorithm>
#include <cmath>

namespace modus {

double Box::squared_distance(const Vec3& p) const {
  const double wx = p.x() - center_x, wz = p.z() - center_z;
  const double lx = cos_yaw * wx - sin_yaw * wz, lz = sin_yaw * wx + cos_yaw * wz;
  const double dx = std::max(std::abs(lx) - half_x, 0.0);
  const double dz = std::max(std::abs(lz) - half_z, 0.0);
  const double dy = p.y() < 0.0 ? -p.y() : std::max(p.y() - height, 0.0);
  return dx * dx + dy * dy + dz * dz;
}

double Box::footprint_distance(double x, double z) const {
  const double wx = x - center_x, wz = z - center_z;
  const double lx = cos_yaw * wx - sin_yaw * wz, lz = sin_yaw * wx + cos_yaw * wz;
  return planar_length(std::max(std::abs(lx) - half_x, 0.0), std::max(std::abs(lz) - half_z, 0.0));
}

double Box::bounding_radius() const { return std::sqrt(half_x * half_x + half_z * half_z); }

bool Scene::inside_bounds(double x, double z, double margin) const {
  if (!has_bounds) return true;
  return x >= min_x + margin && x <= max_x - margin && z >= min_z + margin && z <= max_z - margin;
}

double segment_box_squared_distance(const Vec3& a, const Vec3& b, const Box& box) {
  // The distance along a segment to a convex box is convex: ternary search finds its minimum.
  double lo = 0.0, hi = 1.0;
  auto at = [&](double t) { return box.squared_distance(a + t * (b - a)); };
  for (int i = 0; i < 60; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (at(m1) <= at(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min({at(0.0), at(1.0), at(0.5 * (lo + hi))});
}

}  // namespace modus
