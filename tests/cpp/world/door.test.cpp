#include "modus/world/door.hpp"

#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace modus;

namespace {

Door door_facing_minus_z(HingeSide hinge, OpenDirection opens) {
  Door d;
  d.center_x = 4.0;
  d.center_z = 4.0;
  d.yaw = kPi;  // the front faces -z
  d.width = 1.2;
  d.hinge = hinge;
  d.opens = opens;
  return d;
}

}  // namespace

TEST_CASE("door: the closed leaf fills the doorway, the handle stands off its front face") {
  const Door d = door_facing_minus_z(HingeSide::Left, OpenDirection::Push);
  // Seen from the front (z < 4, looking toward +z) the left is +x: the hinge is there.
  CHECK(d.hinge_point().x() == Approx(4.6));
  const Box leaf = d.leaf_box(0.0);
  CHECK(leaf.center_x == Approx(4.0));
  CHECK(leaf.center_z == Approx(4.0));
  CHECK(leaf.squared_distance({3.45, 1.0, 4.0}) == Approx(0.0));
  CHECK(leaf.squared_distance({4.0, 1.0, 3.9}) > 0.0);
  const Vec3 h = d.handle_point(0.0);
  CHECK(h.x() == Approx(4.6 - (1.2 - d.handle_offset)));
  CHECK(h.z() == Approx(4.0 - 0.5 * d.thickness - d.handle_depth));  // on the front side
  CHECK(h.y() == Approx(d.handle_height));
  CHECK(front_distance(d, 4.0, 3.0) > 0.0);
  CHECK(front_distance(d, 4.0, 5.0) < 0.0);
}

TEST_CASE("door: push swings the leaf away from the front, pull toward it, about the hinge") {
  for (OpenDirection opens : {OpenDirection::Push, OpenDirection::Pull})
    for (HingeSide hinge : {HingeSide::Left, HingeSide::Right}) {
      const Door d = door_facing_minus_z(hinge, opens);
      const Vec3 open = d.handle_point(deg_to_rad(90.0));
      const double side = front_distance(d, open.x(), open.z());
      CHECK((opens == OpenDirection::Push ? side < -0.5 : side > 0.5));
      for (double deg : {0.0, 30.0, 75.0, 100.0}) {
        const double a = deg_to_rad(deg);
        // The handle keeps its distance from the hinge; the leaf's turn maps the closed leaf on the open one.
        const Vec3 hinge_to_handle = d.handle_point(a) - d.hinge_point();
        const Vec3 closed = d.handle_point(0.0) - d.hinge_point();
        CHECK(Vec3(hinge_to_handle.x(), 0, hinge_to_handle.z()).norm() ==
              Approx(Vec3(closed.x(), 0, closed.z()).norm()));
        CHECK((d.leaf_turn(a) * d.hinge_to_edge() - d.leaf_direction(a)).norm() < 1e-9);
        CHECK((d.leaf_turn(a) * d.front() - d.leaf_front(a)).norm() < 1e-9);
        CHECK(d.angle_toward(d.hinge_point() + 0.8 * d.leaf_direction(a)) == Approx(a).margin(1e-9));
      }
    }
}

TEST_CASE("door scene JSON: doors are read with their fields, and bad ones named") {
  const Scene s = test::load_scene("door").scene;
  REQUIRE(s.doors.size() == 1);
  CHECK(s.doors[0].width == Approx(1.2));
  CHECK(s.doors[0].hinge == HingeSide::Left);
  CHECK(s.doors[0].opens == OpenDirection::Push);
  const std::string base = R"({"start":{"position":[0,0]},"goal":{"position":[1,1]},"doors":[)";
  CHECK_THAT(test::input_error_of([&] { test::parse_scene(base + R"({"center":[0,0],"hinge":"up"}]})", "s.json"); }),
             Catch::Contains("doors[0].hinge") && Catch::Contains("'left', 'right'"));
  CHECK_THAT(test::input_error_of([&] { test::parse_scene(base + R"({"center":[0,0],"width":-1}]})", "s.json"); }),
             Catch::Contains("doors[0].width"));
  CHECK_THAT(
      test::input_error_of([&] { test::parse_scene(base + R"({"center":[0,0],"handle_offset":2}]})", "s.json"); }),
      Catch::Contains("doors[0].handle_offset"));
  CHECK_THAT(test::input_error_of([&] { test::parse_scene(base + R"({"width":1}]})", "s.json"); }),
             Catch::Contains("doors[0].center") && Catch::Contains("missing"));
}
