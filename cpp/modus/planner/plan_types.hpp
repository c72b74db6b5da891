// The planning problem and its answer, kept apart from the planner (as OMPL keeps its
// ProblemDefinition apart from Planner): what is asked, the budgets, and what comes back.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "modus/core/math.hpp"

namespace modus {

struct PlanProgress {
  long expansions = 0;
  long frontier = 0;
  double best_distance_m = 0.0;  // closest the search has come to the goal
  double elapsed_ms = 0.0;
  int solutions = 0;
};

struct PlanRequest {
  GroundPose start;
  double goal_x = 0, goal_z = 0, goal_radius = 0.25;
  uint64_t seed = 1;  // picks the graph node (the phase of the gait) the character starts in
  // Budgets, all honoured within a few milliseconds.
  double time_limit_s = 10.0;
  long max_expansions = 500000;
  std::function<bool()> cancelled;  // polled; true stops the search
  // Anytime: keep searching after the first solution, up to this many, while budget remains.
  int max_solutions = 1;
  // Progress: called about every progress_interval_ms with the state of the search.
  std::function<void(const PlanProgress&)> progress;
  double progress_interval_ms = 100.0;

  double heuristic_weight = 2.0;  // f = g + w h; above 1 trades optimality for speed
  // Each change of mode still ahead (tau's fewest steps from the node's mode to the goal's)
  // adds this to h: an estimate of what a manipulation costs, which also lets branches that
  // got further through the task go first.
  double mode_change_cost_m = 0.5;
  double collision_margin_m = 0.03;  // clearance kept in the search, so the per-frame check passes
  double bounds_margin_m = 0.3;      // the root keeps this far inside the floor bounds
  double closed_cell_m = 0.1;        // duplicate states: same mode and node, same cell, same heading bin
  double closed_heading_deg = 10.0;
  double floor_cell_m = 0.1;     // grid of the walking-distance heuristic
  bool use_deformations = true;  // expand the deformed variants of each segment (sigma_loc's alpha)
  // Grid culling (paper 4.1): at most this many tree nodes per floor cell of this size; 0 is
  // no culling. Fewer nodes per cell spread the search (exploration), more let it dig into
  // one region (exploitation); narrow passages want more.
  double cull_cell_m = 0.5;
  int cull_max_nodes = 40;
};

// One partial motion of a plan, produced by one skill.
struct PlanStep {
  int skill = -1;             // index into the planner's skill set
  int mode = 0;               // the mode the step leads to
  int edge = -1;              // graph edge the step's frames come from; -1 with frames > 0 holds the pose
  int variant = 0;            // locomotion: 0 the original segment, k > 0 its deformation k - 1
  GroundPose origin;          // world ground pose of the step's first frame (a transition's entry included)
  int frames = 0;             // frames the step adds (the last locomotion step may stop early)
  bool superimposed = false;  // laid over the previous appended step instead of adding frames
  int payload = -1;           // the skill's own reference to what it planned (non-locomotion skills)
};

// The search tree, for pictures (paper Figure 3): ground projections at both ends of every
// partial motion.
struct PlanTreeNode {
  int parent;
  int mode;
  int skill;
  double x0, z0, x1, z1;
  double heading1;  // at the end
};

struct Solution {
  std::vector<PlanStep> steps;
  double cost = 0.0;
};

// What one skill of the set did in a search.
struct SkillStats {
  std::string name;
  long calls = 0;     // expansions asked of it
  long children = 0;  // partial motions it returned
  double ms = 0.0;    // time spent in it
};

struct PlanResult {
  bool success = false;
  std::string reason;  // why not, when !success
  int start_node = -1;
  std::vector<PlanStep> steps;      // the best solution
  std::vector<Solution> solutions;  // all found, best first
  long expansions = 0;
  long tree_nodes = 0;
  long culled_nodes = 0;
  long frontier_max = 0;
  long skill_calls = 0;          // expansions asked of skills (after lambda's test)
  long activation_refusals = 0;  // skills lambda's fast test kept from running
  double plan_ms = 0.0;
  double best_distance_m = 0.0;  // closest the search came to the goal
  std::vector<PlanTreeNode> tree;
  std::vector<SkillStats> skills;  // per skill of the task, in its order
};

}  // namespace modus
