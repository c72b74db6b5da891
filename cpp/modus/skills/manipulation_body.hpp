// The character as the manipulation skills (reach, displacement, release) see it: the frames
// of a partial motion to lay an arm layer on, the joints a layer moves (one arm, the spine),
// the arm layer as a point of the RRT's space, and the tests of a posture against the world.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "modus/body/arm_ik.hpp"
#include "modus/body/body_model.hpp"
#include "modus/body/self_collision.hpp"
#include "modus/graph/motion_graph.hpp"
#include "modus/motion/database.hpp"
#include "modus/planner/plan_types.hpp"
#include "modus/planner/timed_rrt.hpp"
#include "modus/world/box.hpp"

namespace modus {

class ManipulationBody {
 public:
  ManipulationBody(const Database& db, const MotionGraph& graph, const JointMap& joints, const BodyModel& body);

  const Skeleton& skeleton() const { return db_.skeleton; }
  const ArmChain& arm(Side side) const { return arms_[static_cast<int>(side)]; }
  // The joints the torso avoidance turns, from the hips up.
  const std::vector<int>& spine() const { return spine_; }
  // The grip point (where the hand holds a handle) in the hand joint's frame.
  const Vec3& grip_in_hand(Side side) const { return grip_[static_cast<int>(side)]; }

  // Base motions: frame 0 is the frame before the partial motion, then its frames. A
  // locomotion step (as synthesis makes it), or the pose at a graph node held still.
  Motion step_base(const PlanStep& step, const GroundPose& step_start) const;
  Motion hold_base(int graph_node, const GroundPose& pose, int frames) const;

  // True when the posture comes within `margin` of an obstacle: the arm's capsules (and then
  // also when the arm goes into the body), or all the others (the body under an arm layer).
  enum class Parts { Arm, AllButArm };
  bool collides(const Vec3& root, const Quat* pose, const std::vector<Box>& obstacles, double margin, Side side,
                Parts parts = Parts::Arm) const;
  Vec3 grip_point(const Vec3& root, const Quat* pose, Side side) const;

  // The arm layer as nine numbers: rotation vectors of the shoulder, elbow and wrist
  // relative to the base posture's own.
  RrtConfig arm_offsets(Side side, const Quat* base_pose, const Quat* layered_pose) const;
  void apply_arm_offsets(Side side, const RrtConfig& offsets, const Quat* base_pose,
                         Quat* out_pose) const;  // base_pose and out_pose may be the same
  // Turns the spine by `angle` about a world axis, spread evenly over its joints.
  void turn_spine(const Vec3& root, Quat* pose, const Vec3& axis, double angle) const;

 private:
  const Database& db_;
  const MotionGraph& graph_;
  const BodyModel& body_;
  ArmChain arms_[2];
  Vec3 grip_[2];
  std::vector<int> spine_;
  std::vector<int> arm_capsules_[2];
  std::vector<CapsulePair> self_pairs_[2];
};

}  // namespace modus
