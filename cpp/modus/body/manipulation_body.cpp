#include "modus/body/manipulation_body.hpp"

#include <algorithm>
#include <string>

namespace modus {
namespace {

Eigen::Vector3d rotation_vector(const Quat& q) {
  const Eigen::AngleAxisd aa(q.w() < 0 ? Quat(-q.coeffs()) : q);
  return aa.angle() * aa.axis();
}

Quat from_rotation_vector(const Eigen::Vector3d& v) {
  const double a = v.norm();
  return a < 1e-12 ? Quat::Identity() : Quat(Eigen::AngleAxisd(a, v / a));
}

}  // namespace

ManipulationBody::ManipulationBody(const Skeleton& s, const JointMap& joints, const BodyModel& body,
                                   const std::vector<const Motion*>& clips)
    : skeleton_(s), body_(body), spine_(joints.spine()) {
  const std::vector<CapsulePair> pairs = self_collision_pairs(s, joints, body);
  for (int side = 0; side < 2; ++side) {
    arms_[side] = arm_chain(s, joints, static_cast<Side>(side), clips);
    const ArmChain& arm = arms_[side];
    // The grip: along the hand to its first child with a length (the fingers), or 4 cm on.
    grip_[side] = 0.04 * (arm.lower_dir);
    for (int j = 0; j < s.size(); ++j)
      if (j != arm.wrist && on_chain(s, j, arm.wrist) && s.joints[j].offset.norm() > 0.005) {
        Vec3 to = Vec3::Zero();
        for (int k = j; k != arm.wrist; k = s.joints[k].parent) to += s.joints[k].offset;
        grip_[side] = to;
        break;
      }
    for (size_t c = 0; c < body.capsules.size(); ++c)
      if (on_chain(s, body.capsules[c].joint_a, arm.shoulder)) arm_capsules_[side].push_back(static_cast<int>(c));
    for (const CapsulePair& p : pairs)
      if (on_chain(s, body.capsules[p.a].joint_a, arm.shoulder)) self_pairs_[side].push_back(p);
  }
}

bool ManipulationBody::collides(const Vec3& root, const Quat* pose, const std::vector<Box>& obstacles, double margin,
                                Side side, Scratch& scratch, Parts parts) const {
  const Skeleton& s = skeleton_;
  std::vector<Vec3>& wp = scratch.positions;
  std::vector<Vec3>& points = scratch.points;
  std::vector<Quat>& wr = scratch.rotations;
  wp.resize(s.size());
  wr.resize(s.size());
  forward_kinematics(s, root, pose, wp.data(), wr.data());
  capsule_points(s, body_, wp.data(), wr.data(), points);
  auto hits = [&](int c) {
    for (const Box& b : obstacles)
      if (capsule_touches(points[2 * c], points[2 * c + 1], body_.capsules[c].radius + margin, b)) return true;
    return false;
  };
  const std::vector<int>& arm = arm_capsules_[static_cast<int>(side)];
  if (parts == Parts::AllButArm) {
    for (size_t c = 0; c < body_.capsules.size(); ++c)
      if (std::find(arm.begin(), arm.end(), static_cast<int>(c)) == arm.end() && hits(static_cast<int>(c))) return true;
    // The free arm too: the torso's turn aside swings it against the hips and thighs.
    return self_collision(body_, self_pairs_[1 - static_cast<int>(side)], points) >= 0;
  }
  for (int c : arm)
    if (hits(c)) return true;
  return self_collision(body_, self_pairs_[static_cast<int>(side)], points) >= 0;
}

Vec3 ManipulationBody::grip_point(const Vec3& root, const Quat* pose, Side side) const {
  Vec3 p;
  Quat w;
  joint_world(skeleton_, root, pose, arm(side).wrist, p, w);
  return p + w * grip_in_hand(side);
}

ArmOffsets ManipulationBody::arm_offsets(Side side, const Quat* base, const Quat* layered) const {
  const ArmChain& a = arm(side);
  ArmOffsets c;
  const int joints[3] = {a.shoulder, a.elbow, a.wrist};
  for (int k = 0; k < 3; ++k) c.segment<3>(3 * k) = rotation_vector(base[joints[k]].inverse() * layered[joints[k]]);
  return c;
}

void ManipulationBody::apply_arm_offsets(Side side, const ArmOffsets& c, const Quat* base, Quat* out) const {
  const ArmChain& a = arm(side);
  const int joints[3] = {a.shoulder, a.elbow, a.wrist};
  for (int k = 0; k < 3; ++k)
    out[joints[k]] = (base[joints[k]] * from_rotation_vector(c.segment<3>(3 * k))).normalized();
}

void ManipulationBody::turn_spine(const Vec3& root, Quat* pose, const Vec3& axis, double angle) const {
  if (spine_.empty() || std::abs(angle) < 1e-9) return;
  const Skeleton& s = skeleton_;
  Vec3 p;
  Quat w;
  joint_world(s, root, pose, s.joints[spine_.front()].parent, p, w);
  // A turn about a world axis at each joint, conjugated by the parent's world rotation of the
  // unturned posture: the turns of the joints below then compose, joint k turning by k steps.
  const Quat step(Eigen::AngleAxisd(angle / static_cast<double>(spine_.size()), axis.normalized()));
  for (int j : spine_) {  // a chain: each joint's parent is the one before (w: the unturned parent)
    const Quat parent = w;
    w = w * pose[j];
    pose[j] = (parent.inverse() * step * parent * pose[j]).normalized();
  }
}

}  // namespace modus
