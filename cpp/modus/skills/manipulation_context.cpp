#include "modus/skills/manipulation_context.hpp"

#include <algorithm>

#include "modus/skills/locomotion_skill.hpp"

namespace modus {

std::vector<Expansion> ManipulationContext::moves_from(const SearchNode& node, const MotionGraph& graph,
                                                       int hold_frames, const std::vector<Box>& obstacles,
                                                       double margin) const {
  std::vector<Expansion> moves(1);
  Expansion& hold = moves[0];
  hold.graph_node = node.graph_node;
  hold.pose = node.pose;
  hold.step.origin = node.pose;
  hold.step.frames = hold_frames;
  hold.duration_s = hold_frames / fps();
  hold.cost = standing_cost(hold.duration_s);
  for (int e : graph.out_edges[node.graph_node]) {
    const EdgeMove move = edge_move(graph, node.pose, e, 0);
    if (!scene.inside_bounds(move.end.x, move.end.z, request.bounds_margin_m)) continue;
    if (track_collides(*move.track, move.step.origin, obstacles, margin, move.entry_shift, move.blend_frames)) continue;
    moves.push_back(move.expansion());
  }
  return moves;
}

GripTarget ManipulationContext::grip(int door, double angle, const Quat& hand_in_leaf, Side side) const {
  const Door& d = scene.doors[door];
  GripTarget g;
  g.hand = (d.leaf_turn(angle) * hand_in_leaf).normalized();
  g.handle = d.handle_point(angle);
  g.wrist = g.handle - g.hand * body.grip_in_hand(side);
  return g;
}

double ManipulationContext::torso_turn(const Vec3& root, const Quat* pose, const Box& leaf, double previous,
                                       Vec3& axis) const {
  Vec3 chest;
  Quat turn;
  joint_world(body.skeleton(), root, pose, body.spine().empty() ? 0 : body.spine().back(), chest, turn);
  const Vec3 near = leaf.closest_point(chest);
  Vec3 toward(near.x() - chest.x(), 0.0, near.z() - chest.z());
  const double distance = toward.norm();
  const double step = deg_to_rad(params.torso_step_deg);
  if (distance > 1e-6) {
    toward /= distance;
    axis = toward.cross(Vec3::UnitY());  // turning about it moves the chest against `toward`
  }
  if (distance < params.torso_near_m) return std::min(previous + step, deg_to_rad(params.torso_max_deg));
  return std::max(previous - step, 0.0);
}

}  // namespace modus
