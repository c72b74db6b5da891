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
    x.pose = {x_, z_, n.pose.heading};
    x.cost = cost_;
    x.closest_m = planar_length(x_ - gx_, z_ - gz_);
    x.goal_frames = x.closest_m <= 0.25 ? 0 : -1;
    x.step.origin = n.pose;
    out.push_back(x);
  }
  int calls = 0;

 private:
  std::string name_;
  double x_, z_, cost_, radius_;
  double gx_ = 0, gz_ = 0;
};

PlanRequest request_for(const Scene& scene, uint64_t seed) {
  PlanRequest r;
  r.start = scene.start;
  r.goal_x = scene.goal_x;
  r.goal_z = scene.goal_z;
  r.goal_radius = scene.goal_radius;
  r.seed = seed;
  return r;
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

}  // namespace

TEST_CASE("tau: a reach is always followed by its manipulation") {
  PlanningSession& s = test::default_session();
  const Scene scene = test::load_scene("obstacles");
  const PlanRequest req = request_for(scene, 1);
  LocomotionSkill locomotion(s.graph(), scene, req);
  // Reaching jumps to a free spot half way; opening stays near it; releasing lands in the goal.
  JumpSkill reach("reach", 5.0, 7.6, 0.1), open("open", 5.1, 7.7, 0.1), release("release", 9.0, 9.0, 0.1);
  for (JumpSkill* k : {&reach, &open, &release}) k->set_goal(scene.goal_x, scene.goal_z);
  const std::vector<Skill*> skills = {&locomotion, &reach, &open, &release};

  SECTION("with tau as the task says: reach, open, release") {
    const Task task = door_like_task(false);
    const PlanResult r = plan_multimodal(skills, task, s.graph(), scene, req);
    REQUIRE(r.success);
    CHECK(mode_sequence(task, r) == std::vector<std::string>{"reach", "open", "locomotion"});
  }
  SECTION("a tau that lets reach release at once: the cheaper, inconsistent plan wins") {
    const Task task = door_like_task(true);
    const PlanResult r = plan_multimodal(skills, task, s.graph(), scene, req);
    REQUIRE(r.success);
    CHECK(mode_sequence(task, r) == std::vector<std::string>{"reach", "locomotion"});
  }
  SECTION("every step's mode is one tau allows after the previous") {
    const Task task = door_like_task(false);
    const PlanResult r = plan_multimodal(skills, task, s.graph(), scene, req);
    int mode = task.start_mode;
    for (const PlanStep& step : r.steps) {
      CHECK(std::find(task.next[mode].begin(), task.next[mode].end(), step.mode) != task.next[mode].end());
      mode = step.mode;
    }
    CHECK(mode == task.goal_mode);
  }
}

TEST_CASE("lambda: the fast test keeps expensive skills from running far from their object") {
  PlanningSession& s = test::default_session();
  const Scene scene = test::load_scene("obstacles");
  PlanRequest req = request_for(scene, 2);
  LocomotionSkill locomotion(s.graph(), scene, req);
  // Only within 1.5 m of the goal may this skill act (it goes nowhere useful: a dead end).
  JumpSkill probe("probe", 0.5, 0.5, 100.0, 1.5);
  probe.set_goal(scene.goal_x, scene.goal_z);
  Task task;
  task.modes = {"locomotion", "probed"};
  task.next = {{0, 1}, {}};
  task.skills = {{"locomotion", {0}, 0}, {"probe", {0}, 1}};
  const PlanResult r = plan_multimodal({&locomotion, &probe}, task, s.graph(), scene, req);
  REQUIRE(r.success);
  CHECK(r.activation_refusals > 0);
  CHECK(probe.calls < r.expansions);
  // Exactly the expansions that passed lambda's test called the skill.
  CHECK(r.skill_calls == r.expansions + probe.calls);
  CHECK(probe.calls + r.activation_refusals == r.expansions);
}

TEST_CASE("grid culling caps the nodes per floor cell, mode and heading quadrant") {
  PlanningSession& s = test::default_session();
  const Scene scene = test::load_scene("corridor");
  PlanRequest req = request_for(scene, 1);
  req.cull_max_nodes = 3;
  req.cull_cell_m = 0.5;
  LocomotionSkill locomotion(s.graph(), scene, req);
  const PlanResult r = plan_multimodal({&locomotion}, locomotion_task(), s.graph(), scene, req);
  CHECK(r.culled_nodes > 0);
  std::map<std::tuple<long, long, int>, int> per_cell;
  for (const PlanTreeNode& n : r.tree)
    per_cell[{static_cast<long>(std::floor(n.x1 / 0.5)), static_cast<long>(std::floor(n.z1 / 0.5)),
              static_cast<int>(std::floor((n.heading1 + kPi) / (kPi / 2.0))) & 3}]++;
  for (const auto& [cell, count] : per_cell) CHECK(count <= 3);
}

