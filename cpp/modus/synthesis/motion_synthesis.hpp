// Turns a plan (a chain of graph edges placed on the floor) into one continuous whole-body
// motion: segments are placed at their ground poses, and at each transition the pose
// difference to the previous frame fades out over the first frames of the new segment.
#pragma once

#include <vector>

#include "modus/graph/motion_graph.hpp"
#include "modus/motion/database.hpp"
#include "modus/planner/plan_types.hpp"

namespace modus {

struct SynthesizedMotion {
  Motion motion;
  std::vector<int> step_of_frame;  // which plan step made each frame (-1 for the first frame)
};

// Appends the steps' frames after the start node's frame placed at the plan's start; the layers
// of superimposed steps are left to their skills (see layer_range).
SynthesizedMotion synthesize_plan(const Database& db, const MotionGraph& graph, const PlanResult& plan);

// The source frame of a graph node, placed at a ground pose: where a partial motion ending at
// the node leaves the character.
Motion node_frame(const Database& db, const MotionGraph& graph, int graph_node, const GroundPose& pose);

// Appends the frames of one step after the last frame of `out`: the graph edge's segment
// faded in from that frame, or (edge -1) that frame held.
void append_step_frames(const Database& db, const MotionGraph& graph, const PlanStep& step, Motion& out);

// A partial motion's base, as the skills that lay layers on it see it (frame 0 is the frame
// before the partial motion): a locomotion step as synthesis makes it, or the pose at a graph
// node held still for `frames`.
Motion step_base(const Database& db, const MotionGraph& graph, const PlanStep& step, const GroundPose& step_start);
Motion hold_base(const Database& db, const MotionGraph& graph, int graph_node, const GroundPose& pose, int frames);

// The frames a step's layer goes on: its own when appended; when superimposed, those of the
// appended step it lies on (the nearest before it). False when there are none.
bool layer_range(const SynthesizedMotion& motion, const PlanResult& plan, int s, int& first, int& last);

}  // namespace modus
