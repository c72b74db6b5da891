// sigma_loc(n, j, alpha): the data-driven locomotion skill. From a node of the motion graph it
// offers every out-edge (up to j of them) in every kept deformation alpha, placed on the floor,
// whose sampled body stays clear of the scene; and says where each would stop in the goal.
#pragma once

#include <cstdint>
#include <memory>

#include "modus/graph/motion_graph.hpp"
#include "modus/planner/plan_types.hpp"
#include "modus/planner/skill.hpp"
#include "modus/world/scene.hpp"
#include "modus/world/world_state.hpp"

namespace modus {

class LocomotionSkill : public Skill {
 public:
  // The door leaves are obstacles as they stand at each node (in `worlds`).
  LocomotionSkill(const MotionGraph& graph, const Scene& scene, const PlanRequest& request, WorldStates& worlds,
                  int max_children = 0);
  // Without skills that change the world: the doors stay closed.
  LocomotionSkill(const MotionGraph& graph, const Scene& scene, const PlanRequest& request, int max_children = 0);
  std::string name() const override { return "locomotion"; }
  void expand(const SearchNode& node, std::vector<Expansion>& out) override;

 private:
  const MotionGraph& graph_;
  const Scene& scene_;
  const PlanRequest& request_;
  std::unique_ptr<WorldStates> own_worlds_;
  WorldStates* worlds_;
  int max_children_;  // j: out-edges per expansion, 0 for all
};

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
  // As a partial motion: costing its length, ending at `end` in `to_node`.
  Expansion expansion() const;
};
EdgeMove edge_move(const MotionGraph& graph, const GroundPose& from, int edge, int variant);

// True when the segment's body samples, placed at `origin`, come within the margin of a box.
// `entry_shift` (segment frame) is where the previous root stands relative to the segment's
// first root: synthesis fades the body from there over `blend_frames`, and so does the test.
bool track_collides(const SegmentTrack& track, const GroundPose& origin, const std::vector<Box>& boxes, double margin,
                    const Vec3& entry_shift = Vec3::Zero(), int blend_frames = 0);

}  // namespace modus
