// sigma_reach(s, s') (paper 3.2): the hand reaches a door's handle while the character walks.
// s is the last locomotion segment of the branch; s' is its last frame with the arm put on
// the handle by analytic IK. A time-parameterised RRT moves the arm from the segment's own
// posture to s' without touching the world while the body underneath walks, first trying the
// arm's change spread smoothly over the frames. The arm layer is superimposed on the segment.
#pragma once

#include <vector>

#include "modus/skills/manipulation_context.hpp"

namespace modus {

// The reach problem on a base motion: from the base's own arm at frame 0 to the IK solution on
// the handle at its last frame. False (with the IK's status) when the handle cannot be held there.
struct ReachProblem {
  TimedRrtProblem rrt;
  ArmIkResult ik;
  Quat hand_in_leaf;
};
bool make_reach_problem(ManipulationContext& ctx, const Motion& base, const std::vector<Box>& obstacles, int door,
                        DoorFace face, double angle, Side side, ReachProblem& out);

class ReachSkill : public Skill {
 public:
  explicit ReachSkill(const SkillContext& context) : ctx_(context) {}
  std::string name() const override;
  Composition composition() const override { return Composition::Superimpose; }
  bool can_activate(const SearchNode& node) const override;
  void expand(const SearchNode& node, std::vector<Expansion>& out) override;
  void superimpose(const PlanStep& step, LayeredMotion& motion, int first, int last) const override;

 private:
  // The doors whose handle the character at this node could reach, with the face it is on.
  std::vector<std::pair<int, DoorFace>> doors_in_reach(const SearchNode& node) const;
  mutable ManipulationContext ctx_;  // superimpose reuses its buffers
};

// Registers sigma_reach as "reach".
void register_reach_skill(SkillRegistry& registry);

}  // namespace modus
