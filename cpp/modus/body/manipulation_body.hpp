// The character as the manipulation skills (reach, displacement, release) see it: the joints
// a layer moves (one arm, the spine), where the hand grips, the arm layer as nine numbers, and
// the tests of a posture against the world and against itself.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "modus/body/arm_ik.hpp"
#include "modus/body/body_model.hpp"
#include "modus/body/joint_map.hpp"
#include "modus/body/self_collision.hpp"
#include "modus/world/box.hpp"

namespace modus {

// An arm layer: rotation vectors of the shoulder, elbow and wrist relative to a base posture's own.
using ArmOffsets = Eigen::Matrix<double, 9, 1>;

class ManipulationBody {
 public:
  // `clips` give the elbows' hinge axes. Keeps references to the skeleton and the body.
  ManipulationBody(const Skeleton& skeleton, const JointMap& joints, const BodyModel& body,
                   const std::vector<const Motion*>& clips);

  const Skeleton& skeleton() const { return skeleton_; }
  const ArmChain& arm(Side side) const { return arms_[static_cast<int>(side)]; }
  // The joints the torso avoidance turns, from the hips up.
  const std::vector<int>& spine() const { return spine_; }
  // The grip point (where the hand holds a handle) in the hand joint's frame.
  const Vec3& grip_in_hand(Side side) const { return grip_[static_cast<int>(side)]; }

  // Buffers a caller keeps for collides(), which then allocates nothing.
  struct Scratch {
    std::vector<Vec3> positions, points;
    std::vector<Quat> rotations;
  };
  // True when the posture comes within `margin` of an obstacle: the arm's capsules (and then
  // also when the arm goes into the body), or all the others (the body under an arm layer, and
  // then also when the other arm goes into the body).
  enum class Parts { Arm, AllButArm };
  bool collides(const Vec3& root, const Quat* pose, const std::vector<Box>& obstacles, double margin, Side side,
                Scratch& scratch, Parts parts = Parts::Arm) const;
  Vec3 grip_point(const Vec3& root, const Quat* pose, Side side) const;

  ArmOffsets arm_offsets(Side side, const Quat* base_pose, const Quat* layered_pose) const;
  void apply_arm_offsets(Side side, const ArmOffsets& offsets, const Quat* base_pose,
                         Quat* out_pose) const;  // base_pose and out_pose may be the same
  // Turns the spine by `angle` about a world axis, spread evenly over its joints.
  void turn_spine(const Vec3& root, Quat* pose, const Vec3& axis, double angle) const;

 private:
  const Skeleton& skeleton_;
  const BodyModel& body_;
  ArmChain arms_[2];
  Vec3 grip_[2];
  std::vector<int> spine_;
  std::vector<int> arm_capsules_[2];
  std::vector<CapsulePair> self_pairs_[2];
};

}  // namespace modus
