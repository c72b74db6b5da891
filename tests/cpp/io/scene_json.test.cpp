#include "modus/io/scene_json.hpp"

#include <catch2/catch.hpp>

#include "modus/core/input_error.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {
std::string error_of(const std::string& text) {
  return test::input_error_of([&] { test::parse_scene(text, "s.json"); });
}
const char* kMinimal = R"({"start": {"position": [0, 0]}, "goal": {"position": [1, 2]}})";
}  // namespace

TEST_CASE("scene: shipped scenes load") {
  const Scene c = test::load_scene("corridor").scene;
  CHECK(c.boxes.size() == 6);
  const SceneFile o = test::load_scene("obstacles");
  CHECK(o.scene.boxes.size() >= 8);
  CHECK(o.scene.has_bounds);
  CHECK(o.query.start.pose.heading == Approx(kPi / 4));
  CHECK(o.query.start.graph_node == -1);  // the seed picks it
  CHECK_FALSE(o.task);                    // locomotion only
  CHECK(test::load_scene("door").task->modes.size() == 4);
}

TEST_CASE("scene: a wall is a box from 'from' to 'to'") {
  const Scene s =
      test::parse_scene(
          R"({"walls": [{"from": [0, 0], "to": [0, 4], "thickness": 0.2}], "start": {"position": [5, 5]}, "goal": {"position": [6, 6]}})",
          "s.json")
          .scene;
  REQUIRE(s.boxes.size() == 1);
  const Box& w = s.boxes[0];
  CHECK(w.squared_distance({0, 1, 2}) == 0.0);
  CHECK(w.squared_distance({0, 1, 4.05}) == 0.0);
  CHECK(std::sqrt(w.squared_distance({0.5, 1, 2})) == Approx(0.4));
  CHECK(w.squared_distance({0, 1, 4.2}) > 0.0);
  CHECK(w.height == Approx(2.4));
}

TEST_CASE("scene: defaults") {
  const SceneFile f = test::parse_scene(kMinimal, "s.json");
  CHECK(f.query.goal.radius == Approx(0.25));
  CHECK(f.scene.boxes.empty());
  CHECK_FALSE(f.scene.has_bounds);
}

TEST_CASE("scene: errors name the field") {
  CHECK_THAT(error_of("{"), Catch::Contains("s.json:1") && Catch::Contains("invalid JSON"));
  CHECK_THAT(error_of("{\n\"start\": {\n}\n,,}"), Catch::Contains("s.json:4"));
  CHECK_THAT(error_of(R"({"goal": {"position": [1, 2]}})"), Catch::Contains("'start' is missing"));
  CHECK_THAT(error_of(R"({"start": {"position": [0]}, "goal": {"position": [1, 2]}})"),
             Catch::Contains("'start.position'"));
  CHECK_THAT(error_of(R"({"start": {"position": [0, 0]}, "goal": {"position": [1, "x"]}})"),
             Catch::Contains("'goal.position[1]'"));
  CHECK_THAT(
      error_of(
          R"({"boxes": [{"center": [0, 0], "size": [1, -1]}], "start": {"position": [0, 0]}, "goal": {"position": [1, 2]}})"),
      Catch::Contains("'boxes[0].size'"));
  CHECK_THAT(
      error_of(
          R"({"walls": [{"from": [0, 0], "to": [0, 0]}], "start": {"position": [0, 0]}, "goal": {"position": [1, 2]}})"),
      Catch::Contains("'walls[0].to'"));
  CHECK_THAT(
      error_of(
          R"({"bounds": {"min": [0, 0], "max": [0, 5]}, "start": {"position": [0, 0]}, "goal": {"position": [1, 2]}})"),
      Catch::Contains("'bounds'"));
  CHECK_THAT(error_of(R"({"boxes": {}, "start": {"position": [0, 0]}, "goal": {"position": [1, 2]}})"),
             Catch::Contains("'boxes' must be an array"));
  CHECK_THAT(error_of(R"({"start": {"position": [0, 0]}, "goal": {"position": [1, 2], "radius": 0}})"),
             Catch::Contains("'goal.radius'"));
  CHECK_THAT(error_of(R"({"start": {"position": [1e300, 0]}, "goal": {"position": [1, 2]}})"),
             Catch::Contains("out of range"));
}

TEST_CASE("scene: errors name the line of the field, or of the object it is missing from") {
  const std::string text =
      "{\n  \"start\": {\"position\": [0, 0]},\n  \"goal\": {\"position\": [1, 2]},\n"
      "  \"doors\": [\n    {\"center\": [0, 0]},\n    {\"center\": [2, 0],\n"
      "     \"width\": -1}\n  ],\n  \"boxes\": [{\"size\": [1, 1]}]\n}";
  CHECK_THAT(error_of(text), Catch::StartsWith("s.json:9: field 'boxes[0].center' is missing"));
  std::string fixed = text;
  fixed.replace(fixed.find("{\"size\""), 1, "{\"center\": [5, 5], ");
  CHECK_THAT(error_of(fixed), Catch::StartsWith("s.json:7: field 'doors[1].width' must be positive"));
}
