#include "modus/skills/reach_skill.hpp"

#include <algorithm>

#include "modus/core/easing.hpp"

namespace modus {
namespace {

constexpr char kName[] = "reach";

// One arm motion onto a handle, as planned: offsets per frame of the base segment.
struct ReachLayer : SkillLayer {
  Side side;
  int door;
  DoorFace face;
  double angle;   // the door's angle
  double swivel;  // of the IK solution on the last frame
  Quat hand_in_leaf;
  std::vector<RrtConfig> path;  // arm offsets, frames 0..n of the base
};

}  // namespace

std::string ReachSkill::name() const { return kName; }

void register_reach_skill(SkillRegistry& registry) {
  registry.add(kName, [](const SkillContext& c) { return std::make_unique<ReachSkill>(c); });
}

bool make_reach_problem(ManipulationContext& ctx, const Motion& base, const std::vector<Box>& obstacles, int door,
                        DoorFace face, double angle, Side side, ReachProblem& out) {
  const ManipulationBody& body = ctx.body;
  const Skeleton& s = body.skeleton();
  const ArmChain& arm = body.arm(side);
  const int n = base.frames() - 1;
  const Door& d = ctx.scene.doors[door];
  // The hand's orientation at the handle: straight on from the forearm as IK places it (the
  // wrist barely bent), found in two passes since the wrist's place depends on it a little.
  std::vector<Vec3> wp(s.size());
  std::vector<Quat> wr(s.size());
  const Vec3 root = base.root_positions[n];
  const double margin = ctx.params.arm.arm_margin_m;
  const Vec3 handle = d.handle_point(angle, face);
  Quat hand = Quat::Identity();
  forward_kinematics(s, root, base.pose(n), wp.data(), wr.data());
  hand = wr[arm.wrist];
  for (int pass = 0; pass < 2; ++pass) {
    const Vec3 wrist = handle - hand * body.grip_in_hand(side);
    out.ik = solve_arm_ik_search(
        s, arm, root, base.pose(n), wrist, hand, ctx.ik_scratch,
        [&](const Quat* pose) { return body.collides(root, pose, obstacles, margin, side, ctx.body_scratch); },
        deg_to_rad(ctx.params.arm.swivel_step_deg));
    if (out.ik.status != IkStatus::Ok && out.ik.status != IkStatus::JointLimit) return false;
    if (pass == 1) break;
    // The forearm's world rotation with the wrist as the data holds it on the last frame.
    std::vector<Quat> trial(base.pose(n), base.pose(n) + s.size());
    trial[arm.shoulder] = out.ik.shoulder_local;
    trial[arm.elbow] = out.ik.elbow_local;
    forward_kinematics(s, root, trial.data(), wp.data(), wr.data());
    hand = wr[arm.wrist];
  }
  out.hand_in_leaf = (d.leaf_turn(angle).inverse() * hand).normalized();
  if (out.ik.status != IkStatus::Ok) return false;

  std::vector<Quat> layered(base.pose(n), base.pose(n) + s.size());
  set_arm_pose(arm, out.ik, layered.data());
  TimedRrtProblem& p = out.rrt;
  p = ctx.arm_problem(RrtConfig::Zero(9), body.arm_offsets(side, base.pose(n), layered.data()), n);
  // A state: the arm offset from the base's own posture at that frame, free of the world.
  const Motion* m = &base;
  const ManipulationBody* b = &body;
  std::vector<Quat>* pose = &ctx.pose_scratch;
  ManipulationBody::Scratch* scratch = &ctx.body_scratch;
  p.valid = [m, b, obstacles, margin, side, pose, scratch](const RrtConfig& c, int f) {
    pose->assign(m->pose(f), m->pose(f) + m->joint_count);
    b->apply_arm_offsets(side, c, m->pose(f), pose->data());
    return !b->collides(m->root_positions[f], pose->data(), obstacles, margin, side, *scratch);
  };
  return true;
}

std::vector<std::pair<int, DoorFace>> ReachSkill::doors_in_reach(const SearchNode& node) const {
  std::vector<std::pair<int, DoorFace>> doors;
  const ManipulationContext& c = ctx_;
  const ReachParams& p = c.params.reach;
  // On a walking segment long enough for the arm to get there.
  if (node.step.edge < 0 || node.step.superimposed || node.step.frames < p.min_base_frames) return doors;
  const WorldState& w = c.worlds[node.world];
  if (w.grasp.door >= 0) return doors;  // the hand is busy
  for (size_t d = 0; d < c.scene.doors.size(); ++d) {
    const Door& door = c.scene.doors[d];
    // The handle of the face the character is on, off the leaf's plane, and ahead rather than behind.
    double off = 0.0;
    const DoorFace face = door.face_of(node.pose.x, node.pose.z, w.door_angles[d], &off);
    if (off < p.front_min_m) continue;
    const Vec3 h = door.handle_point(w.door_angles[d], face);
    const double dx = h.x() - node.pose.x, dz = h.z() - node.pose.z;
    if (planar_length(dx, dz) > p.reach_distance_m) continue;
    if (dx * std::sin(node.pose.heading) + dz * std::cos(node.pose.heading) < 0.0) continue;
    doors.push_back({static_cast<int>(d), face});
  }
  return doors;
}

bool ReachSkill::can_activate(const SearchNode& node) const { return !doors_in_reach(node).empty(); }

void ReachSkill::expand(const SearchNode& node, std::vector<Expansion>& out) {
  ManipulationContext& c = ctx_;
  const std::vector<std::pair<int, DoorFace>> doors = doors_in_reach(node);
  if (doors.empty()) return;
  const Motion base = c.step_base(node.step, node.step_start);
  const std::vector<Box>& obstacles = c.worlds.obstacles(node.world);
  const WorldState& world = c.worlds[node.world];
  for (const auto& [d, face] : doors) {
    const double angle = world.door_angles[d];
    for (Side side : {Side::Left, Side::Right}) {
      ReachProblem problem;
      if (!make_reach_problem(c, base, obstacles, d, face, angle, side, problem)) {
        continue;
      }
      TimedRrtResult r = plan_timed_rrt(problem.rrt, c.rng, c.rrt_options());
      if (!r.success) continue;
      auto layer = std::make_shared<ReachLayer>();
      layer->side = side;
      layer->door = d;
      layer->face = face;
      layer->angle = angle;
      layer->swivel = problem.ik.swivel;
      layer->hand_in_leaf = problem.hand_in_leaf;
      layer->path = std::move(r.path);
      WorldState next = c.worlds[node.world];
      next.grasp.door = d;
      next.grasp.face = face;
      next.grasp.side = side;
      next.grasp.swivel = problem.ik.swivel;
      next.grasp.hand_in_leaf = problem.hand_in_leaf;
      next.grasp.torso_angle = 0.0;
      const Quat* last = base.pose(base.frames() - 1);
      next.grasp.layer_end.assign(last, last + base.joint_count);
      set_arm_pose(c.body.arm(side), problem.ik, next.grasp.layer_end.data());
      Expansion x;
      x.graph_node = node.graph_node;
      x.pose = node.pose;
      x.cost = c.params.reach.cost_m;
      x.world = c.worlds.add(std::move(next));
      x.step.origin = node.pose;
      x.step.layer = std::move(layer);
      out.push_back(x);
    }
  }
}

void ReachSkill::superimpose(const PlanStep& step, LayeredMotion& lm, int first, int last) const {
  ManipulationContext& c = ctx_;
  const ReachLayer& rec = static_cast<const ReachLayer&>(*step.layer);
  const ManipulationBody& body = c.body;
  const Skeleton& s = body.skeleton();
  const ArmChain& arm = body.arm(rec.side);
  Motion& m = lm.motion;
  const int n = last - first + 1;  // the base's frames 1..n
  // The hand goes exactly onto the handle on the frame as synthesised: IK there, and its
  // difference to the plan blended in over the last frames.
  const GripTarget g = c.grip(rec.door, rec.face, rec.angle, rec.hand_in_leaf, rec.side);
  const ArmIkResult ik = c.regrip(rec.side, m.root_positions[last], m.pose(last), g, rec.swivel);
  RrtConfig fix = RrtConfig::Zero(9);
  if (ik.status == IkStatus::Ok || ik.status == IkStatus::JointLimit) {
    std::vector<Quat> layered(m.pose(last), m.pose(last) + s.size());
    set_arm_pose(arm, ik, layered.data());
    fix = body.arm_offsets(rec.side, m.pose(last), layered.data()) - rec.path[n];
  }
  const int blend = std::min(n, c.params.reach.final_blend_frames);
  for (int k = 1; k <= n; ++k) {
    const int f = first + k - 1;
    const double u = std::clamp(static_cast<double>(k - (n - blend)) / blend, 0.0, 1.0);
    const RrtConfig offsets = rec.path[k] + smoothstep(u) * fix;
    std::vector<Quat> own(m.pose(f), m.pose(f) + s.size());
    body.apply_arm_offsets(rec.side, offsets, own.data(), m.pose(f));
  }
  lm.contact[last] = {rec.door, arm.wrist, body.grip_in_hand(rec.side), g.handle};
}

}  // namespace modus
