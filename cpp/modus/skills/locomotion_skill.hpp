// sigma_loc(n, j, alpha): the data-driven locomotion skill. From a node of the motion graph it
// offers every out-edge (up to j of them) in every kept deformation alpha, placed on the floor,
// whose sampled body stays clear of the scene (door leaves as they stand at the node) and
// whose root stays inside the floor bounds.
#pragma once

#include "modus/graph/motion_graph.hpp"
#include "modus/planner/skill.hpp"
#include "modus/planner/task.hpp"
#include "modus/skills/skill_registry.hpp"

namespace modus {

class LocomotionSkill : public Skill {
 public:
  explicit LocomotionSkill(const SkillContext& context);
  std::string name() const override;
  void expand(const SearchNode& node, std::vector<Expansion>& out) override;

 private:
  const MotionGraph& graph_;
  const Scene& scene_;
  WorldStates& worlds_;
  const LocomotionParams& params_;
};

// Registers sigma_loc as "locomotion".
void register_locomotion_skill(SkillRegistry& registry);

// Locomotion only: one mode, the locomotion skill leading back to it. The task of a scene
// without one.
Task locomotion_task();

// One out-edge of a graph node taken from a ground pose, in one of its variants: the step as
// the plan records it, where it ends, and how the body fades in from the previous segment.
struct EdgeMove {
  PlanStep step;
  int to_node;  // the graph node it leads to
  GroundPose end;
  const SegmentTrack* track;
  Vec3 entry_shift;  // the previous root, seen from the segment's first root
  int blend_frames;
  double length_m, duration_s;
  // As a partial motion: costing its length, ending at `end` in `to_node`, its root's path.
  Expansion expansion() const;
};
EdgeMove edge_move(const MotionGraph& graph, const GroundPose& from, int edge, int variant);

// True when the segment's body samples, placed at `origin`, come within the margin of a box.
// `entry_shift` (segment frame) is where the previous root stands relative to the segment's
// first root: synthesis fades the body from there over `blend_frames`, and so does the test.
bool track_collides(const SegmentTrack& track, const GroundPose& origin, const std::vector<Box>& boxes, double margin,
                    const Vec3& entry_shift = Vec3::Zero(), int blend_frames = 0);

}  // namespace modus
