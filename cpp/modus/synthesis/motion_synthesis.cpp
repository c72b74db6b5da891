#include "modus/synthesis/motion_synthesis.hpp"

#include <algorithm>

#include "modus/core/easing.hpp"
#include "modus/motion/deformation.hpp"

namespace modus {
namespace {

// Places frame f of clip motion m so that the clip's ground pose at `anchor` lands on `world`.
struct Placement {
  GroundPose delta;  // world pose of the clip's origin
  Placement(const Motion& m, int anchor, const GroundPose& world) : Placement(m.ground(anchor), world) {}
  // delta composed with the anchor's pose gives `world`: delta = world * anchor^-1.
  Placement(const GroundPose& anchor, const GroundPose& world) : delta(world.compose(anchor.relative(GroundPose{}))) {}
  Vec3 position(const Vec3& p) const { return delta.apply(p); }
  Quat rotation(const Quat& q) const { return yaw_quat(delta.heading) * q; }
};

// Root rotation with its heading taken out, so that pose offsets do not turn the path.
Quat without_heading(const Quat& q) { return yaw_quat(-heading_of(q)) * q; }

}  // namespace

Motion node_frame(const Database& db, const MotionGraph& graph, int graph_node, const GroundPose& pose) {
  Motion out;
  out.fps = db.fps;
  out.joint_count = db.skeleton.size();
  const GraphNode& node = graph.nodes[graph_node];
  const Motion& m = db.clips[node.clip].motion;
  const Placement place(m, node.frame, pose);
  std::vector<Quat> frame(m.pose(node.frame), m.pose(node.frame) + out.joint_count);
  frame[0] = place.rotation(frame[0]);
  out.push_frame(place.position(m.root_positions[node.frame]), frame.data());
  return out;
}

void append_step_frames(const Database& db, const MotionGraph& graph, const PlanStep& step, Motion& out) {
  const int J = db.skeleton.size();
  if (step.edge < 0) {  // a hold: the last frame, standing still
    const std::vector<Quat> last(out.pose(out.frames() - 1), out.pose(out.frames() - 1) + J);
    const Vec3 root = out.root_positions.back();
    for (int k = 0; k < step.frames; ++k) out.push_frame(root, last.data());
    return;
  }
  std::vector<Quat> pose(J);
  const GraphEdge& edge = graph.edges[step.edge];
  const Segment& seg = graph.segments[edge.segment];
  const GraphNode& from = graph.nodes[edge.from];
  const Motion& a = db.clips[from.clip].motion;
  // The segment's frames (deformed when the plan took a deformed variant), from index 0.
  const Motion b = deform_segment(db.clips[seg.clip].motion, seg.first_frame, seg.last_frame,
                                  deg_to_rad(seg.variant_angle_deg(step.variant)));
  // Placed by the original first frame, as the planner placed it.
  const Placement place(db.clips[seg.clip].motion.ground(seg.first_frame), step.origin);

  // Offsets that make the new segment start exactly where the previous one ended: the
  // root (the edge's entry shifted the segment so that the planted foot stays put) and
  // every joint's rotation.
  const Vec3 root_offset = out.root_positions.back() - place.position(b.root_positions[0]);
  std::vector<Quat> offset(J);
  offset[0] = without_heading(a.pose(from.frame)[0]) * without_heading(b.pose(0)[0]).inverse();
  for (int j = 1; j < J; ++j) offset[j] = a.pose(from.frame)[j] * b.pose(0)[j].inverse();
  const int length = seg.last_frame - seg.first_frame;
  const int blend = std::max(1, std::min(graph.params.blend_frames, length));

  for (int f = 1; f <= step.frames; ++f) {
    const double w = edge.is_transition() ? fade_out(static_cast<double>(f) / blend) : 0.0;
    const Quat* src = b.pose(f);
    for (int j = 1; j < J; ++j) pose[j] = w > 0.0 ? Quat::Identity().slerp(w, offset[j]) * src[j] : src[j];
    const double h = heading_of(src[0]);
    const Quat root_local =
        w > 0.0 ? Quat::Identity().slerp(w, offset[0]) * without_heading(src[0]) : without_heading(src[0]);
    pose[0] = place.rotation(yaw_quat(h) * root_local);
    out.push_frame(place.position(b.root_positions[f]) + w * root_offset, pose.data());
  }
}

Motion step_base(const Database& db, const MotionGraph& graph, const PlanStep& step, const GroundPose& step_start) {
  Motion m = node_frame(db, graph, graph.edges[step.edge].from, step_start);
  append_step_frames(db, graph, step, m);
  return m;
}

Motion hold_base(const Database& db, const MotionGraph& graph, int graph_node, const GroundPose& pose, int frames) {
  Motion m = node_frame(db, graph, graph_node, pose);
  PlanStep hold;
  hold.frames = frames;
  append_step_frames(db, graph, hold, m);
  return m;
}

SynthesizedMotion synthesize_plan(const Database& db, const MotionGraph& graph, const PlanResult& plan) {
  SynthesizedMotion out;
  // Frame 0: the start node's own frame, placed at the start pose.
  out.motion = node_frame(db, graph, plan.start_node, plan.start);
  out.step_of_frame.push_back(-1);
  for (size_t s = 0; s < plan.steps.size(); ++s) {
    const PlanStep& step = plan.steps[s];
    if (step.superimposed) continue;  // layers are laid on afterwards, by their skills
    append_step_frames(db, graph, step, out.motion);
    out.step_of_frame.resize(out.motion.frames(), static_cast<int>(s));
  }
  return out;
}

bool layer_range(const SynthesizedMotion& m, const PlanResult& plan, int s, int& first, int& last) {
  int base = s;
  if (plan.steps[s].superimposed) {
    base = s - 1;
    while (base >= 0 && plan.steps[base].superimposed) --base;
  }
  if (base < 0) return false;
  first = -1;
  for (int f = 0; f < static_cast<int>(m.step_of_frame.size()); ++f)
    if (m.step_of_frame[f] == base) {
      if (first < 0) first = f;
      last = f;
    }
  return first >= 0;
}

}  // namespace modus
