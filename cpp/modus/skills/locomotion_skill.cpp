#include "modus/skills/locomotion_skill.hpp"

#include <algorithm>
#include <cmath>

#include "modus/core/easing.hpp"

namespace modus {

bool track_collides(const SegmentTrack& t, const GroundPose& origin_pose, const std::vector<Box>& boxes, double margin,
                    const Vec3& entry_shift, int blend_frames) {
  const GroundFrame origin(origin_pose);
  const size_t per_frame = t.radii.size();
  for (size_t s = 0; s < t.sample_frames.size(); ++s) {
    const double w = blend_frames > 0 ? fade_out(static_cast<double>(t.sample_frames[s]) / blend_frames) : 0.0;
    const Vec3 shift = w * entry_shift;
    const Vec3 c = origin.apply(t.sample_centers[s] + shift);
    for (const Box& box : boxes) {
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

namespace {

constexpr char kName[] = "locomotion";

}  // namespace

LocomotionSkill::LocomotionSkill(const SkillContext& c)
    : graph_(c.character.graph()), scene_(c.scene), worlds_(c.worlds), params_(c.params.locomotion) {}

std::string LocomotionSkill::name() const { return kName; }

void register_locomotion_skill(SkillRegistry& registry) {
  registry.add(kName, [](const SkillContext& c) { return std::make_unique<LocomotionSkill>(c); });
}

Task locomotion_task() {
  Task t;
  t.modes = {"locomotion"};
  t.next = {{0}};
  t.skills = {{kName, {0}, 0}};
  return t;
}

EdgeMove edge_move(const MotionGraph& graph, const GroundPose& from, int e, int variant) {
  const GraphEdge& edge = graph.edges[e];
  const Segment& segment = graph.segments[edge.segment];
  EdgeMove m;
  m.step.edge = e;
  m.to_node = edge.to;
  m.step.variant = variant;
  m.step.origin = GroundFrame(from).compose(edge.entry);
  m.step.frames = segment.last_frame - segment.first_frame;
  m.track = &segment.variant_track(variant);
  m.end = GroundFrame(m.step.origin).compose(m.track->root.back());
  m.entry_shift = Vec3(-edge.entry.x, 0.0, -edge.entry.z);
  m.blend_frames = edge.is_transition() ? std::min(graph.params.blend_frames, m.step.frames) : 0;
  m.length_m = m.track->length;
  m.duration_s = m.step.frames / graph.fps;
  return m;
}

Expansion EdgeMove::expansion() const {
  Expansion x;
  x.graph_node = to_node;
  x.pose = end;
  x.cost = length_m;
  x.duration_s = duration_s;
  x.path.track = &track->root;
  x.path.origin = step.origin;
  x.path.entry_shift = entry_shift;
  x.path.blend_frames = blend_frames;
  x.path.frames = step.frames;
  x.step = step;
  return x;
}

void LocomotionSkill::expand(const SearchNode& node, std::vector<Expansion>& out) {
  const std::vector<Box>& obstacles = worlds_.obstacles(node.world);
  const auto& edges = graph_.out_edges[node.graph_node];
  const size_t count =
      params_.max_children > 0 ? std::min(edges.size(), static_cast<size_t>(params_.max_children)) : edges.size();
  for (size_t i = 0; i < count; ++i) {
    const int e = edges[i];
    const Segment& segment = graph_.segments[graph_.edges[e].segment];
    const int variants = params_.use_deformations ? segment.variants() : 1;
    for (int v = 0; v < variants; ++v) {
      const EdgeMove move = edge_move(graph_, node.pose, e, v);
      const SegmentTrack& track = *move.track;
      const GroundFrame placed(move.step.origin);
      const int blend = move.blend_frames;
      const Vec3& entry_shift = move.entry_shift;
      if (track_collides(track, move.step.origin, obstacles, params_.collision_margin_m, entry_shift, blend)) {
        continue;
      }
      bool inside = true;
      for (int k : track.sample_frames) {
        double x, z;
        placed.place(track.root[k].x, track.root[k].z, x, z);
        inside = inside && scene_.inside_bounds(x, z, params_.bounds_margin_m);
      }
      if (!inside) continue;
      out.push_back(move.expansion());
    }
  }
}

}  // namespace modus
