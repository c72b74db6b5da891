#include "modus/body/two_bone_ik.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace modus {
namespace {

double angle_between(const Vec3& u, const Vec3& v) {
  return std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
}

}  // namespace

void solve_two_bone_ik(const Skeleton& s, const Vec3& root_position, Quat* local, int end, const Vec3& target) {
  const int mid = s.joints[end].parent;
  const int top = mid >= 0 ? s.joints[mid].parent : -1;
  if (top < 0) return;
  std::vector<Vec3> p(s.size());
  std::vector<Quat> r(s.size());
  forward_kinematics(s, root_position, local, p.data(), r.data());
  const Vec3 a = p[top], b = p[mid], c = p[end];
  const double lab = (b - a).norm(), lcb = (b - c).norm();
  if (lab < 1e-6 || lcb < 1e-6) return;
  const double eps = 1e-4;
  const double lat = std::clamp((target - a).norm(), std::abs(lab - lcb) + eps, lab + lcb - eps);

  // Current and wanted angles at the top joint (between top->end and top->mid) and at the mid joint.
  const double ac_ab_0 = angle_between(c - a, b - a);
  const double ba_bc_0 = angle_between(a - b, c - b);
  const double ac_at_0 = angle_between(c - a, target - a);
  const double ac_ab_1 = std::acos(std::clamp((lcb * lcb - lab * lab - lat * lat) / (-2.0 * lab * lat), -1.0, 1.0));
  const double ba_bc_1 = std::acos(std::clamp((lat * lat - lab * lab - lcb * lcb) / (-2.0 * lab * lcb), -1.0, 1.0));

  Vec3 bend = (c - a).cross(b - a);
  if (bend.norm() < 1e-9) bend = r[top] * Vec3::UnitX();  // straight chain: bend about the joint's own x
  bend.normalize();
  Vec3 swing = (c - a).cross(target - a);
  const bool has_swing = swing.norm() > 1e-9;
  if (has_swing) swing.normalize();

  const Quat end_world = r[end];
  const Quat r0(Eigen::AngleAxisd(ac_ab_1 - ac_ab_0, r[top].inverse() * bend));
  const Quat r1(Eigen::AngleAxisd(ba_bc_1 - ba_bc_0, r[mid].inverse() * bend));
  const Quat r2 = has_swing ? Quat(Eigen::AngleAxisd(ac_at_0, r[top].inverse() * swing)) : Quat::Identity();
  local[top] = (local[top] * (r2 * r0)).normalized();  // bend first, then swing (world order)
  local[mid] = (local[mid] * r1).normalized();

  // Keep the end joint's world orientation (a planted foot stays flat).
  forward_kinematics(s, root_position, local, p.data(), r.data());
  local[end] = (r[mid].inverse() * end_world).normalized();
}

}  // namespace modus
