// sigma_release(s, s') (paper 3.2, 4.1): the hand lets go of the handle and the arm returns to
// the locomotion's own posture, s' being the last frame of the partial motion it lies on: a
// locomotion segment from the node, or the pose held still. The same time-parameterised RRT
// as the reach keeps the arm off the door while it swings back; the torso's avoidance turn
// eases out over the same frames.
#pragma once

#include <vector>

#include "modus/core/easing.hpp"
#include "modus/skills/manipulation_context.hpp"

namespace modus {

class ReleaseSkill : public Skill {
 public:
  explicit ReleaseSkill(const SkillContext& context) : ctx_(context) {}
  std::string name() const override;
  bool can_activate(const SearchNode& node) const override { return ctx_.worlds[node.world].grasp.door >= 0; }
  void expand(const SearchNode& node, std::vector<Expansion>& out) override;
  void superimpose(const PlanStep& step, LayeredMotion& motion, int first, int last) const override;

 private:
  ManipulationContext ctx_;
};

// Registers sigma_release as "release".
void register_release_skill(SkillRegistry& registry);

// The torso turn's share left at frame k of n as the release eases it out.
inline double release_torso_share(int k, int n) {
  const double u = n > 0 ? static_cast<double>(k) / n : 1.0;
  return 1.0 - smoothstep(u);
}

}  // namespace modus
