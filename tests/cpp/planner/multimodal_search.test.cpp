// The planner's mechanisms with test skills: tau keeps mode sequences consistent, lambda's
// fast test gates skills, culling caps nodes per cell, budgets and cancellation stop in time.
#include <catch2/catch.hpp>
#include <chrono>
#include <map>
#include <tuple>

#include "modus/planner/multimodal_planner.hpp"
#include "modus/skills/locomotion_skill.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

// A manipulation stand-in: from wherever it is activated, puts the character at `to`
// (optionally the goal) in one partial motion without moving the body.
class JumpSkill : public Skill {
 public:
  JumpSkill(std::string name, double x, double z, double cost, double radius_from_goal_to_activate = 1e9)
      : name_(std::move(name)), x_(x), z_(z), cost_(cost), radius_(radius_from_goal_to_activate) {}
  std::string name() const override { return name_; }
  void set_goal(double gx, double gz) { gx_ = gx, gz_ = gz; }
  bool can_activate(const SearchNode& n) const override {
    return planar_length(n.pose.x - gx_, n.pose.z - gz_) <= radius_;
  }
  void expand(const SearchNode& n, std::vector<Expansion>& out) override {
    calls++;
    Expansion x;
    x.graph_node = n.graph_node;
    x.pose = {x_, z_, n.pose.heading};  // no frames of its own: the planner tests its end pose for the goal
    x.cost = cost_;
    x.step.origin = n.pose;
    out.push_back(x);
  }
  int calls = 0;

 private:
  std::string name_;
  double x_, z_, cost_, radius_;
  double gx_ = 0, gz_ = 0;
};

// A scene file's query, starting in the graph node the seed picks.
PlanQuery query_for(const SceneFile& f, uint64_t seed) {
  PlanQuery q = f.query;
  q.start.graph_node = start_node_for_seed(test::character().graph(), seed);
  return q;
}

// A search of a scene file's query with the locomotion skill alone.
PlanResult plan_walk(const SceneFile& f, PlanBudget budget = {}, SearchParams params = {}) {
  test::SkillSetup setup(f.scene);
  LocomotionSkill locomotion(setup.context());
  return plan_multimodal({&locomotion}, locomotion_task(), f.scene, query_for(f, 1), std::move(budget), params);
}

std::vector<std::string> mode_sequence(const Task& task, const PlanResult& r) {
  std::vector<std::string> out;
  for (const PlanStep& s : r.steps)
    if (out.empty() || out.back() != task.modes[s.mode]) out.push_back(task.modes[s.mode]);
  return out;
}

// locomotion -> reach -> open -> release -> locomotion, as the door task of paper §4.1.
Task door_like_task(bool reach_may_release_directly) {
  Task t;
  t.modes = {"locomotion", "reach", "open"};
  t.next = {{0, 1}, {2}, {0}};
  if (reach_may_release_directly) t.next[1] = {2, 0};
  t.skills = {{"locomotion", {0}, 0}, {"reach", {0}, 1}, {"open", {1}, 2}, {"release", {1, 2}, 0}};
  return t;
}

// A pen round the goal with a slit too narrow for the body (0.42 m: open on the heuristic's
// floor grid, which keeps 0.15 m from walls): the search can never succeed.
SceneFile hopeless_pen() {
  SceneFile pen = test::load_scene("obstacles");
  pen.scene.boxes.clear();
  pen.scene.max_x = pen.scene.max_z = 11.0;  // room outside the slit
  auto wall = [&](double cx, double cz, double hx, double yaw) {
    Box b;
    b.center_x = cx, b.center_z = cz, b.half_x = hx, b.half_z = 0.05, b.height = 2;
    b.set_yaw(yaw);
    b.name = "pen";
    pen.scene.boxes.push_back(b);
  };
  wall(9.0, 8.2, 0.9, 0), wall(9.0, 9.8, 0.9, 0), wall(8.2, 9.0, 0.9, kPi / 2), wall(9.8, 9.37, 0.7, kPi / 2);
  return pen;
}

}  // namespace

TEST_CASE("tau: a reach is always followed by its manipulation") {
  const SceneFile f = test::load_scene("obstacles");
  test::SkillSetup setup(f.scene);
  LocomotionSkill locomotion(setup.context());
  // Reaching jumps to a free spot half way; opening stays near it; releasing lands in the goal.
  JumpSkill reach("reach", 5.0, 7.6, 0.1), open("open", 5.1, 7.7, 0.1), release("release", 9.0, 9.0, 0.1);
  for (JumpSkill* k : {&reach, &open, &release}) k->set_goal(f.query.goal.x, f.query.goal.z);
  const std::vector<Skill*> skills = {&locomotion, &reach, &open, &release};

  SECTION("with tau as the task says: reach, open, release") {
    const Task task = door_like_task(false);
    const PlanResult r = plan_multimodal(skills, task, f.scene, query_for(f, 1));
    REQUIRE(r.success);
    CHECK(mode_sequence(task, r) == std::vector<std::string>{"reach", "open", "locomotion"});
  }
  SECTION("a tau that lets reach release at once: the cheaper, inconsistent plan wins") {
    const Task task = door_like_task(true);
    const PlanResult r = plan_multimodal(skills, task, f.scene, query_for(f, 1));
    REQUIRE(r.success);
    CHECK(mode_sequence(task, r) == std::vector<std::string>{"reach", "locomotion"});
  }
  SECTION("every step's mode is one tau allows after the previous") {
    const Task task = door_like_task(false);
    const PlanResult r = plan_multimodal(skills, task, f.scene, query_for(f, 1));
    int mode = task.start_mode;
    for (const PlanStep& step : r.steps) {
      CHECK(std::find(task.next[mode].begin(), task.next[mode].end(), step.mode) != task.next[mode].end());
      mode = step.mode;
    }
    CHECK(mode == task.goal_mode);
  }
}

