#include "modus/skills/displacement_skill.hpp"

#include <algorithm>

namespace modus {

// The hand on the handle, per frame of the partial motion.
struct DisplacementLayer : SkillLayer {
  Side side;
  int door;
  DoorFace face;
  Quat hand_in_leaf;
  std::vector<double> angles, swivels, torso;  // per frame 1..n
  std::vector<Vec3> torso_axes;
};

namespace {

constexpr char kName[] = "displace";

}  // namespace

std::string DisplacementSkill::name() const { return kName; }

void register_displacement_skill(SkillRegistry& registry) {
  registry.add(kName, [](const SkillContext& c) { return std::make_unique<DisplacementSkill>(c); });
}

bool DisplacementSkill::can_activate(const SearchNode& node) const {
  const WorldState& w = ctx_.worlds[node.world];
  return w.grasp.door >= 0 && w.door_angles[w.grasp.door] < ctx_.scene.doors[w.grasp.door].max_angle - 1e-6;
}

int DisplacementSkill::follow(const SearchNode& node, const Motion& base, bool may_stop_early, DisplacementLayer& rec,
                              std::vector<Quat>& last_pose) {
  ManipulationContext& c = ctx_;
  const DisplacementParams& params = c.params.displacement;
  const ManipulationBody& body = c.body;
  const Skeleton& s = body.skeleton();
  const WorldState& world = c.worlds[node.world];
  const Grasp& grasp = world.grasp;
  const Door& door = c.scene.doors[grasp.door];
  const ArmChain& arm = body.arm(grasp.side);
  const double max_turn = deg_to_rad(params.door_speed_deg_s) / c.fps();
  double angle = world.door_angles[grasp.door], swivel = grasp.swivel, torso = grasp.torso_angle;
  Vec3 axis = grasp.torso_axis;
  int still = 0;  // frames without the door moving
  double stretched_angle = 0.0;
  const int n = base.frames() - 1;
  // A quick look ahead: at frames a quarter, half and all the way through, is any angle the
  // door could have reached by then within the arm's reach (the torso's turn aside)? If not,
  // the hand is bound to let go: no need to work through the frames.
  if (!may_stop_early) {
    const double reach = arm.upper + arm.lower + body.grip_in_hand(grasp.side).norm() + params.reach_slack_m;
    for (const int f : {n / 4, n / 2, n}) {
      if (f < 1) continue;
      Vec3 shoulder;
      Quat turn;
      joint_world(s, base.root_positions[f], base.pose(f), arm.shoulder, shoulder, turn);
      const double widest = std::min(door.max_angle, angle + f * max_turn);
      bool any = false;
      for (int k = 0; k <= 8 && !any; ++k)
        any = (door.handle_point(angle + (widest - angle) * k / 8.0, grasp.face) - shoulder).norm() < reach;
      if (!any) return 0;
    }
  }
  std::vector<Quat> pose(s.size());
  // The world as it stands, the held door's leaf moved to each angle tried.
  std::vector<Box> obstacles = c.worlds.obstacles(node.world);
  for (int f = 1; f <= n; ++f) {
    const Vec3& root = base.root_positions[f];
    bool held = false;
    // The most the door may turn this frame first, then less, then not at all; a turn that
    // would stretch the arm near its end is kept only when nothing else holds (the handle would
    // run away from the hand).
    bool stretched = false;
    for (const double turn : {max_turn, 0.5 * max_turn, 0.25 * max_turn, 0.0, -1.0}) {
      if (turn < 0.0 && !stretched) break;
      const double a = turn < 0.0 ? stretched_angle : std::min(angle + turn, door.max_angle);
      Box& leaf = obstacles[c.scene.boxes.size() + grasp.door];
      leaf = door.leaf_box(a);
      pose.assign(base.pose(f), base.pose(f) + s.size());
      Vec3 next_axis = axis;
      const double next_torso = c.torso_turn(root, pose.data(), leaf, torso, next_axis);
      body.turn_spine(root, pose.data(), next_axis, next_torso);
      // The body under the arm first (no IK needed to rule the frame out), then the arm.
      if (body.collides(root, pose.data(), obstacles, c.params.locomotion.collision_margin_m, grasp.side,
                        c.body_scratch, ManipulationBody::Parts::AllButArm))
        continue;
      const GripTarget g = c.grip(grasp.door, grasp.face, a, rec.hand_in_leaf, grasp.side);
      const ArmIkResult ik = solve_arm_ik_search(
          s, arm, root, pose.data(), g.wrist, g.hand, c.ik_scratch,
          [&](const Quat* p) {
            return body.collides(root, p, obstacles, c.params.arm.arm_margin_m, grasp.side, c.body_scratch);
          },
          deg_to_rad(params.swivel_step_deg), swivel, deg_to_rad(params.swivel_range_deg));
      if (ik.status != IkStatus::Ok) continue;
      set_arm_pose(arm, ik, pose.data());
      if (turn > 0.0 && !stretched && ik.extension > params.stretch_limit) {
        stretched = true;
        stretched_angle = a;
        continue;
      }
      still = a > angle + 1e-9 ? 0 : still + 1;
      angle = a, swivel = ik.swivel, torso = next_torso, axis = next_axis;
      held = true;
      break;
    }
    if (!held) return f - 1;  // contact would break, or the body would touch: the door stops here
    rec.angles.push_back(angle);
    rec.swivels.push_back(swivel);
    rec.torso.push_back(torso);
    rec.torso_axes.push_back(axis);
    last_pose = pose;
    // Standing still: no point once the door is fully open or has stopped moving.
    if (may_stop_early && (angle >= door.max_angle - 1e-9 || still >= params.still_frames)) return f;
  }
  return n;
}

void DisplacementSkill::expand(const SearchNode& node, std::vector<Expansion>& out) {
  ManipulationContext& c = ctx_;
  const DisplacementParams& params = c.params.displacement;
  const WorldState& world = c.worlds[node.world];
  const int door = world.grasp.door;
  const double start_angle = world.door_angles[door];
  const double min_opening = deg_to_rad(params.min_opening_deg);
  // Bases: standing still, then every out-edge of the node in its original form; walking into
  // the world without the held door's leaf (which moves) rules an edge out before any IK.
  std::vector<Box> fixed = c.worlds.obstacles(node.world);
  fixed.erase(fixed.begin() + static_cast<std::ptrdiff_t>(c.scene.boxes.size() + door));
  const std::vector<Expansion> options =
      c.moves_from(node, params.hold_frames, fixed, c.params.locomotion.collision_margin_m);
  std::vector<Motion> bases;
  for (const Expansion& x : options) bases.push_back(c.base_of(x, node));
  for (size_t i = 0; i < options.size(); ++i) {
    Expansion x = options[i];
    const bool hold = x.step.edge < 0;
    auto layer = std::make_shared<DisplacementLayer>();
    DisplacementLayer& r = *layer;
    r.side = world.grasp.side;
    r.door = door;
    r.face = world.grasp.face;
    r.hand_in_leaf = world.grasp.hand_in_leaf;
    std::vector<Quat> last;
    const int frames = follow(node, bases[i], hold, r, last);
    if (frames < (hold ? params.min_hold_frames : x.step.frames)) continue;
    const double end_angle = r.angles.back();
    if (end_angle < start_angle + min_opening) continue;
    WorldState next = world;
    next.door_angles[door] = end_angle;
    next.grasp.swivel = r.swivels.back();
    next.grasp.torso_angle = r.torso.back();
    next.grasp.torso_axis = r.torso_axes.back();
    next.grasp.layer_end = last;
    if (hold) {
      x.step.frames = frames;
      x.path.frames = frames;
      x.duration_s = frames / c.fps();
      x.cost = c.standing_cost(x.duration_s);
    }
    x.world = c.worlds.add(std::move(next));
    x.step.layer = std::move(layer);
    out.push_back(x);
  }
}

void DisplacementSkill::superimpose(const PlanStep& step, LayeredMotion& lm, int first, int last) const {
  ManipulationContext& c = ctx_;
  const DisplacementLayer& rec = static_cast<const DisplacementLayer&>(*step.layer);
  const ManipulationBody& body = c.body;
  const ArmChain& arm = body.arm(rec.side);
  Motion& m = lm.motion;
  for (int f = first; f <= last; ++f) {
    const size_t k = static_cast<size_t>(f - first);
    const Vec3& root = m.root_positions[f];
    body.turn_spine(root, m.pose(f), rec.torso_axes[k], rec.torso[k]);
    const GripTarget g = c.grip(rec.door, rec.face, rec.angles[k], rec.hand_in_leaf, rec.side);
    const ArmIkResult ik = c.regrip(rec.side, root, m.pose(f), g, rec.swivels[k]);
    if (ik.status != IkStatus::Unreachable) set_arm_pose(arm, ik, m.pose(f));
    lm.contact[f] = {rec.door, arm.wrist, body.grip_in_hand(rec.side), g.handle};
    lm.door_angles[rec.door][f] = rec.angles[k];
  }
  lm.hold_door(rec.door, last + 1, rec.angles.back());
}

}  // namespace modus
