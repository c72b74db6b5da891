// Analytic IK for a 7-DOF arm (shoulder 3, elbow 1, wrist 3): the hand joint is put at a
// target position with a target world orientation; the elbow's place on its circle around
// the shoulder-wrist line is the swivel angle, searched for a solution within the joint
// limits and free of collisions.
#pragma once

#include <functional>
#include <vector>

#include "modus/body/joint_map.hpp"
#include "modus/core/side.hpp"
#include "modus/motion/motion.hpp"

namespace modus {

struct ArmChain {
  int shoulder = -1, elbow = -1, wrist = -1;  // joints rotating the upper arm, the forearm, the hand
  double upper = 0, lower = 0;                // bone lengths, metres
  Vec3 upper_dir, lower_dir;                  // bone directions in the shoulder's and the elbow's frames
  Vec3 hinge;                                 // the elbow's axis in its own frame; positive angles flex
  double max_flexion = deg_to_rad(155.0);
  double max_wrist_deviation = deg_to_rad(100.0);
};

// The arm of one side, as the joint map places it. The elbow hinge is estimated from the clips'
// elbow rotations (their mean axis), or, without clips, taken so that flexing brings the
// forearm forward.
ArmChain arm_chain(const Skeleton& skeleton, const JointMap& joints, Side side,
                   const std::vector<const Motion*>& clips = {});

enum class IkStatus { Ok, Unreachable, JointLimit, Collision };
const char* ik_status_name(IkStatus s);

struct ArmIkResult {
  IkStatus status = IkStatus::Unreachable;
  double swivel = 0.0;     // radians; 0 puts the elbow lowest
  double extension = 0.0;  // shoulder-to-wrist distance over the arm's length (1: straight)
  Quat shoulder_local, elbow_local, wrist_local;
};

// One swivel angle. `pose` holds the local rotations of the whole skeleton (the arm's parents
// place the shoulder); the result's rotations replace the arm's three joints.
ArmIkResult solve_arm_ik(const Skeleton& skeleton, const ArmChain& arm, const Vec3& root_position, const Quat* pose,
                         const Vec3& hand_position, const Quat& hand_orientation, double swivel);

// Puts an IK solution's three joint rotations into a posture's local rotations.
void set_arm_pose(const ArmChain& arm, const ArmIkResult& ik, Quat* pose);

// The same with the shoulder's world position and its parent's world rotation given.
ArmIkResult solve_arm_ik_at(const ArmChain& arm, const Vec3& shoulder_position, const Quat& shoulder_parent,
                            const Vec3& hand_position, const Quat& hand_orientation, double swivel);

// Tries swivel angles from `center` outward in `step` increments (both ways, up to `range`) and keeps
// the first within the joint limits for which `collides` (given the whole pose with the arm
// set) is false. Without a solution the status says what stopped every angle. `scratch` is the
// caller's buffer for the trial postures (so that a search per frame allocates nothing).
ArmIkResult solve_arm_ik_search(const Skeleton& skeleton, const ArmChain& arm, const Vec3& root_position,
                                const Quat* pose, const Vec3& hand_position, const Quat& hand_orientation,
                                std::vector<Quat>& scratch, const std::function<bool(const Quat* pose)>& collides = {},
                                double step = deg_to_rad(10.0), double center = 0.0, double range = kPi);

}  // namespace modus
