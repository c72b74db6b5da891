// The question a plan answers, apart from the environment (the Scene), the budget and the
// search's tuning, as OMPL keeps its ProblemDefinition apart from the planner: where the
// character starts and where it is to go.
#pragma once

#include "modus/core/math.hpp"

namespace modus {

struct StartState {
  GroundPose pose;      // the root's ground pose
  int graph_node = -1;  // the motion-graph node (gait phase) to go on from; -1: the plan's seed picks one
};

struct Goal {
  double x = 0, z = 0;
  double radius = 0.25;  // the ground-projected root must come to within it
};

struct PlanQuery {
  StartState start;
  Goal goal;
};

}  // namespace modus
