// A motion skill sigma(pi) -> partial motion: asked by the planner for the partial motions it
// can add at a node of the search tree. Skills are registered by name (skills/skill_registry);
// the planner knows only this interface.
#pragma once

#include <string>
#include <vector>

#include "modus/motion/layered_motion.hpp"
#include "modus/planner/plan_types.hpp"
#include "modus/planner/root_path.hpp"

namespace modus {

// What a skill sees of a search-tree node.
struct SearchNode {
  int mode;
  int graph_node;   // motion-graph node the character's locomotion continues from
  GroundPose pose;  // ground pose of the root at the node
  double g;         // cost so far
  int depth;
  double time_s;          // duration of the motion up to the node
  int world = 0;          // the state of the movable objects (see WorldStates); 0 is the scene's own
  PlanStep step;          // the partial motion that led here (skill -1 at the root)
  GroundPose step_start;  // where that partial motion started
};

// One partial motion a skill offers: where it leaves the character, what it costs, the root's
// way there (for the planner's goal test) and how to rebuild it.
struct Expansion {
  int graph_node;
  GroundPose pose;          // root ground pose at the end
  double cost;              // added to g
  double duration_s = 0.0;  // added to the motion's duration (0 for superimposed layers)
  RootPath path;            // frames 1..n of the root; none (frames 0): the end pose alone
  int world = -1;           // the objects' state it leaves; -1 for unchanged
  PlanStep step;            // edge, variant, origin, frames, layer (skill and mode are set by the planner)
};

// How a skill's partial motion joins the solution: appended after the branch's motion (the
// character moves on), or superimposed on the last appended segment (an arm layer on top of
// walking).
enum class Composition { Append, Superimpose };

class Skill {
 public:
  virtual ~Skill() = default;
  virtual std::string name() const = 0;
  virtual Composition composition() const { return Composition::Append; }
  // Lays the step's layer (an arm moving, the hand on a handle, a door turning) over frames
  // [first, last] of the assembled motion: the segment it was planned on when superimposed,
  // its own frames when appended. `step.layer` holds what the skill recorded.
  virtual void superimpose(const PlanStep&, LayeredMotion&, int /*first*/, int /*last*/) const {}
  // Lambda's fast test, before any expensive work: could the skill act here at all?
  virtual bool can_activate(const SearchNode&) const { return true; }
  // The partial motions from this node; none means null (collisions, unreachable, ...).
  virtual void expand(const SearchNode& node, std::vector<Expansion>& out) = 0;
};

}  // namespace modus
