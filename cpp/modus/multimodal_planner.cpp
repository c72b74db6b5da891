#include "modus/multimodal_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "modus/floor_distance.hpp"
#include "modus/locomotion_skill.hpp"

namespace modus {
namespace {

struct TreeNode {
  SearchNode node;
  int parent;
  PlanStep step;  // the partial motion that led here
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

uint64_t state_key(int mode, int node, const GroundPose& p, double cell, double heading_bin) {
  const auto ix = static_cast<int64_t>(std::floor(p.x / cell)) & 0xFFFFF;
  const auto iz = static_cast<int64_t>(std::floor(p.z / cell)) & 0xFFFFF;
  const auto ih = static_cast<int64_t>(std::floor((p.heading + kPi) / heading_bin)) & 0x3FF;
  return (static_cast<uint64_t>(mode) << 58) ^ (static_cast<uint64_t>(node) << 50) ^ (static_cast<uint64_t>(ix) << 30) ^
         (static_cast<uint64_t>(iz) << 10) ^ static_cast<uint64_t>(ih);
}

// A number for messages: "2.6", "0.25", "10".
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// Where the search may go: the scene's bounds, or without them the rectangle around the
// start, the goal and every box, with room to walk around them; so that an unreachable goal
// exhausts the search instead of running into the time limit.
Scene with_search_bounds(const Scene& scene, const PlanRequest& req) {
  Scene s = scene;
  if (s.has_bounds) return s;
  const double room = 2.0;
  s.min_x = std::min(req.start.x, req.goal_x) - room;
  s.max_x = std::max(req.start.x, req.goal_x) + room;
  s.min_z = std::min(req.start.z, req.goal_z) - room;
  s.max_z = std::max(req.start.z, req.goal_z) + room;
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

// A reason the request cannot be planned at all, or "".
std::string precheck(const Scene& scene, const PlanRequest& req) {
  const Vec3 goal_point(req.goal_x, 0.9, req.goal_z);
  for (const Box& b : scene.boxes) {
    if (b.squared_distance(goal_point) < 0.15 * 0.15)
      return "the goal (" + short_number(req.goal_x) + ", " + short_number(req.goal_z) + ") is inside " + b.name;
    if (b.squared_distance({req.start.x, 0.9, req.start.z}) < 0.1 * 0.1)
      return "the start position is inside " + b.name;
  }
  if (!scene.inside_bounds(req.goal_x, req.goal_z, 0.0)) return "the goal is outside the floor bounds";
  return "";
}

}  // namespace

PlanResult plan_multimodal(const std::vector<Skill*>& skill_set, const Task& task, const MotionGraph& graph,
                           const Scene& given_scene, const PlanRequest& req) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); };
  PlanResult result;
  result.start_node = start_node_for_seed(graph, req.seed);
  result.best_distance_m = planar_length(req.start.x - req.goal_x, req.start.z - req.goal_z);

  // The task's skills, resolved to the skill set.
  std::vector<Skill*> skills;
  for (const TaskSkill& k : task.skills) {
    auto it = std::find_if(skill_set.begin(), skill_set.end(), [&](Skill* s) { return s->name() == k.skill; });
    if (it == skill_set.end())
      throw std::invalid_argument("the task names skill '" + k.skill + "', which is not in the set");
    skills.push_back(*it);
  }
  std::vector<std::vector<int>> lambda(task.modes.size());
  for (size_t m = 0; m < task.modes.size(); ++m) lambda[m] = task.activated(static_cast<int>(m));

  const Scene scene = with_search_bounds(given_scene, req);
  result.reason = precheck(scene, req);
  if (!result.reason.empty()) return result;
  // Walking distance around the boxes; infinite where walls cut a place off from the goal.
  const FloorDistance floor(scene, req.goal_x, req.goal_z, req.floor_cell_m, 0.05);
  if (!floor.reachable(req.start.x, req.start.z)) {
    result.reason = "the goal is unreachable: walls separate it from the start";
    result.plan_ms = elapsed_ms();
    return result;
  }
  auto heuristic = [&](const GroundPose& p) { return std::max(0.0, floor.at(p.x, p.z) - req.goal_radius); };

  std::vector<TreeNode> tree;
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  std::unordered_set<uint64_t> closed;
  std::unordered_map<uint64_t, int> per_cell;
  const double heading_bin = deg_to_rad(req.closed_heading_deg);
  tree.push_back({{task.start_mode, result.start_node, req.start, 0.0, 0}, -1, {}});
  tree.back().step.origin = req.start;
  open.push({req.heuristic_weight * heuristic(req.start), 0});
  auto record = [&](int parent, const PlanStep& step) {
    const GroundPose& a = tree[parent].node.pose;
    result.tree.push_back({parent, step.mode, step.skill, a.x, a.z, 0, 0});
  };
  bool any_child = false;
  double last_progress = 0.0;
  std::vector<Expansion> children;