TEST_CASE("lambda: the fast test keeps expensive skills from running far from their object") {
  const SceneFile f = test::load_scene("obstacles");
  test::SkillSetup setup(f.scene);
  LocomotionSkill locomotion(setup.context());
  // Only within 1.5 m of the goal may this skill act (it goes nowhere useful: a dead end).
  JumpSkill probe("probe", 0.5, 0.5, 100.0, 1.5);
  probe.set_goal(f.query.goal.x, f.query.goal.z);
  Task task;
  task.modes = {"locomotion", "probed"};
  task.next = {{0, 1}, {}};
  task.skills = {{"locomotion", {0}, 0}, {"probe", {0}, 1}};
  const PlanResult r = plan_multimodal({&locomotion, &probe}, task, f.scene, query_for(f, 2));
  REQUIRE(r.success);
  CHECK(r.activation_refusals > 0);
  CHECK(probe.calls < r.expansions);
  // Exactly the expansions that passed lambda's test called the skill.
  CHECK(r.skill_calls == r.expansions + probe.calls);
  CHECK(probe.calls + r.activation_refusals == r.expansions);
}

TEST_CASE("the search takes one skill per skill of the task, and the start's graph node") {
  const SceneFile f = test::load_scene("obstacles");
  test::SkillSetup setup(f.scene);
  LocomotionSkill locomotion(setup.context());
  JumpSkill other("probe", 0, 0, 1);
  CHECK_THROWS_AS(MultimodalSearch({&locomotion, &locomotion}, locomotion_task(), f.scene, query_for(f, 1)),
                  std::invalid_argument);
  CHECK_THROWS_AS(MultimodalSearch({&other}, locomotion_task(), f.scene, query_for(f, 1)), std::invalid_argument);
  CHECK_THROWS_AS(MultimodalSearch({&locomotion}, locomotion_task(), f.scene, f.query), std::invalid_argument);
}

TEST_CASE("grid culling caps the nodes per floor cell, mode and heading quadrant") {
  SearchParams params;
  params.cull_max_nodes = 3;
  params.cull_cell_m = 0.5;
  const PlanResult r = plan_walk(test::load_scene("corridor"), {}, params);
  CHECK(r.culled_nodes > 0);
  std::map<std::tuple<long, long, int>, int> per_cell;
  for (const PlanTreeNode& n : r.tree)
    per_cell[{static_cast<long>(std::floor(n.x1 / 0.5)), static_cast<long>(std::floor(n.z1 / 0.5)),
              static_cast<int>(std::floor((n.heading1 + kPi) / (kPi / 2.0))) & 3}]++;
  for (const auto& [cell, count] : per_cell) CHECK(count <= 3);
}

TEST_CASE("budgets and cancellation stop the search in time") {
  const SceneFile pen = hopeless_pen();
  test::character();  // the default character is built (once) before anything is timed
  using Clock = std::chrono::steady_clock;
  SECTION("time limit") {
    PlanBudget budget;
    budget.time_limit_s = 0.2;
    const auto t0 = Clock::now();
    const PlanResult r = plan_walk(pen, budget);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    CHECK_FALSE(r.success);
    CHECK_THAT(r.reason, Catch::Contains("time limit"));
    CHECK(ms < 200 + 50);
  }
  SECTION("cancellation") {
    PlanBudget budget;
    const auto t0 = Clock::now();
    Clock::time_point cancelled_at;
    bool flag = false;
    budget.cancelled = [&] {
      if (!flag && Clock::now() - t0 > std::chrono::milliseconds(100)) flag = true, cancelled_at = Clock::now();
      return flag;
    };
    const PlanResult r = plan_walk(pen, budget);
    const double after_ms = std::chrono::duration<double, std::milli>(Clock::now() - cancelled_at).count();
    CHECK_FALSE(r.success);
    CHECK(r.reason == "cancelled");
    CHECK(after_ms < 50);
  }
  SECTION("progress is reported while the search runs") {
    PlanBudget budget;
    budget.time_limit_s = 0.5;
    budget.progress_interval_ms = 50;
    std::vector<PlanProgress> seen;
    budget.progress = [&](const PlanProgress& p) { seen.push_back(p); };
    plan_walk(pen, budget);
    REQUIRE(seen.size() >= 3);
    for (size_t i = 1; i < seen.size(); ++i) CHECK(seen[i].expansions >= seen[i - 1].expansions);
    CHECK(seen.back().best_distance_m > 0.25);
  }
}

TEST_CASE("anytime: more solutions while budget remains, best first") {
  PlanBudget budget;
  budget.max_solutions = 5;
  const PlanResult r = plan_walk(test::load_scene("narrow"), budget);
  REQUIRE(r.success);
  CHECK(r.solutions.size() == 5);
  for (size_t i = 1; i < r.solutions.size(); ++i) CHECK(r.solutions[i].cost >= r.solutions[i - 1].cost);
}
