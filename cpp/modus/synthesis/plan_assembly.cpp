#include "modus/synthesis/plan_assembly.hpp"

#include <algorithm>

#include "modus/body/self_collision.hpp"
#include "modus/core/easing.hpp"
#include "modus/synthesis/foot_lock.hpp"
#include "modus/synthesis/motion_synthesis.hpp"

namespace modus {
namespace {

// Rounds of locking the feet again with the corrections that pushed a leg in faded out.
constexpr int kLockRounds = 3;

// The joints a heel's lock turns (two-bone IK: thigh, knee, ankle), the capsules that move
// with them and the arm-against-leg pairs of self-collision they are in, per side.
struct LegParts {
  std::vector<int> joints, capsules;
  std::vector<CapsulePair> arm_pairs;
};

LegParts leg_parts(const CharacterLibrary& c, Side side) {
  LegParts p;
  const LimbJoints& l = c.joints().limbs(side);
  p.joints = {l.thigh, l.knee, l.ankle};
  const Skeleton& s = c.skeleton();
  for (size_t k = 0; k < c.body().capsules.size(); ++k)
    if (on_chain(s, c.body().capsules[k].joint_a, l.thigh)) p.capsules.push_back(static_cast<int>(k));
  for (const CapsulePair& pair : self_collision_pairs(s, c.joints(), c.body()))
    if (std::find(p.capsules.begin(), p.capsules.end(), pair.b) != p.capsules.end()) p.arm_pairs.push_back(pair);
  return p;
}

// Per frame: does a leg capsule of `parts`, its joints as `legs` has them and the rest of the
// body as `m` has it, touch a box of the scene, a door's leaf at its angle of the frame, or an
// arm (a locked leg turned into the free hand's path)?
std::vector<char> leg_hits(const CharacterLibrary& c, const Scene& scene, const Motion& legs, const Motion& m,
                           const std::vector<std::vector<double>>& door_angles, const LegParts& parts) {
  const Skeleton& s = c.skeleton();
  std::vector<Vec3> wp(s.size()), points;
  std::vector<Quat> wr(s.size()), pose(s.size());
  std::vector<Box> obstacles;
  std::vector<char> hits(m.frames(), 0);
  for (int f = 0; f < m.frames(); ++f) {
    obstacles = scene.boxes;
    for (size_t d = 0; d < scene.doors.size(); ++d) obstacles.push_back(scene.doors[d].leaf_box(door_angles[d][f]));
    pose.assign(m.pose(f), m.pose(f) + s.size());
    for (int j : parts.joints) pose[j] = legs.pose(f)[j];
    forward_kinematics(s, m.root_positions[f], pose.data(), wp.data(), wr.data());
    capsule_points(s, c.body(), wp.data(), wr.data(), points);
    for (int k : parts.capsules)
      for (const Box& b : obstacles)
        if (capsule_touches(points[2 * k], points[2 * k + 1], c.body().capsules[k].radius, b)) hits[f] = 1;
    if (!hits[f]) hits[f] = self_collision(c.body(), parts.arm_pairs, points) >= 0;
  }
  return hits;
}

}  // namespace

AssembledPlan assemble(const CharacterLibrary& character, const PlanResult& plan,
                       const std::vector<const Skill*>& skills, const Task& task, const Scene& scene) {
  AssembledPlan out;
  if (!plan.success) return out;
  SynthesizedMotion synthesized = synthesize_plan(character.database(), character.graph(), plan);
  const Motion unlocked = synthesized.motion;
  const FootLockParams lock;
  lock_feet(character.skeleton(), character.foot_slide_meter(), synthesized.motion, lock);
  // Layers (arm motions on top of walking, the doors they move) go on after the feet are locked.
  out.layered.motion = std::move(synthesized.motion);
  out.layered.reset_layers(static_cast<int>(scene.doors.size()));
  out.frame_modes.assign(out.layered.motion.frames(), task.start_mode);
  for (size_t s = 0; s < plan.steps.size(); ++s) {
    int first = 0, last = -1;
    if (!layer_range(synthesized, plan, static_cast<int>(s), first, last)) continue;
    for (int f = first; f <= last; ++f) out.frame_modes[f] = plan.steps[s].mode;
    skills[plan.steps[s].skill]->superimpose(plan.steps[s], out.layered, first, last);
  }
  out.step_of_frame = std::move(synthesized.step_of_frame);

  // Where a locked heel pushed a leg into the world or into an arm that the data's leg kept
  // clear of, the lock fades out (over its release frames on either side) and the feet are
  // locked again.
  Motion& m = out.layered.motion;
  const int n = m.frames();
  const LegParts parts[2] = {leg_parts(character, Side::Left), leg_parts(character, Side::Right)};
  std::vector<double> share[2] = {std::vector<double>(n, 1.0), std::vector<double>(n, 1.0)};
  const std::vector<char> hit_unlocked[2] = {
      leg_hits(character, scene, unlocked, m, out.layered.door_angles, parts[0]),
      leg_hits(character, scene, unlocked, m, out.layered.door_angles, parts[1])};
  for (int round = 0; round < kLockRounds; ++round) {
    bool faded = false;
    for (int side = 0; side < 2; ++side) {
      const std::vector<char> hits = leg_hits(character, scene, m, m, out.layered.door_angles, parts[side]);
      for (int f = 0; f < n; ++f) {
        if (!hits[f] || hit_unlocked[side][f] || share[side][f] == 0.0) continue;
        faded = true;
        for (int g = std::max(0, f - lock.release_frames); g <= std::min(n - 1, f + lock.release_frames); ++g)
          share[side][g] =
              std::min(share[side][g], smoothstep(static_cast<double>(std::abs(g - f)) / lock.release_frames));
      }
    }
    if (!faded) break;
    for (int f = 0; f < n; ++f)
      for (const LegParts& p : parts)
        for (int j : p.joints) m.pose(f)[j] = unlocked.pose(f)[j];
    lock_feet(character.skeleton(), character.foot_slide_meter(), m, lock, share);
  }
  return out;
}

}  // namespace modus
