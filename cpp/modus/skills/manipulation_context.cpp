#include "modus/skills/manipulation_context.hpp"

#include <algorithm>

#include "modus/skills/locomotion_skill.hpp"
#include "modus/synthesis/motion_synthesis.hpp"

namespace modus {

ManipulationContext::ManipulationContext(const SkillContext& c)
    : character(c.character),
      body(c.character.manipulation_body()),
      scene(c.scene),
      worlds(c.worlds),
      params(c.params),
      rng(c.rng) {}

TimedRrtProblem ManipulationContext::arm_problem(const RrtConfig& start, const RrtConfig& goal, int frames) const {
  TimedRrtProblem p;
  p.start = start;
  p.goal = goal;
  p.start_frame = 0;
  p.goal_frame = frames;
  p.lower = start.cwiseMin(goal).array() - params.arm.rrt_sample_margin_rad;
  p.upper = start.cwiseMax(goal).array() + params.arm.rrt_sample_margin_rad;
  p.max_step = params.arm.speed_rad_s / fps();
  return p;
}

TimedRrtOptions ManipulationContext::rrt_options() const {
  TimedRrtOptions o;
  o.max_iterations = params.arm.rrt_iterations;
  return o;
}

std::vector<Expansion> ManipulationContext::moves_from(const SearchNode& node, int hold_frames,
                                                       const std::vector<Box>& obstacles, double margin) const {
  const MotionGraph& graph = character.graph();
  std::vector<Expansion> moves(1);
  Expansion& hold = moves[0];
  hold.graph_node = node.graph_node;
  hold.pose = node.pose;
  hold.step.origin = node.pose;
  hold.step.frames = hold_frames;
  hold.duration_s = hold_frames / fps();
  hold.cost = standing_cost(hold.duration_s);
  hold.path.origin = node.pose;
  hold.path.frames = hold_frames;
  for (int e : graph.out_edges[node.graph_node]) {
    const EdgeMove move = edge_move(graph, node.pose, e, 0);
    if (!scene.inside_bounds(move.end.x, move.end.z, params.locomotion.bounds_margin_m)) continue;
    if (track_collides(*move.track, move.step.origin, obstacles, margin, move.entry_shift, move.blend_frames)) continue;
    moves.push_back(move.expansion());
  }
  return moves;
}

Motion ManipulationContext::base_of(const Expansion& move, const SearchNode& node) const {
  return move.step.edge < 0
             ? hold_base(character.database(), character.graph(), node.graph_node, node.pose, move.step.frames)
             : step_base(move.step, node.pose);
}

Motion ManipulationContext::step_base(const PlanStep& step, const GroundPose& step_start) const {
  return modus::step_base(character.database(), character.graph(), step, step_start);
}

GripTarget ManipulationContext::grip(int door, DoorFace face, double angle, const Quat& hand_in_leaf, Side side) const {
  const Door& d = scene.doors[door];
  GripTarget g;
  g.hand = (d.leaf_turn(angle) * hand_in_leaf).normalized();
  g.handle = d.handle_point(angle, face);
  g.wrist = g.handle - g.hand * body.grip_in_hand(side);
  return g;
}

ArmIkResult ManipulationContext::regrip(Side side, const Vec3& root, const Quat* pose, const GripTarget& target,
                                        double swivel) {
  constexpr double kStepDeg = 2.0, kRangeDeg = 20.0;
  return solve_arm_ik_search(body.skeleton(), body.arm(side), root, pose, target.wrist, target.hand, ik_scratch, {},
                             deg_to_rad(kStepDeg), swivel, deg_to_rad(kRangeDeg));
}

double ManipulationContext::torso_turn(const Vec3& root, const Quat* pose, const Box& leaf, double previous,
                                       Vec3& axis) const {
  const DisplacementParams& p = params.displacement;
  Vec3 chest;
  Quat turn;
  joint_world(body.skeleton(), root, pose, body.spine().empty() ? 0 : body.spine().back(), chest, turn);
  const Vec3 near = leaf.closest_point(chest);
  Vec3 toward(near.x() - chest.x(), 0.0, near.z() - chest.z());
  const double distance = toward.norm();
  const double step = deg_to_rad(p.torso_step_deg);
  if (distance > 1e-6) {
    toward /= distance;
    axis = toward.cross(Vec3::UnitY());  // turning about it moves the chest against `toward`
  }
  if (distance < p.torso_near_m) return std::min(previous + step, deg_to_rad(p.torso_max_deg));
  return std::max(previous - step, 0.0);
}

}  // namespace modus
