// Turns a plan (a chain of graph edges placed on the floor) into one continuous whole-body
// motion: segments are placed at their ground poses, and at each transition the pose
// difference to the previous frame fades out over the first frames of the new segment.
#pragma once

#include <vector>

#include "modus/database.hpp"
#include "modus/motion_graph.hpp"
#include "modus/plan_types.hpp"

namespace modus {

struct SynthesizedMotion {
  Motion motion;
  std::vector<int> step_of_frame;  // which plan step made each frame (-1 for the first frame)
};

// Appends the locomotion steps; superimposed steps are left to their skills (see
// superimposed_range).
SynthesizedMotion synthesize_plan(const Database& db, const MotionGraph& graph, const PlanResult& plan,
                                  const GroundPose& start);

// Frames [first, last] of the appended step a superimposed step `s` lies on (the nearest
// appended step before it), or false when there is none.
bool superimposed_range(const SynthesizedMotion& motion, const PlanResult& plan, int s, int& first, int& last);

}  // namespace modus
