// A* over (motion-graph node, ground pose) from a start pose to a goal region on the floor,
// testing the character's body against the scene along every segment it expands.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "modus/motion_graph.hpp"
#include "modus/scene.hpp"

namespace modus {

struct PlanRequest {
  GroundPose start;
  double goal_x = 0, goal_z = 0, goal_radius = 0.25;
  uint64_t seed = 1;  // picks the graph node (the phase of the gait) the character starts in
  double time_limit_s = 10.0;
  long max_expansions = 500000;
  double heuristic_weight = 2.0;     // f = g + w h; above 1 trades optimality for speed
  double collision_margin_m = 0.03;  // clearance kept in the search, so the per-frame check passes
  double bounds_margin_m = 0.3;      // the root keeps this far inside the floor bounds
  double closed_cell_m = 0.1;        // duplicate states: same node, same cell, same heading bin
  double closed_heading_deg = 10.0;
  double floor_cell_m = 0.1;     // grid of the walking-distance heuristic
  bool use_deformations = true;  // expand the deformed variants of each segment (sigma_loc's alpha)
};

struct PlanStep {
  int edge;           // graph edge taken
  int variant;        // of the edge's segment: 0 the original, k > 0 its deformation k - 1
  GroundPose origin;  // world ground pose of the segment's first frame (the edge's entry included)
  int frames;         // frames of the segment used after its first (the last step may stop early)
};

struct PlanResult {
  bool success = false;
  std::string reason;  // why not, when !success
  int start_node = -1;
  std::vector<PlanStep> steps;
  long expansions = 0;
  long tree_nodes = 0;
  double plan_ms = 0.0;
  double best_distance_m = 0.0;  // closest the search came to the goal
};

// The start node the seed picks.
int start_node_for_seed(const MotionGraph& graph, uint64_t seed);

PlanResult plan_locomotion(const MotionGraph& graph, const Scene& scene, const PlanRequest& request);

// True when the segment's body samples, placed at `origin`, come within the margin of a box.
// `entry_shift` (segment frame) is where the previous root stands relative to the segment's
// first root: synthesis fades the body from there over `blend_frames`, and so does the test.
bool track_collides(const SegmentTrack& track, const GroundPose& origin, const Scene& scene, double margin,
                    const Vec3& entry_shift = Vec3::Zero(), int blend_frames = 0);

}  // namespace modus
