// Self-collision: the pairs of body capsules that can meet when an arm moves on its own (upper
// arm, forearm against the torso and the legs), and a test of one posture.
#pragma once

#include <vector>

#include "modus/body/body_model.hpp"
#include "modus/body/joint_map.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

struct CapsulePair {
  int a, b;  // indices into BodyModel::capsules; a is the arm's
};

// Arm capsules (from the shoulder joint down) against torso and leg capsules; pairs that share a
// joint, or meet at the shoulder, are left out.
std::vector<CapsulePair> self_collision_pairs(const Skeleton& skeleton, const JointMap& joints, const BodyModel& body);

// Closest distance between segments ab and cd.
double segment_distance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Capsule endpoints of a posture, two per capsule (from forward kinematics).
void capsule_points(const Skeleton& skeleton, const BodyModel& body, const Vec3* world_positions,
                    const Quat* world_rotations, std::vector<Vec3>& points);

// The first pair that overlaps by more than `slack_m`, or -1. `points` from capsule_points.
int self_collision(const BodyModel& body, const std::vector<CapsulePair>& pairs, const std::vector<Vec3>& points,
                   double slack_m = 0.01);

}  // namespace modus
