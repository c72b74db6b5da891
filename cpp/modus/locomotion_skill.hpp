// sigma_loc(n, j, alpha): the data-driven locomotion skill. From a node of the motion graph it
// offers every out-edge (up to j of them) in every kept deformation alpha, placed on the floor,
// whose sampled body stays clear of the scene; and says where each would stop in the goal.
#pragma once

#include <cstdint>

#include "modus/motion_graph.hpp"
#include "modus/plan_types.hpp"
#include "modus/scene.hpp"
#include "modus/skill.hpp"

namespace modus {

class LocomotionSkill : public Skill {
 public:
  LocomotionSkill(const MotionGraph& graph, const Scene& scene, const PlanRequest& request, int max_children = 0);
  std::string name() const override { return "locomotion"; }
  void expand(const SearchNode& node, std::vector<Expansion>& out) override;

 private:
  const MotionGraph& graph_;
  const Scene& scene_;
  const PlanRequest& request_;
  int max_children_;  // j: out-edges per expansion, 0 for all
};

// The start node the seed picks.
int start_node_for_seed(const MotionGraph& graph, uint64_t seed);

// True when the segment's body samples, placed at `origin`, come within the margin of a box.
// `entry_shift` (segment frame) is where the previous root stands relative to the segment's
// first root: synthesis fades the body from there over `blend_frames`, and so does the test.
bool track_collides(const SegmentTrack& track, const GroundPose& origin, const Scene& scene, double margin,
                    const Vec3& entry_shift = Vec3::Zero(), int blend_frames = 0);

}  // namespace modus
