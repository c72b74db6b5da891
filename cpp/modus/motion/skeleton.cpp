#include "modus/motion/skeleton.hpp"

#include <vector>

namespace modus {

int Skeleton::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (joints[i].name == name) return i;
  return -1;
}

void forward_kinematics(const Skeleton& skeleton, const Vec3& root_position, const Quat* local_rotations,
                        Vec3* world_positions, Quat* world_rotations) {
  const int n = skeleton.size();
  for (int i = 0; i < n; ++i) {
    const Joint& j = skeleton.joints[i];
    if (j.parent < 0) {
      world_positions[i] = root_position;
      world_rotations[i] = local_rotations[i];
    } else {
      world_positions[i] = world_positions[j.parent] + world_rotations[j.parent] * j.offset;
      world_rotations[i] = world_rotations[j.parent] * local_rotations[i];
    }
  }
}

bool on_chain(const Skeleton& skeleton, int joint, int ancestor) {
  for (; joint >= 0; joint = skeleton.joints[joint].parent)
    if (joint == ancestor) return true;
  return false;
}

void joint_world(const Skeleton& skeleton, const Vec3& root_position, const Quat* local_rotations, int joint,
                 Vec3& position, Quat& rotation) {
  int chain[64];
  int n = 0;
  for (int j = joint; j >= 0 && n < 64; j = skeleton.joints[j].parent) chain[n++] = j;
  position = root_position;
  rotation = Quat::Identity();
  for (int k = n - 1; k >= 0; --k) {
    const Joint& j = skeleton.joints[chain[k]];
    if (j.parent >= 0) position += rotation * j.offset;
    rotation = rotation * local_rotations[chain[k]];
  }
}

}  // namespace modus
