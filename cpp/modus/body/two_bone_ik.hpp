// Analytic two-bone IK (hip-knee-ankle, shoulder-elbow-wrist): bends the middle joint so the
// end joint reaches a target, keeping the chain in the plane it already bends in.
#pragma once

#include "modus/motion/skeleton.hpp"

namespace modus {

// Changes the local rotations of `root_joint` and `mid_joint` (the end joint's parent and
// grandparent) in `local` so that `end_joint` lands on `target` (or as close as the bone
// lengths allow), then gives the end joint back its former world orientation.
void solve_two_bone_ik(const Skeleton& skeleton, const Vec3& root_position, Quat* local, int end_joint,
                       const Vec3& target);

}  // namespace modus
