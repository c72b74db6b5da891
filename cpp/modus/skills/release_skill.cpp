#include "modus/skills/release_skill.hpp"

namespace modus {
namespace {

constexpr char kName[] = "release";

// The arm's way back to the walking's own posture.
struct ReleaseLayer : SkillLayer {
  Side side;
  int door;
  std::vector<RrtConfig> path;  // arm offsets, frames 0..n of the base
  double torso;                 // the spine's turn at frame 0, eased out to 0
  Vec3 torso_axis;
};

}  // namespace

std::string ReleaseSkill::name() const { return kName; }

void register_release_skill(SkillRegistry& registry) {
  registry.add(kName, [](const SkillContext& c) { return std::make_unique<ReleaseSkill>(c); });
}

void ReleaseSkill::expand(const SearchNode& node, std::vector<Expansion>& out) {
  ManipulationContext& c = ctx_;
  const WorldState& world = c.worlds[node.world];
  const Grasp& grasp = world.grasp;
  const ManipulationBody& body = c.body;
  const std::vector<Box>& obstacles = c.worlds.obstacles(node.world);
  const double margin = c.params.arm.arm_margin_m;
  // The body under the arm must be clear of the world (the door where it was left), as walking is.
  std::vector<Expansion> options =
      c.moves_from(node, c.params.release.hold_frames, obstacles, c.params.locomotion.collision_margin_m);
  for (Expansion& x : options) {
    const Motion base = c.base_of(x, node);
    const int n = base.frames() - 1;
    TimedRrtProblem p =
        c.arm_problem(body.arm_offsets(grasp.side, base.pose(0), grasp.layer_end.data()), RrtConfig::Zero(9), n);
    const Side side = grasp.side;
    const double torso = grasp.torso_angle;
    const Vec3 axis = grasp.torso_axis;
    p.valid = [&, n](const RrtConfig& offsets, int f) {
      std::vector<Quat>& pose = c.pose_scratch;
      pose.assign(base.pose(f), base.pose(f) + base.joint_count);
      body.turn_spine(base.root_positions[f], pose.data(), axis, torso * release_torso_share(f, n));
      body.apply_arm_offsets(side, offsets, pose.data(), pose.data());
      return !body.collides(base.root_positions[f], pose.data(), obstacles, margin, side, c.body_scratch);
    };
    TimedRrtResult r = plan_timed_rrt(p, c.rng, c.rrt_options());
    if (!r.success) continue;
    auto layer = std::make_shared<ReleaseLayer>();
    layer->side = side;
    layer->door = grasp.door;
    layer->path = std::move(r.path);
    layer->torso = torso;
    layer->torso_axis = axis;
    WorldState next = world;
    next.grasp = Grasp{};
    x.world = c.worlds.add(std::move(next));
    x.step.layer = std::move(layer);
    out.push_back(x);
  }
}

void ReleaseSkill::superimpose(const PlanStep& step, LayeredMotion& lm, int first, int last) const {
  const ReleaseLayer& rec = static_cast<const ReleaseLayer&>(*step.layer);
  const ManipulationBody& body = ctx_.body;
  Motion& m = lm.motion;
  const int n = last - first + 1;
  // The hold as synthesised (the frame before, with its layers) may differ a little from the
  // plan: the difference eases out with the arm's motion.
  RrtConfig fix = RrtConfig::Zero(9);
  if (first > 0) {
    std::vector<Quat> own(lm.base.pose(first - 1), lm.base.pose(first - 1) + m.joint_count);
    body.turn_spine(m.root_positions[first - 1], own.data(), rec.torso_axis, rec.torso);
    fix = body.arm_offsets(rec.side, own.data(), m.pose(first - 1)) - rec.path[0];
  }
  for (int k = 1; k <= n; ++k) {
    const int f = first + k - 1;
    const double share = release_torso_share(k, n);
    body.turn_spine(m.root_positions[f], m.pose(f), rec.torso_axis, rec.torso * share);
    const std::vector<Quat> turned(m.pose(f), m.pose(f) + m.joint_count);
    body.apply_arm_offsets(rec.side, rec.path[k] + share * fix, turned.data(), m.pose(f));
  }
}

}  // namespace modus
