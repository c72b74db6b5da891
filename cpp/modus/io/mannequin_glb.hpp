// The project's own character: a skinned mannequin made of the body model's capsules on the
// database skeleton, written as a binary glTF (GLB). What the viewer sees is what collides.
#pragma once

#include <cstdint>
#include <vector>

#include "modus/body/body_model.hpp"
#include "modus/body/joint_map.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

// GLB bytes: one node per joint (named as the joint, translation = offset, identity rotation,
// so BVH-style local rotations drive it directly), one skinned mesh bound rigidly to the
// joints, vertex colours marking left (warm), right (cool) and the trunk.
std::vector<uint8_t> make_mannequin_glb(const Skeleton& skeleton, const JointMap& joints, const BodyModel& body);

}  // namespace modus
