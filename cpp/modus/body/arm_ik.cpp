#include "modus/body/arm_ik.hpp"

#include <cmath>

namespace modus {
namespace {

// An orthonormal frame from a main direction and a second one (made perpendicular).
Eigen::Matrix3d frame_of(const Vec3& a, const Vec3& b) {
  const Vec3 f1 = a.normalized();
  const Vec3 f2 = (b - b.dot(f1) * f1).normalized();
  Eigen::Matrix3d m;
  m.col(0) = f1;
  m.col(1) = f2;
  m.col(2) = f1.cross(f2);
  return m;
}

}  // namespace

const char* ik_status_name(IkStatus s) {
  switch (s) {
    case IkStatus::Ok:
      return "ok";
    case IkStatus::Unreachable:
      return "unreachable";
    case IkStatus::JointLimit:
      return "joint limits";
    case IkStatus::Collision:
      return "collision";
  }
  return "?";
}

ArmChain arm_chain(const Skeleton& s, const JointMap& joints, Side side, const std::vector<const Motion*>& clips) {
  ArmChain arm;
  const LimbJoints& limb = joints.limbs(side);
  arm.shoulder = limb.shoulder;
  arm.elbow = limb.elbow;
  arm.wrist = limb.wrist;
  arm.upper = s.joints[arm.elbow].offset.norm();
  arm.lower = s.joints[arm.wrist].offset.norm();
  arm.upper_dir = s.joints[arm.elbow].offset.normalized();
  arm.lower_dir = s.joints[arm.wrist].offset.normalized();
  // The hinge: the clips' mean elbow rotation axis, made perpendicular to the forearm.
  Vec3 sum = Vec3::Zero();
  for (const Motion* m : clips)
    for (int f = 0; f < m->frames(); ++f) {
      Quat q = m->pose(f)[arm.elbow];
      if (q.w() < 0) q.coeffs() = -q.coeffs();
      const double angle = 2.0 * std::atan2(q.vec().norm(), q.w());
      if (angle > 1e-3) sum += angle * q.vec().normalized();
    }
  Vec3 hinge = sum.norm() > 1e-6 ? Vec3(sum.normalized()) : Vec3(arm.lower_dir.cross(Vec3::UnitZ()));
  if (hinge.norm() < 1e-6) hinge = arm.lower_dir.unitOrthogonal();
  hinge = (hinge - hinge.dot(arm.lower_dir) * arm.lower_dir).normalized();
  arm.hinge = hinge;
  return arm;
}

// Where the shoulder joint is and how its parent is turned.
void shoulder_frame(const Skeleton& s, const ArmChain& arm, const Vec3& root_position, const Quat* pose, Vec3& S,
                    Quat& parent) {
  Quat own;
  joint_world(s, root_position, pose, arm.shoulder, S, own);
  parent = own * pose[arm.shoulder].inverse();
}

void set_arm_pose(const ArmChain& arm, const ArmIkResult& ik, Quat* pose) {
  pose[arm.shoulder] = ik.shoulder_local;
  pose[arm.elbow] = ik.elbow_local;
  pose[arm.wrist] = ik.wrist_local;
}

ArmIkResult solve_arm_ik(const Skeleton& s, const ArmChain& arm, const Vec3& root_position, const Quat* pose,
                         const Vec3& target, const Quat& hand_orientation, double swivel) {
  Vec3 S;
  Quat parent;
  shoulder_frame(s, arm, root_position, pose, S, parent);
  return solve_arm_ik_at(arm, S, parent, target, hand_orientation, swivel);
}

ArmIkResult solve_arm_ik_at(const ArmChain& arm, const Vec3& S, const Quat& parent, const Vec3& target,
                            const Quat& hand_orientation, double swivel) {
  ArmIkResult r;
  r.swivel = swivel;
  const double L1 = arm.upper, L2 = arm.lower;
  const Vec3 to = target - S;
  const double d = to.norm();
  const double eps = 1e-6;
  r.extension = d / (L1 + L2);
  if (d > L1 + L2 - eps || d < std::abs(L1 - L2) + eps) return r;  // unreachable

  // Elbow flexion from the law of cosines: 0 is a straight arm.
  const double cos_inner = std::clamp((L1 * L1 + L2 * L2 - d * d) / (2.0 * L1 * L2), -1.0, 1.0);
  const double flexion = kPi - std::acos(cos_inner);
  r.elbow_local = Quat(Eigen::AngleAxisd(flexion, arm.hinge));

  // The elbow on its circle around the shoulder-wrist line; swivel 0 is the lowest point.
  const Vec3 n = to / d;
  const double cos_a = std::clamp((L1 * L1 + d * d - L2 * L2) / (2.0 * L1 * d), -1.0, 1.0);
  const double sin_a = std::sqrt(1.0 - cos_a * cos_a);
  Vec3 u = -Vec3::UnitY() - (-Vec3::UnitY()).dot(n) * n;
  if (u.norm() < 1e-6) u = Vec3::UnitZ() - Vec3::UnitZ().dot(n) * n;
  u.normalize();
  const Vec3 v = n.cross(u);
  const Vec3 E = S + L1 * (cos_a * n + sin_a * (std::cos(swivel) * u + std::sin(swivel) * v));

  // The shoulder's world rotation maps the arm's own (wrist, elbow) directions onto the world's.
  const Vec3 wrist_local = L1 * arm.upper_dir + L2 * (r.elbow_local * arm.lower_dir);
  const Vec3 elbow_local = L1 * arm.upper_dir;
  const Eigen::Matrix3d R = frame_of(to, E - S) * frame_of(wrist_local, elbow_local).transpose();
  const Quat shoulder_world(R);
  r.shoulder_local = (parent.inverse() * shoulder_world).normalized();
  r.wrist_local = ((shoulder_world * r.elbow_local).inverse() * hand_orientation).normalized();

  const double wrist_deviation = 2.0 * std::acos(std::min(1.0, std::abs(r.wrist_local.w())));
  r.status =
      flexion > arm.max_flexion || wrist_deviation > arm.max_wrist_deviation ? IkStatus::JointLimit : IkStatus::Ok;
  return r;
}

ArmIkResult solve_arm_ik_search(const Skeleton& s, const ArmChain& arm, const Vec3& root_position, const Quat* pose,
                                const Vec3& target, const Quat& hand_orientation, std::vector<Quat>& trial,
                                const std::function<bool(const Quat*)>& collides, double step, double center,
                                double range) {
  trial.assign(pose, pose + s.size());
  Vec3 S;
  Quat parent;
  shoulder_frame(s, arm, root_position, pose, S, parent);
  ArmIkResult first;
  bool saw_limit = false, saw_collision = false;
  const int n = std::max(1, static_cast<int>(std::ceil(range / step)));
  for (int i = 0; i <= 2 * n; ++i) {
    const double swivel = center + (i % 2 ? 1.0 : -1.0) * ((i + 1) / 2) * step;  // c, c+s, c-s, c+2s, ...
    ArmIkResult r = solve_arm_ik_at(arm, S, parent, target, hand_orientation, swivel);
    if (i == 0) first = r;
    if (r.status == IkStatus::Unreachable) return r;
    if (r.status == IkStatus::JointLimit) {
      saw_limit = true;
      continue;
    }
    set_arm_pose(arm, r, trial.data());
    if (collides && collides(trial.data())) {
      saw_collision = true;
      continue;
    }
    return r;
  }
  first.status = saw_collision ? IkStatus::Collision : saw_limit ? IkStatus::JointLimit : IkStatus::Unreachable;
  return first;
}

}  // namespace modus
