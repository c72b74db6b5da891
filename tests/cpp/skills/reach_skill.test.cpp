#include "modus/skills/reach_skill.hpp"

#include <catch2/catch.hpp>

#include "modus/synthesis/motion_synthesis.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

// A door whose front faces the character (at the origin, facing +z), placed so that its handle
// is at (x, y, z); the door stands closed.
Scene scene_with_handle(double x, double y, double z) {
  Scene s;
  Door d;
  d.yaw = kPi;
  d.width = 1.0;
  d.handle_height = y;
  // handle = hinge + (width - offset) * (-x axis) + (thickness / 2 + depth) * (-z)
  const double hinge_x = x + (d.width - d.handle_offset);
  d.center_x = hinge_x - 0.5 * d.width;
  d.center_z = z + 0.5 * d.thickness + d.handle_depth;
  d.name = "doors[0]";
  s.doors.push_back(d);
  return s;
}

struct Outcome {
  int tried = 0, solved = 0, direct = 0;
};

// Reaches for the handle from the pose held still at several graph nodes (gait phases), with
// either hand; a success is a valid time-parameterised path ending with the grip on the handle.
void reach_from_nodes(const Scene& scene, const std::vector<Box>& extra, Outcome& out) {
  const CharacterLibrary& character = test::character();
  const ManipulationBody& body = character.manipulation_body();
  for (int node = 0; node < static_cast<int>(character.graph().nodes.size()); node += 3) {
    test::SkillSetup setup(scene, static_cast<uint64_t>(node + 1));
    ManipulationContext ctx(setup.context());
    const Motion base = hold_base(character.database(), character.graph(), node, GroundPose{}, 40);
    std::vector<Box> obstacles = setup.worlds.obstacles(0);
    obstacles.insert(obstacles.end(), extra.begin(), extra.end());
    out.tried++;
    bool ok = false;
    for (Side side : {Side::Left, Side::Right}) {
      ReachProblem problem;
      if (!make_reach_problem(ctx, base, obstacles, 0, DoorFace::Front, 0.0, side, problem)) continue;
      const TimedRrtResult r = plan_timed_rrt(problem.rrt, ctx.rng);
      if (!r.success) continue;
      // The last frame's arm as planned puts the grip on the handle; every frame is clear.
      const int n = base.frames() - 1;
      std::vector<Quat> pose(base.pose(n), base.pose(n) + base.joint_count);
      body.apply_arm_offsets(side, r.path.back(), base.pose(n), pose.data());
      CHECK((body.grip_point(base.root_positions[n], pose.data(), side) - scene.doors[0].handle_point(0.0)).norm() <
            1e-3);
      for (int f = 0; f <= n; ++f) CHECK(problem.rrt.valid(r.path[f], f));
      CHECK(max_path_step(r.path) <= problem.rrt.max_step + 1e-9);
      out.direct += r.direct;
      ok = true;
      break;
    }
    out.solved += ok;
  }
}

}  // namespace

// As OMPL's planner tests: many problems, a statistical bar.
TEST_CASE("reach: the hand gets onto handles placed around the character, on at least 95 % of tries") {
  Outcome all;
  for (double x : {-0.2, -0.1, 0.0, 0.1, 0.2})
    for (double z : {0.3, 0.38})
      for (double y : {0.95, 1.05, 1.15}) reach_from_nodes(scene_with_handle(x, y, z), {}, all);
  INFO("solved " << all.solved << " of " << all.tried << ", " << all.direct << " by the eased straight path");
  CHECK(all.tried >= 250);
  CHECK(all.solved >= 0.95 * all.tried);
}

TEST_CASE("reach: around a bar in the way the RRT finds a way where the straight path is blocked") {
  Outcome all;
  for (double x : {-0.15, 0.0, 0.15}) {
    // A bar across the front of the body at hip height, between the hanging hand and the handle.
    Box bar;
    bar.center_x = x;
    bar.center_z = 0.24;
    bar.half_x = 0.12;
    bar.half_z = 0.02;
    bar.height = 0.85;
    bar.name = "bar";
    reach_from_nodes(scene_with_handle(x, 1.05, 0.34), {bar}, all);
  }
  INFO("solved " << all.solved << " of " << all.tried << ", " << all.direct << " by the eased straight path");
  CHECK(all.solved >= 0.9 * all.tried);
  CHECK(all.direct < all.solved);  // the search did real work
}
