// The arm reach problems of the RRT comparison, on the door scene: the character placed at
// seeded random poses in front of the door's handle and within reach, either standing still
// (a graph node's pose held) or finishing a walking step there (a graph edge placed to end
// there), the arm moving from its own posture to the IK solution on the handle. A blocked
// problem adds a thin box across the eased straight path (the direct path then collides), so a
// real search is needed. Only problems a planner could solve at all are kept: the IK holds the
// handle, the start and the goal are free and the arm is fast enough to get there in time.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "modus/skills/manipulation_context.hpp"
#include "modus/skills/reach_skill.hpp"

namespace modus_bench {

struct ReachCase {
  std::string base_kind;     // "hold" (standing still) or "step" (walking)
  bool blocked = false;      // with the extra box
  bool direct_free = false;  // the eased straight path (try_direct) would already have done
  modus::Side side = modus::Side::Right;
  modus::GroundPose pose;  // the character on the last frame
  int frames = 0;
  std::shared_ptr<const modus::Motion> base;  // problem.rrt.valid refers to it
  modus::ReachProblem problem;
};

// Why drawn poses were not kept.
struct ReachSetStats {
  int drawn = 0;
  int ik_failed = 0;      // make_reach_problem false on both sides
  int too_fast = 0;       // the arm cannot reach the goal in the frames at its speed limit
  int ends_invalid = 0;   // start or goal in collision
  int box_not_found = 0;  // blocked: no box made the direct path collide with free ends
};

// `count` problems of one kind (blocked or not), bases alternating hold / step.
std::vector<ReachCase> make_reach_cases(modus::ManipulationContext& ctx, const modus::MotionGraph& graph, int count,
                                        bool blocked, uint64_t seed, ReachSetStats& stats);

}  // namespace modus_bench
