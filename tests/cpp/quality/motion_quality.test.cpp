// The independent per-frame checks of a finished motion.
#include "modus/quality/motion_quality.hpp"

#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace modus;

TEST_CASE("the per-frame collision check sees a box put in the way") {
  PlanningSession& s = test::default_session();
  SceneFile open = test::load_scene("obstacles");
  open.scene.boxes.clear();
  test::use_scene(s, open);
  const PlanReport& o = s.plan(test::request_for(open, 3));
  REQUIRE(o.result.success);
  CHECK(o.collisions.frames_in_collision == 0);
  // A box across the middle of the planned path: the independent check must count it.
  const GroundPose mid = o.path[o.path.size() / 2];
  Box b;
  b.center_x = mid.x;
  b.center_z = mid.z;
  b.half_x = b.half_z = 0.3;
  b.height = 1.0;
  b.name = "probe";
  Scene blocked = open.scene;
  blocked.boxes.push_back(b);
  const CollisionReport r = check_collisions(s.character().database().skeleton, s.character().joints(),
                                             s.character().body(), blocked, o.motion);
  CHECK(r.frames_in_collision > 10);
  CHECK(r.first_box == "probe");
}

TEST_CASE("the per-frame collision check sees door leaves where their tracks put them") {
  PlanningSession& s = test::default_session();
  const SceneFile door = test::load_scene("door");
  test::use_scene(s, door);
  const PlanReport& o = s.plan(test::request_for(door, 1));
  REQUIRE(o.result.success);
  const CharacterLibrary& c = s.character();
  CHECK(check_collisions(c.skeleton(), c.joints(), c.body(), door.scene, o.motion, o.door_angles).frames_in_collision ==
        0);
  // The same motion with the door left shut: the body walks through the leaf.
  const CollisionReport shut = check_collisions(c.skeleton(), c.joints(), c.body(), door.scene, o.motion);
  CHECK(shut.frames_in_collision > 5);
  CHECK(shut.first_box == "doors[0]");
  s.set_task(locomotion_task());
}
