// Our time-parameterised RRT (modus::plan_timed_rrt) run under a wall-clock budget: the
// planner itself stops only after max_iterations, so the problem's `valid` is wrapped to count
// the collision checks and to abandon the search (by an exception) once the budget is spent.
#pragma once

#include <cstdint>

#include "rrt_run.hpp"

namespace modus_bench {

RrtRun run_modus_rrt(const modus::TimedRrtProblem& problem, uint64_t seed, double budget_s,
                     const modus::TimedRrtOptions& options);

}  // namespace modus_bench
