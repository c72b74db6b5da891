#include "modus/graph/motion_graph.hpp"

#include <catch2/catch.hpp>
#include <queue>

#include "modus/core/random.hpp"
#include "modus/quality/motion_quality.hpp"
#include "modus/synthesis/motion_synthesis.hpp"
#include "test_support.hpp"

using namespace modus;

namespace {

std::vector<char> reachable(const MotionGraph& g, bool reverse) {
  std::vector<std::vector<int>> adj(g.nodes.size());
  for (const GraphEdge& e : g.edges) reverse ? adj[e.to].push_back(e.from) : adj[e.from].push_back(e.to);
  std::vector<char> seen(g.nodes.size(), 0);
  std::queue<int> q;
  q.push(0);
  seen[0] = 1;
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    for (int w : adj[v])
      if (!seen[w]) seen[w] = 1, q.push(w);
  }
  return seen;
}

}  // namespace

TEST_CASE("foot plants alternate at a walking cadence on every default clip") {
  const PlanningSession& s = test::default_session();
  const FootJoints feet = s.character().joints().feet();
  for (const Clip& clip : s.character().database().clips) {
    INFO(clip.name);
    const auto plants = detect_foot_plants(s.character().database().skeleton, clip.motion, feet, {});
    REQUIRE(plants.size() >= 4);
    for (size_t i = 1; i < plants.size(); ++i) {
      CHECK(plants[i].side != plants[i - 1].side);
      // Single steps of sharp turns run long (0.77 s in 69_20): each within 0.3-0.9 s ...
      const double step_s = (plants[i].first_frame - plants[i - 1].first_frame) / clip.motion.fps;
      CHECK(step_s >= 0.3);
      CHECK(step_s <= 0.9);
    }
    // ... and the clip's mean cadence a walking one.
    const double mean_s =
        (plants.back().first_frame - plants.front().first_frame) / clip.motion.fps / (plants.size() - 1);
    CHECK(mean_s >= 0.4);
    CHECK(mean_s <= 0.7);
  }
}

TEST_CASE("the motion graph is strongly connected") {
  const MotionGraph& g = test::character().graph();
  REQUIRE(g.nodes.size() >= 10);
  for (bool reverse : {false, true}) {
    const auto seen = reachable(g, reverse);
    CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(g.nodes.size()));
  }
}

TEST_CASE("every transition joins like features under the threshold") {
  const PlanningSession& s = test::default_session();
  const MotionGraph& g = s.character().graph();
  int transitions = 0;
  for (const GraphEdge& e : g.edges) {
    const Segment& seg = g.segments[e.segment];
    const GraphNode& from = g.nodes[e.from];
    const bool same_place = seg.clip == from.clip && seg.first_frame == from.frame;
    CHECK(e.is_transition() == !same_place);
    if (same_place) continue;
    transitions++;
    // Recomputed from the clips: the distance between the node's pose and the segment's first pose.
    const double d =
        pose_distance(s.character().database().skeleton, s.character().database().clips[from.clip].motion, from.frame,
                      s.character().database().clips[seg.clip].motion, seg.first_frame, g.params.window_frames);
    CHECK(d < g.params.transition_threshold_m);
    CHECK(d == Approx(e.transition_cost));
    // The edge arrives where its segment ends, at a node of the opposite foot.
    CHECK(g.nodes[e.to].clip == seg.clip);
    CHECK(g.nodes[e.to].frame == seg.last_frame);
  }
  CHECK(transitions > 0);
}

TEST_CASE("random walks through the graph are continuous: no pops at transitions") {
  const PlanningSession& s = test::default_session();
  const MotionGraph& g = s.character().graph();
  double source_max_speed = 0.0;
  for (const Clip& c : s.character().database().clips)
    source_max_speed = std::max(
        source_max_speed, measure_quality(s.character().database().skeleton, s.character().foot_slide_meter(), c.motion)
                              .max_joint_speed_mps);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    Random rng(seed);
    PlanResult walk;
    walk.start_node = rng.below(static_cast<int>(g.nodes.size()));
    GroundPose at;
    int node = walk.start_node;
    int transitions = 0;
    for (int i = 0; i < 20; ++i) {
      const auto& out = g.out_edges[node];
      // Prefer transitions, to test them.
      int e = out[rng.below(static_cast<int>(out.size()))];
      if (!g.edges[e].is_transition()) e = out[rng.below(static_cast<int>(out.size()))];
      transitions += g.edges[e].is_transition();
      const GroundPose origin = at.compose(g.edges[e].entry);
      const int variant = rng.below(g.segments[g.edges[e].segment].variants());
      const SegmentTrack& vt = g.segments[g.edges[e].segment].variant_track(variant);
      PlanStep step;
      step.edge = e;
      step.variant = variant;
      step.origin = origin;
      step.frames = static_cast<int>(vt.root.size()) - 1;
      walk.steps.push_back(step);
      at = origin.compose(vt.root.back());
      node = g.edges[e].to;
    }
    const Motion m = synthesize_plan(s.character().database(), g, walk).motion;
    const QualityReport q = measure_quality(s.character().database().skeleton, s.character().foot_slide_meter(), m);
    INFO("seed " << seed << ", " << transitions << " transitions");
    CHECK(q.max_joint_speed_mps < 1.25 * source_max_speed);
    CHECK(q.max_root_step_m < 0.05);  // 3 m/s at 60 Hz
    // The ground path the planner predicted is the one synthesised.
    CHECK(std::hypot(m.ground(m.frames() - 1).x - at.x, m.ground(m.frames() - 1).z - at.z) < 1e-6);
  }
}

TEST_CASE("largest strong component") {
  // 0 <-> 1 -> 2 <-> 3 <-> 4: {2, 3, 4} is the largest.
  const std::vector<std::vector<int>> adj = {{1}, {0, 2}, {3}, {2, 4}, {3}};
  CHECK(largest_strong_component(adj) == std::vector<int>{2, 3, 4});
}
