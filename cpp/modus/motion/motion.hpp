// A motion: root positions and local joint rotations over frames, as plain flat arrays
// (frame-major) so that algorithms can take views of it.
#pragma once

#include <vector>

#include "modus/core/math.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

struct Motion {
  double fps = 60.0;
  int joint_count = 0;
  std::vector<Vec3> root_positions;  // one per frame, metres
  std::vector<Quat> rotations;       // frame * joint_count + joint, local to the parent

  int frames() const { return static_cast<int>(root_positions.size()); }
  const Quat* pose(int frame) const { return rotations.data() + static_cast<size_t>(frame) * joint_count; }
  Quat* pose(int frame) { return rotations.data() + static_cast<size_t>(frame) * joint_count; }
  GroundPose ground(int frame) const { return ground_pose_of(root_positions[frame], pose(frame)[0]); }
  void resize(int frames) {
    root_positions.resize(frames);
    rotations.resize(static_cast<size_t>(frames) * joint_count);
  }
  // Appends one frame copied from `src`.
  void push_frame(const Vec3& root, const Quat* pose) {
    root_positions.push_back(root);
    rotations.insert(rotations.end(), pose, pose + joint_count);
  }
};

// World joint positions of every frame: frame * joints + joint.
std::vector<Vec3> joint_positions(const Skeleton& skeleton, const Motion& motion);

// Resamples to `fps` by interpolation (linear for positions, slerp for rotations).
Motion resample(const Motion& motion, double fps);

}  // namespace modus
