// Small geometric vocabulary shared by the whole core: Eigen types, Euler angles in any
// BVH channel order, and ground poses (position on the floor plus heading about +Y).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace modus {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

constexpr double kPi = 3.14159265358979323846;
inline double deg_to_rad(double d) { return d * kPi / 180.0; }
inline double rad_to_deg(double r) { return r * 180.0 / kPi; }

// Wraps an angle to (-pi, pi]. Angles here are sums of a few wrapped ones, so a loop beats
// fmod (slow in WebAssembly's libc) and gives the same bits everywhere.
inline double wrap_angle(double a) {
  if (!std::isfinite(a)) return a;
  if (a > 64.0 || a < -64.0) a = std::fmod(a, 2.0 * kPi);
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Length of a vector on the floor plan. sqrt, unlike std::hypot, is exact in IEEE arithmetic
// everywhere (the same bits natively and in WebAssembly) and much faster in glibc.
inline double planar_length(double x, double z) { return std::sqrt(x * x + z * z); }

inline Quat yaw_quat(double heading) { return Quat(Eigen::AngleAxisd(heading, Vec3::UnitY())); }

// Heading of an orientation: the angle about +Y of its forward (+Z) axis projected on the floor.
// Characters face +Z in their rest pose; heading 0 faces +Z, positive turns toward +X.
inline double heading_of(const Quat& q) {
  const Vec3 f = q * Vec3::UnitZ();
  return std::atan2(f.x(), f.z());
}

// A pose on the floor: where the ground-projected root is and which way it faces.
struct GroundPose {
  double x = 0.0, z = 0.0, heading = 0.0;

  // This pose followed by a pose expressed in this pose's frame.
  GroundPose compose(const GroundPose& local) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return {x + c * local.x + s * local.z, z - s * local.x + c * local.z, wrap_angle(heading + local.heading)};
  }
  // The pose `world` expressed in this pose's frame (inverse of compose).
  GroundPose relative(const GroundPose& world) const {
    const double c = std::cos(heading), s = std::sin(heading);
    const double dx = world.x - x, dz = world.z - z;
    return {c * dx - s * dz, s * dx + c * dz, wrap_angle(world.heading - heading)};
  }
  // Applies the pose to a point (3D; y unchanged).
  Vec3 apply(const Vec3& p) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return {x + c * p.x() + s * p.z(), p.y(), z - s * p.x() + c * p.z()};
  }
};

// A ground pose with its sine and cosine worked out once, for placing many points.
struct GroundFrame {
  double x, z, heading, c, s;
  explicit GroundFrame(const GroundPose& p)
      : x(p.x), z(p.z), heading(p.heading), c(std::cos(p.heading)), s(std::sin(p.heading)) {}
  Vec3 apply(const Vec3& p) const { return {x + c * p.x() + s * p.z(), p.y(), z - s * p.x() + c * p.z()}; }
  GroundPose compose(const GroundPose& l) const {
    return {x + c * l.x + s * l.z, z - s * l.x + c * l.z, wrap_angle(heading + l.heading)};
  }
  // Position only: where a point given in this frame lands on the floor.
  void place(double lx, double lz, double& wx, double& wz) const {
    wx = x + c * lx + s * lz;
    wz = z - s * lx + c * lz;
  }
  // A floor point expressed in this frame.
  void local(double wx, double wz, double& lx, double& lz) const {
    const double dx = wx - x, dz = wz - z;
    lx = c * dx - s * dz;
    lz = s * dx + c * dz;
  }
};

inline GroundPose ground_pose_of(const Vec3& root_position, const Quat& root_rotation) {
  return {root_position.x(), root_position.z(), heading_of(root_rotation)};
}

}  // namespace modus
