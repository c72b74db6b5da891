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

std::optional<Task> task_of(const std::string& text) {
  const JsonDocument doc(text, "t.json");
  return read_task(JsonFields(doc), kSkills);
}

std::string error_of(const std::string& text) {
  return test::input_error_of([&] { task_of(text); });
}
}  // namespace

TEST_CASE("task: a scene without one has none (the session plans locomotion only)") {
  CHECK_FALSE(task_of(test::read_text(test::repo_path("assets/scenes/corridor.json"))));
  const Task t = locomotion_task();
  CHECK(t.modes == std::vector<std::string>{"locomotion"});
  CHECK(t.activated(0) == std::vector<int>{0});
}

TEST_CASE("task: the door task's lambda and tau") {
  const Task t = *task_of(kDoor);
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
  CHECK_THAT(error_of("{\"task\": {\n\"modes\": [\"a\",\n 3]}}"), Catch::StartsWith("t.json:3: field 'task.modes[1]'"));
}

TEST_CASE("task: an explicit locomotion task plans as the default") {
  PlanningSession& s = test::default_session();
  const SceneFile f = test::load_scene("narrow");
  s.set_scene(f.scene);
  s.set_task(locomotion_task());
  const PlanRequest r = test::request_for(f);
  const long expansions = s.plan(r).result.expansions;
  const std::string text = test::read_text(test::repo_path("assets/scenes/narrow.json"));
  s.set_task(*read_scene_file(text, "narrow.json", s.skills().names()).task);
  CHECK(s.task().modes.size() == 1);
  const PlanReport& o = s.plan(r);
  CHECK(o.result.success);
  CHECK(o.result.expansions == expansions);
  s.set_task(locomotion_task());
}
