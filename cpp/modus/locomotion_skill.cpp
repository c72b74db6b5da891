#include "modus/locomotion_skill.hpp"

#include <algorithm>
#include <cmath>

#include "modus/blend.hpp"
#include "modus/random.hpp"

namespace modus {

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
      if (planar_length(c.x() - box.center_x, c.z() - box.center_z) > reach + box.bounding_radius()) continue;
      if (box.footprint_distance(c.x(), c.z()) > reach) continue;
      for (size_t i = 0; i < per_frame; ++i) {
        const double r = t.radii[i] + margin;
        if (box.squared_distance(origin.apply(t.points[s * per_frame + i] + shift)) < r * r) return true;
      }
    }
  }
  return false;
}

LocomotionSkill::LocomotionSkill(const MotionGraph& graph, const Scene& scene, const PlanRequest& request,
                                 int max_children)
    : graph_(graph), scene_(scene), request_(request), max_children_(max_children) {}

void LocomotionSkill::expand(const SearchNode& node, std::vector<Expansion>& out) {
  const GroundFrame frame(node.pose);
  const auto& edges = graph_.out_edges[node.graph_node];
  const size_t count = max_children_ > 0 ? std::min(edges.size(), static_cast<size_t>(max_children_)) : edges.size();
  for (size_t i = 0; i < count; ++i) {
    const int e = edges[i];
    const GraphEdge& edge = graph_.edges[e];
    const Segment& segment = graph_.segments[edge.segment];
    const GroundPose origin = frame.compose(edge.entry);
    const GroundFrame placed(origin);
    // The previous root, seen from the segment's first root: the body fades from there.
    const Vec3 entry_shift(-edge.entry.x, 0.0, -edge.entry.z);
    const int blend =
        edge.is_transition() ? std::min(graph_.params.blend_frames, segment.last_frame - segment.first_frame) : 0;
    const int variants = request_.use_deformations ? segment.variants() : 1;
    for (int v = 0; v < variants; ++v) {
      const SegmentTrack& track = segment.variant_track(v);
      if (track_collides(track, origin, scene_, request_.collision_margin_m, entry_shift, blend)) continue;
      bool inside = true;
      for (int k : track.sample_frames) {
        double x, z;
        placed.place(track.root[k].x, track.root[k].z, x, z);
        inside = inside && scene_.inside_bounds(x, z, request_.bounds_margin_m);
      }
      if (!inside) continue;
      // The goal test runs on every frame, where synthesis will put the root (the
      // transition's root offset fades over the blend): the motion may stop inside a segment.
      int best_k = -1;
      double best_d = 1e300;
      for (int k = 1; k < static_cast<int>(track.root.size()); ++k) {
        const double w = blend > 0 ? transition_fade(static_cast<double>(k) / blend) : 0.0;
        double x, z;
        placed.place(track.root[k].x + w * entry_shift.x(), track.root[k].z + w * entry_shift.z(), x, z);
        const double d = planar_length(x - request_.goal_x, z - request_.goal_z);
        if (d < best_d) best_d = d, best_k = k;
      }
      Expansion x;
      x.graph_node = edge.to;
      x.pose = placed.compose(track.root.back());
      x.cost = track.length;
      x.duration_s = (segment.last_frame - segment.first_frame) / graph_.fps;
      x.goal_frames = best_d <= request_.goal_radius ? best_k : -1;
      x.closest_m = best_d;
      x.step.edge = e;
      x.step.variant = v;
      x.step.origin = origin;
      x.step.frames = segment.last_frame - segment.first_frame;
      out.push_back(x);
    }
  }
}

}  // namespace modus