TEST_CASE("budgets and cancellation stop the search in time") {
  PlanningSession& s = test::default_session();
  // A pen round the goal with a slit too narrow for the body (0.42 m: open on the heuristic's
  // floor grid, which keeps 0.15 m from walls): the search can never succeed.
  Scene pen = test::load_scene("obstacles");
  pen.boxes.clear();
  pen.max_x = pen.max_z = 11.0;  // room outside the slit
  auto wall = [&](double cx, double cz, double hx, double yaw) {
    Box b;
    b.center_x = cx, b.center_z = cz, b.half_x = hx, b.half_z = 0.05, b.height = 2;
    b.set_yaw(yaw);
    b.name = "pen";
    pen.boxes.push_back(b);
  };
  wall(9.0, 8.2, 0.9, 0), wall(9.0, 9.8, 0.9, 0), wall(8.2, 9.0, 0.9, kPi / 2), wall(9.8, 9.37, 0.7, kPi / 2);
  using Clock = std::chrono::steady_clock;
  SECTION("time limit") {
    PlanRequest req = request_for(pen, 1);
    req.time_limit_s = 0.2;
    LocomotionSkill locomotion(s.graph(), pen, req);
    const auto t0 = Clock::now();
    const PlanResult r = plan_multimodal({&locomotion}, locomotion_task(), s.graph(), pen, req);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    CHECK_FALSE(r.success);
    CHECK_THAT(r.reason, Catch::Contains("time limit"));
    CHECK(ms < 200 + 50);
  }
  SECTION("cancellation") {
    PlanRequest req = request_for(pen, 1);
    const auto t0 = Clock::now();
    Clock::time_point cancelled_at;
    bool flag = false;
    req.cancelled = [&] {
      if (!flag && Clock::now() - t0 > std::chrono::milliseconds(100)) flag = true, cancelled_at = Clock::now();
      return flag;
    };
    LocomotionSkill locomotion(s.graph(), pen, req);
    const PlanResult r = plan_multimodal({&locomotion}, locomotion_task(), s.graph(), pen, req);
    const double after_ms = std::chrono::duration<double, std::milli>(Clock::now() - cancelled_at).count();
    CHECK_FALSE(r.success);
    CHECK(r.reason == "cancelled");
    CHECK(after_ms < 50);
  }
  SECTION("progress is reported while the search runs") {
    PlanRequest req = request_for(pen, 1);
    req.time_limit_s = 0.5;
    req.progress_interval_ms = 50;
    std::vector<PlanProgress> seen;
    req.progress = [&](const PlanProgress& p) { seen.push_back(p); };
    LocomotionSkill locomotion(s.graph(), pen, req);
    plan_multimodal({&locomotion}, locomotion_task(), s.graph(), pen, req);
    REQUIRE(seen.size() >= 3);
    for (size_t i = 1; i < seen.size(); ++i) CHECK(seen[i].expansions >= seen[i - 1].expansions);
    CHECK(seen.back().best_distance_m > 0.25);
  }
}

TEST_CASE("anytime: more solutions while budget remains, best first") {
  PlanningSession& s = test::default_session();
  const Scene scene = test::load_scene("narrow");
  PlanRequest req = request_for(scene, 1);
  req.max_solutions = 5;
  LocomotionSkill locomotion(s.graph(), scene, req);
  const PlanResult r = plan_multimodal({&locomotion}, locomotion_task(), s.graph(), scene, req);
  REQUIRE(r.success);
  CHECK(r.solutions.size() == 5);
  for (size_t i = 1; i < r.solutions.size(); ++i) CHECK(r.solutions[i].cost >= r.solutions[i - 1].cost);
}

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

}  // namespace

TEST_CASE("skills: a superimposed partial motion lies on the segment it was planned on") {
  // A session of its own: the skill registered here must not reach the other tests.
  const auto own = test::make_default_session();
  PlanningSession& s = *own;
  s.set_scene(test::load_scene("obstacles"));
  const int forearm = s.database().skeleton.find("RightForeArm");
  WaveSkill* wave = nullptr;
  s.register_skill("wave", [&](const PlanningSession&, const PlanRequest&) {
    auto w = std::make_unique<WaveSkill>(forearm);
    wave = w.get();
    return w;
  });
  // Walk, wave once, walk on to the goal: the goal mode is only reached after a wave.
  Task task;
  task.modes = {"locomotion", "waved", "after"};
  task.next = {{0, 1}, {2}, {2}};
  task.skills = {{"locomotion", {0}, 0}, {"wave", {0}, 1}, {"locomotion", {1, 2}, 2}};
  task.goal_mode = 2;
  s.set_task(task);
  PlanRequest r;
  r.goal_x = s.scene().goal_x;
  r.goal_z = s.scene().goal_z;
  const PlanOutcome& o = s.plan(r);
  REQUIRE(o.result.success);
  REQUIRE(wave != nullptr);
  // The wave comes between steps of walking, and its layer covers exactly the appended step
  // before it.
  REQUIRE(o.modes.size() == 3);
  CHECK(o.modes == std::vector<std::string>{"locomotion", "waved", "after"});
  REQUIRE(wave->layered_first > 0);
  CHECK(o.mode_frames.at("waved") == wave->layered_last - wave->layered_first + 1);
  for (int f = wave->layered_first; f <= wave->layered_last; ++f) CHECK(o.synthesized.step_of_frame[f] >= 0);
  CHECK(o.collisions.frames_in_collision == 0);
  // Tree nodes carry the motion's time: three or more steps of walking take over a second.
  CHECK(wave->seen_time_s > 1.0);
  CHECK(wave->seen_time_s < o.duration_s);
}
