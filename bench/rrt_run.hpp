// One planner run on one timed-RRT problem, as the RRT comparison records it, and the checks
// and measures of the per-frame path it returned.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "modus/planner/timed_rrt.hpp"

namespace modus_bench {

struct RrtRun {
  bool success = false;
  bool timed_out = false;              // stopped by the time budget
  double ms = 0.0;                     // wall time of the search
  long checks = 0;                     // calls of the problem's `valid` (collision checks)
  std::vector<modus::RrtConfig> path;  // one configuration per frame, start_frame..goal_frame
};

// A per-frame path is a solution: it runs from the start to the goal over every frame, each
// frame is valid and no coordinate changes by more than max_step between frames.
bool path_solves(const modus::TimedRrtProblem& problem, const std::vector<modus::RrtConfig>& path);

// Length in configuration space: the sum of the per-frame changes' Euclidean norms (radians).
double path_length(const std::vector<modus::RrtConfig>& path);

}  // namespace modus_bench
