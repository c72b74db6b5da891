#include "modus/graph/motion_graph.hpp"

#include <algorithm>
#include <functional>
#include <map>

#include "modus/core/input_error.hpp"
#include "modus/core/random.hpp"
#include "modus/motion/deformation.hpp"

namespace modus {
namespace {

// Joint positions of frames f-w..f+w (clamped to the clip) in the ground frame of f.
std::vector<Vec3> window_positions(const Skeleton& s, const Motion& m, int f, int window) {
  std::vector<Vec3> out;
  std::vector<Vec3> p(s.size());
  std::vector<Quat> r(s.size());
  const GroundFrame origin(m.ground(f));
  for (int k = -window; k <= window; ++k) {
    const int g = std::clamp(f + k, 0, m.frames() - 1);
    forward_kinematics(s, m.root_positions[g], m.pose(g), p.data(), r.data());
    for (const Vec3& q : p) {
      double lx, lz;
      origin.local(q.x(), q.z(), lx, lz);
      out.push_back({lx, q.y(), lz});
    }
  }
  return out;
}

double mean_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).norm();
  return sum / static_cast<double>(a.size());
}

// Deformed versions of a segment whose feet drift less than the quality threshold.
void add_deformations(const Skeleton& s, const BodyModel& body, const FootJoints& feet, const Motion& clip,
                      const GraphParams& params, Segment& seg, GraphStats& stats) {
  const Motion original = deform_segment(clip, seg.first_frame, seg.last_frame, 0.0);
  const int n = seg.last_frame - seg.first_frame;
  for (double angle : params.deformation_angles_deg) {
    const Motion deformed = deform_segment(clip, seg.first_frame, seg.last_frame, deg_to_rad(angle));
    const double q = deformation_quality(s, feet, original, deformed);
    if (q > params.deformation_quality_max_m2) {
      stats.deformations_rejected++;
      continue;
    }
    // Expressed in the original first frame's ground pose, where the planner places segments.
    const GroundPose origin = original.ground(0);
    seg.deformations.push_back({angle, q, make_segment_track(s, body, deformed, 0, n, params.sample_step, &origin)});
    stats.deformation_quality_mean_m2 += q;
    stats.deformations_kept++;
  }
}

}  // namespace

int start_node_for_seed(const MotionGraph& graph, uint64_t seed) {
  Random rng(seed);
  return rng.below(static_cast<int>(graph.nodes.size()));
}

double pose_distance(const Skeleton& s, const Motion& a, int fa, const Motion& b, int fb, int window) {
  return mean_distance(window_positions(s, a, fa, window), window_positions(s, b, fb, window));
}

std::vector<int> largest_strong_component(const std::vector<std::vector<int>>& adj) {
  // Tarjan's algorithm, iterative so that long chains cannot overflow the stack.
  const int n = static_cast<int>(adj.size());
  std::vector<int> index(n, -1), low(n, 0), comp(n, -1), stack;
  std::vector<char> on_stack(n, 0);
  int counter = 0, components = 0;
  std::vector<std::pair<int, size_t>> call;
  for (int s = 0; s < n; ++s) {
    if (index[s] >= 0) continue;
    call.push_back({s, 0});
    while (!call.empty()) {
      auto& [v, i] = call.back();
      if (i == 0) {
        index[v] = low[v] = counter++;
        stack.push_back(v);
        on_stack[v] = 1;
      }
      if (i < adj[v].size()) {
        const int w = adj[v][i++];
        if (index[w] < 0)
          call.push_back({w, 0});
        else if (on_stack[w])
          low[v] = std::min(low[v], index[w]);
        continue;
      }
      if (low[v] == index[v]) {
        for (;;) {
          const int w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          comp[w] = components;
          if (w == v) break;
        }
        ++components;
      }
      const int done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    }
  }
  std::vector<int> size(components, 0);
  for (int c : comp) size[c]++;
  const int best = components ? static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin()) : -1;
  std::vector<int> out;
  for (int v = 0; v < n; ++v)
    if (comp[v] == best) out.push_back(v);
  return out;
}

