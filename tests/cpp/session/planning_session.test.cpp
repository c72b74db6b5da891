// Locomotion plans through the session, end to end: the shipped scenes over seeds, the
// independent collision check, and the reasons of unsolvable queries.
#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace modus;

namespace {

PlanRequest request_for(const SceneFile& file, uint64_t seed) {
  PlanRequest r = test::request_for(file, seed);
  r.budget.time_limit_s = 30;
  return r;
}

}  // namespace

// Statistical, as OMPL's planner tests: over 20 seeds (start phases) at least 95 % succeed,
// and every success reaches the goal without a single frame in collision.
TEST_CASE("locomotion plans reach the goal without collisions in the shipped scenes") {
  for (const char* name : {"corridor", "obstacles", "narrow"}) {
    PlanningSession& s = test::default_session();
    const SceneFile file = test::load_scene(name);
    test::use_scene(s, file);
    int solved = 0;
    double slide = 0.0, source_slide = 0.0, source_speed = 0.0;
    for (const Clip& c : s.character().database().clips)
      source_speed = std::max(
          source_speed, measure_quality(s.character().database().skeleton, s.character().foot_slide_meter(), c.motion)
                            .max_joint_speed_mps);
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const PlanReport& o = s.plan(request_for(file, seed));
      INFO(name << " seed " << seed << ": " << o.result.reason);
      if (!o.result.success) continue;
      solved++;
      CHECK(o.collisions.frames_in_collision == 0);
      CHECK(o.goal_error_m <= 0.25);
      CHECK(o.quality.max_root_step_m < 0.05);
      CHECK(o.quality.max_joint_speed_mps < 1.25 * source_speed);  // no pops
      slide += o.quality.foot_slide_mps;
      source_slide += o.source_foot_slide_mps;
      for (const GroundPose& p : o.path) CHECK(s.scene().inside_bounds(p.x, p.z, 0.0));
    }
    INFO(name);
    CHECK(solved >= 19);
    // No more foot sliding than the source frames the plans are made of.
    CHECK(slide <= source_slide);
  }
}

TEST_CASE("unreachable goals fail with a reason, within the limits") {
  PlanningSession& s = test::default_session();
  SceneFile file = test::load_scene("obstacles");
  test::use_scene(s, file);
  Scene& walled = file.scene;
  walled.max_x = walled.max_z = 11.0;  // room outside the pen
  // A closed pen around the goal.
  for (double yaw : {0.0, kPi / 2}) {
    for (double side : {-1.0, 1.0}) {
      Box w;
      w.center_x = 9.0 + (yaw == 0.0 ? 0.0 : side * 0.8);
      w.center_z = 9.0 + (yaw == 0.0 ? side * 0.8 : 0.0);
      w.half_x = 0.9;
      w.half_z = 0.05;
      w.set_yaw(yaw);
      w.height = 2;
      w.name = "pen";
      walled.boxes.push_back(w);
    }
  }
  s.set_scene(walled);
  SECTION("walls around the goal are seen before searching") {
    PlanRequest r = request_for(file, 1);
    r.budget.time_limit_s = 2.0;
    const PlanReport& o = s.plan(r);
    CHECK_FALSE(o.result.success);
    CHECK_THAT(o.result.reason, Catch::Contains("walls separate it from the start"));
    CHECK(o.result.expansions == 0);
  }
  SECTION("a gap too narrow for the body: the search gives up within its time limit") {
    Scene gap = walled;
    // The pen's last wall (x = 9.8, along z from 8.1 to 9.9) made shorter: a 0.42 m slit
    // at its low end, open on the floor grid (which keeps 0.15 m from walls) but too narrow
    // for the body.
    gap.boxes.back().half_x = 0.7;
    gap.boxes.back().center_z = 9.0 + 0.37;
    s.set_scene(gap);
    PlanRequest r = request_for(file, 1);
    r.budget.time_limit_s = 1.0;
    const PlanReport& o = s.plan(r);
    CHECK_FALSE(o.result.success);
    CHECK_FALSE(o.result.reason.empty());
    CHECK(o.result.expansions > 0);  // the grid saw the slit, so the search ran
    CHECK(o.result.plan_ms < 1000 + 100);
  }
  SECTION("goal inside a box") {
    PlanRequest r = request_for(file, 1);
    r.query.goal.x = 2.6;
    r.query.goal.z = 2.4;
    const PlanReport& o = s.plan(r);
    CHECK_FALSE(o.result.success);
    CHECK_THAT(o.result.reason, Catch::Contains("inside boxes[0]"));
  }
  SECTION("expansion limit") {
    s.set_scene(test::load_scene("obstacles").scene);
    PlanRequest r = request_for(file, 1);
    r.budget.max_expansions = 10;
    const PlanReport& o = s.plan(r);
    CHECK_FALSE(o.result.success);
    CHECK(o.result.expansions == 10);
    CHECK_THAT(o.result.reason, Catch::Contains("expansion limit"));
  }
}
