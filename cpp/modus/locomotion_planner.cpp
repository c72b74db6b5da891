#include "modus/locomotion_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <queue>
#include <unordered_set>

#include "modus/blend.hpp"
#include "modus/floor_distance.hpp"
#include "modus/random.hpp"

namespace modus {
namespace {

struct SearchNode {
  int graph_node;
  GroundPose pose;    // ground pose at the graph node's frame
  GroundPose origin;  // where the segment that led here started
  double g;
  int parent;
  int edge;
  int variant;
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

uint64_t state_key(int node, const GroundPose& p, double cell, double heading_bin) {
  const auto ix = static_cast<int64_t>(std::floor(p.x / cell)) & 0xFFFFF;
  const auto iz = static_cast<int64_t>(std::floor(p.z / cell)) & 0xFFFFF;
  const auto ih = static_cast<int64_t>(std::floor((p.heading + kPi) / heading_bin)) & 0x3FF;
  return (static_cast<uint64_t>(node) << 50) ^ (static_cast<uint64_t>(ix) << 30) ^ (static_cast<uint64_t>(iz) << 10) ^
         static_cast<uint64_t>(ih);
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

double distance(double x0, double z0, double x1, double z1) { return planar_length(x1 - x0, z1 - z0); }

}  // namespace

int start_node_for_seed(const MotionGraph& graph, uint64_t seed) {
  Random rng(seed);
  return rng.below(static_cast<int>(graph.nodes.size()));
}

bool track_collides(const SegmentTrack& t, const GroundPose& origin_pose, const Scene& scene, double margin,
                    const Vec3& entry_shift, int blend_frames) {
  const GroundFrame origin(origin_pose);
  const size_t per_frame = t.radii.size();
  for (size_t s = 0; s < t.sample_frames.size(); ++s) {
    const double w = blend_frames > 0 ? transition_fade(static_cast<double>(t.sample_frames[s]) / blend_frames) : 0.0;
    const Vec3 shift = w * entry_shift;
    const Vec3 c = origin.apply(t.sample_centers[s] + shift);
    for (const Box& box : scene.boxes) {
      // Only boxes whose footprint comes within the sample's bounding circle need the point tests.
      const double reach = t.sample_radii[s] + margin;
      if (distance(c.x(), c.z(), box.center_x, box.center_z) > reach + box.bounding_radius()) continue;
      if (box.footprint_distance(c.x(), c.z()) > reach) continue;
      for (size_t i = 0; i < per_frame; ++i) {
        const double r = t.radii[i] + margin;
        if (box.squared_distance(origin.apply(t.points[s * per_frame + i] + shift)) < r * r) return true;
      }
    }
  }
  return false;
}

PlanResult plan_locomotion(const MotionGraph& graph, const Scene& given_scene, const PlanRequest& req) {
  const Scene scene = with_search_bounds(given_scene, req);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); };
  PlanResult result;
  result.start_node = start_node_for_seed(graph, req.seed);
  result.best_distance_m = distance(req.start.x, req.start.z, req.goal_x, req.goal_z);

  const Vec3 goal_point(req.goal_x, 0.9, req.goal_z);
  for (const Box& b : scene.boxes) {
    if (b.squared_distance(goal_point) < 0.15 * 0.15) {
      result.reason =
          "the goal (" + short_number(req.goal_x) + ", " + short_number(req.goal_z) + ") is inside " + b.name;
      return result;
    }
    if (b.squared_distance({req.start.x, 0.9, req.start.z}) < 0.1 * 0.1) {
      result.reason = "the start position is inside " + b.name;
      return result;
    }
  }
  if (!scene.inside_bounds(req.goal_x, req.goal_z, 0.0)) {
    result.reason = "the goal is outside the floor bounds";
    return result;
  }

  std::vector<SearchNode> tree;
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  std::unordered_set<uint64_t> closed;
  const double heading_bin = deg_to_rad(req.closed_heading_deg);
  // Walking distance around the boxes; infinite where walls cut a place off from the goal.
  const FloorDistance floor(scene, req.goal_x, req.goal_z, req.floor_cell_m, 0.05);
  if (!floor.reachable(req.start.x, req.start.z)) {
    result.reason = "the goal is unreachable: walls separate it from the start";
    result.plan_ms = elapsed_ms();
    return result;
  }
  auto heuristic = [&](const GroundPose& p) { return std::max(0.0, floor.at(p.x, p.z) - req.goal_radius); };
  tree.push_back({result.start_node, req.start, req.start, 0.0, -1, -1, 0});
  open.push({req.heuristic_weight * heuristic(req.start), 0});
  bool any_free_edge = false;

