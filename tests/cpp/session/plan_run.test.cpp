// A plan run on the shared character library: the skills come from the registry (a user's
// skill as the built-in ones), the query's start is honoured, and two runs live side by side.
#include "modus/session/plan_run.hpp"

#include <catch2/catch.hpp>

#include "modus/io/report_json.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

// An arm layer stand-in: superimposed on the segment it is planned on, it turns the right
// forearm; it may act once, from locomotion, and leads to the "waved" mode.
class WaveSkill : public Skill {
 public:
  explicit WaveSkill(int joint) : joint_(joint) {}
  std::string name() const override { return "wave"; }
  Composition composition() const override { return Composition::Superimpose; }
  void expand(const SearchNode& n, std::vector<Expansion>& out) override {
    if (n.depth < 3) return;  // only after a few steps of walking
    seen_time_s = std::max(seen_time_s, n.time_s);
    Expansion x;
    x.graph_node = n.graph_node;
    x.pose = n.pose;
    x.cost = 0.01;
    x.step.origin = n.pose;
    out.push_back(x);
  }
  void superimpose(const PlanStep&, LayeredMotion& lm, int first, int last) const override {
    Motion& m = lm.motion;
    for (int f = first; f <= last; ++f)
      m.pose(f)[joint_] = Quat(Eigen::AngleAxisd(1.0, Vec3::UnitY())) * m.pose(f)[joint_];
    layered_first = first, layered_last = last;
  }
  mutable int layered_first = -1, layered_last = -1;
  double seen_time_s = 0.0;

 private:
  int joint_;
};

// Walk, wave once, walk on to the goal: the goal mode is only reached after a wave.
Task wave_task() {
  Task task;
  task.modes = {"locomotion", "waved", "after"};
  task.next = {{0, 1}, {2}, {2}};
  task.skills = {{"locomotion", {0}, 0}, {"wave", {0}, 1}, {"locomotion", {1, 2}, 2}};
  task.goal_mode = 2;
  return task;
}

}  // namespace

TEST_CASE("registry: the built-in skills are registered like any other, and name what a task may use") {
  const SkillRegistry r = builtin_skills();
  CHECK(r.names() == std::vector<std::string>{"locomotion", "reach", "displace", "release"});
  const SceneFile f = test::load_scene("door");
  test::SkillSetup setup(f.scene);
  for (const std::string& name : r.names()) CHECK(r.make(name, setup.context())->name() == name);
  CHECK_THROWS_AS(r.make("fly", setup.context()), std::invalid_argument);
  // A task naming a skill the registry lacks is refused when it is read, naming the field.
  std::string text = test::read_text(test::repo_path("assets/scenes/door.json"));
  text.replace(text.find("\"skill\": \"reach\""), 16, "\"skill\": \"grab\"");
  CHECK_THAT(test::input_error_of([&] { read_scene_file(text, "door.json", r.names()); }),
             Catch::Contains("task.skills[1].skill") && Catch::Contains("'grab' is not a skill of this build"));
}

TEST_CASE("registry: a user's skill, superimposed, lies on the segment it was planned on") {
  const SceneFile f = test::load_scene("obstacles");
  SkillRegistry registry = builtin_skills();
  const int forearm = test::character().skeleton().find("RightForeArm");
  WaveSkill* wave = nullptr;
  registry.add("wave", [&](const SkillContext&) {
    auto w = std::make_unique<WaveSkill>(forearm);
    wave = w.get();
    return w;
  });
  PlanRun run(test::default_session().character_library(), f.scene, wave_task(), registry, test::request_for(f, 1));
  while (!run.run(1e9)) {
  }
  const PlanReport o = run.report();
  REQUIRE(o.result.success);
  REQUIRE(wave != nullptr);
  // The wave comes between steps of walking, and its layer covers exactly the appended step
  // before it.
  REQUIRE(o.modes.size() == 3);
  CHECK(o.modes == std::vector<std::string>{"locomotion", "waved", "after"});
  REQUIRE(wave->layered_first > 0);
  CHECK(o.mode_frames.at("waved") == wave->layered_last - wave->layered_first + 1);
  for (int f2 = wave->layered_first; f2 <= wave->layered_last; ++f2) CHECK(o.step_of_frame[f2] >= 0);
  CHECK(o.collisions.frames_in_collision == 0);
  // Tree nodes carry the motion's time: three or more steps of walking take over a second.
  CHECK(wave->seen_time_s > 1.0);
  CHECK(wave->seen_time_s < o.duration_s);
}

TEST_CASE("query: a start that differs from the scene file's is where the motion begins") {
  PlanningSession& s = test::default_session();
  const SceneFile f = test::load_scene("obstacles");
  test::use_scene(s, f);
  for (const GroundPose start : {GroundPose{6.0, 2.0, deg_to_rad(-90.0)}, GroundPose{2.0, 8.5, deg_to_rad(135.0)}}) {
    PlanRequest r = test::request_for(f, 2);
    r.query.start.pose = start;
    const PlanReport& o = s.plan(r);
    INFO(o.result.reason);
    REQUIRE(o.result.success);
    const GroundPose first = o.motion.ground(0);
    CHECK(std::abs(first.x - start.x) < 1e-9);
    CHECK(std::abs(first.z - start.z) < 1e-9);
    CHECK(std::abs(wrap_angle(first.heading - start.heading)) < 1e-9);
    CHECK(o.goal_error_m <= f.query.goal.radius);
    CHECK(o.collisions.frames_in_collision == 0);
  }
  SECTION("and so is a graph node it names; a node the graph lacks is refused") {
    PlanRequest r = test::request_for(f, 1);
    r.query.start.graph_node = 3;
    const PlanReport& o = s.plan(r);
    CHECK(o.result.start_node == 3);
    r.query.start.graph_node = static_cast<int>(test::character().graph().nodes.size());
    CHECK_THAT(test::input_error_of([&] { s.plan(r); }), Catch::Contains("not in the motion graph"));
  }
}

TEST_CASE("two plan runs on one library, side by side, give the plans each gives alone") {
  const auto character = test::default_session().character_library();
  const SkillRegistry registry = builtin_skills();
  const SceneFile door = test::load_scene("door"), field = test::load_scene("obstacles");
  auto alone = [&](const SceneFile& f, uint64_t seed) {
    PlanRun run(character, f.scene, *f.task, registry, test::request_for(f, seed));
    while (!run.run(1e9)) {
    }
    return plan_summary_json(run.report());
  };
  auto untimed = [](nlohmann::json j) {
    j.erase("plan_ms");
    for (auto& k : j["skill_stats"]) k.erase("ms");
    return j;
  };
  const SceneFile field_task{field.scene, field.query, locomotion_task(), ""};
  const nlohmann::json a = untimed(alone(door, 3)), b = untimed(alone(field_task, 5));
  PlanRun first(character, door.scene, *door.task, registry, test::request_for(door, 3));
  PlanRun second(character, field.scene, locomotion_task(), registry, test::request_for(field, 5));
  // Interleaved slices: neither run sees the other's world states, skills or buffers.
  bool done_a = false, done_b = false;
  while (!done_a || !done_b) {
    if (!done_a) done_a = first.run(2.0);
    if (!done_b) done_b = second.run(2.0);
  }
  CHECK(untimed(plan_summary_json(first.report())) == a);
  CHECK(untimed(plan_summary_json(second.report())) == b);
}
