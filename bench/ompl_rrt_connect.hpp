// OMPL's RRTConnect on a timed-RRT problem: the state is the configuration with time (in
// frames) as its last coordinate, a state is valid when the problem's `valid` accepts its
// configuration at its time rounded to a frame, and a motion s1 -> s2 is valid only when time
// strictly increases, no coordinate moves faster than max_step per frame, s2 is valid and so
// is every whole frame strictly between (the configuration interpolated linearly). OMPL 1.5's
// RRTConnect checks a goal-tree motion as checkMotion(new state, tree node), i.e. in the
// path's own order (see ompl_direction_probe.hpp, which verifies it on the installed library),
// so the same time-directed validator is right for both trees.
#pragma once

#include <cstdint>

#include "rrt_run.hpp"

namespace modus_bench {

// Seeds OMPL's global random generator and quiets its console (info goes to stdout).
void init_ompl(uint32_t seed);

// One RRTConnect search with its default range, stopped after budget_s; the solution (exact
// ones only) is returned per frame. A run's checks count calls of `valid`; states already
// checked (OMPL checks a goal-tree node again as the end of each motion toward it) are
// answered from a cache and not counted. The time coordinate is time_scale * frame: 1 is time
// in frames; max_step makes one frame weigh as much as the arm may turn in it.
RrtRun run_ompl_rrt_connect(const modus::TimedRrtProblem& problem, uint32_t seed, double budget_s,
                            double time_scale = 1.0);

}  // namespace modus_bench
