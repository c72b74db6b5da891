// A time-parameterised bidirectional RRT (paper 3.2): paths through configuration x time from
// a start configuration at one frame to a goal configuration at a later frame, where time only
// moves forward and no coordinate changes faster than a speed limit, so that an arm can avoid
// the world while the body under it keeps walking. The configuration space and what is valid
// are the caller's; the planner knows nothing of arms.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "modus/core/random.hpp"

namespace modus {

// A configuration: up to 16 numbers kept inline (no heap allocation, which costs most in
// WebAssembly), of any size up to that.
using RrtConfig = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 16, 1>;

struct TimedRrtProblem {
  RrtConfig start, goal;
  int start_frame = 0, goal_frame = 0;
  RrtConfig lower, upper;  // where to sample
  double max_step = 0.05;  // largest change of any coordinate per frame
  std::function<bool(const RrtConfig& config, int frame)> valid;
};

struct TimedRrtOptions {
  int max_iterations = 1500;
  double goal_bias = 0.1;
  int max_extend_frames = 6;  // how far in time one extension may reach
  int shortcut_rounds = 40;
  bool try_direct = true;  // first the eased straight path: the arm's change spread over the frames
};

struct TimedRrtResult {
  bool success = false;
  bool direct = false;          // the eased straight path was free
  std::vector<RrtConfig> path;  // one configuration per frame, start_frame..goal_frame
  int iterations = 0;
  int tree_nodes = 0;
  long checks = 0;  // calls of `valid`
};

TimedRrtResult plan_timed_rrt(const TimedRrtProblem& problem, Random& rng, const TimedRrtOptions& options = {});

// The eased straight path: start + (goal - start) * smoothstep, one configuration per frame.
std::vector<RrtConfig> eased_path(const RrtConfig& start, const RrtConfig& goal, int frames);

// Largest per-frame change of any coordinate along a per-frame path.
double max_path_step(const std::vector<RrtConfig>& path);

}  // namespace modus