  while (!open.empty()) {
    if ((result.expansions & 31) == 0 && elapsed_ms() > req.time_limit_s * 1000.0) {
      result.reason = "time limit of " + short_number(req.time_limit_s) + " s reached";
      break;
    }
    if (result.expansions >= req.max_expansions) {
      result.reason = "expansion limit of " + std::to_string(req.max_expansions) + " reached";
      break;
    }
    const int id = open.top().id;
    open.pop();
    result.expansions++;
    const SearchNode node = tree[id];
    const GroundFrame frame(node.pose);
    for (int e : graph.out_edges[node.graph_node]) {
      const GraphEdge& edge = graph.edges[e];
      const Segment& segment = graph.segments[edge.segment];
      const int variants = req.use_deformations ? segment.variants() : 1;
      for (int v = 0; v < variants; ++v) {
        const SegmentTrack& track = segment.variant_track(v);
        const GroundPose origin = frame.compose(edge.entry);
        const GroundFrame placed(origin);
        // The previous root, seen from the segment's first root: the body fades from there.
        const Vec3 entry_shift(-edge.entry.x, 0.0, -edge.entry.z);
        const int blend =
            edge.is_transition() ? std::min(graph.params.blend_frames, segment.last_frame - segment.first_frame) : 0;
        if (track_collides(track, origin, scene, req.collision_margin_m, entry_shift, blend)) continue;
        bool inside = true;
        for (int k : track.sample_frames) {
          double x, z;
          placed.place(track.root[k].x, track.root[k].z, x, z);
          inside = inside && scene.inside_bounds(x, z, req.bounds_margin_m);
        }
        if (!inside) continue;
        any_free_edge = true;
        // The goal test runs on every frame: the motion may end inside a segment, at its
        // frame closest to the goal.
        int best_k = -1;
        double best_d = 1e300;
        for (int k = 1; k < static_cast<int>(track.root.size()); ++k) {
          // Where synthesis will put the root: the transition's root offset fades over the blend.
          const double w = blend > 0 ? transition_fade(static_cast<double>(k) / blend) : 0.0;
          double x, z;
          placed.place(track.root[k].x + w * entry_shift.x(), track.root[k].z + w * entry_shift.z(), x, z);
          const double d = distance(x, z, req.goal_x, req.goal_z);
          if (d < best_d) best_d = d, best_k = k;
        }
        result.best_distance_m = std::min(result.best_distance_m, best_d);
        const int full = static_cast<int>(track.root.size()) - 1;
        if (best_d <= req.goal_radius) {
          result.success = true;
          result.reason.clear();
          result.steps.push_back({e, v, origin, best_k});
          for (int n = id; tree[n].parent >= 0; n = tree[n].parent) {
            const SearchNode& t = tree[n];
            const Segment& seg = graph.segments[graph.edges[t.edge].segment];
            result.steps.push_back({t.edge, t.variant, t.origin, seg.last_frame - seg.first_frame});
          }
          std::reverse(result.steps.begin(), result.steps.end());
          result.tree_nodes = static_cast<long>(tree.size());
          result.plan_ms = elapsed_ms();
          return result;
        }
        const GroundPose end = placed.compose(track.root[full]);
        if (!closed.insert(state_key(edge.to, end, req.closed_cell_m, heading_bin)).second) continue;
        const double h = heuristic(end);
        if (!std::isfinite(h)) continue;
        const double g = node.g + track.length;
        tree.push_back({edge.to, end, origin, g, id, e, v});
        open.push({g + req.heuristic_weight * h, static_cast<int>(tree.size()) - 1});
      }
    }
  }
  if (result.reason.empty())
    result.reason = any_free_edge ? "the goal is unreachable: the search exhausted every collision-free motion "
                                    "(closest approach " +
                                        short_number(result.best_distance_m) + " m)"
                                  : "no collision-free motion leaves the start pose";
  result.tree_nodes = static_cast<long>(tree.size());
  result.plan_ms = elapsed_ms();
  return result;
}

}  // namespace modus
