// sigma_disp (paper 3.3): the hand holds a door's handle and follows it along the hinge arc,
// with IK at every frame, while the character walks on (a locomotion segment from the node)
// or stands still. The door opens as far as it can each frame: the most it may turn in the
// frame, or less, until the hand would lose the handle or the body would touch the leaf or
// itself. Meanwhile the torso avoidance turns the spine away from the leaf. The partial motion
// says how far the door got.
#pragma once

#include <vector>

#include "modus/graph/motion_graph.hpp"
#include "modus/planner/skill.hpp"
#include "modus/skills/manipulation_context.hpp"

namespace modus {

struct DisplacementRecord {
  Side side;
  int door;
  Quat hand_in_leaf;
  std::vector<double> angles, swivels, torso;  // per frame 1..n
  std::vector<Vec3> torso_axes;
};

class DisplacementSkill : public Skill {
 public:
  DisplacementSkill(std::shared_ptr<ManipulationContext> ctx, const MotionGraph& graph)
      : ctx_(std::move(ctx)), graph_(graph) {}
  std::string name() const override { return "displace"; }
  bool can_activate(const SearchNode& node) const override;
  void expand(const SearchNode& node, std::vector<Expansion>& out) override;
  void superimpose(const PlanStep& step, LayeredMotion& motion, int first, int last) const override;

 private:
  // Follows the handle over a base motion; the number of frames it held on (0..n).
  int follow(const SearchNode& node, const Motion& base, bool may_stop_early, DisplacementRecord& rec,
             std::vector<Quat>& last_pose);
  std::shared_ptr<ManipulationContext> ctx_;
  const MotionGraph& graph_;
  std::vector<DisplacementRecord> records_;
};

}  // namespace modus
