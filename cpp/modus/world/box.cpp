#include "modus/world/box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

Vec3 Box::closest_point(const Vec3& p) const {
  const double wx = p.x() - center_x, wz = p.z() - center_z;
  const double lx = std::clamp(cos_yaw * wx - sin_yaw * wz, -half_x, half_x);
  const double lz = std::clamp(sin_yaw * wx + cos_yaw * wz, -half_z, half_z);
  // Back from the box's axes to the world's (the inverse rotation).
  return {center_x + cos_yaw * lx + sin_yaw * lz, std::clamp(p.y(), 0.0, height),
          center_z - sin_yaw * lx + cos_yaw * lz};
}

double Box::bounding_radius() const { return std::sqrt(half_x * half_x + half_z * half_z); }

double segment_box_squared_distance(const Vec3& a, const Vec3& b, const Box& box) {
  // In the box's frame (centred, axes along its sides, y from its base's middle height) the
  // squared distance along the segment, p(t) = p0 + t d, is a sum over the axes of
  // max(|p_i(t)| - h_i, 0)^2: a quadratic between the times where some |p_i| crosses h_i.
  // Minimising it on each such piece is exact, and cheap.
  auto local = [&](const Vec3& p) {
    const double wx = p.x() - box.center_x, wz = p.z() - box.center_z;
    return Vec3(box.cos_yaw * wx - box.sin_yaw * wz, p.y() - 0.5 * box.height, box.sin_yaw * wx + box.cos_yaw * wz);
  };
  const Vec3 p0 = local(a), d = local(b) - p0;
  const double h[3] = {box.half_x, 0.5 * box.height, box.half_z};
  double cuts[8] = {0.0, 1.0};
  int n = 2;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) continue;
    for (const double edge : {h[i], -h[i]}) {
      const double t = (edge - p0[i]) / d[i];
      if (t > 0.0 && t < 1.0) cuts[n++] = t;
    }
  }
  for (int i = 1; i < n; ++i)  // insertion sort: at most eight times
    for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = cuts[k], t1 = cuts[k + 1];
    const double mid = 0.5 * (t0 + t1);
    // The piece's quadratic A t^2 + B t + C from the axes outside the box on it.
    double A = 0.0, B = 0.0, C = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double v = p0[i] + mid * d[i];
      if (std::abs(v) <= h[i]) continue;
      const double off = p0[i] - (v > 0.0 ? h[i] : -h[i]);  // (off + t d)^2
      A += d[i] * d[i];
      B += 2.0 * off * d[i];
      C += off * off;
    }
    double t = A > 1e-18 ? std::clamp(-B / (2.0 * A), t0, t1) : t0;
    best = std::min({best, (A * t + B) * t + C, (A * t0 + B) * t0 + C, (A * t1 + B) * t1 + C});
  }
  return std::max(best, 0.0);
}

bool capsule_touches(const Vec3& a, const Vec3& b, double radius, const Box& box) {
  const Vec3 mid = 0.5 * (a + b);
  const double reach = 0.5 * (b - a).norm() + radius;
  // Far from the footprint or above the box: no contact possible.
  if (box.footprint_distance(mid.x(), mid.z()) > reach || mid.y() - reach > box.height) return false;
  return segment_box_squared_distance(a, b, box) < radius * radius;
}

}  // namespace modus