MotionGraph build_motion_graph(const Database& db, const BodyModel& body, const FootJoints& feet,
                               const GraphParams& params) {
  if (db.clips.empty()) throw InputError("database", 0, "no clips to build a motion graph from");
  MotionGraph g;
  g.params = params;
  g.fps = db.fps;
  g.feet = feet;

  // Features: every foot landing of every clip.
  struct Feature {
    int clip, frame;
    Side side;
    int next = -1;  // the clip's next feature, whose frame ends this feature's segment
    std::vector<Vec3> window;
  };
  std::vector<Feature> features;
  for (int c = 0; c < static_cast<int>(db.clips.size()); ++c) {
    const Motion& m = db.clips[c].motion;
    const size_t first = features.size();
    for (const FootPlant& p : detect_foot_plants(db.skeleton, m, g.feet, params.plants))
      if (p.first_frame + params.window_frames < m.frames())
        features.push_back(
            {c, p.first_frame, p.side, -1, window_positions(db.skeleton, m, p.first_frame, params.window_frames)});
    for (size_t i = first; i + 1 < features.size(); ++i) features[i].next = static_cast<int>(i + 1);
  }
  g.stats.feature_count = static_cast<int>(features.size());

  // Transitions between like features (same foot) of different places in the database.
  const int F = static_cast<int>(features.size());
  std::vector<std::vector<std::pair<int, double>>> similar(F);
  for (int a = 0; a < F; ++a)
    for (int b = a + 1; b < F; ++b) {
      if (features[a].side != features[b].side) continue;
      g.stats.transition_candidates++;
      const double d = mean_distance(features[a].window, features[b].window);
      if (d < params.transition_threshold_m) {
        similar[a].push_back({b, d});
        similar[b].push_back({a, d});
        g.stats.transitions_kept++;
      }
    }

  // Edges: from feature a, play the segment of a itself or of any similar feature b.
  struct RawEdge {
    int from, to, segment_feature;
    double cost;
  };
  std::vector<RawEdge> raw;
  std::vector<std::vector<int>> adj(F);
  for (int a = 0; a < F; ++a) {
    if (features[a].next >= 0) raw.push_back({a, features[a].next, a, 0.0});
    for (auto [b, d] : similar[a])
      if (features[b].next >= 0) raw.push_back({a, features[b].next, b, std::max(d, 1e-9)});
  }
  for (const RawEdge& e : raw) adj[e.from].push_back(e.to);

  const std::vector<int> keep = largest_strong_component(adj);
  if (keep.size() < 2)
    throw InputError("database", 0,
                     "the motion graph has no cycle of transitions: add clips with more steps, or raise the transition "
                     "threshold (found " +
                         std::to_string(F) + " foot landings, " + std::to_string(g.stats.transitions_kept) +
                         " transitions)");
  std::vector<int> node_of(F, -1);
  for (int v : keep) {
    node_of[v] = static_cast<int>(g.nodes.size());
    g.nodes.push_back({features[v].clip, features[v].frame, features[v].side});
  }
  g.out_edges.resize(g.nodes.size());
  std::map<int, int> segment_of;  // feature -> segment index
  double error_sum = 0.0;
  int error_count = 0;
  for (const RawEdge& e : raw) {
    if (node_of[e.from] < 0 || node_of[e.to] < 0) continue;
    auto it = segment_of.find(e.segment_feature);
    if (it == segment_of.end()) {
      const Feature& f = features[e.segment_feature];
      const Motion& m = db.clips[f.clip].motion;
      const int last = features[f.next].frame;
      g.segments.push_back(
          {f.clip, f.frame, last, make_segment_track(db.skeleton, body, m, f.frame, last, params.sample_step), {}});
      add_deformations(db.skeleton, body, g.feet, m, params, g.segments.back(), g.stats);
      it = segment_of.emplace(e.segment_feature, static_cast<int>(g.segments.size()) - 1).first;
    }
    g.out_edges[node_of[e.from]].push_back(static_cast<int>(g.edges.size()));
    GroundPose entry;
    if (e.cost > 0.0) {
      // Both windows hold the joints of frames f-w..f+w in f's ground frame: the centre frame's stance ankle.
      const int ankle = g.feet.heel[static_cast<int>(features[e.from].side)];
      const size_t at = static_cast<size_t>(params.window_frames) * db.skeleton.size() + ankle;
      const Vec3 shift = features[e.from].window[at] - features[e.segment_feature].window[at];
      entry = {shift.x(), shift.z(), 0.0};
    }
    g.edges.push_back({node_of[e.from], node_of[e.to], it->second, e.cost, entry});
    if (e.cost > 0.0) {
      error_sum += e.cost;
      error_count++;
      g.stats.transition_error_max_m = std::max(g.stats.transition_error_max_m, e.cost);
    }
  }
  g.stats.transition_error_mean_m = error_count ? error_sum / error_count : 0.0;
  if (g.stats.deformations_kept) g.stats.deformation_quality_mean_m2 /= g.stats.deformations_kept;
  return g;
}

}  // namespace modus
