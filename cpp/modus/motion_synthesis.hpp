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

SynthesizedMotion synthesize_plan(const Database& db, const MotionGraph& graph, const PlanResult& plan,
                                  const GroundPose& start);

}  // namespace modus
