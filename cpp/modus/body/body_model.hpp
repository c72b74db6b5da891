// The character's collision body: one capsule per bone, sized from the skeleton.
#pragma once

#include <vector>

#include "modus/body/joint_map.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

struct Capsule {
  int joint_a, joint_b;  // the bone runs from joint_a to joint_b (or to b's end site when a == b)
  double radius;
  bool to_end_site = false;
};

struct BodyModel {
  std::vector<Capsule> capsules;
};

// Capsules for every bone longer than 2 cm: the torso and head thick, limbs thinner, in
// proportion to the bone's length. Fingers and other short bones are covered by their parent.
BodyModel make_body_model(const Skeleton& skeleton, const JointMap& joints);

// Endpoints of a capsule in world space, from world joint positions and rotations.
void capsule_endpoints(const Skeleton& skeleton, const Capsule& c, const Vec3* world_positions,
                       const Quat* world_rotations, Vec3& a, Vec3& b);

}  // namespace modus