  while (!open.empty()) {
    if ((result.expansions & 15) == 0) {
      const double now = elapsed_ms();
      if (now > req.time_limit_s * 1000.0) {
        result.reason = "time limit of " + short_number(req.time_limit_s) + " s reached";
        break;
      }
      if (req.cancelled && req.cancelled()) {
        result.reason = "cancelled";
        break;
      }
      if (req.progress && now - last_progress >= req.progress_interval_ms) {
        last_progress = now;
        req.progress({result.expansions, static_cast<long>(open.size()), result.best_distance_m, now,
                      static_cast<int>(result.solutions.size())});
      }
    }
    if (result.expansions >= req.max_expansions) {
      result.reason = "expansion limit of " + std::to_string(req.max_expansions) + " reached";
      break;
    }
    const int id = open.top().id;
    open.pop();
    result.expansions++;
    const SearchNode node = tree[id].node;
    for (int k : lambda[node.mode]) {
      Skill* skill = skills[k];
      if (!skill->can_activate(node)) {
        result.activation_refusals++;
        continue;
      }
      result.skill_calls++;
      children.clear();
      skill->expand(node, children);
      int best_goal = -1;  // this expansion's cheapest child that ends in the goal
      for (size_t c = 0; c < children.size(); ++c) {
        Expansion& x = children[c];
        any_child = true;
        x.step.skill = k;
        x.step.mode = task.skills[k].to_mode;
        result.best_distance_m = std::min(result.best_distance_m, x.closest_m);
        if (x.step.mode == task.goal_mode && x.goal_frames >= 0) {
          if (best_goal < 0 || x.cost < children[best_goal].cost) best_goal = static_cast<int>(c);
          continue;
        }
        if (!closed.insert(state_key(x.step.mode, x.graph_node, x.pose, req.closed_cell_m, heading_bin)).second)
          continue;
        const double h = heuristic(x.pose);
        if (!std::isfinite(h)) continue;
        if (req.cull_max_nodes > 0 && ++per_cell[cell_key(x.pose.x, x.pose.z, req.cull_cell_m)] > req.cull_max_nodes) {
          result.culled_nodes++;
          continue;
        }
        const double g = node.g + x.cost;
        tree.push_back({{x.step.mode, x.graph_node, x.pose, g, node.depth + 1}, id, x.step});
        record(id, x.step);
        result.tree.back().x1 = x.pose.x;
        result.tree.back().z1 = x.pose.z;
        open.push({g + req.heuristic_weight * h, static_cast<int>(tree.size()) - 1});
      }
      if (best_goal >= 0) {
        // A solution: the branch up to here, the last partial motion stopped in the goal.
        const Expansion& x = children[best_goal];
        Solution sol;
        sol.cost = node.g + x.cost;
        PlanStep last = x.step;
        last.frames = x.goal_frames;
        sol.steps.push_back(last);
        for (int n = id; tree[n].parent >= 0; n = tree[n].parent) sol.steps.push_back(tree[n].step);
        std::reverse(sol.steps.begin(), sol.steps.end());
        result.solutions.push_back(std::move(sol));
      }
    }
    result.frontier_max = std::max(result.frontier_max, static_cast<long>(open.size()));
    if (static_cast<int>(result.solutions.size()) >= req.max_solutions) break;
  }
  result.tree_nodes = static_cast<long>(tree.size());
  result.plan_ms = elapsed_ms();
  if (!result.solutions.empty()) {
    std::stable_sort(result.solutions.begin(), result.solutions.end(),
                     [](const Solution& a, const Solution& b) { return a.cost < b.cost; });
    result.success = true;
    result.reason.clear();
    result.steps = result.solutions.front().steps;
    return result;
  }
  if (result.reason.empty())
    result.reason = any_child ? "the goal is unreachable: the search exhausted every collision-free motion "
                                "(closest approach " +
                                    short_number(result.best_distance_m) + " m)"
                              : "no collision-free motion leaves the start pose";
  return result;
}

PlanResult plan_locomotion(const MotionGraph& graph, const Scene& scene, const PlanRequest& request) {
  // sigma_loc tests bounds against the same search bounds the planner uses.
  LocomotionSkill locomotion(graph, scene, request);
  return plan_multimodal({&locomotion}, locomotion_task(), graph, scene, request);
}

}  // namespace modus
