#include "modus/skeleton.hpp"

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
  std::vector<Quat> scratch;
  if (!world_rotations) {
    scratch.resize(n);
    world_rotations = scratch.data();
  }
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

}  // namespace modus
