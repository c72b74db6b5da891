// What each manipulation skill (reach, displacement, release) works with in one plan run: the
// character and its manipulation body, the scene and its changing state, the parameters, the
// run's random stream for the arm RRTs, how a hand grips a door's handle, and the buffers its
// per-frame work reuses (one context per skill: nothing is shared between plan runs).
#pragma once

#include <vector>

#include "modus/body/manipulation_body.hpp"
#include "modus/planner/skill.hpp"
#include "modus/planner/timed_rrt.hpp"
#include "modus/skills/skill_registry.hpp"

namespace modus {

// How a hand holds a handle: the hand's world orientation and the wrist's target position.
struct GripTarget {
  Quat hand;
  Vec3 wrist;
  Vec3 handle;
};

class ManipulationContext {
 public:
  explicit ManipulationContext(const SkillContext& context);

  const CharacterLibrary& character;
  const ManipulationBody& body;
  const Scene& scene;
  WorldStates& worlds;
  const SkillParams& params;
  Random& rng;

  double fps() const { return character.fps(); }
  // An arm RRT problem over frames 0..frames of a base motion, from one layer configuration to
  // another, sampled around both, at the arm's speed limit (validity: the caller's).
  TimedRrtProblem arm_problem(const RrtConfig& start, const RrtConfig& goal, int frames) const;
  TimedRrtOptions rrt_options() const;
  double standing_cost(double seconds) const { return params.arm.standing_cost_m_per_s * seconds; }
  // Where a manipulation may go on from a node: standing still for `hold_frames`, then along each
  // out-edge of its graph node in its original form that stays inside the floor and clear of
  // `obstacles` by `margin`.
  std::vector<Expansion> moves_from(const SearchNode& node, int hold_frames, const std::vector<Box>& obstacles,
                                    double margin) const;
  // The motion under a partial motion from `moves_from` (frame 0 the node's own).
  Motion base_of(const Expansion& move, const SearchNode& node) const;
  // The walking segment that led to a node, frame 0 the one before it.
  Motion step_base(const PlanStep& step, const GroundPose& step_start) const;
  // The grip on a door's handle (of one face) at an angle, for a hand orientation given
  // relative to the leaf.
  GripTarget grip(int door, DoorFace face, double angle, const Quat& hand_in_leaf, Side side) const;
  // The arm IK on the synthesised motion: the grip put exactly on its target, the swivel
  // searched finely near the one planned (the synthesised frame differs little from the plan's).
  ArmIkResult regrip(Side side, const Vec3& root, const Quat* pose, const GripTarget& target, double swivel);
  // Where the torso avoidance turns the spine: about the axis that moves the chest away from
  // the leaf, when the leaf is near. Returns the new angle; `axis` is set.
  double torso_turn(const Vec3& root, const Quat* pose, const Box& leaf, double previous, Vec3& axis) const;

  // Buffers for the per-frame work (body tests, IK, postures).
  ManipulationBody::Scratch body_scratch;
  std::vector<Quat> ik_scratch, pose_scratch;
};

}  // namespace modus
