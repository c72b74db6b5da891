// What the manipulation skills (reach, displacement, release) share for one plan: the body,
// the scene and its changing state, their parameters, a seeded random stream for their RRTs,
// and how a hand grips a door's handle.
#pragma once

#include <memory>
#include <vector>

#include "modus/core/random.hpp"
#include "modus/planner/plan_types.hpp"
#include "modus/planner/skill.hpp"
#include "modus/planner/timed_rrt.hpp"
#include "modus/skills/manipulation_body.hpp"
#include "modus/world/scene.hpp"
#include "modus/world/world_state.hpp"

namespace modus {

struct ManipulationParams {
  double reach_distance_m = 0.9;    // lambda: the handle within this of the root, on the floor plan
  double arm_speed_rad_s = 5.0;     // no arm joint turns faster (the RRT's speed limit)
  double door_speed_deg_s = 110.0;  // the fastest the hand swings a door
  double arm_margin_m = 0.015;      // clearance of the arm from obstacles
  double body_margin_m = 0.01;      // of the whole body, tested at every frame
  int open_hold_frames = 60;        // standing still while opening, at most
  int release_hold_frames = 30;     // standing still while letting go
  double min_opening_deg = 3.0;     // a displacement must open the door at least this much
  double torso_max_deg = 12.0;      // torso avoidance (paper 3.3): the largest spine turn
  double torso_step_deg = 0.4;      // its change per frame
  double torso_near_m = 0.3;        // it turns away when the leaf comes this near the chest
  double swivel_step_deg = 10.0;
  // The arm RRT's effort per partial motion: a skill that cannot move the arm soon gives the
  // search back to other branches (which are many) rather than insisting on this one.
  int rrt_iterations = 300;
};

// How a hand holds a handle: the hand's world orientation and the wrist's target position.
struct GripTarget {
  Quat hand;
  Vec3 wrist;
  Vec3 handle;
};

class ManipulationContext {
 public:
  ManipulationContext(const ManipulationBody& body, const Scene& scene, WorldStates& worlds, const PlanRequest& request,
                      ManipulationParams params = {})
      : body(body), scene(scene), worlds(worlds), request(request), params(params), rng(request.seed ^ 0x5eedULL) {}

  const ManipulationBody& body;
  const Scene& scene;
  WorldStates& worlds;
  const PlanRequest& request;
  const ManipulationParams params;
  Random rng;

  double fps() const { return fps_; }
  // An arm RRT problem over frames 0..frames of a base motion, from one layer configuration to
  // another, sampled within 0.8 rad around both, at the arm's speed limit (validity: the caller's).
  TimedRrtProblem arm_problem(const RrtConfig& start, const RrtConfig& goal, int frames) const {
    TimedRrtProblem p;
    p.start = start;
    p.goal = goal;
    p.start_frame = 0;
    p.goal_frame = frames;
    p.lower = start.cwiseMin(goal).array() - 0.8;
    p.upper = start.cwiseMax(goal).array() + 0.8;
    p.max_step = params.arm_speed_rad_s / fps();
    return p;
  }
  TimedRrtOptions rrt_options() const {
    TimedRrtOptions o;
    o.max_iterations = params.rrt_iterations;
    return o;
  }
  void set_fps(double fps) { fps_ = fps; }
  // What standing still costs the search: half a metre a second.
  static double standing_cost(double seconds) { return 0.5 * seconds; }
  // Where a manipulation may go on from a node: standing still for `hold_frames`, then along each out-edge of its graph
  // node in its original form that stays inside the floor and clear of `obstacles` by `margin`.
  std::vector<Expansion> moves_from(const SearchNode& node, const MotionGraph& graph, int hold_frames,
                                    const std::vector<Box>& obstacles, double margin) const;
  // The grip on a door's handle at an angle, for a hand orientation given relative to the leaf.
  GripTarget grip(int door, double angle, const Quat& hand_in_leaf, Side side) const;
  // Where the torso avoidance turns the spine: about the axis that moves the chest away from
  // the leaf, when the leaf is near. Returns the new angle; `axis` is set.
  double torso_turn(const Vec3& root, const Quat* pose, const Box& leaf, double previous, Vec3& axis) const;

 private:
  double fps_ = 60.0;
};

}  // namespace modus
