// sigma_disp (paper 3.3): the hand holds a door's handle and follows it along the hinge arc,
// with IK at every frame, while the character walks on (a locomotion segment from the node)
// or stands still. The door opens as far as it can each frame: the most it may turn in the
// frame, or less, until the hand would lose the handle or the body would touch the leaf or
// itself. Meanwhile the torso avoidance turns the spine away from the leaf. The partial motion
// says how far the door got.
#pragma once

#include <vector>

#include "modus/skills/manipulation_context.hpp"

namespace modus {

struct DisplacementLayer;

class DisplacementSkill : public Skill {
 public:
  explicit DisplacementSkill(const SkillContext& context) : ctx_(context) {}
  std::string name() const override;
  bool can_activate(const SearchNode& node) const override;
  void expand(const SearchNode& node, std::vector<Expansion>& out) override;
  void superimpose(const PlanStep& step, LayeredMotion& motion, int first, int last) const override;

 private:
  // Follows the handle over a base motion; the number of frames it held on (0..n).
  int follow(const SearchNode& node, const Motion& base, bool may_stop_early, DisplacementLayer& rec,
             std::vector<Quat>& last_pose);
  mutable ManipulationContext ctx_;  // superimpose reuses its buffers
};

// Registers sigma_disp as "displace".
void register_displacement_skill(SkillRegistry& registry);

}  // namespace modus
