// What a plan is made of and what the search answers: the partial motions of a solution, the
// search tree for pictures, and the search's figures. The question is in plan_query.hpp, the
// limits in plan_budget.hpp, the tuning in search_params.hpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "modus/core/math.hpp"

namespace modus {

// What a skill keeps of one of its partial motions to lay its layer later (an arm's path, the
// door's angles): a type of the skill's own, travelling with the step.
struct SkillLayer {
  virtual ~SkillLayer() = default;
};

// One partial motion of a plan, produced by one skill.
struct PlanStep {
  int skill = -1;             // index into the task's skills
  int mode = 0;               // the mode the step leads to
  int edge = -1;              // graph edge the step's frames come from; -1 with frames > 0 holds the pose
  int variant = 0;            // locomotion: 0 the original segment, k > 0 its deformation k - 1
  GroundPose origin;          // world ground pose of the step's first frame (a transition's entry included)
  int frames = 0;             // frames the step adds (the last locomotion step may stop early)
  bool superimposed = false;  // laid over the previous appended step instead of adding frames
  std::shared_ptr<const SkillLayer> layer;  // the skill's own record of what it planned; null for none
};

// The search tree, for pictures (paper Figure 3): ground projections at both ends of every
// partial motion.
struct PlanTreeNode {
  int parent;
  int mode;
  int skill;
  bool layered;  // the partial motion lays a layer (an arm's motion) on the character
  int world;     // the state of the movable objects it leaves (see WorldStates)
  double x0, z0, x1, z1;
  double heading1;  // at the end
};

struct Solution {
  std::vector<PlanStep> steps;
  double cost = 0.0;
};

// What one skill of the task did in a search.
struct SkillStats {
  std::string name;
  long calls = 0;     // expansions asked of it
  long children = 0;  // partial motions it returned
  double ms = 0.0;    // time spent in it
};

struct PlanResult {
  bool success = false;
  std::string reason;  // why not, when !success
  GroundPose start;    // where the motion begins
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
