#include "modus/planner/multimodal_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "modus/core/hashing.hpp"
#include "modus/planner/floor_distance.hpp"

namespace modus {
namespace {

struct TreeNode {
  SearchNode node;  // node.step: the partial motion that led here
  int parent;
};

// Frontier entry. f is kept in whole micrometres: costs that differ only by rounding (a
// deformed step is as long as the original) are then equal on every platform, and the tie
// goes to the older node, so native and WebAssembly searches expand the same nodes.
struct Open {
  int64_t f_um;
  int id;
  Open(double f, int node) : f_um(std::llround(f * 1e6)), id(node) {}
  bool operator>(const Open& o) const { return f_um != o.f_um ? f_um > o.f_um : id > o.id; }
};

uint64_t cell_key(double x, double z, double cell) {
  const auto ix = static_cast<int64_t>(std::floor(x / cell)) & 0xFFFFFFF;
  const auto iz = static_cast<int64_t>(std::floor(z / cell)) & 0xFFFFFFF;
  return (static_cast<uint64_t>(ix) << 28) ^ static_cast<uint64_t>(iz);
}

// Grid culling counts nodes per floor cell, mode, heading quadrant and world state: a crowd
// walking one way past a cell does not crowd out the few that face another way (toward a door,
// say), nor do the walks before a door is opened crowd out those after.
uint64_t cull_key(int mode, uint64_t world, const GroundPose& p, double cell) {
  const auto quadrant = static_cast<uint64_t>(std::floor((p.heading + kPi) / (kPi / 2.0))) & 3;
  return cell_key(p.x, p.z, cell) ^ (static_cast<uint64_t>(mode) << 58) ^ (quadrant << 56) ^
         (world * 0xc2b2ae3d27d4eb4fULL);
}

uint64_t state_key(int mode, int node, uint64_t world, const GroundPose& p, double cell, double heading_bin) {
  const auto ix = static_cast<int64_t>(std::floor(p.x / cell)) & 0xFFFFF;
  const auto iz = static_cast<int64_t>(std::floor(p.z / cell)) & 0xFFFFF;
  const auto ih = static_cast<int64_t>(std::floor((p.heading + kPi) / heading_bin)) & 0x3FF;
  return (static_cast<uint64_t>(mode) << 58) ^ (static_cast<uint64_t>(node) << 50) ^ (static_cast<uint64_t>(ix) << 30) ^
         (static_cast<uint64_t>(iz) << 10) ^ static_cast<uint64_t>(ih) ^ (world * 0x9e3779b97f4a7c15ULL);
}

// The start and the goal are tested for lying inside a box at about hip height; the goal is
// refused nearer than this to a box (no root stands there), the start only when inside one.
constexpr double kProbeHeight_m = 0.9;
constexpr double kGoalClearance_m = 0.15;
constexpr double kStartClearance_m = 0.1;

// A number for messages: "2.6", "0.25", "10".
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// Where the search may go: the scene's bounds, or without them the rectangle around the
// start, the goal and every box, with room to walk around them; so that an unreachable goal
// exhausts the search instead of running into the time limit.
Scene with_search_bounds(const Scene& scene, const PlanQuery& q, double room) {
  Scene s = scene;
  if (s.has_bounds) return s;
  const GroundPose& start = q.start.pose;
  s.min_x = std::min(start.x, q.goal.x) - room;
  s.max_x = std::max(start.x, q.goal.x) + room;
  s.min_z = std::min(start.z, q.goal.z) - room;
  s.max_z = std::max(start.z, q.goal.z) + room;
  for (const Box& b : scene.boxes) {
    const double r = b.bounding_radius() + room;
    s.min_x = std::min(s.min_x, b.center_x - r);
    s.max_x = std::max(s.max_x, b.center_x + r);
    s.min_z = std::min(s.min_z, b.center_z - r);
    s.max_z = std::max(s.max_z, b.center_z + r);
  }
  s.has_bounds = true;
  return s;
}

// A reason the query cannot be planned at all, or "".
std::string precheck(const Scene& scene, const PlanQuery& q) {
  const Vec3 goal_point(q.goal.x, kProbeHeight_m, q.goal.z);
  const Vec3 start_point(q.start.pose.x, kProbeHeight_m, q.start.pose.z);
  for (const Box& b : scene.boxes) {
    if (b.squared_distance(goal_point) < kGoalClearance_m * kGoalClearance_m)
      return "the goal (" + short_number(q.goal.x) + ", " + short_number(q.goal.z) + ") is inside " + b.name;
    if (b.squared_distance(start_point) < kStartClearance_m * kStartClearance_m)
      return "the start position is inside " + b.name;
  }
  if (!scene.inside_bounds(q.goal.x, q.goal.z, 0.0)) return "the goal is outside the floor bounds";
  return "";
}

// Where along its root path a partial motion comes closest to the goal: the frame (0 for a
// partial motion without frames of its own, tested at its end) and the distance.
void closest_approach(const Expansion& x, const Goal& goal, int& frame, double& distance) {
  frame = 0;
  distance = planar_length(x.pose.x - goal.x, x.pose.z - goal.z);
  if (x.path.frames <= 0) return;
  const GroundFrame placed(x.path.origin);
  distance = 1e300;
  for (int k = 1; k <= x.path.frames; ++k) {
    double px, pz;
    x.path.at(placed, k, px, pz);
    const double d = planar_length(px - goal.x, pz - goal.z);
    if (d < distance) distance = d, frame = k;
  }
}

}  // namespace

struct MultimodalSearch::State {
  using Clock = std::chrono::steady_clock;
  State(std::vector<Skill*> skill_set, const Task& t, const Scene& given_scene, const PlanQuery& q, PlanBudget b,
        SearchParams p, const WorldStates* w)
      : worlds(w),
        task(t),
        query(q),
        budget(std::move(b)),
        params(p),
        scene(with_search_bounds(given_scene, q, p.unbounded_room_m)),
        floor(floor_plan(0, true), q.goal.x, q.goal.z),
        t0(Clock::now()),
        skills(std::move(skill_set)) {
    if (skills.size() != task.skills.size())
      throw std::invalid_argument("the search needs one skill per skill of the task");
    for (size_t k = 0; k < skills.size(); ++k)
      if (!skills[k] || skills[k]->name() != task.skills[k].skill)
        throw std::invalid_argument("skill " + std::to_string(k) + " is not the task's '" + task.skills[k].skill + "'");
    if (q.start.graph_node < 0) throw std::invalid_argument("the query's start names no graph node");
    for (size_t m = 0; m < task.modes.size(); ++m) lambda.push_back(task.activated(static_cast<int>(m)));
    // Fewest mode changes from each mode to the goal mode, over tau (breadth first, backwards).
    modes_left.assign(task.modes.size(), -1);
    modes_left[task.goal_mode] = 0;
    for (bool grew = true; grew;) {
      grew = false;
      for (size_t m = 0; m < task.modes.size(); ++m)
        for (int n : task.next[m])
          if (modes_left[n] >= 0 && static_cast<int>(m) != n &&
              (modes_left[m] < 0 || modes_left[n] + 1 < modes_left[m])) {
            modes_left[m] = modes_left[n] + 1;
            grew = true;
          }
    }
    // The modes from which tau leads back to the start mode, where the task's manipulations
    // begin: in them a door still to be opened may yet be; elsewhere (a task that ends once
    // through a door) a closed door is a wall.
    reopens.assign(task.modes.size(), 0);
    reopens[task.start_mode] = 1;
    for (bool grew = true; grew;) {
      grew = false;
      for (size_t m = 0; m < task.modes.size(); ++m)
        for (int n : task.next[m])
          if (reopens[n] && !reopens[m]) reopens[m] = 1, grew = true;
    }
    heading_bin = deg_to_rad(params.closed_heading_deg);
  }
  double elapsed_ms() const { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
  double heuristic(const GroundPose& p, int world = 0, int mode = -1) const {
    const int left = mode < 0 ? 0 : modes_left[mode];
    if (left < 0) return std::numeric_limits<double>::infinity();
    const double changes = left * params.mode_change_cost_m;
    const bool portals = mode < 0 || reopens[mode];
    return std::max(0.0, floor_of(world, portals).at(p.x, p.z) - query.goal.radius) + changes;
  }
  // The walking distance for a world state, with the doors still to be opened passable at their
  // cost or not at all; shared by the states whose doors stand alike, and looked up once per
  // world state (h is asked for every child).
  const FloorDistance& floor_of(int world, bool portals) const {
    if ((world == 0 || !worlds) && portals) return floor;
    std::vector<const FloorDistance*>& cache = floor_by_world[portals ? 1 : 0];
    if (static_cast<int>(cache.size()) <= world) cache.resize(world + 1, nullptr);
    if (!cache[world]) {
      Fnv1a key;
      key.word(portals);
      const FloorPlan plan = floor_plan(world, portals, &key);
      auto it = floors.find(key.value());
      if (it == floors.end())
        it = floors.emplace(key.value(), std::make_unique<FloorDistance>(plan, query.goal.x, query.goal.z)).first;
      cache[world] = it->second.get();
    }
    return *cache[world];
  }
  // 0 closed or too little open, 1 held, 2 open to pass.
  int door_class(int world, size_t d) const {
    const double angle = worlds ? (*worlds)[world].door_angles[d] : 0.0;
    if (worlds && (*worlds)[world].grasp.door == static_cast<int>(d)) return 1;
    return scene.doors[d].width * (1.0 - std::cos(angle)) >= params.door_passage_m ? 2 : 0;
  }
  // The floor as a world state leaves it: the scene's boxes, and each door as it stands. A
  // door a hand holds is on its way open (the modes still ahead count that work): passable. A
  // door open wide enough and let go is a wall where it stands. A door closed, or open too
  // little to pass, is a portal: passable at the price of opening it on the way (with
  // `portals`), or a wall. `key`, when given, gets what tells plans apart (the doors' states,
  // leaves to a tenth of a degree).
  FloorPlan floor_plan(int world, bool portals, Fnv1a* key = nullptr) const {
    FloorPlan plan;
    plan.min_x = scene.min_x, plan.min_z = scene.min_z, plan.max_x = scene.max_x, plan.max_z = scene.max_z;
    plan.cell = params.floor_cell_m;
    for (const Box& b : scene.boxes) plan.blocks.push_back({b, params.floor_clearance_m});
    for (size_t d = 0; d < scene.doors.size(); ++d) {
      const Door& door = scene.doors[d];
      const double angle = worlds ? (*worlds)[world].door_angles[d] : 0.0;
      const int cls = door_class(world, d);
      int state = cls;
      if (cls == 2) {
        state = 2 + static_cast<int>(std::lround(rad_to_deg(angle) * 10.0));
        plan.blocks.push_back({door.leaf_box(angle), params.floor_clearance_m});
      } else if (cls == 0 && portals) {
        // The doorway: the closed leaf's footprint, made deep enough to hold a row of cells.
        Box region = door.leaf_box(0.0);
        region.half_z = std::max(region.half_z, 1.5 * params.floor_cell_m);
        plan.portals.push_back({region, params.door_crossing_cost_m});
      } else if (cls == 0) {
        plan.blocks.push_back({door.leaf_box(angle), params.floor_clearance_m});
      }
      if (key) key->word(static_cast<uint64_t>(state));
    }
    return plan;
  }

  const WorldStates* worlds;
  const Task& task;
  const PlanQuery query;
  const PlanBudget budget;
  const SearchParams params;
  const Scene scene;
  // Walking distance around the boxes; infinite where walls cut a place off from the goal.
  const FloorDistance floor;
  const Clock::time_point t0;
  const std::vector<Skill*> skills;
  std::vector<std::vector<int>> lambda;
  std::vector<int> modes_left;  // -1: the goal mode cannot follow
  double heading_bin = 0;

  PlanResult result;
  std::vector<TreeNode> tree;
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  std::unordered_set<uint64_t> closed;
  std::unordered_map<uint64_t, int> per_cell;
  mutable std::unordered_map<uint64_t, std::unique_ptr<FloorDistance>> floors;
  mutable std::vector<const FloorDistance*> floor_by_world[2];  // per world, without and with portals
  std::vector<char> reopens;                                    // per mode: tau leads back to the start mode
  std::vector<Expansion> children;
  bool any_child = false, done = false, cancel_requested = false;
  double last_progress = 0.0;
};

MultimodalSearch::MultimodalSearch(std::vector<Skill*> skills, const Task& task, const Scene& scene,
                                   const PlanQuery& query, PlanBudget budget, SearchParams params,
                                   const WorldStates* worlds)
    : s_(std::make_unique<State>(std::move(skills), task, scene, query, std::move(budget), params, worlds)) {
  State& s = *s_;
  PlanResult& result = s.result;
  const GroundPose& start = query.start.pose;
  result.start = start;
  result.start_node = query.start.graph_node;
  result.best_distance_m = planar_length(start.x - query.goal.x, start.z - query.goal.z);
  result.reason = precheck(s.scene, query);
  if (result.reason.empty() && !s.floor.reachable(start.x, start.z))
    result.reason = "the goal is unreachable: walls separate it from the start";
  if (!result.reason.empty()) {
    s.done = true;
    result.plan_ms = s.elapsed_ms();
    return;
  }
  for (const TaskSkill& k : task.skills) result.skills.push_back({k.skill});
  s.tree.push_back({{task.start_mode, result.start_node, start, 0.0, 0, 0.0, 0, {}, start}, -1});
  s.open.push({params.heuristic_weight * s.heuristic(start, 0, task.start_mode), 0});
}

MultimodalSearch::~MultimodalSearch() = default;

void MultimodalSearch::cancel() { s_->cancel_requested = true; }
bool MultimodalSearch::done() const { return s_->done; }
const PlanResult& MultimodalSearch::result() const { return s_->result; }

PlanProgress MultimodalSearch::progress() const {
  const State& s = *s_;
  return {s.result.expansions, static_cast<long>(s.open.size()), s.result.best_distance_m, s.elapsed_ms(),
          static_cast<int>(s.result.solutions.size())};
}

bool MultimodalSearch::run(double slice_ms) {
  State& s = *s_;
  if (s.done) return true;
  const PlanBudget& budget = s.budget;
  const SearchParams& params = s.params;
  PlanResult& result = s.result;
  const double slice_end = s.elapsed_ms() + slice_ms;
  bool stop = false;
  while (!s.open.empty() && !stop) {
    {  // every expansion: a clock read costs far less than one expansion
      const double now = s.elapsed_ms();
      if (now > budget.time_limit_s * 1000.0) {
        result.reason = "time limit of " + short_number(budget.time_limit_s) + " s reached";
        break;
      }
      if (s.cancel_requested || (budget.cancelled && budget.cancelled())) {
        result.reason = "cancelled";
        break;
      }
      if (budget.progress && now - s.last_progress >= budget.progress_interval_ms) {
        s.last_progress = now;
        budget.progress(progress());
      }
      if (now >= slice_end) return false;  // more to do: call run again
    }
    if (result.expansions >= budget.max_expansions) {
      result.reason = "expansion limit of " + std::to_string(budget.max_expansions) + " reached";
      break;
    }
    const int id = s.open.top().id;
    s.open.pop();
    result.expansions++;
    const SearchNode node = s.tree[id].node;
    for (int k : s.lambda[node.mode]) {
      Skill* skill = s.skills[k];
      if (!skill->can_activate(node)) {
        result.activation_refusals++;
        continue;
      }
      result.skill_calls++;
      s.children.clear();
      const double t0 = s.elapsed_ms();
      skill->expand(node, s.children);
      SkillStats& stats = result.skills[k];
      stats.calls++;
      stats.children += static_cast<long>(s.children.size());
      stats.ms += s.elapsed_ms() - t0;
      int best_goal = -1, best_goal_frames = 0;  // this expansion's cheapest child that ends in the goal
      for (size_t c = 0; c < s.children.size(); ++c) {
        Expansion& x = s.children[c];
        s.any_child = true;
        x.step.skill = k;
        x.step.mode = s.task.skills[k].to_mode;
        x.step.superimposed = skill->composition() == Composition::Superimpose;
        // The goal test, on the root's way through the partial motion: it may stop inside it.
        int goal_frame;
        double closest;
        closest_approach(x, s.query.goal, goal_frame, closest);
        result.best_distance_m = std::min(result.best_distance_m, closest);
        if (x.step.mode == s.task.goal_mode && closest <= s.query.goal.radius) {
          if (best_goal < 0 || x.cost < s.children[best_goal].cost)
            best_goal = static_cast<int>(c), best_goal_frames = goal_frame;
          continue;
        }
        const int world = x.world >= 0 ? x.world : node.world;
        const uint64_t world_key = s.worlds && world > 0 ? s.worlds->signature(world) : 0;
        if (!s.closed
                 .insert(state_key(x.step.mode, x.graph_node, world_key, x.pose, params.closed_cell_m, s.heading_bin))
                 .second)
          continue;
        const double h = s.heuristic(x.pose, world, x.step.mode);
        if (!std::isfinite(h)) continue;
        if (params.cull_max_nodes > 0 &&
            ++s.per_cell[cull_key(x.step.mode, world_key, x.pose, params.cull_cell_m)] > params.cull_max_nodes) {
          result.culled_nodes++;
          continue;
        }
        const double g = node.g + x.cost;
        s.tree.push_back({{x.step.mode, x.graph_node, x.pose, g, node.depth + 1, node.time_s + x.duration_s, world,
                           x.step, node.pose},
                          id});
        result.tree.push_back({id, x.step.mode, x.step.skill, x.step.layer != nullptr, world, node.pose.x, node.pose.z,
                               x.pose.x, x.pose.z, x.pose.heading});
        s.open.push({g + params.heuristic_weight * h, static_cast<int>(s.tree.size()) - 1});
      }
      if (best_goal >= 0) {
        // A solution: the branch up to here, the last partial motion stopped in the goal.
        const Expansion& x = s.children[best_goal];
        Solution sol;
        sol.cost = node.g + x.cost;
        PlanStep last = x.step;
        last.frames = best_goal_frames;
        sol.steps.push_back(last);
        for (int n = id; s.tree[n].parent >= 0; n = s.tree[n].parent) sol.steps.push_back(s.tree[n].node.step);
        std::reverse(sol.steps.begin(), sol.steps.end());
        result.solutions.push_back(std::move(sol));
      }
    }
    result.frontier_max = std::max(result.frontier_max, static_cast<long>(s.open.size()));
    stop = static_cast<int>(result.solutions.size()) >= budget.max_solutions;
  }
  s.done = true;
  result.tree_nodes = static_cast<long>(s.tree.size());
  result.plan_ms = s.elapsed_ms();
  if (!result.solutions.empty()) {
    std::stable_sort(result.solutions.begin(), result.solutions.end(),
                     [](const Solution& a, const Solution& b) { return a.cost < b.cost; });
    result.success = true;
    result.reason.clear();
    result.steps = result.solutions.front().steps;
  } else if (result.reason.empty()) {
    result.reason = s.any_child ? "the goal is unreachable: the search exhausted every collision-free motion "
                                  "(closest approach " +
                                      short_number(result.best_distance_m) + " m)"
                                : "no collision-free motion leaves the start pose";
  }
  return true;
}

PlanResult plan_multimodal(std::vector<Skill*> skills, const Task& task, const Scene& scene, const PlanQuery& query,
                           PlanBudget budget, SearchParams params) {
  MultimodalSearch search(std::move(skills), task, scene, query, std::move(budget), params);
  search.run(std::numeric_limits<double>::infinity());
  return search.result();
}

}  // namespace modus
