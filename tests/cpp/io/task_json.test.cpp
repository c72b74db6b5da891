#include "modus/io/task_json.hpp"

#include <catch2/catch.hpp>

#include "modus/core/input_error.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {
const std::vector<std::string> kSkills = {"locomotion", "reach", "open", "release"};
const char* kDoor = R"({"task": {
  "modes": ["locomotion", "reach", "open", "release"],
  "start_mode": "locomotion", "goal_mode": "locomotion",
  "next": {"locomotion": ["locomotion", "reach"], "reach": ["open"], "open": ["release"], "release": ["locomotion"]},
  "skills": [
    {"skill": "locomotion", "from": ["locomotion", "release"], "to": "locomotion"},
    {"skill": "reach", "from": ["locomotion"], "to": "reach"},
    {"skill": "open", "from": ["reach"], "to": "open"},
    {"skill": "release", "from": ["open"], "to": "release"}]}})";

std::string error_of(const std::string& text) {
  return test::input_error_of([&] { parse_task_json(text, "t.json", kSkills); });
}
}  // namespace

TEST_CASE("task: a scene without one is locomotion only") {
  const Task t = parse_task_json(test::read_text(test::repo_path("assets/scenes/corridor.json")), "c", kSkills);
  CHECK(t.modes == std::vector<std::string>{"locomotion"});
  CHECK(t.activated(0) == std::vector<int>{0});
}

TEST_CASE("task: the door task's lambda and tau") {
  const Task t = parse_task_json(kDoor, "t.json", kSkills);
  REQUIRE(t.modes.size() == 4);
  CHECK(t.activated(t.mode_index("locomotion")) == std::vector<int>{0, 1});  // walk on, or reach
  CHECK(t.activated(t.mode_index("reach")) == std::vector<int>{2});          // a reach must open
  CHECK(t.activated(t.mode_index("open")) == std::vector<int>{3});
  CHECK(t.activated(t.mode_index("release")) == std::vector<int>{0});
}

TEST_CASE("task: errors name the field") {
  CHECK_THAT(error_of(R"({"task": {"modes": []}})"), Catch::Contains("'task.modes'"));
  CHECK_THAT(error_of(R"({"task": {"modes": ["a"], "next": {"b": []}, "skills": []}})"),
             Catch::Contains("'task.next.b'"));
  CHECK_THAT(
      error_of(
          R"({"task": {"modes": ["a"], "next": {"a": ["a"]}, "skills": [{"skill": "fly", "from": ["a"], "to": "a"}]}})"),
      Catch::Contains("'task.skills[0].skill' 'fly' is not a skill of this build"));
  CHECK_THAT(
      error_of(
          R"({"task": {"modes": ["a"], "next": {"a": ["z"]}, "skills": [{"skill": "reach", "from": ["a"], "to": "a"}]}})"),
      Catch::Contains("'task.next.a[0]'"));
  CHECK_THAT(error_of(R"({"task": {"modes": ["a", "a"]}})"), Catch::Contains("repeats mode"));
}

TEST_CASE("task: an explicit locomotion task plans as the default") {
  PlanningSession& s = test::default_session();
  s.set_scene(test::load_scene("narrow"));
  const std::string text = test::read_text(test::repo_path("assets/scenes/narrow.json"));
  PlanRequest r;
  r.goal_x = s.scene().goal_x;
  r.goal_z = s.scene().goal_z;
  s.set_task(locomotion_task());
  const long expansions = s.plan(r).result.expansions;
  s.set_task(parse_task_json(text, "narrow.json", s.skill_names()));
  CHECK(s.task().modes.size() == 1);
  const PlanOutcome& o = s.plan(r);
  CHECK(o.result.success);
  CHECK(o.result.expansions == expansions);
  s.set_task(locomotion_task());
}
