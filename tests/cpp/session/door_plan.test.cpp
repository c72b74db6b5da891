// The paper's door scenarios (Figures 1 and 6) end to end: walk to the door, reach the handle,
// open the door, let go, walk through.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "modus/io/report_json.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

void solve_over_seeds(const std::string& name) {
  const auto own = test::make_default_session();  // its own: the task set here stays here
  PlanningSession& s = *own;
  const SceneFile file = test::load_scene(name);
  test::use_scene(s, file);
  const Door& door = file.scene.doors.at(0);
  int solved = 0;
  const int seeds = 20;
  for (uint64_t seed = 1; seed <= seeds; ++seed) {
    PlanRequest req = test::request_for(file, seed);
    req.budget.time_limit_s = 60.0;  // a budget, not a speed test: bench/ measures speed
    const PlanReport& o = s.plan(req);
    INFO(name << " seed " << seed << ": " << o.result.reason);
    if (!o.result.success) continue;
    solved++;
    // Walking, then one or more rounds of reach, open, let go, each walked on from: as tau allows.
    REQUIRE(o.modes.size() >= 5);
    CHECK(o.modes.front() == "locomotion");
    CHECK(o.modes.back() == "locomotion");
    const Task& task = *file.task;
    for (size_t i = 1; i < o.modes.size(); ++i) {
      const auto& allowed = task.next[task.mode_index(o.modes[i - 1])];
      CHECK(std::find(allowed.begin(), allowed.end(), task.mode_index(o.modes[i])) != allowed.end());
    }
    CHECK(o.collisions.frames_in_collision == 0);
    CHECK(o.collisions.self_collision_frames == 0);
    CHECK(o.contact_frames > 10);
    CHECK(o.hand_target_error_m <= 0.01);
    CHECK(o.goal_error_m <= file.query.goal.radius + 1e-9);
    // The root went through the doorway, and the door was open then; it opened further while held.
    REQUIRE(std::isfinite(o.doors[0].angle_at_passage));
    CHECK(o.doors[0].angle_at_passage > deg_to_rad(10.0));
    CHECK(o.doors[0].max_angle >= o.doors[0].angle_at_passage);
    CHECK(o.doors[0].max_angle <= door.max_angle + 1e-9);
    // The body kept clear of the leaf while it crossed: a clearance, measured.
    REQUIRE(std::isfinite(o.doors[0].clearance_at_passage));
    CHECK(o.doors[0].clearance_at_passage >= 0.0);
    CHECK(o.doors[0].clearance_at_passage < 1.0);
    // The door track: closed until a hand holds it, never closing, still while no hand holds it.
    const std::vector<double>& angle = o.door_angles[0];
    int first_contact = -1;
    for (int f = 0; f < static_cast<int>(o.contact.size()) && first_contact < 0; ++f)
      if (o.contact[f].door == 0) first_contact = f;
    REQUIRE(first_contact >= 0);
    for (int f = 0; f <= first_contact; ++f) CHECK(angle[f] == 0.0);
    for (size_t f = 1; f < angle.size(); ++f) {
      CHECK(angle[f] >= angle[f - 1] - 1e-12);
      if (o.contact[f].door != 0 && o.contact[f - 1].door != 0) CHECK(angle[f] == angle[f - 1]);
    }
    // The summary says the same.
    const nlohmann::json j = plan_summary_json(o);
    CHECK(j["passed_doorway"] == true);
    CHECK(j["self_collisions"] == 0);
  }
  CHECK(solved >= 19);  // at least 95 % of the seeds
}

}  // namespace

TEST_CASE("door (paper Figure 1): solved on at least 95 % of 20 seeds, collision-free, hand on the handle") {
  solve_over_seeds("door");
}

TEST_CASE("door among obstacles (paper Figure 6): solved on at least 95 % of 20 seeds") {
  solve_over_seeds("door_obstacles");
}

TEST_CASE("door: closed, it is a wall: locomotion alone cannot pass it") {
  PlanningSession& s = test::default_session();
  const SceneFile file = test::load_scene("door");
  s.set_scene(file.scene);
  s.set_task(locomotion_task());
  const PlanReport& o = s.plan(test::request_for(file));
  CHECK_FALSE(o.result.success);
  CHECK_THAT(o.result.reason, Catch::Contains("exhausted"));
}
