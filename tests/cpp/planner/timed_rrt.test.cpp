#include "modus/planner/timed_rrt.hpp"

#include <catch2/catch.hpp>

using namespace modus;

namespace {

// A point in the plane going from (0, 0) at frame 0 to (1, 0) at frame 60, while a wall
// across its way moves: a gap in it slides from y = -0.2 up to y = 0.6 over the frames (the
// straight path meets the wall at frame 30, where the gap is at y = 0.2).
TimedRrtProblem moving_gap_problem() {
  TimedRrtProblem p;
  p.start = Eigen::Vector2d(0.0, 0.0);
  p.goal = Eigen::Vector2d(1.0, 0.0);
  p.start_frame = 0;
  p.goal_frame = 60;
  p.lower = Eigen::Vector2d(-0.5, -1.0);
  p.upper = Eigen::Vector2d(1.5, 1.0);
  p.max_step = 0.06;
  p.valid = [](const RrtConfig& c, int f) {
    const double gap = -0.2 + 0.8 * f / 60.0;
    return !(std::abs(c[0] - 0.5) < 0.05 && std::abs(c[1] - gap) > 0.12);
  };
  return p;
}

void check_path(const TimedRrtProblem& p, const TimedRrtResult& r) {
  REQUIRE(static_cast<int>(r.path.size()) == p.goal_frame - p.start_frame + 1);
  CHECK((r.path.front() - p.start).norm() < 1e-12);
  CHECK((r.path.back() - p.goal).norm() < 1e-12);
  for (size_t k = 0; k < r.path.size(); ++k) CHECK(p.valid(r.path[k], p.start_frame + static_cast<int>(k)));
  CHECK(max_path_step(r.path) <= p.max_step + 1e-9);
}

}  // namespace

TEST_CASE("timed RRT: the eased straight path when it is free") {
  TimedRrtProblem p = moving_gap_problem();
  p.valid = [](const RrtConfig&, int) { return true; };
  Random rng(1);
  const TimedRrtResult r = plan_timed_rrt(p, rng);
  REQUIRE(r.success);
  CHECK(r.direct);
  check_path(p, r);
}

// As OMPL's planner tests: many seeds, a statistical bar.
TEST_CASE("timed RRT: through a moving gap, on at least 95 % of 40 seeds, every path valid at every frame") {
  const TimedRrtProblem p = moving_gap_problem();
  int solved = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    Random rng(seed);
    const TimedRrtResult r = plan_timed_rrt(p, rng);
    if (!r.success) continue;
    solved++;
    CHECK_FALSE(r.direct);
    check_path(p, r);
  }
  CHECK(solved >= 38);
}

TEST_CASE("timed RRT: no path when the speed limit cannot cover the way, or an end is blocked") {
  TimedRrtProblem p = moving_gap_problem();
  p.max_step = 0.01;  // 0.6 in 60 frames: short of the 1.0 to go
  Random rng(1);
  CHECK_FALSE(plan_timed_rrt(p, rng).success);
  p = moving_gap_problem();
  p.valid = [](const RrtConfig& c, int) { return c[0] < 0.9; };  // the goal itself is blocked
  CHECK_FALSE(plan_timed_rrt(p, rng).success);
}
