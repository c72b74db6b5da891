// A joint hierarchy in its rest pose. Joints are stored parents-first, so a single forward
// pass computes world transforms.
#pragma once

#include <string>
#include <vector>

#include "modus/core/math.hpp"

namespace modus {

struct Joint {
  std::string name;
  int parent = -1;               // -1 for the root
  Vec3 offset = Vec3::Zero();    // metres, in the parent's frame
  Vec3 end_site = Vec3::Zero();  // offset of a BVH "End Site" child, zero when there is none
  bool has_end_site = false;
};

struct Skeleton {
  std::vector<Joint> joints;

  int size() const { return static_cast<int>(joints.size()); }
  // Index of the joint named `name`, or -1.
  int find(const std::string& name) const;
};

// World positions and world rotations of every joint for one pose given by the root position
// and the local rotations of all joints (the caller keeps both buffers: nothing is allocated).
void forward_kinematics(const Skeleton& skeleton, const Vec3& root_position, const Quat* local_rotations,
                        Vec3* world_positions, Quat* world_rotations);

// True when `joint` is `ancestor` or lies below it.
bool on_chain(const Skeleton& skeleton, int joint, int ancestor);

// One joint's world position and rotation: forward kinematics down its chain only.
void joint_world(const Skeleton& skeleton, const Vec3& root_position, const Quat* local_rotations, int joint,
                 Vec3& position, Quat& rotation);

}  // namespace modus
